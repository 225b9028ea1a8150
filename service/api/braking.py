"""``POST /v1/braking``: the brake balance of a fixed front-rear distribution."""

from __future__ import annotations

import math

from fastapi import APIRouter, Request
from starlette.responses import Response

from schemas.braking import BrakingRequest, BrakingResponse, StatesBrakingResponse
from service.model.braking import brake_balance
from service.model.errors import ModelInputError
from service.model.params import Load
from service.model.pitchplane import grade_angle
from service.model.sweep import axis_values
from service.model.warnings import braking_findings

from .adapters import body_params
from .admission import column_cost, compute, plot_cost, table_elements
from .body import JsonRoute, off_loop_if_large
from .columns import evaluate_located
from .media import JSON, PNG, SVG, image_format, json_response
from .openapi import described_examples, operation_id, problems
from .presets import PRESETS
from .problems import ProblemError, invalid, model_error
from .warnings import field_warnings, in_json

router = APIRouter(prefix="/v1", tags=["braking"], route_class=JsonRoute,
                   generate_unique_id_function=operation_id)

_DEG = 180.0 / math.pi
_VEHICLE = {"weight": 15000.0, "a": 1.2, "b": 1.4, "cg_height": 0.6}
_EXAMPLES = {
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


def attitude(request: dict, front_fraction: float, z) -> dict:
    """Steady-state bounce [m] and pitch [deg] at each braking rate ``z`` [g].

    The one call of the steady-state model: a steady-state request (``vehicle``,
    ``suspension``, ``longitudinal = {acceleration_g: -z, front_fraction}``)
    evaluated with ``z`` as a column, as sweeps are.
    """
    if body_params(request["vehicle"]).weight is None:
        raise invalid(("vehicle",), "the attitude (with a suspension) needs vehicle.weight "
                                    "or vehicle.mass")
    steady = {"vehicle": request["vehicle"], "suspension": request["suspension"],
              "longitudinal": {"acceleration_g": 0.0, "front_fraction": front_fraction}}
    if request.get("road") is not None:
        steady["road"] = request["road"]
    _, _, result = evaluate_located(steady, {"longitudinal.acceleration_g": -z}, (),
                                 "deceleration")
    return {"bounce": result["bounce"].tolist(), "pitch_deg": (result["pitch"] * _DEG).tolist()}


def _braking(request: dict) -> dict:
    """The brake balance of a validated request (plain data), as the model returns it;
    with ``states``, each state's and the regulation over all."""
    if request.get("states") is not None:
        return _states(request)
    body = body_params(request["vehicle"])
    front_fraction = float(Load.split(1.0, **request["distribution"]).front_force)
    rates = request["decelerations"]
    z = axis_values(start=rates["start"], stop=rates["stop"], num=rates["num"])
    road = request.get("road")
    result = brake_balance(a=float(body.a), b=float(body.b), cg_height=float(body.cg_height),
                           front_fraction=front_fraction, decelerations=z,
                           adhesion=request["adhesion"], category=request["category"],
                           weight=None if body.weight is None else float(body.weight),
                           grade=0.0 if road is None
                           else float(grade_angle(road["grade_percent"])))
    result["attitude"] = (attitude(request, front_fraction, z)
                          if request.get("suspension") is not None else None)
    return result


def _states(request: dict) -> dict:
    """Each load state answered as the one-vehicle request of its vehicle, and the
    regulation over all: it passes only when every state passes."""
    states, failures = [], []
    for index, state in enumerate(request["states"]):
        one = {key: value for key, value in request.items() if key != "states"}
        try:
            try:
                result = _braking({**one, "vehicle": state["vehicle"]})
            except ModelInputError as exc:
                raise model_error(exc) from None
        except ProblemError as problem:           # located in the state
            for error in problem.errors or ():
                loc = list(error["loc"])
                if loc[1:2] == ["vehicle"]:
                    error["loc"] = [loc[0], "states", index, *loc[1:]]
            problem.detail = f"state '{state['name']}': {problem.detail}"
            raise
        states.append({"name": state["name"], **result})
        failures += [{"state": state["name"], **failure}
                     for failure in result["regulation"]["failures"]]
    return {"states": states,
            "regulation": {"category": request["category"], "passes": not failures,
                           "failures": failures}}


def plottable(body: BrakingRequest) -> None:
    """Refuse a plot of a request the plot cannot draw (one vehicle, not states)."""
    if body.states is not None:
        raise invalid(("states",), "a plot draws one vehicle: give vehicle, not states")


def _lists(tree):
    """The result with its arrays as lists, for the response model."""
    if isinstance(tree, dict):
        return {key: _lists(value) for key, value in tree.items()}
    return tree.tolist() if hasattr(tree, "tolist") else tree


@router.post(
    "/braking",
    summary="Brake balance: adhesion utilisation, locking, efficiency and UN ECE R13",
    response_model=BrakingResponse | StatesBrakingResponse,
    response_model_exclude_unset=True,      # warnings: absent when there are none
    responses=problems(400, 413, 415, 422),
    openapi_extra=described_examples(_EXAMPLES),
)
async def braking(body: BrakingRequest, request: Request) -> Response:
    """Axle loads, each axle's adhesion utilisation, the ideal distribution, the
    critical rate z*, which axle locks first, the efficiency, the largest rate on
    each road, and the regulation's failing ranges; with a suspension, bounce and
    pitch at each rate. ``POST /v1/braking/plot`` plots the utilisation curves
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


def _cost(data: dict, image: str | None) -> int:
    rates = data["decelerations"]["num"]
    vehicles = len(data["states"]) if data.get("states") is not None else 1
    cost = vehicles * column_cost(rates, 2, table_elements(data.get("suspension")), JSON)
    return cost + (plot_cost(rates, 0) if image is not None else 0)


def _answer(data: dict, image: str | None):
    result = _braking(data)
    if image is not None:
        from service.plots.braking import plot_braking

        return Response(plot_braking(result, image), media_type=PNG if image == "png" else SVG)
    return json_response(in_json(_lists(result), _warnings(data, result)))


def _warnings(data: dict, result: dict) -> list[dict]:
    """Numbers outside their unit's range, and axles near lift-off at a braking rate
    (located at the rates, or at the state's vehicle)."""
    warnings = field_warnings(data, BrakingRequest)
    answers = ([(("body", "decelerations"), data["vehicle"], result)]
               if data.get("states") is None else
               [(("body", "states", index, "vehicle"), state["vehicle"], answer)
                for index, (state, answer) in enumerate(zip(data["states"], result["states"]))])
    for loc, vehicle, answer in answers:
        body = body_params(vehicle)
        findings = braking_findings(
            answer["deceleration"], answer["axle_load"],
            None if body.weight is None else float(body.weight), float(body.a), float(body.b))
        warnings += [{"code": f.code, "message": f.message, "loc": list(loc)} for f in findings]
    return warnings
