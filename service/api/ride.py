"""``POST /v1/ride``: the half car on a rough road, in the frequency domain."""

from __future__ import annotations

from typing import Any

from anyio import to_thread
from fastapi import APIRouter, Request
from starlette.responses import Response

from schemas.ride import RideRequest, RideResponse
from service.evaluate.ride import ride_document, ride_grid_points, ride_result

from .admission import compute, plot_cost, ride_cost
from .body import JsonRoute
from .media import PNG, SVG, image_format, json_response
from .openapi import described_examples, operation_id, problems
from .presets import PRESETS

router = APIRouter(prefix="/v1", tags=["ride"], route_class=JsonRoute,
                   generate_unique_id_function=operation_id)

_PAPER = PRESETS["paper-conventional"]["request"]
_WHEELS = {"front": {"unsprung_mass": 80.0, "tyre_stiffness": 220000.0, "tyre_damping": 150.0},
           "rear": {"unsprung_mass": 70.0, "tyre_stiffness": 220000.0, "tyre_damping": 150.0}}
EXAMPLES = {
    "four-dof": {
        "summary": "The paper's conventional car with wheels and tyres on a class C road",
        "value": {"vehicle": _PAPER["vehicle"],
                  "suspension": {**_PAPER["suspension"],
                                 **{side: {**_PAPER["suspension"][side], **_WHEELS[side]}
                                    for side in ("front", "rear")}},
                  "road": {"speed": 25.0, "class": "C"},
                  "seats": [{"name": "driver", "x": 0.3}, {"name": "rear", "x": -0.6}]}},
    "two-dof": {
        "summary": "The body on its springs and dampers, on a given roughness",
        "value": {"vehicle": _PAPER["vehicle"], "suspension": _PAPER["suspension"],
                  "road": {"speed": 20.0, "roughness": 6.4e-5, "waviness": 2.0}}},
}


def _answer(body: dict[str, Any], image: str | None) -> Response:
    result = ride_result(body)
    if image is not None:
        from service.plots.ride import plot_ride

        return Response(plot_ride(result, image), media_type=PNG if image == "png" else SVG)
    return json_response(ride_document(body, result))


@router.post(
    "/ride",
    summary="Ride on a rough road: transmissibilities, rms values and ISO 2631-1 comfort",
    response_model=RideResponse,
    responses=problems(400, 413, 415, 422),
    openapi_extra=described_examples(EXAMPLES),
)
async def ride_on_road(body: RideRequest,
                       request: Request) -> Response:
    """Frequency responses of the half car (4-DOF with unsprung masses on both axles,
    else the 2-DOF body) to an ISO 8608 road at a speed, the rear wheel meeting the
    front wheel's road L/V later; rms values over the band; Wk- and We-weighted comfort,
    the vibration total value and the ISO 2631-1 Annex C reactions, at the c.g. and
    each seat. `POST /v1/ride/plot` plots the transmissibilities."""
    return await answer(request, body, image_format(request))


async def answer(request: Request, body: RideRequest, image: str | None) -> Response:
    """The ride of ``body`` (drawn as ``image``, "svg" or "png", when given), under the
    request's share of the memory budget and its bounds."""
    data = body.model_dump()
    # the rms grid is built to be measured (up to 400 000 points): off the event loop
    cost = await to_thread.run_sync(_cost, data, image)
    return await compute(request, cost, _answer, data, image)


#: Points of the rms grid about each lightly damped pole (see rms_grid), four poles
#: at most (the 4-DOF half car).
_POLE_POINTS = 4 * 121


def _cost(data: dict[str, Any], image: str | None) -> int:
    """The memory a ride holds: its rms grid (that of :func:`rms_grid` without the
    points about the poles, counted at most), its answered frequencies and seats."""
    grid = ride_grid_points(data) + _POLE_POINTS
    cost = ride_cost(grid, data["frequencies"]["num"], len(data["seats"]))
    return cost + (plot_cost(data["frequencies"]["num"], 0) if image is not None else 0)
