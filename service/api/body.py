"""Reading JSON request bodies: typed routes (:class:`JsonRoute`) and raw bytes.

Typed routes declare their body as a FastAPI parameter, so FastAPI validates and
documents it; :class:`JsonRoute` gives them the service's rules for what comes
before validation: a JSON content type (415 otherwise), a non-empty body, and the
JSON parsed by pydantic's parser (which, unlike the standard library's, reads
``NaN``, ``Infinity`` and ``1e400`` as numbers, so that the schema's finiteness
rule reports them with their location). :func:`read_json` validates raw bytes
straight into a model, for the fast paths.
"""

from __future__ import annotations

import json
import warnings
from collections.abc import Callable, Coroutine
from typing import Any, TypeVar

import pydantic_core
from fastapi import Request
from fastapi.exceptions import RequestValidationError
from fastapi.routing import APIRoute
from pydantic import BaseModel, ValidationError
from starlette.responses import Response

from .problems import ProblemError

__all__ = ["read_json", "JsonRoute"]

M = TypeVar("M", bound=BaseModel)


def _is_json(headers: list[tuple[bytes, bytes]]) -> bool:
    """Whether the raw ASGI headers declare a JSON body (``application/json``, ``+json``)."""
    for name, value in headers:
        if name == b"content-type":
            media = value.split(b";", 1)[0].strip().lower()
            return media == b"application/json" or (media.startswith(b"application/")
                                                    and media.endswith(b"+json"))
    return False


# A typed body parameter trips a pydantic notice about FastAPI's own alias on it; it
# is FastAPI's business and changes nothing.
warnings.filterwarnings("ignore", message="The 'alias' attribute with value 'body'")

_NOT_JSON = "the body must be JSON, sent as 'Content-Type: application/json'"


class _JsonRequest(Request):
    """A request whose ``json()`` is pydantic's parser, errors as JSON decode errors."""

    async def json(self) -> Any:
        if not hasattr(self, "_json"):
            body = await self.body()
            try:
                self._json = pydantic_core.from_json(body, allow_inf_nan=True)
            except ValueError as exc:
                raise json.JSONDecodeError(str(exc), "", 0) from None
        return self._json


class JsonRoute(APIRoute):
    """A FastAPI route that checks the content type and an empty body itself, and
    parses JSON with pydantic's parser (see the module's description)."""

    def get_route_handler(self) -> Callable[[Request], Coroutine[Any, Any, Response]]:
        handler = super().get_route_handler()
        if self.body_field is None:
            return handler

        async def route_handler(request: Request) -> Response:
            if not _is_json(request.scope["headers"]):
                raise ProblemError(415, _NOT_JSON)
            request = _JsonRequest(request.scope, request.receive)
            if not await request.body():
                raise ProblemError(400, "the body is not valid JSON: it is empty")
            return await handler(request)

        return route_handler


async def read_json(request: Request, model: type[M]) -> M:
    """Validate the body of ``request`` as ``model``.

    Raises a 415 problem for a non-JSON content type and a
    :class:`RequestValidationError` (400 for malformed JSON, 422 otherwise).
    """
    if not _is_json(request.scope["headers"]):
        raise ProblemError(415, _NOT_JSON)
    raw = await request.body()
    try:
        return model.model_validate_json(raw)
    except ValidationError as exc:
        errors = exc.errors(include_url=False, include_input=False, include_context=False)
        for error in errors:
            error["loc"] = ("body", *error["loc"])
        raise RequestValidationError(errors) from None
