"""Limits at the connection, in the service's own process: uvicorn's httptools
protocol with a header size cap, header and body read deadlines and a connection cap.

uvicorn bounds neither the size of a request's head nor the time it may take to
arrive, nor the time a body may take: a client sending a byte every few seconds
holds its connection, and a header of any size is read to its end. This protocol adds:

- a cap on the bytes of a request head (request line and headers): a head that
  has not ended within the cap's bytes gets a 431 problem+json and the connection
  is closed (the parser is never fed past the cap);
- a deadline for the head, from the connection's first byte (or its opening) to the
  end of the headers: past it, a 408 and the connection is closed;
- a deadline for the body, from the end of the headers to the end of the body:
  past it the connection is closed (the application sees a client disconnect);
- a connection cap: a request arriving on a connection over the cap is answered
  by the application with a 503 problem+json, ``Retry-After`` and
  ``Connection: close`` (it finds ``scope["attitude.over_capacity"]`` set).

The protocol is chosen in :mod:`service.server` for every worker.
"""

from __future__ import annotations

import asyncio
import logging
from collections.abc import Callable
from http import HTTPStatus
from typing import TYPE_CHECKING, Any

import orjson
from uvicorn.protocols.http.httptools_impl import HttpToolsProtocol

from schemas.problem_types import type_of
from service.scope import OVER_CAPACITY

if TYPE_CHECKING:
    from uvicorn.config import Config
    from uvicorn.server import ServerState

__all__ = ["GuardedHttpToolsProtocol", "OVER_CAPACITY", "LIMITS"]

log = logging.getLogger("service.connections")



class Limits:
    """The connection limits in force (set from the settings by :func:`configure`)."""

    max_head_bytes: int = 64 * 1024
    head_timeout: float = 10.0
    body_timeout: float = 30.0
    max_connections: int = 1000
    #: Called with a reason ("head_too_large", "head_timeout", "body_timeout").
    on_reject = staticmethod(lambda reason: None)


LIMITS = Limits()


def _problem(status: int, detail: str) -> bytes:
    """A complete HTTP/1.1 response: problem+json, ``Connection: close``."""
    body = orjson.dumps({"type": type_of(status), "title": HTTPStatus(status).phrase,
                         "status": status, "detail": detail})
    head = (f"HTTP/1.1 {status} {HTTPStatus(status).phrase}\r\n"
            "content-type: application/problem+json\r\n"
            f"content-length: {len(body)}\r\nconnection: close\r\n\r\n")
    return head.encode() + body


class GuardedHttpToolsProtocol(HttpToolsProtocol):
    """:class:`HttpToolsProtocol` with the limits of :data:`LIMITS`."""

    def __init__(self, config: Config, server_state: ServerState, app_state: dict[str, Any],
                 _loop: asyncio.AbstractEventLoop | None = None) -> None:
        super().__init__(config, server_state, app_state, _loop)
        self._in_head = True       # between requests, or within a request's head
        self._head_bytes = 0
        self._heads = 0            # request heads parsed on this connection
        self._timer: asyncio.TimerHandle | None = None

    # the timers --------------------------------------------------------------------
    def _arm(self, seconds: float, callback: Callable[[], object]) -> None:
        self._disarm()
        self._timer = self.loop.call_later(seconds, callback)

    def _disarm(self) -> None:
        if self._timer is not None:
            self._timer.cancel()
            self._timer = None

    def _reject(self, reason: str, status: int | None, detail: str) -> None:
        self._disarm()
        if self.transport.is_closing():
            return
        client = f"{self.client[0]}:{self.client[1]}" if self.client else None
        log.warning("connection closed: %s", detail,
                    extra={"fields": {"reason": reason, "client": client}})
        LIMITS.on_reject(reason)
        cycle = self.cycle
        if cycle is not None and not cycle.response_complete:
            # the application, if it is waiting for the body, sees a disconnect
            cycle.disconnected = True
            cycle.message_event.set()
            if cycle.response_started:
                status = None
        if status is not None:
            self.transport.write(_problem(status, detail))
        self.transport.close()

    def _head_timeout(self) -> None:
        self._timer = None
        if self._head_bytes or self.cycle is None:   # a request begun, or none yet at all
            self._reject("head_timeout", 408,
                         f"the request head did not arrive within {LIMITS.head_timeout:g} s")

    def _body_timeout(self) -> None:
        self._timer = None
        self._reject("body_timeout", 408,
                     f"the request body did not arrive within {LIMITS.body_timeout:g} s")

    # the protocol ------------------------------------------------------------------
    # asyncio.Protocol takes any BaseTransport; uvicorn's protocol, and so this one, a
    # Transport (the same ignore as uvicorn's own)
    def connection_made(self, transport: asyncio.Transport) -> None:  # type: ignore[override]
        super().connection_made(transport)
        self._arm(LIMITS.head_timeout, self._head_timeout)

    def connection_lost(self, exc: Exception | None) -> None:
        self._disarm()
        super().connection_lost(exc)

    def data_received(self, data: bytes) -> None:
        if self._in_head:
            if self._head_bytes == 0 and self._timer is None:   # a new request begins
                self._arm(LIMITS.head_timeout, self._head_timeout)
            room = LIMITS.max_head_bytes - self._head_bytes
            if len(data) > room:
                # the head must end within the cap: feed the parser up to the cap, and
                # only if the head ended there the rest (a body, a next request)
                heads = self._heads
                self._head_bytes += room
                super().data_received(data[:room])
                if self._heads == heads:
                    self._reject("head_too_large", 431, "the request line and headers are "
                                 "larger than the service accepts "
                                 f"({LIMITS.max_head_bytes} bytes)")
                    return
                if not self.transport.is_closing():
                    self.data_received(data[room:])
                return
            self._head_bytes += len(data)
        super().data_received(data)

    def on_headers_complete(self) -> None:
        self._in_head = False
        self._heads += 1
        self._arm(LIMITS.body_timeout, self._body_timeout)
        if len(self.connections) > LIMITS.max_connections:
            self.scope[OVER_CAPACITY] = True  # type: ignore[literal-required]
        super().on_headers_complete()

    def on_message_complete(self) -> None:
        self._disarm()
        self._in_head, self._head_bytes = True, 0
        super().on_message_complete()
