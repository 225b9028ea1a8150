"""The ``warnings`` of an answer (API.md "Warnings"), from the schemas' unit rules and
the model's findings: the one place that turns them into ``{"code", "message", "loc"}``.

A request field's warning is located from ``"body"``, as a problem's ``loc`` is; a
number of the answer from ``"response"`` and its path in the answer. The routes call
these after computing their answer and add the list only when it is not empty, so that
an answer with nothing to say is the same as before.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from operator import itemgetter
from typing import Any

import orjson
from pydantic import BaseModel

from schemas.fields import UNIT_RULES, implausible
from service.model.errors import ModelInputError
from service.model.params import STANDARD_GRAVITY, Load, Vehicle
from service.model.quantities import AXLES, STEADY_STATE, WHOLE_CAR, by_path
from service.model.results import SteadyState
from service.model.warnings import (
    LIFT_OFF_FRACTION,
    STEADY_STATE_INPUTS,
    Finding,
    inertia_findings,
    near_lift_off,
    over_anti,
    steady_state_findings,
)

from .adapters import loc_of
from .errors import ProblemError, located, model_error, summary
from .results import reader, response_paths

__all__ = ["field_warnings", "output_warnings", "finding_warnings", "steady_values",
           "steady_warnings", "flagged_rows", "with_warnings", "in_json", "slips_blamed",
           "LARGE_TRAVEL", "PITCH_PLANE_ONLY", "WHEEL_LIFT", "pitch_plane_warnings",
           "lift_warnings"]

#: The code of an answer's length over the travel rule's limit: a finding about the
#: answer, never a ``units`` warning (which is about a number the request typed).
LARGE_TRAVEL = "large_travel"
#: The steady state's outputs that are lengths [m] (bounce, deflections): all travels,
#: checked against the length rule.
_LENGTH_OUTPUTS = tuple(q for q in STEADY_STATE if q.unit == "m")
_LENGTH = UNIT_RULES["m"]
#: Every output the steady state's warnings read.
_READ = (*_LENGTH_OUTPUTS, *(by_path(path) for path in STEADY_STATE_INPUTS))
#: The whole car's corner lengths (travels, as the axles'), and whether each lifts.
_WHOLE_LENGTHS = tuple(q for q in WHOLE_CAR if q.unit == "m" and q.path.startswith("corners."))
#: The paths of the lengths of the pitch-plane car's answer and of the whole car's corners.
_LENGTH_PATHS = tuple(q.path for q in _LENGTH_OUTPUTS)
_WHOLE_LENGTH_PATHS = tuple(q.path for q in _WHOLE_LENGTHS)
_WHOLE_LENGTHS_OF = itemgetter(*_WHOLE_LENGTH_PATHS)
_WHOLE_READ = (*_WHOLE_LENGTHS, *(q for q in WHOLE_CAR if q.boolean or q.path.endswith(
    (".wheel_load", ".load_change")) and q.path.startswith("corners.")))
#: An axle's geometry fields, any one of which its anti % comes from.
_GEOMETRY = ("anti_percent", "derivative", "instant_centre", "derivative_curve")
#: A plain number of the data (not a column).
_NUMBER = (float, int)
#: The vehicle fields each inertia's check reads: when one of them has its own ``units``
#: warning, the inertia's ratio only echoes that slip and is not reported.
_READS = {"pitch": frozenset({"weight", "mass", "pitch_inertia", "a", "b"}),
          "roll": frozenset({"weight", "mass", "roll_inertia", "track"})}


def _warning(code: str, message: str, loc: Iterable[Any]) -> dict[str, Any]:
    return {"code": code, "message": message, "loc": list(loc)}


#: One slip of a request: its loc (from the data's root), what is suspected in a few
#: words ("600 m: millimetres typed as metres?") and the whole message.
_Slip = tuple[tuple[Any, ...], str, str]


def _slips(data: dict[str, Any], model: type[BaseModel],
           relative: bool = True) -> list[_Slip]:
    """Every number of validated ``data`` (of ``model``) outside its unit's plausible
    range, and (``relative``) every vehicle's pitch and roll inertia outside its band."""
    found: list[_Slip] = [
        (loc, f"{value:g} {rule.unit}: {rule.suspect(value)}",
         f"{'.'.join(map(str, loc))}: {rule.message(value)}")
        for loc, rule, value in implausible(data, model)]
    if not relative:
        return found
    flagged = {loc for loc, _, _ in found}
    vehicles: list[tuple[tuple[Any, ...], Any]] = [(("vehicle",), data.get("vehicle"))]
    states = data.get("states")
    if isinstance(states, list):
        vehicles += [(("states", index, "vehicle"), state.get("vehicle"))
                     for index, state in enumerate(states) if isinstance(state, dict)]
    for loc, vehicle in vehicles:
        if not isinstance(vehicle, dict):
            continue
        slipped = {at[len(loc)] for at in flagged if at[:len(loc)] == loc and len(at) > len(loc)}
        weight, mass = vehicle.get("weight"), vehicle.get("mass")
        if isinstance(mass, _NUMBER):
            body_mass = float(mass)
        elif isinstance(weight, _NUMBER):
            body_mass = float(weight) / STANDARD_GRAVITY
        else:
            continue
        track = vehicle.get("track")
        if not isinstance(track, dict):
            track = {}
        lengths = (("pitch", vehicle.get("a"), vehicle.get("b"), "L"),
                   ("roll", track.get("front"), track.get("rear"), "t"))
        for axis, one, other, symbol in lengths:
            inertia = vehicle.get(f"{axis}_inertia")
            if not (isinstance(inertia, _NUMBER) and isinstance(one, _NUMBER)
                    and isinstance(other, _NUMBER)):
                continue                   # no inertia, or a column of them
            if slipped and _READS[axis] & slipped:
                continue
            length = (float(one) + float(other)) * (1.0 if axis == "pitch" else 0.5)
            for finding in inertia_findings(axis, float(inertia), body_mass, length, symbol):
                at = (*loc, f"{axis}_inertia")
                found.append((at, finding.message,
                              f"{'.'.join(map(str, at))}: {finding.message}"))
    return found


