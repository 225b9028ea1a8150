"""Findings of an answer that is plausible but probably not meant (API.md "Warnings").

Pure checks on the model's own numbers: more than 100 % anti at an axle (the body
rises there under braking, or squats less than nothing under drive), a wheel load
under 10 % of its static load (the tyre is close to lifting off), the dynamics solved
on rigid tyres. Each finding names the model parameter or output it concerns, in the
model's vocabulary (``"front.geometry"``, ``"front"``); the service maps it to the
request's ``loc``. Checks of a number against its unit's plausible range belong to
the schemas' field declarations (``schemas/fields.py``), not here.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from .quantities import AXLES

__all__ = ["ANTI_LIMIT_PERCENT", "LIFT_OFF_FRACTION", "Finding", "over_anti", "near_lift_off",
           "static_axle_loads", "steady_state_findings", "rigid_tyres", "lift_off_findings"]

#: Anti-dive, anti-lift or anti-squat above which an axle is reported [%].
ANTI_LIMIT_PERCENT = 100.0
#: Share of its static load under which a wheel load is reported [-].
LIFT_OFF_FRACTION = 0.10


@dataclass(frozen=True)
class Finding:
    """One warning: its code, what it concerns (a model parameter such as
    ``"front.geometry"`` or an axle ``"front"``) and a message."""

    code: str
    concerns: str
    message: str


def over_anti(anti_percent: float) -> bool:
    """Whether an axle's anti % is over :data:`ANTI_LIMIT_PERCENT` (never for an
    undefined one, NaN)."""
    return anti_percent > ANTI_LIMIT_PERCENT


def near_lift_off(wheel_load: float, static_load: float) -> bool:
    """Whether a wheel load [N] is under :data:`LIFT_OFF_FRACTION` of its static load
    [N] (never when either is undefined, NaN)."""
    return wheel_load < LIFT_OFF_FRACTION * static_load


def static_axle_loads(weight: float, a: float, b: float) -> tuple[float, float]:
    """The level static axle loads ``W b/L`` and ``W a/L`` [N] of a weight [N] and the
    c.g. distances [m]."""
    wheelbase = a + b
    return weight * b / wheelbase, weight * a / wheelbase


def _number(value: Any) -> float:
    """A scalar result as a float (a nonlinear solve answers one-element arrays)."""
    try:
        return float(value)
    except TypeError:
        return float(value.ravel()[0])


def lift_off_findings(wheel_loads: dict[str, float], static_loads: dict[str, float],
                      when: str = "") -> list[Finding]:
    """A ``wheel_near_lift_off`` finding per axle whose wheel load is under 10 % of its
    static load; ``when`` says at what (", at z = 0.9 g")."""
    findings = []
    for axle in AXLES:
        load, static = wheel_loads[axle], static_loads[axle]
        if near_lift_off(load, static):
            findings.append(Finding(
                "wheel_near_lift_off", axle,
                f"the {axle} wheel load of {load:.6g} N{when} is under "
                f"{LIFT_OFF_FRACTION:.0%} of its static {static:.6g} N: the tyres are close "
                "to lifting off"))
    return findings


def steady_state_findings(weight: float | None, a: float, b: float,
                          result: dict[str, Any]) -> list[Finding]:
    """The findings of one steady state (floats): anti over 100 % and wheels near lift
    off, from the result of :func:`service.model.attitude.steady_state` and the
    vehicle's weight [N] (None when unknown) and c.g. distances [m]."""
    findings = []
    for axle in AXLES:
        anti = _number(result[f"{axle}_anti_percent"])
        if over_anti(anti):
            findings.append(Finding(
                "anti_over_100", f"{axle}.geometry",
                f"the {axle} axle's anti is {anti:.4g} %, over {ANTI_LIMIT_PERCENT:g} %: "
                "its geometry more than cancels its load transfer, so the body "
                f"{'rises' if _number(result[f'{axle}_load_change']) > 0 else 'sinks'} "
                "there instead"))
    if weight is not None:
        static = static_axle_loads(weight, a, b)
        loads = (_number(result["front_wheel_load"]), _number(result["rear_wheel_load"]))
        if near_lift_off(loads[0], static[0]) or near_lift_off(loads[1], static[1]):
            findings += lift_off_findings(dict(zip(AXLES, loads)), dict(zip(AXLES, static)))
    return findings


def rigid_tyres(model: str) -> list[Finding]:
    """A ``rigid_tyres`` finding for a dynamics answer of the 2-DOF body."""
    if model != "2-dof":
        return []
    return [Finding("rigid_tyres", "suspension",
                    "no unsprung masses were given, so this is the 2-DOF body on rigid "
                    "tyres: give unsprung_mass and tyre_stiffness on both axles for the "
                    "4-DOF half car")]
