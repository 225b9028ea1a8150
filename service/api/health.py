"""Probes: ``GET /healthz`` (alive) and ``GET /readyz`` (ready for traffic)."""

from __future__ import annotations

from fastapi import APIRouter, Request
from starlette.responses import JSONResponse

from .openapi import operation_id

router = APIRouter(tags=["operations"],
                   generate_unique_id_function=operation_id)


@router.get("/healthz", summary="Liveness probe")
async def healthz() -> JSONResponse:
    """200 while the process serves requests."""
    return JSONResponse({"status": "ok"})


@router.get("/readyz", summary="Readiness probe")
async def readyz(request: Request) -> JSONResponse:
    """200 when ready; 503 while starting or draining after SIGTERM."""
    if request.app.state.ready:
        return JSONResponse({"status": "ready"})
    return JSONResponse({"status": "unavailable"}, status_code=503)