def field_warnings(data: dict[str, Any], model: type[BaseModel],
                   prefix: tuple[Any, ...] = ("body",)) -> list[dict[str, Any]]:
    """A ``units`` warning per number of validated ``data`` (of ``model``) outside its
    unit's plausible range, and per pitch inertia outside its band of ``M (L/2)^2``,
    located from ``prefix``."""
    return [_warning("units", message, (*prefix, *loc))
            for loc, _, message in _slips(data, model)]


@contextmanager
def slips_blamed(data: dict[str, Any], model: type[BaseModel],
                 prefix: tuple[Any, ...] = ()) -> Iterator[None]:
    """Refusals of a request with a likely unit slip blamed on the slip: a 422 raised
    inside (a model error or a problem) becomes a 422 whose first error names the input
    that looks mistyped and what is suspected, the refusal's own reason after it. A
    request with no slip is refused as before. ``prefix``: where ``data`` is in the
    body."""
    try:
        yield
    except (ModelInputError, ProblemError) as exc:
        # the inertia's band is relative to the mass and the wheelbase: out of it, which
        # of the numbers slipped is not known, so it warns but is never blamed
        slips = _slips(data, model, relative=False)
        if not slips:
            if isinstance(exc, ModelInputError) and prefix:
                raise model_error(exc, prefix) from None
            raise
        problem = model_error(exc, prefix) if isinstance(exc, ModelInputError) else exc
        if problem.status != 422:
            raise
        reason = problem.errors[0]["msg"] if problem.errors else problem.detail
        errors = [{"loc": located(("body", *prefix, *loc)),
                   "msg": f"{suspect} (the likely cause of the refusal: {reason})",
                   "type": "value_error"} for loc, suspect, _ in slips]
        errors += problem.errors or []
        # the refusal's own kind (a wheel lift stays one): the slip is its likely cause
        raise ProblemError(422, summary(errors), errors, problem.headers,
                           kind=problem.kind) from None


def _float(value: Any) -> float:
    try:
        return float(value)
    except TypeError:          # a one-element array of a nonlinear solve
        return float(value.ravel()[0])


def output_warnings(values: dict[str, Any],
                    prefix: tuple[Any, ...] = ("response",)) -> list[dict[str, Any]]:
    """A ``large_travel`` warning per length of an answer (by its dotted path in
    ``values``) over the travel rule's limit (never for an undefined one, NaN): the
    answer's own number, which the request may well mean."""
    limit = _LENGTH.high
    try:          # the usual answer: none over (a NaN first leaves the call to the loop)
        if max(map(abs, values.values()), default=0.0) <= limit:   # type: ignore[operator]
            return []
    except (TypeError, ValueError):      # arrays of several elements: the loop tells
        pass
    warnings = []
    for path, value in values.items():
        number = value if type(value) is float else _float(value)
        if abs(number) > limit:          # type: ignore[operator]  # the rule has a high
            warnings.append(_warning(
                LARGE_TRAVEL, f"{path} is {number:.6g} m, over {limit:g} m: more travel "
                              "than a car's suspension has; are the stiffnesses right, "
                              "and are stops missing?",
                (*prefix, *path.split("."))))
    return warnings


