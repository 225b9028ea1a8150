"""``GET /v1/presets`` and ``GET /v1/presets/{id}``: the paper's vehicles.

The presets are Table 1's vehicles (``service.model.paper``) written as request
bodies of the contract; the routes' examples are these bodies too.
"""

from __future__ import annotations

import copy
from typing import Any, TypedDict

import orjson
from fastapi import APIRouter, Request
from pydantic import ConfigDict, RootModel
from starlette.responses import Response

from schemas import Preset
from service.evaluate.errors import ProblemError
from service.model.paper import PITCH_INERTIA, STUDY_ACCELERATION_G, TABLE1, WEIGHT

from .openapi import operation_id, path_parameter, problems, returns


def _request(system: str) -> dict[str, Any]:
    t = TABLE1[system]
    suspension: dict[str, Any] = {
        "type": system,
        "front": {"stiffness": t["front_stiffness"], "damping": t["front_damping"],
                  "derivative": -0.5},
        "rear": {"stiffness": t["rear_stiffness"], "damping": t["rear_damping"],
                 "derivative": 0.5},
    }
    if system == "coupled":
        suspension["coupling_stiffness"] = t["coupling_stiffness"]
    return {
        "vehicle": {
            "weight": WEIGHT, "pitch_inertia": round(PITCH_INERTIA, 1),
            "a": t["a"], "b": t["b"], "wheelbase": t["wheelbase"], "cg_height": t["cg_height"],
        },
        "suspension": suspension,
        "longitudinal": {"acceleration_g": STUDY_ACCELERATION_G, "force_ratio": 1.5},
    }


class _Vehicle(TypedDict):
    """A preset's vehicle: its title, what it is, and its steady-state request (JSON)."""

    title: str
    description: str
    request: dict[str, Any]


#: The paper's vehicles as ready-to-post request bodies, by preset id.
PRESETS: dict[str, _Vehicle] = {
    "paper-conventional": {
        "title": "Table 1, conventional suspension",
        "description": "The paper's medium saloon on independent front and rear springs, "
                       "braking at 0.6 g with lambda = Fx1/Fx2 = 1.5 (Table 2, no. 4), "
                       "front derivative -0.5, rear derivative 0.5.",
        "request": _request("conventional"),
    },
    "paper-coupled": {
        "title": "Table 1, coupled (interconnected) suspension",
        "description": "The paper's medium saloon on a front-rear interconnected "
                       "suspension (1K1 = 30 kN/m, 2K2 = 40 kN/m, 1K2 = 2K1 = 16 kN/m), "
                       "braking at 0.6 g with lambda = 1.5, derivatives -0.5 and 0.5.",
        "request": _request("coupled"),
    },
}


def preset_request(preset_id: str) -> dict[str, Any]:
    """A deep copy of a preset's request body (raises KeyError for an unknown id)."""
    return copy.deepcopy(PRESETS[preset_id]["request"])


#: Wheels and tyres for the dynamics bodies, which Table 1 does not give: unsprung
#: masses of a medium saloon [kg] and a radial tyre's rate and damping per axle [N/m],
#: [N s/m], so that the ride and the time response are the 4-DOF half car's.
WHEELS = {"front": {"unsprung_mass": 80.0, "tyre_stiffness": 220000.0, "tyre_damping": 150.0},
          "rear": {"unsprung_mass": 70.0, "tyre_stiffness": 220000.0, "tyre_damping": 150.0}}


def with_wheels(request: dict[str, Any]) -> dict[str, Any]:
    """A request whose axles also carry :data:`WHEELS`."""
    suspension = request["suspension"]
    return {**request, "suspension": {**suspension, **{
        side: {**suspension[side], **WHEELS[side]} for side in ("front", "rear")}}}


def preset_bodies(preset_id: str) -> dict[str, dict[str, Any]]:
    """A preset's vehicle as one ready body per endpoint, by the endpoint's path after
    ``/v1/``: the steady-state request as it is for the steady state and the modes;
    with wheels and tyres (:data:`WHEELS`) for the ride (a class C road at 25 m/s, a
    driver's and a rear seat) and the time response (the force ramped over 0.2 s); its axle
    forces' distribution for the brake balance; zero pitch by both derivatives with the
    least bounce for the design (which takes more than 100 % anti-dive, and says so in
    its warnings); Table 2's
    force ratios against the rear derivative for a sweep; the tolerances of
    :func:`study_parameters` around the vehicle's own values for the samples (the
    c.g. height normal) and the sensitivity."""
    request = preset_request(preset_id)
    wheeled = with_wheels(request)
    derivatives = [{"parameter": f"suspension.{side}.derivative", "min": -0.5, "max": 0.5}
                   for side in ("front", "rear")]
    return {
        "steady-state": request,
        "modes": copy.deepcopy(request),
        "ride": {**copy.deepcopy(wheeled), "road": {"speed": 25.0, "class": "C"},
                 "seats": [{"name": "driver", "x": 0.3}, {"name": "rear", "x": -0.6}]},
        "response": {**copy.deepcopy(wheeled),
                     "simulation": {"duration": 4.0, "time_step": 0.005, "rise_time": 0.2}},
        "braking": {"vehicle": copy.deepcopy(request["vehicle"]),
                    "suspension": copy.deepcopy(request["suspension"]),
                    "distribution": {"force_ratio": request["longitudinal"]["force_ratio"]},
                    "adhesion": [0.3, 0.5, 0.8, 1.0], "category": "M1"},
        "design": {"base": copy.deepcopy(request), "free": derivatives,
                   "targets": [{"output": "pitch_deg", "equals": 0.0}],
                   "objective": {"minimize_abs": "bounce"}},
        "sweeps": {"base": copy.deepcopy(request),
                   "axes": [{"parameter": "longitudinal.force_ratio",
                             "values": [1.0, 1.2, 1.4, 1.5, 1.7]},
                            {"parameter": "suspension.rear.derivative",
                             "values": [-0.5, 0.0, 0.5]}]},
        "samples": {"base": copy.deepcopy(request), "parameters": samples_parameters(request),
                    "sampling": {"method": "sobol", "count": 1024, "seed": 1},
                    "outputs": list(STUDY_OUTPUTS)},
        "sensitivity": {"base": copy.deepcopy(request),
                        "parameters": study_parameters(request),
                        "outputs": list(STUDY_OUTPUTS), "samples": 512, "seed": 1},
    }


