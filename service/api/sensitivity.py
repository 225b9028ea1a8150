"""``POST /v1/sensitivity``: Sobol' indices of outputs over parameter ranges."""

from __future__ import annotations

from fastapi import APIRouter, Request
from starlette.responses import Response

from schemas.studies import SensitivityRequest, SensitivityResponse
from service.evaluate.sensitivity import sensitivity_answer
from service.studies.sensitivity import evaluations

from .admission import base_elements, column_cost, compute
from .body import JsonRoute, off_loop_if_large
from .jobs import respond_async
from .media import json_response
from .openapi import examples, operation_id, problems
from .presets import PRESETS

router = APIRouter(prefix="/v1", tags=["studies"], route_class=JsonRoute,
                   generate_unique_id_function=operation_id)

_EXAMPLE = {
    "derivatives": {
        "base": PRESETS["paper-conventional"]["request"],
        "parameters": [{"parameter": "suspension.front.derivative", "min": -0.5, "max": 0.5},
                       {"parameter": "suspension.rear.derivative", "min": -0.5, "max": 0.5},
                       {"parameter": "vehicle.cg_height", "min": 0.55, "max": 0.65}],
        "outputs": ["pitch_deg", "bounce"], "samples": 1024, "seed": 1},
}


def _answer(request: SensitivityRequest, max_evaluations: int) -> Response:
    return json_response(sensitivity_answer(request, max_evaluations))


@router.post(
    "/sensitivity",
    summary="Sobol' global sensitivity indices (Saltelli's scheme) of outputs",
    response_model=SensitivityResponse,
    openapi_extra=examples(_EXAMPLE),
    responses={**problems(400, 413, 415, 422)},
)
async def sensitivity(request: Request, body: SensitivityRequest) -> Response:
    """First-order and total Sobol' indices of each output over independent uniform
    parameters, with asymptotic 95 % confidence half-widths: N (D + 2) evaluations.
    `Prefer: respond-async` runs it as a job (`/v1/jobs`)."""
    if (job := await respond_async(request, "sensitivity", body)) is not None:
        return job
    limit = request.app.state.settings.sensitivity_max_evaluations
    size = min(evaluations(body.samples, len(body.parameters)), limit)
    # the evaluations' parameter and output columns are held as arrays (npz's cost)
    cost = column_cost(size, len(body.parameters) + len(body.outputs),
                       await off_loop_if_large(request, base_elements, body),
                       "application/x-npz")
    return await compute(request, cost, _answer, body, limit)
