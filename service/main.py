"""The ASGI application: ``service.main:app``."""

from __future__ import annotations

import gc
from contextlib import asynccontextmanager

from fastapi import FastAPI

from service import __version__
from service.api import dynamics, health, paper, presets, problems, steady_state, sweeps
from service.api.openapi import build_openapi
from service.settings import Settings

__all__ = ["create_app", "app"]

#: The resource modules, each with its ``router``, in the order routes are matched.
RESOURCES = (steady_state, sweeps, dynamics, presets, paper, health)

DESCRIPTION = (
    "Steady-state bounce and pitch of a two-axle vehicle under braking or drive, for "
    "conventional and front-rear interconnected (coupled) suspensions, with the pitch "
    "broken down into load transfer and front and rear geometry (anti-dive, anti-lift, "
    "anti-squat). SI units; SAE J670 axes (z down: bounce positive down, pitch positive "
    "nose-up); a longitudinal force is negative when braking. Errors are "
    "application/problem+json (RFC 9457)."
)


class AttitudeApp(FastAPI):
    """FastAPI, answering a declared over-size body with a problem+json 413 at once.

    FastAPI's body limit (``max_body_size``) stops a body that grows past the limit;
    for one whose ``Content-Length`` already says so, Starlette would send a plain
    text 413, so this answers that case before any reading starts.
    """

    async def __call__(self, scope, receive, send) -> None:
        if scope["type"] == "http" and self.max_body_size is not None:
            for name, value in scope["headers"]:
                if name == b"content-length":
                    if value.isdigit() and int(value) > self.max_body_size:
                        response = problems.problem_response(
                            413, problems.too_large(self.max_body_size), instance=scope.get("path"))
                        await response(scope, receive, send)
                        return
                    break
        await super().__call__(scope, receive, send)


def create_app(settings: Settings | None = None) -> FastAPI:
    """Build the application for ``settings`` (read from the environment by default)."""
    settings = settings or Settings()

    @asynccontextmanager
    async def lifespan(app: FastAPI):
        # Everything loaded at start-up lives as long as the process: keep it out of
        # the garbage collector's scans, so that collections stay cheap per request.
        gc.freeze()
        app.state.ready = True
        yield
        app.state.ready = False

    # The resources' routes are served flat, not through include_router: an included
    # router adds a layer of matching to every request (about 14 us of the ~100 us a
    # small request costs here, see bench/). Each APIRouter still gives its routes
    # their prefix, tags and operation ids.
    routes = [route for module in RESOURCES for route in module.router.routes]
    app = AttitudeApp(
        routes=routes,
        title="Suspension Attitude Service",
        version=__version__,
        description=DESCRIPTION,
        lifespan=lifespan,
        max_body_size=settings.max_body_bytes,
    )
    app.state.settings = settings
    app.state.ready = False
    problems.install(app)
    app.openapi = lambda: app.openapi_schema or _cache(app)
    return app


def _cache(app: FastAPI) -> dict:
    app.openapi_schema = build_openapi(app)
    return app.openapi_schema


app = create_app()
