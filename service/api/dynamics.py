"""``POST /v1/modes`` and ``POST /v1/response``: the ride dynamics."""

from __future__ import annotations

import dataclasses

from anyio import to_thread
from fastapi import APIRouter, Request
from starlette.responses import Response

from schemas import ModesRequest, ModesResponse, ResponseRequest, TimeResponse
from service.model import steady_state, steady_state_inputs
from service.model.dynamics import (
    modes,
    response_summary,
    ride_indices,
    sample_count,
    time_response,
)
from service.model.inputs import dynamics_inputs
from service.model.paper import PRESETS

from .admission import admit
from .body import read_json
from .media import PNG, SVG, accepts, json_response
from .openapi import json_body, operation_id, problems, returns

router = APIRouter(prefix="/v1", tags=["dynamics"],
                   generate_unique_id_function=operation_id)

_ERRORS = problems(400, 413, 415, 422)
_MODES_EXAMPLES = {pid: {"vehicle": p["request"]["vehicle"],
                         "suspension": p["request"]["suspension"]}
                   for pid, p in PRESETS.items()}
_RESPONSE_EXAMPLES = {pid: {**p["request"], "simulation": {"duration": 4.0, "time_step": 0.005,
                                                           "rise_time": 0.2}}
                      for pid, p in PRESETS.items()}


def _modes(body: dict) -> dict:
    parameters = dynamics_inputs(body)
    modal = modes(**parameters)
    ride_parameters = {k: v for k, v in parameters.items() if not k.endswith("damping")}
    return {"modes": [dataclasses.asdict(mode) | {"shape": dict(zip(("bounce", "pitch"),
                                                                     mode.shape))}
                      for mode in modal],
            "ride": ride_indices(**ride_parameters, modal=modal)}


@router.post("/modes", summary="Vibration modes and ride indices",
             openapi_extra=json_body(ModesRequest, _MODES_EXAMPLES),
             responses={**returns(ModesResponse), **_ERRORS})
async def vibration_modes(request: Request) -> Response:
    """Natural and damped frequencies, damping ratios, shapes and nodes of both modes."""
    body = await read_json(request, ModesRequest)
    return json_response(_modes(body.model_dump()))


def _response(request: ResponseRequest, max_samples: int, image: str | None) -> Response:
    simulation = request.simulation
    sample_count(simulation.duration, simulation.time_step, max_samples)
    body = request.model_dump()
    forces = steady_state_inputs(body)
    dynamic = dynamics_inputs(body)
    steady = steady_state(**forces)
    run = time_response(**{**forces, **dynamic}, duration=simulation.duration,
                        time_step=simulation.time_step, rise_time=simulation.rise_time)
    settles = dynamic["front_damping"] > 0 or dynamic["rear_damping"] > 0
    if image is not None:
        from service.plots.response import plot_response

        picture = plot_response(run["time"], run["bounce"], run["pitch"], steady, image)
        return Response(picture, media_type=PNG if image == "png" else SVG)
    summary = {key: response_summary(run["time"], run[key], steady[key], settles)
               for key in ("bounce", "pitch")}
    return json_response({
        "time": run["time"], "bounce": run["bounce"], "pitch": run["pitch"],
        "steady_state": {key: steady[key] for key in ("bounce", "pitch")},
        **{name: {key: summary[key][name] for key in ("bounce", "pitch")}
           for name in ("peak", "overshoot_percent", "settling_time")},
        "settles": settles,
    })


@router.post("/response", summary="Time response from rest to a ramped longitudinal force",
             openapi_extra=json_body(ResponseRequest, _RESPONSE_EXAMPLES),
             responses={**returns(TimeResponse, media_types={
                 SVG: {"schema": {"type": "string"}},
                 PNG: {"schema": {"type": "string", "format": "binary"}}}), **_ERRORS})
async def time_response_route(request: Request) -> Response:
    """Bounce and pitch against time; ``Accept: image/svg+xml`` or ``image/png`` plots it."""
    body = await read_json(request, ResponseRequest)
    image = "png" if accepts(request, PNG) else "svg" if accepts(request, SVG) else None
    limit = request.app.state.settings.response_max_samples
    samples = sample_count(body.simulation.duration, body.simulation.time_step, limit)
    async with admit(request, samples):
        return await to_thread.run_sync(_response, body, limit, image)