def _loc(concerns: str, request: dict[str, Any]) -> tuple[Any, ...]:
    """The request field a finding concerns: an axle's geometry by the field given."""
    axle, _, what = concerns.partition(".")
    if what == "geometry":
        given = request.get("suspension", {}).get(axle, {})
        field = next((name for name in _GEOMETRY if given.get(name) is not None), None)
        return ("suspension", axle) if field is None else ("suspension", axle, field)
    if concerns in ("front", "rear"):
        return ("suspension", concerns)
    return loc_of(concerns)


def finding_warnings(findings: Iterable[Finding], request: dict[str, Any],
                     prefix: tuple[Any, ...] = ("body",)) -> list[dict[str, Any]]:
    """The model's findings as warnings located at the fields of ``request`` (its
    validated data) they concern, from ``prefix``."""
    return [_warning(f.code, f.message, (*prefix, *_loc(f.concerns, request)))
            for f in findings]


def steady_values(vehicle: Vehicle, load: Load, result: SteadyState,
                  response: list[Any] | None = None) -> dict[str, Any]:
    """The outputs of one steady state that its warnings read, by response path (with
    the whole car's corners where it is one); ``response``: the point's
    :func:`~service.evaluate.results.response_values`, when already read (they hold
    every output read here), picked from rather than read again."""
    whole = "roll" in result
    if response is not None:
        paths, pick = _WHOLE_PICK if whole else _PICK
        return dict(zip(paths, pick(response)))
    paths, read = _WHOLE_READER if whole else _READER
    return dict(zip(paths, read(vehicle, load, result)))


#: The paths of the outputs that the warnings read, and their reader: the pitch-plane
#: car's, and the whole car's.
_READER = (tuple(q.path for q in _READ), reader(_READ))
_WHOLE_READER = (tuple(q.path for q in (*_READ, *_WHOLE_READ)), reader((*_READ, *_WHOLE_READ)))


def _picker(paths: tuple[str, ...], whole_car: bool) -> tuple[tuple[str, ...], Any]:
    """``paths`` and the ``itemgetter`` of their places among a response's values
    (every path the warnings read is one of the response's)."""
    places = response_paths(whole_car)
    return paths, itemgetter(*(places.index(path) for path in paths))


#: The same paths, picked from a response's values.
_PICK = _picker(_READER[0], False)
_WHOLE_PICK = _picker(_WHOLE_READER[0], True)


def steady_warnings(values: dict[str, Any], request: dict[str, Any],
                    prefix: tuple[Any, ...] = ("body",),
                    answer: tuple[Any, ...] = ("response",)) -> list[dict[str, Any]]:
    """The answer's warnings of one steady state, from its outputs by path
    (:func:`steady_values`, or one row of columns): its lengths over 0.3 m (located
    from ``answer``), anti over 100 % and wheels near lift off (at the request's fields,
    from ``prefix``)."""
    lengths = {path: values[path] for path in _LENGTH_PATHS}
    if _WHOLE_LENGTH_PATHS[0] in values:               # the whole car's: all its corners
        lengths.update(zip(_WHOLE_LENGTH_PATHS, _WHOLE_LENGTHS_OF(values)))
    return (output_warnings(lengths, answer)
            + finding_warnings(steady_state_findings(values), request, prefix)
            + lift_warnings(values, answer, prefix))


def flagged_rows(columns: dict[str, Any]) -> Any:
    """The rows of steady-state output ``columns`` (arrays by path) that have a
    warning of their answer: a length over the rule's limit, anti over 100 %, a wheel
    near lift-off (the same tests as :func:`steady_warnings`, on arrays)."""
    from service.lazy import numpy as np

    rows = np.zeros(len(columns["bounce"]), dtype=bool)
    for q in _LENGTH_OUTPUTS:
        rows |= np.abs(columns[q.path]) > _LENGTH.high
    for axle in AXLES:
        load = columns[f"{axle}.wheel_load"]
        rows |= over_anti(columns[f"{axle}.anti_percent"])
        rows |= near_lift_off(load, load - columns[f"{axle}.load_change"])
    for q in _WHOLE_LENGTHS:             # the whole car's items (NaN for the others)
        if q.path in columns:
            rows |= np.abs(np.asarray(columns[q.path], dtype=float)) > _LENGTH.high
    for corner in _CORNERS:
        lifted = columns.get(f"corners.{corner}.lifted")
        if lifted is not None:
            rows |= np.asarray(lifted, dtype=float) > 0.5
            rows |= near_lift_off(columns[f"corners.{corner}.wheel_load"],
                                  columns[f"corners.{corner}.wheel_load"]
                                  - columns[f"corners.{corner}.load_change"])
    return np.flatnonzero(rows)


