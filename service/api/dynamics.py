"""``POST /v1/modes`` and ``POST /v1/response``: the ride dynamics."""

from __future__ import annotations

from fastapi import APIRouter, Request
from starlette.responses import Response

from schemas import ModesRequest, ModesResponse, TimeResponse, TimeResponseRequest
from service.lazy import numpy as np
from service.model.attitude import steady_state
from service.model.modes import MODE_FIELDS, modes, ride_indices, ride_rates
from service.model.nonlinear import nonlinear_time_response
from service.model.params import Load
from service.model.response import response_summary, sample_count, system_response
from service.model.road import ISO_8608_BAND
from service.model.systems import ride_system_of
from service.model.warnings import rigid_tyres, steady_state_findings

from .adapters import (
    RANDOM_ROAD_POINTS,
    RANDOM_ROAD_SPACING,
    dynamics_params,
    force_profile,
    response_load,
    road_displacement,
)
from .admission import compute, plot_cost, response_cost, table_elements
from .body import JsonRoute, off_loop_if_large
from .media import PNG, SVG, image_format, json_response
from .openapi import examples, operation_id, problems
from .presets import PRESETS
from .warnings import (
    field_warnings,
    finding_warnings,
    in_json,
    output_warnings,
    steady_values,
)

router = APIRouter(prefix="/v1", tags=["dynamics"], route_class=JsonRoute,
                   generate_unique_id_function=operation_id)

_ERRORS = problems(400, 413, 415, 422)
_MODES_EXAMPLES = {pid: {"vehicle": p["request"]["vehicle"],
                         "suspension": p["request"]["suspension"]}
                   for pid, p in PRESETS.items()}
_MODES_EXAMPLES["a-steady-state-request"] = PRESETS["paper-conventional"]["request"]
_RESPONSE_EXAMPLES = {pid: {**p["request"], "simulation": {"duration": 4.0, "time_step": 0.005,
                                                           "rise_time": 0.2}}
                      for pid, p in PRESETS.items()}
_PAPER = PRESETS["paper-conventional"]["request"]
_RESPONSE_EXAMPLES["four-dof-bump"] = {
    "vehicle": _PAPER["vehicle"],
    "suspension": {**_PAPER["suspension"],
                   **{side: {**_PAPER["suspension"][side], "unsprung_mass": mass,
                             "tyre_stiffness": 220000.0, "tyre_damping": 150.0}
                      for side, mass in (("front", 80.0), ("rear", 70.0))}},
    "road": {"speed": 10.0, "bump": {"start": 2.0, "length": 0.6, "height": 0.05}},
    "simulation": {"duration": 2.0, "time_step": 0.002}}


def _modes(body: dict) -> dict:
    system = ride_system_of(dynamics_params(body, geometry=False))
    modal = modes(system)
    return {"model": system.model,
            "modes": [{name: getattr(mode, name) for name in MODE_FIELDS} for mode in modal],
            "ride": (ride_indices if system.model == "2-dof" else ride_rates)(system, modal)}


@router.post("/modes", summary="Vibration modes and ride indices",
             response_model=ModesResponse, openapi_extra=examples(_MODES_EXAMPLES),
             responses=_ERRORS)
async def vibration_modes(body: ModesRequest) -> Response:
    """Natural and damped frequencies, damping ratios, shapes and nodes of the modes:
    the body's two (2-DOF), or with unsprung masses on both axles the 4-DOF half car's
    four (body bounce and pitch, front and rear wheel hop), with ride rates and hop
    frequencies."""
    data = body.model_dump()
    return json_response(in_json(_modes(data), field_warnings(data, ModesRequest)))


def _contiguous(values):
    """A series as orjson writes it (a C-contiguous array), or None."""
    return None if values is None else np.ascontiguousarray(values)


