"""``POST /v1/design``: the free fields' values that meet targets on the outputs."""

from __future__ import annotations

from typing import Any

from fastapi import APIRouter, Request
from starlette.responses import Response

from schemas.design import DesignRequest, DesignResponse, ParetoResponse
from service.evaluate.design import design_answer, dumped_base

from .admission import INLINE_BYTES, admit, design_cost, run_bounded, table_elements
from .body import JsonRoute, off_loop_if_large
from .jobs import respond_async
from .media import json_response
from .openapi import described_examples, operation_id, problems
from .presets import PRESETS

router = APIRouter(prefix="/v1", tags=["design"], route_class=JsonRoute,
                   generate_unique_id_function=operation_id)

_BASE = PRESETS["paper-conventional"]["request"]
EXAMPLES = {
    "zero-pitch": {
        "summary": "Zero pitch at 0.8 g with the least change of both derivatives",
        "value": {"base": {**_BASE, "longitudinal": {"acceleration_g": -0.8,
                                                     "force_ratio": 1.5}},
                  "free": [{"parameter": "suspension.front.derivative", "min": -0.5, "max": 0.5},
                           {"parameter": "suspension.rear.derivative", "min": -0.5, "max": 0.5}],
                  "targets": [{"output": "pitch_deg", "equals": 0.0}]}},
    "anti-dive-limited": {
        "summary": "Zero pitch with the front anti-dive at most 60 %, least bounce",
        "value": {"base": _BASE,
                  "free": [{"parameter": "suspension.front.derivative", "min": -0.5, "max": 0.5},
                           {"parameter": "suspension.rear.derivative", "min": -0.5, "max": 0.5}],
                  "targets": [{"output": "pitch_deg", "equals": 0.0},
                              {"output": "front.anti_percent", "max": 60}],
                  "objective": {"minimize_abs": "bounce"}}},
}


@router.post(
    "/design",
    summary="Solve for the free fields that meet targets on the outputs",
    response_model=DesignResponse | ParetoResponse,
    responses={**problems(400, 413, 415, 422)},
    openapi_extra=described_examples(EXAMPLES),
)
async def design(body: DesignRequest,
                 request: Request) -> Response:
    """The values of the `free` fields, within their bounds, that meet every target,
    with the smallest normalised change from the base (or the best `objective`);
    the steady state there. Problems linear in the free fields are solved as linear
    algebra; others by scipy.optimize from a fixed set of starts. Targets that cannot
    all be met answer `met: false` and the point of least squared violation.
    `Prefer: respond-async` runs it as a job (`/v1/jobs`)."""
    if (job := await respond_async(request, "design", body)) is not None:
        return job
    settings = request.app.state.settings
    limits = (settings.design_max_evaluations, settings.design_max_seconds)
    base, elements = await off_loop_if_large(request, _base_elements, body)
    cost = design_cost(BATCH_POINTS, elements)
    async with admit(request, cost):
        # linear equalities of short curves are one linear solve: answered at once;
        # others, whose search may run to the time cap, off the event loop
        answer = await run_bounded(request, design_answer, body, *limits, True, base,
                                   inline=cost <= INLINE_BYTES)
        if answer is None:
            answer = await run_bounded(request, design_answer, body, *limits, False, base)
    return json_response(answer)


def _base_elements(body: DesignRequest) -> tuple[dict[str, Any], int]:
    """The base as :func:`dumped_base` gives it, and its table elements
    (:func:`service.api.admission.table_elements`: the fields it leaves out hold none)."""
    base = dumped_base(body)
    return base, table_elements(base)


#: The most design points one evaluation of the search asks for at once (a point and
#: its finite-difference neighbours, the corners of the free box), rounded up.
BATCH_POINTS = 128