#: The code of an analysis of the pitch-plane car asked of a car with a track.
PITCH_PLANE_ONLY = "pitch_plane_only"
#: The code of a whole car's corner that lifts off the ground (an answer, not an error).
WHEEL_LIFT = "wheel_lift"


def pitch_plane_warnings(data: dict[str, Any], analysis: str) -> list[dict[str, Any]]:
    """A ``pitch_plane_only`` warning at each ``vehicle.track`` of a request (its
    vehicle's, or each load state's) to an ``analysis`` that is of the pitch-plane car:
    the answer stands for one wheel per axle, without roll."""
    vehicles: list[tuple[tuple[Any, ...], Any]] = [(("vehicle",), data.get("vehicle"))]
    states = data.get("states")
    if isinstance(states, list):
        vehicles += [(("states", index, "vehicle"), state.get("vehicle"))
                     for index, state in enumerate(states) if isinstance(state, dict)]
    return [_warning(PITCH_PLANE_ONLY,
                     f"vehicle.track is given, but the {analysis} is of the pitch-plane car "
                     "(one wheel per axle): roll, the bars, the roll centres, the "
                     "interconnection and the four corners are not modelled here yet; "
                     "/v1/steady-state answers the whole car",
                     ("body", *loc, "track"))
            for loc, vehicle in vehicles
            if isinstance(vehicle, dict) and vehicle.get("track") is not None]


#: The whole car's corners, as the answer names them, and their words.
_CORNERS = ("front_left", "front_right", "rear_left", "rear_right")
#: Each corner with the paths of whether it lifts, its wheel load and its load change.
_CORNER_PATHS = tuple((corner, f"corners.{corner}.lifted", f"corners.{corner}.wheel_load",
                       f"corners.{corner}.load_change") for corner in _CORNERS)


def lift_warnings(values: dict[str, Any], answer: tuple[Any, ...] = ("response",),
                  prefix: tuple[Any, ...] = ("body",)) -> list[dict[str, Any]]:
    """The whole car's corners in a steady state (outputs by path, :func:`steady_values`):
    a ``wheel_lift`` warning naming the corners that lift off the ground (located at the
    first in the answer, from ``answer``), and a ``wheel_near_lift_off`` per corner on the
    ground under 10 % of its static load (at its axle, from ``prefix``, as an axle's);
    none for the pitch-plane car."""
    if _CORNER_PATHS[0][1] not in values:
        return []
    warnings = []
    lifted, near = [], []                  # near: (corner, wheel load, static load)
    for corner, lifted_path, load_path, change_path in _CORNER_PATHS:
        up, load, change = values[lifted_path], values[load_path], values[change_path]
        if not (type(up) is float and type(load) is float and type(change) is float):
            up, load, change = _float(up), _float(load), _float(change)
        if up > 0.5:
            lifted.append(corner)
        elif near_lift_off(load, load - change):
            near.append((corner, load, load - change))
    if lifted:
        names = ", ".join(corner.replace("_", " ") for corner in lifted)
        wheels = "wheel lifts" if len(lifted) == 1 else "wheels lift"
        warnings.append(_warning(WHEEL_LIFT,
                                 f"the {names} {wheels} off the ground: it carries no load "
                                 "and the other wheels carry the car",
                                 (*answer, "corners", lifted[0])))
    for corner, load, static in near:
        warnings.append(_warning(
            "wheel_near_lift_off",
            f"the {corner.replace('_', ' ')} wheel load of {load:.6g} N is under "
            f"{LIFT_OFF_FRACTION:.0%} of its static {static:.6g} N: the tyre is close to "
            "lifting off", (*prefix, "suspension", corner.split("_")[0])))
    return warnings


def with_warnings(answer: bytes, warnings: list[dict[str, Any]]) -> bytes:
    """A JSON object's bytes with ``"warnings"`` last, when there are any."""
    if not warnings:
        return answer
    return answer[:-1] + b',"warnings":' + orjson.dumps(warnings) + b"}"


def in_json(answer: dict[str, Any], warnings: list[dict[str, Any]]) -> dict[str, Any]:
    """An answer (a dict) with its ``warnings``, when there are any."""
    if warnings:
        answer["warnings"] = warnings
    return answer
