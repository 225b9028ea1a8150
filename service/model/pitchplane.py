"""The rest of the pitch plane: road grade, aerodynamic drag and lift, traction limits.

A car on a road of grade ``alpha`` (``grade_percent = 100 tan(alpha)``, uphill
positive) accelerating along it at ``ax``, with the aerodynamic drag
``D = rho CdA v^2/2`` acting rearward at the height ``hd`` above the ground and the
lift ``L_i = rho ClA_i v^2/2`` (up positive) on the body at each axle
(docs/PITCH_PLANE.md). With ``X = M ax + W sin(alpha)``, what the c.g. asks of the
tyres, the total tyre force is ``Fx = X + D``, and moments about the contact points
give the tyre load changes from the level static loads ``W b/L``, ``W a/L``:

- ``dW1 = W b (cos(alpha) - 1)/L - (X h + D hd)/L - L_1``,
- ``dW2 = W a (cos(alpha) - 1)/L + (X h + D hd)/L - L_2``.

With no grade and no aero these are the load transfer ``-T``, ``+T``, ``T = Fx h/L``.
The suspension equilibrium takes them unchanged (``S_i = Fx_i D_i + dW_i``): lift acts
on the body, so it changes the suspension force and the tyre load alike.

Every function is plain arithmetic on floats or numpy arrays alike.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from service.lazy import numpy as np

from .errors import ModelInputError, first_true_index
from .params import Load

if TYPE_CHECKING:
    from .params import Body, Vehicle
    from .results import SteadyState
    from .values import Value

__all__ = ["AIR_DENSITY", "DRIVES", "LIMITED_BY", "RoadLoad", "grade_angle", "aero_forces",
           "load_changes", "road_load", "load_changes_of", "traction_limit", "traction",
           "graded_braking"]

#: Density of dry air at 20 degC and 101.325 kPa [kg/m^3] (ISO 2533 gives 1.225 at 15 degC).
AIR_DENSITY = 1.204
#: The driven axles of a traction request, and the front share of the drive force each
#: fixes (``None``: the request's own distribution).
DRIVES = {"front": 1.0, "rear": 0.0, "all": None}
#: Codes of the axle that limits the traction, in the order of the model's code 0, 1, 2.
LIMITED_BY = ("front", "rear", "both")
#: Relative tolerance within which the two axles' limits count as equal [-].
EQUAL_TOLERANCE = 1e-9


def grade_angle(grade_percent: Value) -> Value:
    """The road's angle ``alpha = atan(grade_percent/100)`` [rad], uphill positive."""
    return np.arctan(np.asarray(grade_percent, dtype=float) / 100.0) if isinstance(
        grade_percent, np.ndarray) else math.atan(grade_percent / 100.0)


def aero_forces(speed: Value, air_density: Value, drag_area: Value,
                front_lift_area: Value = 0.0,
                rear_lift_area: Value = 0.0) -> tuple[Value, Value, Value]:
    """Aerodynamic drag and lift ``(D, L_1, L_2)`` [N] at a speed.

    Parameters
    ----------
    speed : float or array
        Air speed v, the car's speed in still air [m/s].
    air_density : float or array
        Air density rho [kg/m^3].
    drag_area : float or array
        Drag area CdA [m^2].
    front_lift_area, rear_lift_area : float or array
        Lift areas ClA_1, ClA_2 at the front and rear axle, up positive (negative:
        downforce) [m^2].

    Returns
    -------
    tuple
        ``D = rho CdA v^2/2`` (rearward), ``L_i = rho ClA_i v^2/2`` (up positive) [N].
    """
    pressure = 0.5 * air_density * speed * speed
    return pressure * drag_area, pressure * front_lift_area, pressure * rear_lift_area


