"""Content negotiation, and the responses of JSON documents and of column tables (the
tables' encoders are :mod:`service.evaluate.tables`)."""

from __future__ import annotations

import asyncio
import logging
from collections.abc import Sequence
from typing import TYPE_CHECKING

import orjson
from fastapi import Request
from starlette.responses import Response, StreamingResponse
from starlette.types import Message, Receive, Scope, Send

from service.evaluate.tables import (
    JSON_BLOCK_VALUES,
    csv_blocks,
    json_blocks,
    npz_bytes,
    parquet_bytes,
)

if TYPE_CHECKING:
    from service.evaluate.tables import Columns

__all__ = ["negotiate", "acceptable", "image_format", "json_response",
           "TimedStreamingResponse", "columns_response", "column_media_type", "COLUMN_MEDIA",
           "CSV", "NPZ", "PARQUET", "PNG", "SVG", "JSON"]

log = logging.getLogger("service.media")

JSON = "application/json"
CSV = "text/csv"
NPZ = "application/x-npz"
PARQUET = "application/vnd.apache.parquet"
PNG = "image/png"
SVG = "image/svg+xml"


def _media_ranges(accept: str) -> list[tuple[str, str, float]]:
    """The media ranges of an Accept header as ``(type, subtype, q)``, lower case.

    A range whose q-value is not a number from 0 to 1 is left out (RFC 9110, 12.4.2);
    parameters other than ``q`` are not compared.
    """
    ranges = []
    for part in accept.split(","):
        media, *parameters = part.split(";")
        kind, slash, subtype = media.strip().lower().partition("/")
        if not slash or not kind or not subtype:
            continue
        q = 1.0
        for parameter in parameters:
            name, _, value = parameter.partition("=")
            if name.strip().lower() == "q":
                try:
                    q = float(value.strip())
                except ValueError:
                    q = -1.0
        if 0.0 <= q <= 1.0:
            ranges.append((kind, subtype.strip(), q))
    return ranges


def _quality(ranges: list[tuple[str, str, float]], media_type: str) -> tuple[float, int]:
    """``(q, specificity)`` of ``media_type`` by the most specific range naming it
    (``type/subtype`` 2, ``type/*`` 1, ``*/*`` 0); ``(0, -1)`` when none does."""
    kind, _, subtype = media_type.partition("/")
    best = (0.0, -1)
    for range_kind, range_subtype, q in ranges:
        if (range_kind, range_subtype) == (kind, subtype):
            specificity = 2
        elif range_kind == kind and range_subtype == "*":
            specificity = 1
        elif (range_kind, range_subtype) == ("*", "*"):
            specificity = 0
        else:
            continue
        if specificity > best[1]:
            best = (q, specificity)
    return best


def negotiate(request: Request, offered: Sequence[str]) -> str:
    """The one of ``offered`` the Accept header prefers (RFC 9110, 12.5.1).

    The highest q-value wins; at equal q, a type the header names outright wins over
    one matched by a wildcard, then the earlier offer. With no Accept header, or none
    of ``offered`` acceptable, the first offer (the route's default): never a 406.
    """
    ranges = _media_ranges(request.headers.get("accept", ""))
    best, best_key = offered[0], (0.0, -1)
    for media_type in offered:
        key = _quality(ranges, media_type)
        if key[0] > 0.0 and key > best_key:
            best, best_key = media_type, key
    return best


def acceptable(request: Request, media_type: str) -> bool:
    """Whether the Accept header admits ``media_type`` (no header admits everything)."""
    accept = request.headers.get("accept", "")
    return not accept.strip() or _quality(_media_ranges(accept), media_type)[0] > 0.0


def image_format(request: Request) -> str | None:
    """``"png"`` or ``"svg"`` when the Accept header prefers that image to JSON, else
    ``None`` (the answer is JSON): the v1 image forms of the JSON operations."""
    chosen = negotiate(request, (JSON, PNG, SVG))
    return "png" if chosen == PNG else "svg" if chosen == SVG else None


def json_response(body: object, status_code: int = 200) -> Response:
    """JSON of dicts, lists, floats and numpy arrays (NaN is written as null)."""
    return Response(orjson.dumps(body, option=orjson.OPT_SERIALIZE_NUMPY),
                    status_code=status_code, media_type="application/json")


#: Scope key set when a streamed answer was cut short by the write timeout.
WRITE_TIMED_OUT = "attitude.write_timed_out"


class _WriteTimeout(Exception):
    pass


class TimedStreamingResponse(StreamingResponse):
    """A streamed answer whose every write must be taken by the client within the
    app's ``write_timeout_seconds``; past it the answer is cut short and the
    connection closed, so that a client that does not read cannot pin memory."""

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        app = scope.get("app")
        timeout = app.state.settings.write_timeout_seconds if app is not None else None

        async def timed_send(message: Message) -> None:
            try:
                await asyncio.wait_for(send(message), timeout)
            except TimeoutError:
                scope[WRITE_TIMED_OUT] = True
                log.warning("write timeout: the client took no data for %s s on %s",
                            timeout, scope.get("path"))
                raise _WriteTimeout from None

        try:
            await super().__call__(scope, receive, timed_send)
        except* _WriteTimeout:
            # uvicorn closes a connection whose answer was left incomplete; the blocks
            # not written, and the arrays they come from, are let go at once
            await self.body_iterator.aclose()  # type: ignore[attr-defined]  # a generator


#: OpenAPI content of a column answer other than JSON.
COLUMN_MEDIA = {CSV: {"schema": {"type": "string"}},
                NPZ: {"schema": {"type": "string", "format": "binary", "contentMediaType": NPZ}},
                PARQUET: {"schema": {"type": "string", "format": "binary",
                                     "contentMediaType": PARQUET}}}


def column_media_type(request: Request) -> str:
    """JSON, CSV, NPZ or Parquet, as the Accept header prefers (JSON by default)."""
    return negotiate(request, (JSON, CSV, NPZ, PARQUET))


def columns_response(size: int, columns: Columns, media_type: str) -> Response:
    """``{"size", "columns"}`` as JSON, or the columns as CSV or NPZ."""
    # CSV and large JSON are streamed: a big grid's text is never whole in memory
    if media_type == CSV:
        return TimedStreamingResponse(csv_blocks(columns), media_type=CSV)
    if media_type == NPZ:
        return Response(npz_bytes(columns), media_type=NPZ)
    if media_type == PARQUET:
        return Response(parquet_bytes(columns), media_type=PARQUET)
    if size > JSON_BLOCK_VALUES:
        return TimedStreamingResponse(json_blocks(size, columns), media_type=JSON)
    return json_response({"size": size, "columns": columns})
