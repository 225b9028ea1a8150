"""The steady state of a nonlinear car: piecewise-linear springs, stops and geometry.

Unknowns are the suspension deflections ``d1``, ``d2`` (compression positive). Each
axle balances ``S_i(d) - Fx_i D_i(d_i) = dW_i`` (docs/NONLINEAR.md), with
``S1 = spring1(d1) + Kc d2``, ``S2 = spring2(d2) + Kc d1``, ``D_i`` the derivative
dX/dZ at the deflection, ``dW1 = -T``, ``dW2 = +T`` and ``T = Fx h/L`` (on a grade or
with aero, the load changes of :func:`service.model.pitchplane.load_changes`).

Springs, stops and derivative tables are piecewise linear, so each axle's own
residual ``r_i(d) = spring_i(d) - Fx_i D_i(d) - dW_i`` is piecewise linear with kinks
at known breakpoints. A conventional axle is solved exactly: ``r_i`` is evaluated at
all breakpoints at once (one array axis per breakpoint, the sweep's points along the
others), the segment where it changes sign is picked and the root interpolated. A
coupled pair is solved by a semismooth Newton iteration, with a backtracking
safeguard, started from the linear solution at the static rates.

One point given in Python floats (a single request) takes a scalar path: the same
residuals, rates, segments and Newton steps, computed point by point in plain floats
instead of on arrays, since numpy's overhead dominates on a handful of numbers; an
uncoupled axle whose net rate is positive by its parameters alone (:func:`_rising`)
skips the check of its rates there, which could refuse nothing.

The equilibrium is unique when every segment of each ``r_i`` has a positive slope
(the axle's net rate ``dS/dd - Fx_i dD/dd``) and, coupled, when the smallest net
rates ``m1``, ``m2`` satisfy ``m1 m2 > Kc^2`` (the Jacobian is then positive definite
everywhere); otherwise :class:`ModelInputError`, never one root of several.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any, Protocol, TypeAlias

from service.lazy import numpy as np

from .errors import ModelInputError, first_false_index, first_true_index
from .geometry import Constant
from .pitchplane import load_changes_of
from .springs import Linear, WithStops
from .symmetric_split import Remembered, is_point

if TYPE_CHECKING:
    from .geometry import Geometry
    from .params import Body, Load, Vehicle
    from .springs import Spring
    from .values import FloatArray, Value

    #: One axle's equilibrium: its name, the axle, its tyre force Fx_i and dW_i.
    AxleCase: TypeAlias = tuple[str, "Sprung", Value, Value]
    #: An axle's breakpoints and its residuals there, on axis 0.
    Table: TypeAlias = tuple[FloatArray, FloatArray]
    #: An axle's breakpoints and its residuals there, for one point.
    PointTable: TypeAlias = tuple[list[float], list[float]]

__all__ = ["TOLERANCE", "Sprung", "axle_residual", "solve", "solve_axles"]

#: Relative tolerance of each axle's equilibrium [-].
TOLERANCE = 1e-9
#: Newton iterations before the coupled solver gives up.
MAX_ITERATIONS = 100
#: Breakpoints of an axle's table up to which one point's residuals are evaluated
#: point by point in floats (numpy's per-call overhead dominates on a few numbers).
_SHORT_TABLE = 12
#: Infinity, for the comparisons of :func:`_rising`.
_INF = math.inf


class Sprung(Protocol):
    """What an axle's equilibrium reads of it: its spring and its geometry (an
    :class:`Axle` has both)."""

    @property
    def spring(self) -> Spring: ...

    @property
    def geometry(self) -> Geometry: ...


def axle_residual(axle: Sprung, force: Value, load_change: Value, deflection: Value) -> Value:
    """``spring(d) - Fx_i D(d) - dW_i`` [N] of one axle without the coupling."""
    spring, geometry = _terms(axle, force, deflection)
    residual: Value = spring - geometry - load_change
    return residual


def _terms(axle: Sprung, force: Value, deflection: Value) -> tuple[Value, Value]:
    """The spring's force ``spring(d)`` and the geometry's ``Fx_i D(d)`` [N] of one
    axle, of which its residual and its tolerance's scale are made."""
    return axle.spring.force(deflection), force * axle.geometry.derivative(deflection)


