"""The answer of the whole car's steady state: its keys, stacked as rows.

:func:`outputs` makes the rows of :class:`service.model.results.SteadyState`'s
whole-car keys from a state of the car (:mod:`service.model.whole_car`, linear or
nonlinear): the corners, the axles (sums of loads and forces, means of deflections),
the lateral load transfer, the roll stiffness and axis, the gradients and the pitch
components of the symmetric split. One row per key, one column per point, so that
one point's answer is one ``tolist`` and a sweep's keys are contiguous rows.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from service.lazy import numpy as np

from .whole_car_matrix import CORNERS, roll_stiffnesses

if TYPE_CHECKING:
    from .values import FloatArray
    from .whole_car import _Car

__all__ = ["CORNER_KEYS", "AXLE_KEYS", "CAR_KEYS", "SPLIT_KEYS", "percent", "keys",
           "split_rows", "outputs",
           "linear_outputs"]


def percent(numerator: FloatArray, denominator: FloatArray) -> FloatArray:
    """``100 numerator/denominator``, NaN where the denominator is 0 (under the
    caller's ``errstate``)."""
    out: FloatArray = np.where(denominator != 0, 100.0 * numerator
                               / np.where(denominator != 0, denominator, 1.0), np.nan)
    return out


#: The corner keys of an answer, in the order of the rows :func:`outputs` stacks.
CORNER_KEYS = tuple(f"{corner}_{what}" for what in (
    "deflection", "tyre_deflection", "stop_force", "load_change", "wheel_load", "lifted")
    for corner in CORNERS)
#: The axle keys, front then rear for each.
AXLE_KEYS = tuple(f"{axle}_{what}" for what in (
    "deflection", "tyre_deflection", "stop_force", "load_change", "wheel_load",
    "vertical_force", "derivative", "anti_percent", "lateral_transfer",
    "lateral_transfer_geometric", "lateral_transfer_elastic", "roll_stiffness")
    for axle in ("front", "rear"))
#: The car's keys.
CAR_KEYS = ("bounce", "pitch", "roll", "lltd_front_percent", "roll_stiffness",
             "roll_stiffness_front_percent", "roll_axis_height",
             "roll_axis_geometric_percent", "roll_gradient", "pitch_gradient",
             "bounce_gradient")
#: The pitch components of the symmetric split.
SPLIT_KEYS = ("theta0", "theta1", "theta2", "front_effectiveness", "rear_effectiveness")
#: The keys without and with the split, by ``split``.
_KEYS = {False: CORNER_KEYS + AXLE_KEYS + CAR_KEYS,
         True: CORNER_KEYS + AXLE_KEYS + CAR_KEYS + SPLIT_KEYS}


def split_rows(pitches: FloatArray, pitch: FloatArray) -> FloatArray:
    """The rows of :data:`SPLIT_KEYS` from the pitch with both geometries off, the
    front's alone on and the rear's alone on (``(m, 3)``) and with both on: the
    symmetric (Shapley) split."""
    th00, th10, th01 = pitches[:, 0], pitches[:, 1], pitches[:, 2]
    theta1 = (th10 - th00 + pitch - th01) / 2.0
    theta2 = (th01 - th00 + pitch - th10) / 2.0
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.stack([th00, theta1, theta2, percent(theta1, th00),
                         percent(theta2, th00)])


def keys(split: bool) -> tuple[str, ...]:
    """The keys of the rows of :func:`service.model.whole_car._chunk`."""
    return _KEYS[split]


def outputs(car: _Car, x: FloatArray, change: FloatArray, geometry: FloatArray,
            lifted: FloatArray, stops: FloatArray, derivatives: FloatArray) -> FloatArray:
    """The rows of :data:`CORNER_KEYS`, :data:`AXLE_KEYS` and :data:`CAR_KEYS` of a
    state ``x = (q, d)`` (``(m, 7)``) with its corners' load changes, geometry forces,
    lift (bool), stop forces (``(m, 4)``) and the axles' derivatives (``(2, m)``)."""
    p = car.p
    q, d = x[:, :3], x[:, 3:]
    loads = car.n0 + change
    tyre = change * car.ct
    corners = np.concatenate([d.T, tyre.T, stops.T, change.T, loads.T, lifted.T])
    fx = p["fx1"] + p["fx2"]
    fy = p["fy1"] + p["fy2"]
    outer = np.where(fy >= 0, 1.0, -1.0)                # the outer wheel: left when Fy >= 0
    k_front, k_rear = roll_stiffnesses(car.k, car.y)
    k_roll = k_front + k_rear
    anti = car.wheelbase / p["h"] * np.stack([p["fx1"], -p["fx2"]]) * derivatives
    pairs = np.stack([change[:, 0] - change[:, 1], change[:, 2] - change[:, 3]])
    total = outer * pairs / 2.0
    geometric = outer * np.stack([p["fy1"] * p["hr_f"] / p["tf"], p["fy2"] * p["hr_r"] / p["tr"]])

    def axles(values: FloatArray) -> FloatArray:              # (m, 4) -> (2, m) sums
        return np.stack([values[:, 0] + values[:, 1], values[:, 2] + values[:, 3]])

    axle = np.concatenate([
        axles(d) / 2.0, axles(tyre) / 2.0, axles(stops), axles(change), axles(loads),
        axles(geometry) + np.stack([p["dw1"], p["dw2"]]), derivatives + 0.0 * total,
        percent(anti, fx), total, geometric, total - geometric,
        np.stack([k_front, k_rear])])
    h_ra = p["h"] - car.h1
    weight = p["w"]
    car_rows = np.stack([
        q[:, 0], q[:, 1], q[:, 2],
        np.where(fy != 0, percent(total[0], total[0] + total[1]), np.nan),
        k_roll, percent(k_front, k_roll), h_ra, 100.0 * h_ra / p["h"],
        weight * car.h1 / (k_roll - p["ws"] * car.h1),
        percent(q[:, 1], fx / weight) / 100.0, percent(q[:, 0], fx / weight) / 100.0])
    return np.concatenate([corners, axle, car_rows])


def linear_outputs(car: _Car, s: FloatArray, chosen: FloatArray, x: FloatArray) -> FloatArray:
    """The rows of :data:`CORNER_KEYS`, :data:`AXLE_KEYS` and :data:`CAR_KEYS` of the
    chosen states ``x`` (``(m, 7)``) of the linear car."""
    d = x[:, 3:]
    lifted = chosen[:, None] == np.arange(1, 5)
    net = (1.0 - s)[:, :, None] * car.k
    change = np.where(lifted, -car.n0, np.einsum("mij,mj->mi", net, d) - s * car.n0)
    geometry = np.where(lifted, 0.0, s * (car.n0 + np.einsum("mij,mj->mi", car.k, d)))
    return outputs(car, x, change, geometry, lifted, 0.0 * d,
                   np.stack([car.p["x1"], car.p["x2"]]))