def load_changes(*, a: Value, b: Value, cg_height: Value, along_force: Value,
                 weight: Value = 0.0, grade: Value = 0.0, drag_force: Value = 0.0,
                 drag_height: Value = 0.0, front_lift: Value = 0.0,
                 rear_lift: Value = 0.0) -> tuple[Value, Value]:
    """Tyre load changes ``(dW1, dW2)`` [N] from the level static loads, more load positive.

    Parameters
    ----------
    a, b : float or array
        Distances from the c.g. to the front and rear axles [m].
    cg_height : float or array
        Height h of the c.g. [m].
    along_force : float or array
        ``X = M ax + W sin(alpha)``, the force the c.g. asks of the tyres along the road,
        positive forward [N].
    weight : float or array
        W [N] (only its cosine share matters here: 0 without a grade).
    grade : float or array
        Road angle alpha, uphill positive [rad].
    drag_force, drag_height : float or array
        Drag D [N] and its height hd above the ground [m].
    front_lift, rear_lift : float or array
        Lift L_1, L_2 at each axle, up positive [N].

    Returns
    -------
    tuple
        ``dW1 = W b (cos(alpha) - 1)/L - (X h + D hd)/L - L_1`` and
        ``dW2 = W a (cos(alpha) - 1)/L + (X h + D hd)/L - L_2``.
    """
    wheelbase = a + b
    cosine = np.cos(grade) if isinstance(grade, np.ndarray) else math.cos(grade)
    moment = (along_force * cg_height + drag_force * drag_height) / wheelbase
    relief = weight * (cosine - 1.0) / wheelbase
    return b * relief - moment - front_lift, a * relief + moment - rear_lift


@dataclass(frozen=True)
class RoadLoad(Load):
    """The tyre forces of :class:`Load` on a graded road, with aerodynamic loads and
    optionally a traction question. Built by :func:`service.evaluate.adapters.load_params`
    when a request gives ``road``, ``aero`` or ``traction``.

    Parameters
    ----------
    front_force, rear_force : float or array
        Tyre forces Fx1, Fx2 [N]; ``Fx = X + D``.
    front_load_change, rear_load_change : float or array
        dW1, dW2 of :func:`load_changes` [N].
    grade : float or array
        alpha [rad].
    along_force : float or array
        X [N].
    drag_force, drag_height, front_aero_load, rear_aero_load : float or array
        D [N], hd [m], L_1 and L_2 [N].
    adhesion : float or array, optional
        Tyre-road adhesion mu of a traction question [-]; None: none asked.
    drive_share : float or array, optional
        Front share phi of the drive force with traction [-] (1 front drive, 0 rear).
    """

    front_load_change: Value = 0.0
    rear_load_change: Value = 0.0
    grade: Value = 0.0
    along_force: Value = 0.0
    drag_force: Value = 0.0
    drag_height: Value = 0.0
    front_aero_load: Value = 0.0
    rear_aero_load: Value = 0.0
    adhesion: Value | None = None
    drive_share: Value | None = None


def road_load(*, a: Value, b: Value, cg_height: Value, weight: Value | None = None,
              grade: Value = 0.0, drag_force: Value = 0.0, drag_height: Value = 0.0,
              front_lift: Value = 0.0, rear_lift: Value = 0.0,
              acceleration_g: Value | None = None, force: Value | None = None,
              front_share: Value | None = None, front_force: Value | None = None,
              rear_force: Value | None = None, adhesion: Value | None = None,
              drive_share: Value | None = None) -> RoadLoad:
    """The tyre forces and load changes of a car on a grade, with aero loads.

    Give the acceleration along the road ``acceleration_g`` [g] (then
    ``X = W (acceleration_g + sin(alpha))`` and the tyre force ``Fx = X + D``) or the
    tyre force ``force`` [N], each with the ``front_share`` Fx1/Fx [-]; or the axles'
    tyre forces ``front_force``, ``rear_force`` [N]. Then ``X = Fx - D``, and the load
    changes are those of :func:`load_changes`. ``weight`` W [N] is needed with an
    acceleration or a grade. ``adhesion`` mu [-] and ``drive_share`` (the front share of
    the drive, None: Fx1/Fx) ask the traction question of :func:`traction`.

    Raises
    ------
    ModelInputError
        An all-wheel drive with no force (its share Fx1/Fx undefined),
        ``parameter="load"``.
    """
    if front_force is None:
        if force is None:
            assert weight is not None and acceleration_g is not None, "no force, no weight"
            sine = np.sin(grade) if isinstance(grade, np.ndarray) else math.sin(grade)
            force = weight * (acceleration_g + sine) + drag_force
        assert front_share is not None, "a force needs its front share"
        front_force = force * front_share
        rear_force = force - front_force
    else:
        assert rear_force is not None, "a front force needs its rear force"
        force = front_force + rear_force
    along = force - drag_force
    front_change, rear_change = load_changes(
        a=a, b=b, cg_height=cg_height, along_force=along,
        weight=0.0 if weight is None else weight, grade=grade, drag_force=drag_force,
        drag_height=drag_height, front_lift=front_lift, rear_lift=rear_lift)
    if adhesion is not None and drive_share is None:
        index = first_true_index(np.asarray(force) == 0)
        if index is not None:
            raise ModelInputError("an all-wheel drive's front share Fx1/Fx is undefined with "
                                  "no force: give a force, or a front_fraction",
                                  parameter="load", index=index)
        drive_share = front_force / force
    return RoadLoad(front_force, rear_force, front_load_change=front_change,
                    rear_load_change=rear_change, grade=grade, along_force=along,
                    drag_force=drag_force, drag_height=drag_height, front_aero_load=front_lift,
                    rear_aero_load=rear_lift, adhesion=adhesion, drive_share=drive_share)


