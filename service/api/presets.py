"""``GET /v1/presets`` and ``GET /v1/presets/{id}``: the paper's vehicles."""

from __future__ import annotations

import orjson
from fastapi import APIRouter, Request
from pydantic import RootModel
from starlette.responses import Response

from schemas import Preset
from service.model.paper import PRESETS, preset_request

from .openapi import operation_id, path_parameter, problems, returns
from .problems import ProblemError

router = APIRouter(prefix="/v1/presets", tags=["presets"],
                   generate_unique_id_function=operation_id)


class PresetList(RootModel[list[Preset]]):
    """All presets."""


def _preset(preset_id: str) -> dict:
    preset = PRESETS[preset_id]
    return {"id": preset_id, "title": preset["title"], "description": preset["description"],
            "request": preset_request(preset_id)}


_ALL = orjson.dumps([_preset(preset_id) for preset_id in PRESETS])


@router.get("", summary="List the paper's vehicles", responses=returns(PresetList))
async def list_presets() -> Response:
    """Table 1's conventional and coupled vehicles, each a ready-to-post request."""
    return Response(_ALL, media_type="application/json")


@router.get("/{preset_id}", summary="One of the paper's vehicles",
            responses={**returns(Preset), **problems(404)},
            openapi_extra=path_parameter("preset_id", {"type": "string"}, "Preset id"))
async def get_preset(request: Request) -> Response:
    """One preset by id: ``paper-conventional`` or ``paper-coupled``."""
    preset_id = request.path_params["preset_id"]
    if preset_id not in PRESETS:
        known = ", ".join(PRESETS)
        raise ProblemError(404, f"no preset '{preset_id}'; known presets: {known}")
    return Response(orjson.dumps(_preset(preset_id)), media_type="application/json")
