"""Response headers every answer carries: ``X-Content-Type-Options`` and a
``Cache-Control`` suited to the route, as one pure ASGI middleware.

- computed answers, errors, probes and metrics: ``no-store`` (each is of its
  moment; with an API key they are the caller's own);
- the paper's fixed data (presets, study, figures) and the OpenAPI document:
  cacheable for an hour, ``private`` when an API key guards them;
- the docs' static assets: cacheable for a day;
- the docs pages: ``no-cache`` (they carry their own Content-Security-Policy,
  set in :mod:`service.api.operations`).

A route's own ``Cache-Control`` is kept.
"""

from __future__ import annotations

__all__ = ["SecurityHeaders", "cache_control"]

_FIXED = ("/v1/presets", "/v1/paper/", "/openapi.json")
_ASSETS = "/docs-assets/"
_PAGES = ("/docs", "/redoc")


def cache_control(method: str, path: str, status: int, private: bool) -> bytes:
    """The ``Cache-Control`` of an answer to ``method path`` with ``status``."""
    if method in ("GET", "HEAD") and status == 200:
        if path.startswith(_ASSETS):
            return b"public, max-age=86400"
        if path.startswith(_FIXED):
            return b"private, max-age=3600" if private else b"public, max-age=3600"
        if path in _PAGES:
            return b"no-cache"
    return b"no-store"


class SecurityHeaders:
    """ASGI middleware adding ``X-Content-Type-Options: nosniff`` and
    ``Cache-Control`` to every HTTP answer."""

    def __init__(self, app, private: bool) -> None:
        self.app = app
        self.private = private

    async def __call__(self, scope, receive, send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return

        async def send_with_headers(message) -> None:
            if message["type"] == "http.response.start":
                headers = list(message.get("headers", ()))
                names = {name.lower() for name, _ in headers}
                headers.append((b"x-content-type-options", b"nosniff"))
                if b"cache-control" not in names:
                    headers.append((b"cache-control", cache_control(
                        scope["method"], scope["path"], message["status"], self.private)))
                message["headers"] = headers
            await send(message)

        await self.app(scope, receive, send_with_headers)