def load_changes_of(body: Body, load: Load) -> tuple[Value, Value]:
    """``(dW1, dW2)`` [N] of a load on a body: those of a :class:`RoadLoad`, else the
    level, still-air load transfer ``(-T, +T)``, ``T = Fx h/L``."""
    if isinstance(load, RoadLoad):
        return load.front_load_change, load.rear_load_change
    transfer = load.force * body.cg_height / body.wheelbase
    return -transfer, transfer


def traction_limit(*, a: Value, b: Value, cg_height: Value, weight: Value, adhesion: Value,
                   front_share: Value, grade: Value = 0.0, drag_force: Value = 0.0,
                   drag_height: Value = 0.0, front_lift: Value = 0.0,
                   rear_lift: Value = 0.0) -> tuple[Value, Value]:
    """The largest acceleration the tyres can transmit, and the axle that limits it.

    Each axle must carry its share of the tyre force within its adhesion,
    ``phi Fx <= mu N1`` and ``(1 - phi) Fx <= mu N2`` with ``Fx = X + D`` and the
    normal loads ``N_i`` of :func:`load_changes`, linear in X:

    - front: ``X <= (mu (W b cos(alpha) - D hd)/L - mu L_1 - phi D) / (phi + mu h/L)``;
    - rear: ``X <= (mu (W a cos(alpha) + D hd)/L - mu L_2 - (1 - phi) D) /
      ((1 - phi) - mu h/L)``, no limit where the denominator is not positive (the
      rear load then grows faster than the force it must carry).

    Rear drive (phi = 0) gives MODEL_NOTES.md section 6's
    ``X_max = (mu (W a cos(alpha) + D hd)/L - mu L_2 - D)/(1 - mu h/L)``, its front
    condition being the front wheels' lift-off ``N1 = 0``; front drive (phi = 1)
    ``(mu (W b cos(alpha) - D hd)/L - mu L_1 - D)/(1 + mu h/L)``. Level, no aero:
    ``mu a/(L - mu h)`` (rear) and ``mu b/(L + mu h)`` (front) [g].

    Parameters
    ----------
    a, b, cg_height, weight : float or array
        [m], [m], [m], W [N].
    adhesion : float or array
        mu [-].
    front_share : float or array
        phi = Fx1/Fx of the drive force [-].
    grade, drag_force, drag_height, front_lift, rear_lift : float or array
        As for :func:`load_changes`.

    Returns
    -------
    tuple
        ``(max_acceleration_g, limited_by)``: ``(X_max - W sin(alpha))/W`` [g] and the
        code of the limiting axle (index into :data:`LIMITED_BY`).
    """
    mu, phi, h = adhesion, front_share, cg_height
    wheelbase = a + b
    cosine, sine = ((np.cos(grade), np.sin(grade)) if isinstance(grade, np.ndarray)
                    else (math.cos(grade), math.sin(grade)))
    drag_moment = drag_force * drag_height
    front = ((mu * (weight * b * cosine - drag_moment) / wheelbase - mu * front_lift
              - phi * drag_force) / (phi + mu * h / wheelbase))
    rear_span = (1.0 - phi) - mu * h / wheelbase
    rear_need = (mu * (weight * a * cosine + drag_moment) / wheelbase - mu * rear_lift
                 - (1.0 - phi) * drag_force)
    with np.errstate(divide="ignore", invalid="ignore"):
        rear = np.where(rear_span > 0, rear_need / np.where(rear_span > 0, rear_span, 1.0),
                        np.inf)
    front, rear = np.broadcast_arrays(np.asarray(front, dtype=float), rear)
    limit = np.minimum(front, rear)
    scale = np.maximum(np.abs(front), np.abs(np.where(np.isfinite(rear), rear, front)))
    both = np.abs(front - rear) <= EQUAL_TOLERANCE * scale
    code = np.where(both, 2.0, np.where(front < rear, 0.0, 1.0))
    acceleration = (limit - weight * sine) / weight
    if acceleration.ndim == 0:
        return float(acceleration), float(code)
    return acceleration, code


