"""``POST /v1/modes`` and ``POST /v1/response``: the ride dynamics."""

from __future__ import annotations

import dataclasses

from anyio import to_thread
from fastapi import APIRouter, Request
from starlette.responses import Response

from schemas import ModesRequest, ModesResponse, TimeResponse, TimeResponseRequest
from service.model import halfcar
from service.model.attitude import steady_state
from service.model.dynamics import (
    Mode,
    modes,
    response_summary,
    ride_indices,
    sample_count,
)
from service.model.dynamics import time_response as simulate
from service.model.halfcar import ride_parameters, ride_system_of

from .adapters import dynamics_params, load_params
from .body import JsonRoute
from .media import PNG, SVG, accepts, json_response
from .openapi import IMAGES, examples, operation_id, problems, returns
from .presets import PRESETS

router = APIRouter(prefix="/v1", tags=["dynamics"], route_class=JsonRoute,
                   generate_unique_id_function=operation_id)

_ERRORS = problems(400, 413, 415, 422)
_MODES_EXAMPLES = {pid: {"vehicle": p["request"]["vehicle"],
                         "suspension": p["request"]["suspension"]}
                   for pid, p in PRESETS.items()}
_RESPONSE_EXAMPLES = {pid: {**p["request"], "simulation": {"duration": 4.0, "time_step": 0.005,
                                                           "rise_time": 0.2}}
                      for pid, p in PRESETS.items()}


_MODE_FIELDS = tuple(f.name for f in dataclasses.fields(Mode))


def _modes(body: dict) -> dict:
    vehicle = dynamics_params(body)
    if ride_system_of(vehicle).model == "2-dof":
        modal = modes(vehicle)
        return {"model": "2-dof", "modes": [dataclasses.asdict(mode) for mode in modal],
                "ride": ride_indices(vehicle, modal)}
    parameters = ride_parameters(vehicle)
    return {"model": "4-dof",
            "modes": [{name: getattr(mode, name) for name in _MODE_FIELDS}
                      for mode in halfcar.modes(**parameters)],
            "ride": halfcar.ride_rates(**parameters)}


@router.post("/modes", summary="Vibration modes and ride indices",
             response_model=ModesResponse, openapi_extra=examples(_MODES_EXAMPLES),
             responses=_ERRORS)
async def vibration_modes(body: ModesRequest) -> Response:
    """Natural and damped frequencies, damping ratios, shapes and nodes of the modes:
    the body's two (2-DOF), or with unsprung masses on both axles the 4-DOF half car's
    four (body bounce and pitch, front and rear wheel hop), with ride rates and hop
    frequencies."""
    return json_response(_modes(body.model_dump()))


def _response(request: TimeResponseRequest, max_samples: int, image: str | None) -> Response:
    simulation = request.simulation
    sample_count(simulation.duration, simulation.time_step, max_samples)
    body = request.model_dump()
    vehicle, load = dynamics_params(body), load_params(body)
    steady = steady_state(vehicle, load)
    run = simulate(vehicle, load, duration=simulation.duration,
                        time_step=simulation.time_step, rise_time=simulation.rise_time)
    settles = bool(vehicle.front.damping > 0 or vehicle.rear.damping > 0)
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
             response_model=TimeResponse, openapi_extra=examples(_RESPONSE_EXAMPLES),
             responses={**returns(None, media_types=IMAGES), **_ERRORS})
async def time_response(request: Request, body: TimeResponseRequest) -> Response:
    """Bounce and pitch against time; ``Accept: image/svg+xml`` or ``image/png`` plots it."""
    image = "png" if accepts(request, PNG) else "svg" if accepts(request, SVG) else None
    limit = request.app.state.settings.response_max_samples
    return await to_thread.run_sync(_response, body, limit, image)