def _net_rate(axle: Sprung, force: Value, deflection: Value) -> Value:
    """``dS/dd - Fx_i dD/dd`` [N/m] of one axle without the coupling (right-hand)."""
    rate: Value = axle.spring.rate(deflection) - force * axle.geometry.slope(deflection)
    return rate


def _segments(axle: Sprung, force: Value, load_change: Value) -> Table:
    """Breakpoints (axis 0, sorted, extended by 1 m at each end) and the residual there.

    When the breakpoints are the same for every point (no swept clearance), they are
    one column, of shape ``(k, 1, ...)``, that broadcasts against the points: the
    spring and geometry are then evaluated on ``k`` deflections, not on ``k`` per point
    (the same numbers, elementwise)."""
    breakpoints = [0.0, *axle.spring.breakpoints, *axle.geometry.breakpoints]
    shape = np.shape(axle_residual(axle, force, load_change, 0.0))
    if all(np.ndim(p) == 0 for p in breakpoints):      # one table for every point: one array
        table = np.sort(np.asarray(breakpoints, dtype=float))
        points = table.reshape(-1, *(1,) * len(shape))
    else:                                               # a swept stop clearance among them
        shape = np.broadcast_shapes(shape, *(np.shape(p) for p in breakpoints))
        points = np.sort(np.stack([np.broadcast_to(np.asarray(p, dtype=float), shape)
                                   for p in breakpoints]), axis=0)
    points = np.concatenate([points[:1] - 1.0, points, points[-1:] + 1.0])
    residuals = np.asarray(axle_residual(axle, force, load_change, points))
    return points, np.broadcast_to(residuals, (points.shape[0], *shape))


def _min_rate(axle: Sprung, force: Value, table: Table, name: str) -> FloatArray:
    """Smallest net rate of the segments [N/m] (each from the rates at its midpoint, so
    that a short segment is not lost to rounding), one per point; ModelInputError
    where one is not positive."""
    points, residuals = table
    width = np.diff(points, axis=0)
    middle = points[:-1] + width / 2.0
    slope = np.where(width > 0, _net_rate(axle, force, middle), np.inf)
    smallest: FloatArray = np.broadcast_to(np.min(slope, axis=0), residuals.shape[1:])
    index = first_false_index(smallest > 0)
    if index is not None:
        raise ModelInputError(
            f"the {name} equilibrium is not unique: its net rate dS/dd - Fx*dD/dd is not "
            "positive everywhere (a falling spring curve or a derivative that rises too "
            "fast with travel)", parameter=name, index=index)
    return smallest


def _root(points: FloatArray, residuals: FloatArray) -> FloatArray:
    """The zero of a piecewise-linear increasing function given at ``points`` [m]
    (axis 0; ``points`` may be one column for every point)."""
    k, shape = residuals.shape[0], residuals.shape[1:]
    negative = (residuals < 0).reshape(k, -1)
    if k < 128:                 # row by row in bytes: cheaper than a sum along axis 0
        count = sum(negative[i].view(np.int8) for i in range(1, k)) + negative[0].view(np.int8)
    else:
        count = np.sum(negative, axis=0)
    upper = np.clip(count, 1, k - 1).astype(np.intp)
    size = upper.size
    flat = np.ascontiguousarray(residuals).reshape(-1)
    at = (upper - 1) * size + np.arange(size)
    lo_r, hi_r = flat[at], flat[at + size]
    if points.size == k:                                # one column for every point
        column = points.reshape(k)
        lo_d, hi_d = column[upper - 1], column[upper]
    else:
        every = np.ascontiguousarray(np.broadcast_to(points, residuals.shape)).reshape(-1)
        lo_d, hi_d = every[at], every[at + size]
    rise = (hi_d - lo_d) / (hi_r - lo_r)
    # interpolate from the nearer end, so that a root at a breakpoint is exact
    root: FloatArray = np.where(-lo_r <= hi_r, lo_d - lo_r * rise, hi_d - hi_r * rise)
    return root.reshape(shape)


def _scale(axle: Sprung, force: Value, load_change: Value, deflection: Value,
           coupling: Value = 0.0) -> Value:
    """Size of the terms of an axle's equilibrium [N], for the relative tolerance."""
    return _residual_and_scale(axle, force, load_change, deflection, coupling)[1]