def _response(request: TimeResponseRequest, max_samples: int, image: str | None) -> Response:
    simulation = request.simulation
    count = sample_count(simulation.duration, simulation.time_step, max_samples)
    body = request.model_dump()
    vehicle, load = dynamics_params(body), response_load(body)
    time = np.arange(count) * simulation.time_step
    profile, final = force_profile(body["simulation"])
    road = road_displacement(body["road"], time, float(vehicle.body.wheelbase))
    if vehicle.front.linear and vehicle.rear.linear:
        run = system_response(ride_system_of(vehicle, load), duration=simulation.duration,
                              time_step=simulation.time_step, road=road,
                              force_profile=profile)
    else:
        run = nonlinear_time_response(
            vehicle, duration=simulation.duration, time_step=simulation.time_step, road=road,
            force_profile=profile, front_force=float(load.front_force),
            rear_force=float(load.rear_force))
    final_load = Load(load.front_force * final, load.rear_force * final)
    steady = steady_state(vehicle, final_load)
    settles = bool(vehicle.front.damping > 0 or vehicle.rear.damping > 0)
    if image is not None:
        from service.plots.response import plot_response

        picture = plot_response(run["time"], run["bounce"], run["pitch"], steady, image)
        return Response(picture, media_type=PNG if image == "png" else SVG)
    summary = {key: response_summary(run["time"], run[key], steady[key], settles)
               for key in ("bounce", "pitch")}
    no_stop = np.zeros(count)
    series = ("time", "bounce", "pitch", "bounce_acceleration", "pitch_acceleration")
    return json_response(in_json({
        "model": run["model"], **{name: _contiguous(run[name]) for name in series},
        **{side: {"stop_force": no_stop,
                  **{name: _contiguous(values) for name, values in run[side].items()}}
           for side in ("front", "rear")},
        "steady_state": {key: steady[key] for key in ("bounce", "pitch")},
        **{name: {key: summary[key][name] for key in ("bounce", "pitch")}
           for name in ("peak", "overshoot_percent", "settling_time")},
        "settles": settles,
    }, _response_warnings(body, run["model"], vehicle, final_load, steady)))


def _response_warnings(body: dict, model: str, vehicle, load: Load, steady: dict) -> list[dict]:
    """Numbers outside their unit's range, the 2-DOF body on rigid tyres, and the steady
    state's bounce over 0.3 m, anti over 100 % or a wheel near lift-off."""
    return (field_warnings(body, TimeResponseRequest)
            + finding_warnings(rigid_tyres(model), body)
            + output_warnings({"bounce": steady["bounce"]}, ("response", "steady_state"))
            + finding_warnings(steady_state_findings(steady_values(vehicle, load, steady)),
                               body))


@router.post("/response", summary="Time response from rest to a longitudinal force and a road",
             response_model=TimeResponse, openapi_extra=examples(_RESPONSE_EXAMPLES),
             responses=_ERRORS)
async def time_response(request: Request, body: TimeResponseRequest) -> Response:
    """Bounce, pitch, their accelerations and each axle's suspension deflection (with
    unsprung masses also the wheels and tyre loads) against time, from rest under a
    ramped or tabulated longitudinal force and a road (a table, a cosine bump or
    pothole, a random ISO 8608 road); ``POST /v1/response/plot`` plots bounce and
    pitch. Linear cars are integrated exactly; with spring curves, stops or
    derivative curves numerically, each kink (a stop contact) located as an event."""
    return await answer(request, body, image_format(request))


async def answer(request: Request, body: TimeResponseRequest, image: str | None) -> Response:
    """The time response of ``body`` (drawn as ``image``, "svg" or "png", when given),
    under the request's share of the memory budget and its bounds."""
    limit = request.app.state.settings.response_max_samples
    samples = sample_count(body.simulation.duration, body.simulation.time_step, limit)
    cost = await off_loop_if_large(request, _cost, body, samples, image)
    return await compute(request, cost, _response, body, limit,
                         image)


def _road_samples(body: TimeResponseRequest) -> int:
    """Points of the random road a response draws (0 for a table, a bump, none)."""
    road = body.road
    if road is None or road.profile is not None or road.bump is not None:
        return 0
    length = road.speed * body.simulation.duration
    return min(RANDOM_ROAD_POINTS, int(max(length, 1.0 / ISO_8608_BAND[0])
                                       / RANDOM_ROAD_SPACING) + 2)


def _cost(body: TimeResponseRequest, samples: int, image: str | None) -> int:
    cost = response_cost(samples, _road_samples(body), table_elements(body.model_dump()))
    return cost + (plot_cost(samples, 0) if image is not None else 0)
