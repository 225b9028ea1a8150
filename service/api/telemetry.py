"""The service's edge as one pure ASGI middleware: request id, metrics, access log,
the security headers of :mod:`service.api.security` and the admission's releases
after the response (:func:`service.api.admission.defer_releases`): one layer, one
``send`` wrapper and one ``try`` per request, where a layer each would cost a call, a
closure and a wrapped ``send`` apiece.

- ``X-Request-ID``: taken from the request when it is sensible (printable ASCII, at
  most 128 characters), else generated; echoed on the response.
- Prometheus metrics: ``http_requests_total{method, route, status}`` and
  ``http_request_duration_seconds{method, route}``, labelled by route template
  (``/v1/presets/{preset_id}``), never by raw path, so that label sets stay few.
- One JSON access-log line per request: method, route, path, status, duration, id,
  client address and user agent. A client that went away is status 499.
"""

from __future__ import annotations

import functools
import logging
import os
import time
from collections.abc import Callable, Iterable
from typing import TYPE_CHECKING

from starlette.routing import Match, Route

from service.api.admission import defer_releases
from service.api.media import WRITE_TIMED_OUT
from service.api.problems import CLIENT_CLOSED
from service.api.security import with_security_headers
from service.logs import ACCESS_LOGGER, log_access

if TYPE_CHECKING:
    from prometheus_client import CollectorRegistry, Counter, Histogram
    from starlette.routing import BaseRoute
    from starlette.types import ASGIApp, Message, Receive, Scope, Send

#: A request's or a response's headers, as ASGI gives them.
_Headers = Iterable[tuple[bytes, bytes]]

__all__ = ["Telemetry", "Metrics"]

_HEADER = b"x-request-id"
_BUCKETS = (0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0,
            10.0, 30.0)


class Metrics:
    """The service's Prometheus metrics, in a registry of their own, made on first use
    (the first request, scrape or closed connection): start-up does not import the
    Prometheus client."""

    def __init__(self) -> None:
        self._children: dict[tuple[str, str, int], tuple[Counter, Histogram]] = {}
        self._hooks: list[Callable[[CollectorRegistry], None]] = []

    def on_registry(self, hook: Callable[[CollectorRegistry], None]) -> None:
        """Call ``hook(registry)`` once the registry is made (at once if it is), so that
        other owners' metrics (admission, jobs) register in a fixed order."""
        if "registry" in self.__dict__:
            hook(self.registry)
        else:
            self._hooks.append(hook)

    @functools.cached_property
    def registry(self) -> CollectorRegistry:
        """The registry, with the request and connection metrics and then each hook's."""
        from prometheus_client import CollectorRegistry, Counter, Histogram

        registry = CollectorRegistry()
        self.requests = Counter("http_requests_total", "HTTP requests answered",
                                ("method", "route", "status"), registry=registry)
        self.duration = Histogram("http_request_duration_seconds",
                                  "Time from request to the end of the response [s]",
                                  ("method", "route"), buckets=_BUCKETS, registry=registry)
        self.connections_closed = Counter(
            "http_connections_closed_total",
            "Connections closed by the service's limits (service/connections.py)",
            ("reason",), registry=registry)
        for hook in self._hooks:
            hook(registry)
        return registry

    def connection_closed(self, reason: str) -> None:
        """Count one connection closed by a limit: ``head_too_large``, ``head_timeout``,
        ``body_timeout``."""
        self.registry  # noqa: B018 -- made on first use
        self.connections_closed.labels(reason).inc()

    def record(self, method: str, route: str, status: int, seconds: float) -> None:
        """Count one request and observe its duration (label children cached)."""
        key = (method, route, status)
        children = self._children.get(key)
        if children is None:
            self.registry  # noqa: B018 -- made on first use
            children = (self.requests.labels(method, route, str(status)),
                        self.duration.labels(method, route))
            self._children[key] = children
        children[0].inc()
        children[1].observe(seconds)


def _request_id(headers: _Headers) -> bytes:
    for name, value in headers:
        if name == _HEADER:
            if 0 < len(value) <= 128 and value.isascii() and all(33 <= c < 127 for c in value):
                return value
            break
    return os.urandom(8).hex().encode()


def _user_agent(headers: _Headers) -> str | None:
    """The User-Agent, at most 256 characters of it (undecodable bytes replaced)."""
    for name, value in headers:
        if name == b"user-agent":
            return value[:256].decode("latin-1")
    return None


class Telemetry:
    """ASGI middleware: request id, metrics and the access log of every HTTP request,
    its security headers (``private``: answers are an API key's own) and its
    admission's releases once the response has been sent."""

    def __init__(self, app: ASGIApp, metrics: Metrics, access_log: bool = True,
                 fixed: frozenset[str] = frozenset(), prefixes: dict[str, str] | None = None,
                 routes: list[BaseRoute] | None = None, private: bool = False) -> None:
        self.app = app
        self.private = private
        self.routes = routes or []          # to label what was answered before routing
        self.metrics = metrics
        self.log = logging.getLogger(ACCESS_LOGGER) if access_log else None
        self.fixed = fixed                  # paths served outside the API's routes
        self.prefixes = prefixes or {}      # path prefix: its label

    def _label(self, scope: Scope) -> str:
        """The route template of ``scope``, or of a path served outside the routes."""
        template: str | None = getattr(scope.get("route"), "path", None)
        if template:
            return template
        path: str = scope["path"]
        if path in self.fixed:
            return path
        # answered before routing (a 401 of the API key): the route the path is for
        for route in self.routes:
            if isinstance(route, Route) and route.methods \
                    and route.matches(scope)[0] != Match.NONE:
                return route.path
        for prefix, label in self.prefixes.items():
            if path.startswith(prefix):
                return label
        return "unmatched"

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        start = time.perf_counter()
        request_id = _request_id(scope["headers"])
        status = 500
        releases = defer_releases(scope)

        async def send_with_id(message: Message) -> None:
            nonlocal status
            if message["type"] == "http.response.start":
                status = message["status"]
                headers = with_security_headers(list(message.get("headers", ())),
                                                scope["method"], scope["path"], status,
                                                self.private)
                headers.append((_HEADER, request_id))
                message["headers"] = headers
            await send(message)

        try:
            await self.app(scope, receive, send_with_id)
        finally:
            for release in releases:
                release()
            duration = time.perf_counter() - start
            if scope.get(WRITE_TIMED_OUT):
                status = CLIENT_CLOSED        # the client stopped reading the answer
            template = self._label(scope)
            method = scope["method"]
            self.metrics.record(method, template, status, duration)
            if self.log is not None and self.log.isEnabledFor(logging.INFO):
                client = scope.get("client")
                log_access({
                    "method": method, "route": template, "path": scope["path"],
                    "status": status, "duration_ms": round(duration * 1000, 3),
                    "request_id": request_id.decode(),
                    "client": f"{client[0]}:{client[1]}" if client else None,
                    "user_agent": _user_agent(scope["headers"])})