def _residual_and_scale(axle: Sprung, force: Value, load_change: Value, deflection: Value,
                        coupling: Value = 0.0) -> tuple[Value, Value]:
    """:func:`axle_residual` (without the coupling) and :func:`_scale`, from one
    evaluation of the axle's :func:`_terms`."""
    terms: tuple[Any, Any] = _terms(axle, force, deflection)
    spring, geometry = terms
    scale: Value = abs(spring) + abs(coupling) + abs(geometry) + abs(load_change)
    return spring - geometry - load_change, scale


def _check_residual(residual: Value, scale: Value, name: str) -> None:
    index = first_true_index(~(np.abs(residual) <= TOLERANCE * np.asarray(scale)))
    if index is not None:
        raise ModelInputError(f"the {name} equilibrium could not be solved to a relative "
                              f"{TOLERANCE:g}", parameter=name, index=index)


def solve(vehicle: Vehicle, load: Load) -> tuple[Value, Value]:
    """Deflections ``(d1, d2)`` [m] of the axle equilibria, checked unique and solved
    to a relative :data:`TOLERANCE`."""
    return solve_axles(vehicle.body, vehicle.front, vehicle.rear,
                       vehicle.coupling_stiffness, load)


def solve_axles(body: Body, front: Sprung, rear: Sprung, kc: Value,
                load: Load) -> tuple[Value, Value]:
    """:func:`solve` for a body on two axles given by what the equilibrium reads (a
    symmetric split's, :func:`split_axles`), coupled by ``kc`` [N/m]."""
    front_change, rear_change = load_changes_of(body, load)
    axles = (("front", front, load.front_force, front_change),
             ("rear", rear, load.rear_force, rear_change))
    if is_point(kc):
        points = [_point_segments(axle, force, change) for _, axle, force, change in axles]
        found = [table for table in points if table is not None]
        if len(found) == len(points):
            return _solve_point(axles, found, kc)
    tables = [_segments(axle, force, change) for _, axle, force, change in axles]
    rates = [_min_rate(axle, force, table, name)
             for (name, axle, force, _), table in zip(axles, tables)]
    if np.all(np.asarray(kc) == 0):
        d1, d2 = (_root(points, residuals) for points, residuals in tables)
        for (name, axle, force, change), d in zip(axles, (d1, d2)):
            _check_residual(axle_residual(axle, force, change, d),
                            _scale(axle, force, change, d), name)
        return d1, d2
    index = first_false_index(rates[0] * rates[1] > kc * kc)
    if index is not None:
        raise ModelInputError(
            "the coupled equilibrium is not unique: the Jacobian [[r1', Kc], [Kc, r2']] is "
            "not positive definite on every segment", parameter="coupling_stiffness",
            index=index)
    return _newton(axles, kc)


def _newton(axles: tuple[AxleCase, AxleCase], kc: Value) -> tuple[Value, Value]:
    """Safeguarded semismooth Newton iteration for the coupled pair."""
    (_, front, fx1, w1), (_, rear, fx2, w2) = axles

    def residual(d1: Value, d2: Value) -> tuple[Value, Value]:
        return (axle_residual(front, fx1, w1, d1) + kc * d2,
                axle_residual(rear, fx2, w2, d2) + kc * d1)

    # start: the linear solution at the rates about the static position
    k1 = _net_rate(front, fx1, 0.0)
    k2 = _net_rate(rear, fx2, 0.0)
    r1, r2 = residual(0.0 * k1, 0.0 * k2)
    det = k1 * k2 - kc * kc
    d1 = -(k2 * r1 - kc * r2) / det
    d2 = -(k1 * r2 - kc * r1) / det
    for _ in range(MAX_ITERATIONS):
        r1, r2 = residual(d1, d2)
        done = ((np.abs(r1) <= TOLERANCE * np.asarray(_scale(front, fx1, w1, d1, kc * d2)))
                & (np.abs(r2) <= TOLERANCE * np.asarray(_scale(rear, fx2, w2, d2, kc * d1))))
        if np.all(done):
            return d1 + 0.0 * d2, d2 + 0.0 * d1
        j1 = _net_rate(front, fx1, d1)
        j2 = _net_rate(rear, fx2, d2)
        det = j1 * j2 - kc * kc
        s1 = -(j2 * r1 - kc * r2) / det
        s2 = -(j1 * r2 - kc * r1) / det
        merit = r1 * r1 + r2 * r2
        step = 1.0 + 0.0 * merit
        for _ in range(30):          # backtrack where the full step does not reduce |r|
            t1, t2 = residual(d1 + step * s1, d2 + step * s2)
            worse = (t1 * t1 + t2 * t2 > merit) & ~done
            if not np.any(worse):
                break
            step = np.where(worse, step / 2.0, step)
        d1 = np.where(done, d1, d1 + step * s1)
        d2 = np.where(done, d2, d2 + step * s2)
    raise ModelInputError("the coupled equilibrium did not converge",
                          parameter="coupling_stiffness",
                          index=first_false_index(done))