def traction(vehicle: Vehicle, load: RoadLoad, front_wheel_load: Value,
             rear_wheel_load: Value) -> SteadyState:
    """The traction answer of a steady state on adhesion ``load.adhesion``.

    Returns
    -------
    dict
        ``traction_max_acceleration_g`` [g] and ``traction_limited_by`` (code) of
        :func:`traction_limit`; ``front_utilisation``, ``rear_utilisation``
        ``f_i = Fx_i/N_i`` at the requested force [-] (NaN where ``N_i = 0``);
        ``traction_wheelspin`` 1.0 where a driven axle needs more than mu, else 0.0.

    Raises
    ------
    ModelInputError
        Where an axle's tyre force is negative: traction is for driving only (braking:
        the brake balance), ``parameter="traction"``.
    """
    index = first_true_index((np.asarray(load.front_force) < 0)
                             | (np.asarray(load.rear_force) < 0))
    if index is not None:
        raise ModelInputError(
            "traction is for driving: an axle's tyre force is negative (braking); "
            "ask /v1/braking for the brake balance", parameter="traction", index=index)
    body = vehicle.body
    assert body.weight is not None and load.adhesion is not None \
        and load.drive_share is not None, "traction needs a weight, an adhesion and a share"
    limit, code = traction_limit(
        a=body.a, b=body.b, cg_height=body.cg_height, weight=body.weight,
        adhesion=load.adhesion, front_share=load.drive_share, grade=load.grade,
        drag_force=load.drag_force, drag_height=load.drag_height,
        front_lift=load.front_aero_load, rear_lift=load.rear_aero_load)
    with np.errstate(divide="ignore", invalid="ignore"):
        f1 = np.where(front_wheel_load > 0, load.front_force
                      / np.where(front_wheel_load > 0, front_wheel_load, 1.0), np.nan)
        f2 = np.where(rear_wheel_load > 0, load.rear_force
                      / np.where(rear_wheel_load > 0, rear_wheel_load, 1.0), np.nan)
    threshold = load.adhesion * (1.0 + EQUAL_TOLERANCE)
    spin = np.where((f1 > threshold) | (f2 > threshold), 1.0, 0.0)
    if np.ndim(f1) == 0 and np.ndim(limit) == 0:           # one point: plain floats
        return {"traction_max_acceleration_g": float(limit),
                "traction_limited_by": float(code), "front_utilisation": float(f1),
                "rear_utilisation": float(f2), "traction_wheelspin": float(spin)}
    return {"traction_max_acceleration_g": limit, "traction_limited_by": code,
            "front_utilisation": f1, "rear_utilisation": f2, "traction_wheelspin": spin}