#: What the study bodies ask of each design: the attitude and the springs' travel.
STUDY_OUTPUTS = ("pitch_deg", "bounce", "front.deflection", "rear.deflection")
#: A production spread of a spring's rate, relative [-]; of the c.g. height with the
#: load [m]; of a derivative with the geometry's tolerances [-].
SPRING_SPREAD, CG_SPREAD, DERIVATIVE_SPREAD = 0.1, 0.05, 0.1


def study_parameters(request: dict[str, Any]) -> list[dict[str, Any]]:
    """Uniform ranges around a preset's own values: each spring within
    :data:`SPRING_SPREAD` of its rate, each derivative within :data:`DERIVATIVE_SPREAD`,
    the c.g. height within :data:`CG_SPREAD` and the wheelbase within 0.1 m (a and b
    moved with it, a/L held)."""
    vehicle, suspension = request["vehicle"], request["suspension"]

    def around(path: str, value: float, spread: float) -> dict[str, Any]:
        return {"parameter": path, "min": round(value - spread, 6),
                "max": round(value + spread, 6)}

    springs = [around(f"suspension.{side}.stiffness", suspension[side]["stiffness"],
                      SPRING_SPREAD * suspension[side]["stiffness"]) for side in ("front", "rear")]
    derivatives = [around(f"suspension.{side}.derivative", suspension[side]["derivative"],
                          DERIVATIVE_SPREAD) for side in ("front", "rear")]
    return [*springs, *derivatives,
            around("vehicle.cg_height", vehicle["cg_height"], CG_SPREAD),
            around("vehicle.wheelbase", vehicle["wheelbase"], 0.1)]


def samples_parameters(request: dict[str, Any]) -> list[dict[str, Any]]:
    """The ranges of :func:`study_parameters` for a tolerance analysis, the c.g. height
    normal about its own value (a standard deviation of a third of its range, truncated
    to the range)."""
    parameters = study_parameters(request)
    for parameter in parameters:
        if parameter["parameter"] == "vehicle.cg_height":
            parameter.update(distribution="normal",
                             mean=request["vehicle"]["cg_height"],
                             std=round(CG_SPREAD / 3, 6))
    return parameters



router = APIRouter(prefix="/v1/presets", tags=["presets"],
                   generate_unique_id_function=operation_id)


class PresetList(RootModel[list[Preset]]):
    """All presets."""

    # built when the document asks for it: not at start-up
    model_config = ConfigDict(defer_build=True)

    root: list[Preset]


#: Models the routes' documentation refers to (see openapi.py).
DOCUMENTED = (PresetList, Preset)


def _preset(preset_id: str) -> dict[str, Any]:
    preset = PRESETS[preset_id]
    return {"id": preset_id, "title": preset["title"], "description": preset["description"],
            "request": preset_request(preset_id), "bodies": preset_bodies(preset_id)}


_ALL = orjson.dumps([_preset(preset_id) for preset_id in PRESETS])


@router.get("", summary="List the paper's vehicles", responses=returns(PresetList))
async def list_presets() -> Response:
    """Table 1's conventional and coupled vehicles, each a ready-to-post request and a
    body for every analysis."""
    return Response(_ALL, media_type="application/json")


@router.get("/{preset_id}", summary="One of the paper's vehicles",
            responses={**returns(Preset), **problems(404)},
            openapi_extra=path_parameter("preset_id", {"type": "string"}, "Preset id"))
async def get_preset(request: Request) -> Response:
    """One preset by id: `paper-conventional` or `paper-coupled`: its steady-state
    `request`, and in `bodies` one body per endpoint (`steady-state`, `modes`,
    `ride`, `response`, `braking`, `design`, `sweeps`, `samples`,
    `sensitivity`), each answered 200 as
    it is; the ride and response bodies add wheels and tyres, which Table 1 does not
    give."""
    preset_id = request.path_params["preset_id"]
    if preset_id not in PRESETS:
        known = ", ".join(PRESETS)
        raise ProblemError(404, f"no preset '{preset_id}'; known presets: {known}")
    return Response(orjson.dumps(_preset(preset_id)), media_type="application/json")
