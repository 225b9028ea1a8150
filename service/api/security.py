"""Response headers every answer carries: ``X-Content-Type-Options`` and a
``Cache-Control`` suited to the route, added by the service's edge
(:class:`service.api.telemetry.Telemetry`, one pure ASGI layer with the telemetry).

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

__all__ = ["cache_control", "with_security_headers"]

_NOSNIFF = (b"x-content-type-options", b"nosniff")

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


def with_security_headers(headers: list[tuple[bytes, bytes]], method: str, path: str,
                          status: int, private: bool) -> list[tuple[bytes, bytes]]:
    """``headers`` (a response start's, a list of byte pairs) with
    ``X-Content-Type-Options: nosniff`` and, unless the route set its own, the
    ``Cache-Control`` of :func:`cache_control` appended, in place."""
    own = False
    for name, _ in headers:
        if name.lower() == b"cache-control":
            own = True
            break
    headers.append(_NOSNIFF)
    if not own:
        headers.append((b"cache-control", cache_control(method, path, status, private)))
    return headers
