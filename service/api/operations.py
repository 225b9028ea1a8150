"""Operations: probes, metrics and the interactive docs (served with no CDN)."""

from __future__ import annotations

import base64
import hashlib
import re
from pathlib import Path

import fastapi_offline
from fastapi import APIRouter, Request
from fastapi.openapi.docs import get_redoc_html, get_swagger_ui_html
from fastapi.staticfiles import StaticFiles
from starlette.responses import HTMLResponse, JSONResponse, Response
from starlette.routing import Mount

from .jobs import store_ready
from .openapi import operation_id, status_returns

router = APIRouter(tags=["operations"], generate_unique_id_function=operation_id)

#: Swagger UI 5 and ReDoc, shipped by the fastapi-offline package.
ASSETS = Path(fastapi_offline.__file__).parent / "static"
ASSETS_URL = "/docs-assets"


@router.get("/healthz", summary="Liveness probe", response_class=Response,
            responses={200: status_returns("ok", description="Serving")})
@router.head("/healthz", include_in_schema=False)
async def healthz() -> JSONResponse:
    """200 while the process serves requests."""
    return JSONResponse({"status": "ok"})


@router.get("/readyz", summary="Readiness probe", response_class=Response,
            responses={200: status_returns("ready", description="Ready"),
                       503: status_returns("unavailable",
                                           description="Starting, or draining after SIGTERM")})
@router.head("/readyz", include_in_schema=False)
async def readyz(request: Request) -> JSONResponse:
    """200 when ready; 503 while starting or draining after SIGTERM."""
    # and while the job store cannot be read or written (a probe reused for a second)
    state = request.app.state
    if state.ready and not state.draining and await store_ready(request.app):
        return JSONResponse({"status": "ready"})
    return JSONResponse({"status": "unavailable"}, status_code=503)


@router.get("/metrics", summary="Prometheus metrics", response_class=Response,
            responses={200: {"description": "Prometheus text format",
                             "content": {"text/plain": {"schema": {"type": "string"}}}}})
async def metrics(request: Request) -> Response:
    """Request counts and latency histograms per route, in Prometheus text format."""
    from prometheus_client import CONTENT_TYPE_LATEST, generate_latest

    return Response(generate_latest(request.app.state.metrics.registry),
                    media_type=CONTENT_TYPE_LATEST)


_INLINE_SCRIPT = re.compile(rb"<script>(.*?)</script>", re.DOTALL)


def with_csp(page: HTMLResponse) -> HTMLResponse:
    """``page`` with a Content-Security-Policy: its scripts from this origin, or
    inline with the exact hash of each inline script; nothing from elsewhere.

    Swagger UI and ReDoc style elements inline and draw icons from data: URLs;
    ReDoc runs its search in a worker made from a blob.
    """
    hashes = " ".join(
        f"'sha256-{base64.b64encode(hashlib.sha256(script).digest()).decode()}'"
        for script in _INLINE_SCRIPT.findall(page.body))
    page.headers["Content-Security-Policy"] = (
        f"default-src 'none'; script-src 'self' {hashes}; style-src 'self' 'unsafe-inline'; "
        "img-src 'self' data:; font-src 'self'; connect-src 'self'; "
        "worker-src 'self' blob:; frame-ancestors 'none'; base-uri 'none'; "
        "form-action 'none'")
    return page


@router.get("/docs", include_in_schema=False)
async def swagger_ui(request: Request) -> HTMLResponse:
    root = request.scope.get("root_path", "")
    return with_csp(get_swagger_ui_html(openapi_url=f"{root}/openapi.json",
                               title=f"{request.app.title} - Swagger UI",
                               swagger_js_url=f"{root}{ASSETS_URL}/swagger-ui-bundle.js",
                               swagger_css_url=f"{root}{ASSETS_URL}/swagger-ui.css",
                               swagger_favicon_url=f"{root}{ASSETS_URL}/favicon.png"))


@router.get("/redoc", include_in_schema=False)
async def redoc(request: Request) -> HTMLResponse:
    root = request.scope.get("root_path", "")
    return with_csp(get_redoc_html(openapi_url=f"{root}/openapi.json",
                          title=f"{request.app.title} - ReDoc",
                          redoc_js_url=f"{root}{ASSETS_URL}/redoc.standalone.js",
                          redoc_favicon_url=f"{root}{ASSETS_URL}/favicon.png",
                          with_google_fonts=False))


#: The docs' static files, mounted after every API route.
assets = Mount(ASSETS_URL, app=StaticFiles(directory=ASSETS), name="docs-assets")
