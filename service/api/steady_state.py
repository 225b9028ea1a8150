"""``POST /v1/steady-state`` and ``POST /v1/steady-state/batch``."""

from __future__ import annotations

import numpy as np
import orjson
from fastapi import APIRouter, Request
from starlette.responses import Response

from schemas import BatchRequest, BatchResponse, SteadyStateRequest, SteadyStateResponse
from service.model import ModelInputError, steady_state, steady_state_inputs
from service.model.paper import PRESETS

from .body import read_json
from .openapi import json_body, problems, returns
from .problems import ProblemError, model_error
from .results import steady_state_response, steady_state_responses

router = APIRouter(prefix="/v1", tags=["steady state"])

_EXAMPLES = {preset_id: preset["request"] for preset_id, preset in PRESETS.items()}
_ERRORS = problems(400, 413, 415, 422)


def _json(body) -> Response:
    return Response(orjson.dumps(body), media_type="application/json")


@router.post(
    "/steady-state",
    summary="Steady-state bounce and pitch under a longitudinal force",
    openapi_extra=json_body(SteadyStateRequest, _EXAMPLES),
    responses={**returns(SteadyStateResponse), **_ERRORS},
)
async def steady_state_single(request: Request) -> Response:
    """Bounce, pitch, its breakdown into load transfer and geometry, and per-axle results."""
    body = await read_json(request, SteadyStateRequest)
    inputs = steady_state_inputs(body.model_dump())
    return _json(steady_state_response(inputs, steady_state(**inputs)))


def _batch_inputs(items: list[SteadyStateRequest]) -> dict:
    columns: dict[str, list] = {}
    for index, item in enumerate(items):
        try:
            inputs = steady_state_inputs(item.model_dump())
        except ModelInputError as exc:
            raise model_error(exc, prefix=("items", index)) from None
        for key, value in inputs.items():
            columns.setdefault(key, []).append(value)
    return {key: np.asarray(values, dtype=float) for key, values in columns.items()}


@router.post(
    "/steady-state/batch",
    summary="Many steady states in one call",
    openapi_extra=json_body(BatchRequest),
    responses={**returns(BatchResponse), **_ERRORS},
)
async def steady_state_batch(request: Request) -> Response:
    """The steady state of each item, in order. The item limit is a setting."""
    body = await read_json(request, BatchRequest)
    limit = request.app.state.settings.batch_max_items
    if len(body.items) > limit:
        raise ProblemError(413, f"a batch holds at most {limit} items; got {len(body.items)}")
    if not body.items:
        return _json({"results": []})
    inputs = _batch_inputs(body.items)
    try:
        result = steady_state(**inputs)
    except ModelInputError as exc:
        raise model_error(exc, prefix=("items", exc.index or 0)) from None
    return _json({"results": steady_state_responses(inputs, result, len(body.items))})