# --- one point in plain floats: the steps of the array path above, point by point ---


def _point_segments(axle: Sprung, force: Value, load_change: Value) -> PointTable | None:
    """Sorted breakpoints [m], extended by 1 m at each end, and the residual [N] there,
    as :func:`_segments` for one point; None when a parameter is an array (a sweep).

    A short table (springs, stops and derivatives given by a few numbers) is evaluated
    point by point in floats; a long one (a tabulated curve) in one call on all its
    points, linear in the curve's length where one call per point would be quadratic.
    The residuals are the same numbers either way (the same arithmetic, elementwise)."""
    points = [0.0, *axle.spring.breakpoints, *axle.geometry.breakpoints]
    for p in points:
        if type(p) is not float and not is_point(p):   # a swept clearance: an array
            return None
    at_zero = axle_residual(axle, force, load_change, 0.0)
    if not is_point(at_zero):
        return None                                # a swept force, stiffness or derivative
    at = sorted([float(p) for p in points])
    at = [at[0] - 1.0, *at, at[-1] + 1.0]
    if len(at) <= _SHORT_TABLE:                    # the residual at +0.0 is the one above
        return at, [float(at_zero) if d == 0.0 and math.copysign(1.0, d) > 0.0
                    else float(axle_residual(axle, force, load_change, d)) for d in at]
    residuals = np.asarray(axle_residual(axle, force, load_change, np.asarray(at)),
                           dtype=float)
    return at, residuals.tolist()


def _point_min_rate(axle: Sprung, force: Value, points: list[float], name: str) -> float:
    """Smallest net rate of the segments [N/m], as :func:`_min_rate` for one point (a
    short table point by point, a long one in one call on all the midpoints)."""
    middle = [lo + (hi - lo) / 2.0 for lo, hi in zip(points, points[1:]) if hi - lo > 0]
    if len(middle) <= _SHORT_TABLE:
        slopes = [float(_net_rate(axle, force, m)) for m in middle]
    else:
        slopes = (np.asarray(_net_rate(axle, force, np.asarray(middle)), dtype=float)
                  + np.zeros(len(middle))).tolist()
    smallest = math.inf
    for slope in slopes:            # the first smallest, as min(); a loop costs less
        if not slope > 0:           # as np.min: a NaN is not positive
            raise ModelInputError(
                f"the {name} equilibrium is not unique: its net rate dS/dd - Fx*dD/dd is "
                "not positive everywhere (a falling spring curve or a derivative that "
                "rises too fast with travel)", parameter=name, index=0)
        if slope < smallest:
            smallest = slope
    return smallest


def _point_root(points: list[float], residuals: list[float]) -> float:
    """The zero of a piecewise-linear increasing function given at ``points`` [m], as
    :func:`_root` for one point."""
    upper = 0
    for r in residuals:             # the negative ones: min(max(count, 1), k - 1) below
        if r < 0:
            upper += 1
    if upper < 1:
        upper = 1
    elif upper > len(points) - 1:
        upper = len(points) - 1
    lo_d, hi_d = points[upper - 1], points[upper]
    lo_r, hi_r = residuals[upper - 1], residuals[upper]
    rise = (hi_d - lo_d) / (hi_r - lo_r)
    return lo_d - lo_r * rise if -lo_r <= hi_r else hi_d - hi_r * rise


