"""The ``warnings`` of an answer (API.md "Warnings"), from the schemas' unit rules and
the model's findings: the one place that turns them into ``{"code", "message", "loc"}``.

A request field's warning is located from ``"body"``, as a problem's ``loc`` is; a
number of the answer from ``"response"`` and its path in the answer. The routes call
these after computing their answer and add the list only when it is not empty, so that
an answer with nothing to say is the same as before.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

import orjson
from pydantic import BaseModel

from schemas.fields import UNIT_RULES, implausible
from service.model.params import Load, Vehicle
from service.model.quantities import AXLES, STEADY_STATE, by_path
from service.model.results import SteadyState
from service.model.warnings import (
    STEADY_STATE_INPUTS,
    Finding,
    near_lift_off,
    over_anti,
    steady_state_findings,
)

from .adapters import loc_of

__all__ = ["field_warnings", "output_warnings", "finding_warnings", "steady_values",
           "steady_warnings", "flagged_rows", "with_warnings", "in_json"]

#: The steady state's outputs that are lengths [m] (bounce, deflections): all travels,
#: checked against the length rule.
_LENGTH_OUTPUTS = tuple(q for q in STEADY_STATE if q.unit == "m")
_LENGTH = UNIT_RULES["m"]
#: Every output the steady state's warnings read.
_READ = (*_LENGTH_OUTPUTS, *(by_path(path) for path in STEADY_STATE_INPUTS))
#: An axle's geometry fields, any one of which its anti % comes from.
_GEOMETRY = ("anti_percent", "derivative", "instant_centre", "derivative_curve")


def _warning(code: str, message: str, loc: Iterable[Any]) -> dict[str, Any]:
    return {"code": code, "message": message, "loc": list(loc)}


def field_warnings(data: dict[str, Any], model: type[BaseModel],
                   prefix: tuple[Any, ...] = ("body",)) -> list[dict[str, Any]]:
    """A ``units`` warning per number of validated ``data`` (of ``model``) outside its
    unit's plausible range, located from ``prefix``."""
    return [_warning("units", f"{'.'.join(map(str, loc))}: {rule.message(value)}",
                     (*prefix, *loc))
            for loc, rule, value in implausible(data, model)]


def _float(value: Any) -> float:
    try:
        return float(value)
    except TypeError:          # a one-element array of a nonlinear solve
        return float(value.ravel()[0])


def output_warnings(values: dict[str, Any],
                    prefix: tuple[Any, ...] = ("response",)) -> list[dict[str, Any]]:
    """A ``units`` warning per length of an answer (by its dotted path in ``values``)
    over the length rule's limit (never for an undefined one, NaN)."""
    limit = _LENGTH.high
    warnings = []
    for path, value in values.items():
        number = _float(value)
        if abs(number) > limit:          # type: ignore[operator]  # the rule has a high
            warnings.append(_warning(
                "units", f"{path} is {number:.6g} m, over {limit:g} m: millimetres typed "
                         "as metres, or a stiffness in N/mm typed as N/m?",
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


def steady_values(vehicle: Vehicle, load: Load, result: SteadyState) -> dict[str, Any]:
    """The outputs of one steady state that its warnings read, by response path."""
    return {q.path: q.get(vehicle, load, result) for q in _READ}


def steady_warnings(values: dict[str, Any], request: dict[str, Any],
                    prefix: tuple[Any, ...] = ("body",),
                    answer: tuple[Any, ...] = ("response",)) -> list[dict[str, Any]]:
    """The answer's warnings of one steady state, from its outputs by path
    (:func:`steady_values`, or one row of columns): its lengths over 0.3 m (located
    from ``answer``), anti over 100 % and wheels near lift off (at the request's fields,
    from ``prefix``)."""
    return (output_warnings({q.path: values[q.path] for q in _LENGTH_OUTPUTS}, answer)
            + finding_warnings(steady_state_findings(values), request, prefix))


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
    return np.flatnonzero(rows)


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
