"""``POST /v1/braking``: the brake balance of a fixed front-rear distribution."""

from __future__ import annotations

from typing import Any

from fastapi import APIRouter, Request
from starlette.responses import Response

from schemas.braking import BrakingRequest, BrakingResponse, StatesBrakingResponse
from service.evaluate.braking import braking_document, braking_result
from service.evaluate.errors import invalid

from .admission import column_cost, compute, plot_cost, table_elements
from .body import JsonRoute, off_loop_if_large
from .media import JSON, PNG, SVG, image_format, json_response
from .openapi import described_examples, operation_id, problems
from .presets import PRESETS

router = APIRouter(prefix="/v1", tags=["braking"], route_class=JsonRoute,
                   generate_unique_id_function=operation_id)

_VEHICLE = {"weight": 15000.0, "a": 1.2, "b": 1.4, "cg_height": 0.6}
EXAMPLES = {
    "car": {"summary": "A car with 70 % of the braking on the front axle",
            "value": {"vehicle": _VEHICLE, "distribution": {"front_fraction": 0.7},
                      "decelerations": {"start": 0.05, "stop": 1.0, "num": 20},
                      "adhesion": [0.3, 0.5, 0.8, 1.0], "category": "M1"}},
    "with-suspension": {
        "summary": "The same, with the paper's conventional suspension: attitude too",
        "value": {"vehicle": _VEHICLE, "distribution": {"force_ratio": 2.33},
                  "suspension": PRESETS["paper-conventional"]["request"]["suspension"]}},
    "laden-unladen-downhill": {
        "summary": "Laden and unladen states of a car, braking down an 8 % grade",
        "value": {"states": [{"name": "laden", "vehicle": _VEHICLE},
                             {"name": "unladen", "vehicle": {"weight": 11000.0, "a": 1.0,
                                                             "b": 1.6, "cg_height": 0.55}}],
                  "road": {"grade_percent": -8.0}, "distribution": {"front_fraction": 0.7},
                  "category": "M1"}},
}


def plottable(body: BrakingRequest) -> None:
    """Refuse a plot of a request the plot cannot draw (one vehicle, not states)."""
    if body.states is not None:
        raise invalid(("states",), "a plot draws one vehicle: give vehicle, not states")


@router.post(
    "/braking",
    summary="Brake balance: adhesion utilisation, locking, efficiency and UN ECE R13",
    response_model=BrakingResponse | StatesBrakingResponse,
    response_model_exclude_unset=True,      # warnings: absent when there are none
    responses=problems(400, 413, 415, 422),
    openapi_extra=described_examples(EXAMPLES),
)
async def braking(body: BrakingRequest, request: Request) -> Response:
    """Axle loads, each axle's adhesion utilisation, the ideal distribution, the
    critical rate z*, which axle locks first, the efficiency, the largest rate on
    each road, and the regulation's failing ranges; with a suspension, bounce and
    pitch at each rate. `POST /v1/braking/plot` plots the utilisation curves
    against the regulation's bounds."""
    return await answer(request, body, image_format(request))


async def answer(request: Request, body: BrakingRequest, image: str | None) -> Response:
    """The brake balance of ``body`` (drawn as ``image``, "svg" or "png", when given),
    under the request's share of the memory budget and its bounds."""
    if image is not None:
        plottable(body)
    data = body.model_dump(exclude_none=True)
    cost = await off_loop_if_large(request, _cost, data, image)
    return await compute(request, cost, _answer, data, image)


def _cost(data: dict[str, Any], image: str | None) -> int:
    rates = data["decelerations"]["num"]
    vehicles = len(data["states"]) if data.get("states") is not None else 1
    cost = vehicles * column_cost(rates, 2, table_elements(data.get("suspension")), JSON)
    return cost + (plot_cost(rates, 0) if image is not None else 0)


def _answer(data: dict[str, Any], image: str | None) -> Response:
    result = braking_result(data)
    if image is not None:
        from service.plots.braking import plot_braking

        return Response(plot_braking(result, image), media_type=PNG if image == "png" else SVG)
    return json_response(braking_document(data, result))