def _rising(axle: Sprung, force: Value, points: list[float]) -> bool:
    """Whether the net rate of ``axle`` is positive on every segment of ``points`` by
    its parameters alone, for one point: a constant geometry (its slope 0), a linear
    spring of a finite positive stiffness with no stops or stops of finite positive
    stiffness (its rate at least the spring's), a finite force ``Fx_i`` and finite
    breakpoints. :func:`_point_min_rate` would then compute, at each segment's
    midpoint, ``rate - Fx_i * 0 >= K > 0``: its check could refuse nothing.
    (The tests are written out, not called: this runs on every solve of a single
    request.)"""
    if type(axle.geometry) is not Constant or type(force) is not float \
            or not -_INF < force < _INF:
        return False
    spring: Any = axle.spring
    if type(spring) is Remembered:
        spring = spring.spring
    if type(spring) is WithStops:
        for stop in (spring.bump, spring.rebound):
            if stop is not None and not (type(stop.stiffness) is float
                                         and 0.0 < stop.stiffness < _INF):
                return False
        spring = spring.spring
    if type(spring) is not Linear or type(spring.stiffness) is not float \
            or not 0.0 < spring.stiffness < _INF:
        return False
    # finite breakpoints: a NaN or an infinity makes the sum one (as may an overflow,
    # which only keeps the check)
    return math.isfinite(sum(points))


def _solve_point(axles: tuple[AxleCase, AxleCase], tables: list[PointTable],
                 kc: Value) -> tuple[float, float]:
    """:func:`solve` for one point, given the tables of :func:`_point_segments`: the
    same steps on plain floats, except that uncoupled axles whose net rate is positive
    by their parameters (:func:`_rising`) skip the check of the rates, which could
    refuse nothing."""
    kc = float(kc)
    if kc == 0:
        for (name, axle, force, _), (points, _) in zip(axles, tables):
            if not _rising(axle, force, points):
                _point_min_rate(axle, force, points, name)
        d1, d2 = (_point_root(points, residuals) for points, residuals in tables)
        for (name, axle, force, change), d in zip(axles, (d1, d2)):
            residual, scale = _residual_and_scale(axle, force, change, d)
            if not abs(float(residual)) <= TOLERANCE * float(scale):
                raise ModelInputError(f"the {name} equilibrium could not be solved to a "
                                      f"relative {TOLERANCE:g}", parameter=name, index=0)
        return d1, d2
    rates = [_point_min_rate(axle, force, points, name)
             for (name, axle, force, _), (points, _) in zip(axles, tables)]
    if not rates[0] * rates[1] > kc * kc:
        raise ModelInputError(
            "the coupled equilibrium is not unique: the Jacobian [[r1', Kc], [Kc, r2']] is "
            "not positive definite on every segment", parameter="coupling_stiffness",
            index=0)
    return _point_newton(axles, kc)


def _point_newton(axles: tuple[AxleCase, AxleCase], kc: float) -> tuple[float, float]:
    """:func:`_newton` for one point: the same iteration on plain floats."""
    (_, front, fx1, w1), (_, rear, fx2, w2) = axles

    def residual(d1: float, d2: float) -> tuple[float, float]:
        return (float(axle_residual(front, fx1, w1, d1)) + kc * d2,
                float(axle_residual(rear, fx2, w2, d2)) + kc * d1)

    k1 = float(_net_rate(front, fx1, 0.0))
    k2 = float(_net_rate(rear, fx2, 0.0))
    r1, r2 = residual(0.0, 0.0)
    det = k1 * k2 - kc * kc
    d1 = -(k2 * r1 - kc * r2) / det
    d2 = -(k1 * r2 - kc * r1) / det
    for _ in range(MAX_ITERATIONS):
        # the residuals and their scales from the same terms (each evaluated once)
        own1, scale1 = _residual_and_scale(front, fx1, w1, d1, kc * d2)
        own2, scale2 = _residual_and_scale(rear, fx2, w2, d2, kc * d1)
        r1, r2 = float(own1) + kc * d2, float(own2) + kc * d1
        if abs(r1) <= TOLERANCE * float(scale1) and abs(r2) <= TOLERANCE * float(scale2):
            return d1, d2
        j1 = float(_net_rate(front, fx1, d1))
        j2 = float(_net_rate(rear, fx2, d2))
        det = j1 * j2 - kc * kc
        s1 = -(j2 * r1 - kc * r2) / det
        s2 = -(j1 * r2 - kc * r1) / det
        merit = r1 * r1 + r2 * r2
        step = 1.0
        for _ in range(30):          # backtrack where the full step does not reduce |r|
            t1, t2 = residual(d1 + step * s1, d2 + step * s2)
            if not t1 * t1 + t2 * t2 > merit:
                break
            step = step / 2.0
        d1, d2 = d1 + step * s1, d2 + step * s2
    raise ModelInputError("the coupled equilibrium did not converge",
                          parameter="coupling_stiffness", index=0)