def graded_braking(*, a: float, b: float, cg_height: float, front_fraction: float,
                   decelerations: Value, adhesion: Value, grade: float,
                   weight: float | None = None) -> dict[str, Any]:
    """The brake balance of MODEL_NOTES.md section 5 on a road of grade ``alpha``.

    Braking at the rate z (deceleration along the road over g), the brake force is
    ``B = W (z - sin(alpha))`` (more downhill) and the axle loads
    ``N1 = (W b cos(alpha) + B h)/L``, ``N2 = (W a cos(alpha) - B h)/L``. Per unit
    weight, with ``c = cos(alpha)``, ``s = sin(alpha)``:

    - ``f1 = phi (z - s) L/(b c + (z - s) h)``, ``f2 = (1 - phi)(z - s) L/(a c - (z - s) h)``;
    - ideal front share ``N1/(N1 + N2) = (b c + (z - s) h)/(L c)``;
    - both lock together at ``z* = c (phi L - b)/h + s``;
    - the largest rate on adhesion mu: ``min(mu b c/(phi L - mu h), mu a c/((1 - phi) L
      + mu h)) + s`` (the first term only where ``phi L > mu h``);
    - efficiency ``(z - s)/(c max(f1, f2))``, the brake force over the adhesion the
      most demanding axle would give the whole normal load (1 at the ideal share).

    With ``alpha = 0`` each is the level formula. Uphill, the rates ``z <= s`` are
    those the grade alone provides (``B <= 0``: no brake force is needed, and the brakes
    cannot give less): their axle loads, utilisations, ideal shares and efficiencies
    are NaN, and ``braked`` is False there.

    Parameters
    ----------
    a, b, cg_height : float
        [m].
    front_fraction : float
        phi = Fx1/Fx of the brake force [-].
    decelerations : array
        Braking rates z [g]; each below ``a c/h + s`` (the rear axle keeps some load);
        those at or below ``sin(alpha)`` need no brake force (NaN in the answer).
    adhesion : array
        mu [-].
    grade : float
        alpha [rad].
    weight : float, optional
        W [N], for the axle loads.

    Returns
    -------
    dict
        As :func:`service.model.braking.brake_balance`, without ``regulation``, and
        ``braked``: whether each rate needs a brake force (``z > sin(alpha)``).
    """
    z = np.asarray(decelerations, dtype=float)
    mu = np.asarray(adhesion, dtype=float)
    wheelbase, h, phi = a + b, cg_height, front_fraction
    c, s = math.cos(grade), math.sin(grade)
    braked = z - s > 0
    brake = np.where(braked, z - s, np.nan)       # B/W; undefined where no brake acts
    top = a * c / h + s
    index = first_true_index(~(z < top))
    if index is not None:
        raise ModelInputError(
            f"at z = {float(z[index]):g} g the rear axle would carry no load on this grade "
            f"(z >= a cos(alpha)/h + sin(alpha) = {top:g}); brake at lower rates",
            parameter="decelerations", index=index)
    front_load, rear_load = b * c + brake * h, a * c - brake * h      # N_i L/W
    f1 = phi * brake * wheelbase / front_load
    f2 = (1.0 - phi) * brake * wheelbase / rear_load
    span = phi * wheelbase - mu * h
    with np.errstate(divide="ignore", invalid="ignore"):
        front_limit = np.where(span > 0, mu * b * c / np.where(span > 0, span, 1.0) + s,
                               np.inf)
    rear_limit = mu * a * c / ((1.0 - phi) * wheelbase + mu * h) + s
    limit = np.minimum(front_limit, rear_limit)
    index = first_true_index(~(limit < top))
    if index is not None:
        raise ModelInputError(
            f"at adhesion {float(mu[index]):g} the rear axle would lift off before any "
            "axle locks", parameter="adhesion", index=index)
    critical = c * (phi * wheelbase - b) / h + s
    return {
        "critical_deceleration": (critical if phi * wheelbase - b > 0 and critical > 0
                                  else None),
        "deceleration": z,
        "axle_load": (None if weight is None else
                      {"front": weight * front_load / wheelbase,
                       "rear": weight * rear_load / wheelbase}),
        "ideal_front_fraction": front_load / (wheelbase * c),
        "adhesion_utilisation": {"front": f1, "rear": f2},
        "efficiency": brake / (c * np.maximum(f1, f2)),
        "max_deceleration": (limit, rear_limit, front_limit),
        "braked": braked,
    }
