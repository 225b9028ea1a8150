"""Design: the free parameters that meet targets on outputs, with the least change.

A design problem has ``n`` free parameters ``x`` within bounds ``[lower, upper]``,
targets on some outputs ``y(x)`` (an equality within a tolerance, or a lower and/or
an upper limit) and an objective: by default the smallest normalised change from
the base, ``sum(u^2)`` with ``u = (x - x_base)/(upper - lower)``, or the minimum,
maximum or smallest magnitude of one output.

The outputs come from a callable ``f(X)`` that maps points ``X`` of shape
``(m, n)`` to outputs of shape ``(m, k)`` in one vectorized call (the steady state
of ``m`` requests at once), so that every probe, finite-difference Jacobian and
start costs one call, never a Python loop per point.

Two paths:

- **Linear.** Where every output the problem uses is affine in ``x`` (the closed
  forms are linear in the suspension derivatives, in ``front_fraction`` and in the
  axle forces), ``f`` is probed once at the base, at a step along each free
  parameter and at irregular combinations of the steps (fixed weights), and the
  affine prediction is checked at the combinations. Equalities with the default
  objective are then a minimum-norm solve ``A u = c`` in the normalised variables
  (``numpy.linalg.lstsq``); where that leaves the bounds, a small quadratic program
  (SLSQP on the linear model); where the equalities conflict with each other or
  with the bounds, the least squared violation within the bounds
  (``scipy.optimize.lsq_linear``). Any other linear problem runs the optimizer of
  the second path on the exact linear model, at no further cost in evaluations.
- **Nonlinear.** ``scipy.optimize.least_squares`` on the targets' violations
  finds a feasible point (from the base, then from the bounds' midpoint and
  corners, in a fixed order, until one is feasible); SLSQP then minimises the
  objective subject to the targets from that point. Infeasible problems answer the
  point of least squared violation found. An optimizer's answer counts clipped to the
  bounds and, where the targets fail there, on the bounds it lies within
  :data:`~service.model.design_search.BOUND_TOLERANCE` of (bounded least squares stops
  short of a bound by its own tolerance, so a target met only on a bound would
  otherwise be missed); where SLSQP's answer fails the targets, feasibility is
  restored from that answer, so that a met point near the optimum competes with
  SLSQP's start.

Every step is deterministic: the same problem gives the same answer, unless the
wall-time cap stops the search (the evaluation cap is deterministic).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from service.lazy import numpy as np

from .design_linear import affine, linear_equalities
from .design_search import Model, objective_scale, objective_value, search

__all__ = ["Target", "Objective", "Solution", "Counted", "Problem", "solve", "violations",
           "met_each", "MET_RTOL"]

#: How far an inequality may be exceeded and still count as met, relative to
#: ``max(1, |limit|)`` [-] (optimizers stop on their own tolerances).
MET_RTOL = 1e-9
#: Finite-difference step in the normalised variables [-].
_STEP = 1e-7


@dataclass(frozen=True)
class Target:
    """A target on output column ``column`` of ``f``.

    Parameters
    ----------
    column : int
        Index of the output in the columns of ``f`` [-].
    equals : float, optional
        The value the output must take [output unit], within ``tolerance``.
    tolerance : float
        Allowed distance from ``equals`` [output unit].
    low, high : float, optional
        Lower and upper limits of the output [output unit].
    """

    column: int
    equals: float | None = None
    tolerance: float = 1e-6
    low: float | None = None
    high: float | None = None


@dataclass(frozen=True)
class Objective:
    """``sense`` ("minimize", "maximize", "minimize_abs") of output ``column``."""

    column: int
    sense: str


@dataclass
class Solution:
    """The answer of :func:`solve`.

    Attributes
    ----------
    x : numpy.ndarray
        The free parameters at the answer [their units].
    outputs : numpy.ndarray
        Every output column of ``f`` at ``x`` [their units].
    violations : numpy.ndarray
        Each target's violation (:func:`violations`) [output unit].
    met : bool
        Whether every target is met (:func:`met_each`) and no cap stopped the search.
    targets_met : numpy.ndarray
        Whether each target is met: :func:`met_each` of ``violations``.
    evaluations : int
        Points evaluated (rows of all calls of ``f``) [-].
    linear : bool
        Whether the problem was found linear and solved as linear algebra.
    stopped_by : str or None
        ``"evaluations"`` or ``"seconds"`` when a cap stopped the search.
    """

    x: np.ndarray
    outputs: np.ndarray
    violations: np.ndarray
    met: bool
    targets_met: np.ndarray
    evaluations: int
    linear: bool
    stopped_by: str | None = None


class _Capped(Exception):
    """A cap stopped the search."""

    def __init__(self, which: str) -> None:
        super().__init__(which)
        self.which = which


def violations(targets: list[Target], outputs: np.ndarray) -> np.ndarray:
    """How far each target is from being met, >= 0 [output unit].

    ``|y - equals| - tolerance`` for an equality, ``low - y`` or ``y - high`` for a
    limit, each where positive; an undefined output (NaN) violates by ``inf``.
    ``outputs`` holds the columns of ``f`` along its last axis.
    """
    y = np.asarray(outputs, dtype=float)
    if y.ndim == 1:                 # one point: the same numbers on floats
        values = y.tolist()
        return np.array([_violation(t, values[t.column]) for t in targets], dtype=float)
    out = np.zeros((*y.shape[:-1], len(targets)))
    for j, t in enumerate(targets):
        value = y[..., t.column]
        v = np.zeros_like(value)
        if t.equals is not None:
            v = np.maximum(v, np.abs(value - t.equals) - t.tolerance)
        if t.low is not None:
            v = np.maximum(v, t.low - value)
        if t.high is not None:
            v = np.maximum(v, value - t.high)
        out[..., j] = np.where(np.isfinite(value), v, np.inf)
    return out


def _violation(t: Target, value: float) -> float:
    """:func:`violations` of one output value on floats: the same operations, and
    numpy's ``maximum`` (:func:`_maximum`)."""
    v = 0.0
    if t.equals is not None:
        v = _maximum(v, abs(value - t.equals) - t.tolerance)
    if t.low is not None:
        v = _maximum(v, t.low - value)
    if t.high is not None:
        v = _maximum(v, value - t.high)
    return v if math.isfinite(value) else math.inf


def _maximum(a: float, b: float) -> float:
    """``numpy.maximum`` of two floats: NaN if either is, ``b`` where they are equal
    (so the sign of a zero is numpy's)."""
    return a if (a > b or a != a) else b


def _clip(x: float, low: float, high: float) -> float:
    """``numpy.clip`` of a float: ``min(max(x, low), high)`` with numpy's ties (a
    bound where ``x`` equals it) and NaN kept."""
    if x != x:
        return x
    m = x if x > low else low
    return m if m < high else high


def _clipped(u: np.ndarray, low: list[float], high: list[float]) -> np.ndarray:
    """``numpy.clip(u, low, high)`` of a short vector, on floats."""
    return np.array([_clip(x, lo, hi) for x, lo, hi in zip(u.tolist(), low, high)])


def met_each(targets: list[Target], v: np.ndarray) -> np.ndarray:
    """Whether each target is met: its violation ``v`` within :data:`MET_RTOL` of
    ``max(1, |limit|)`` (optimizers stop on their own tolerances)."""
    slack = [MET_RTOL * max(1.0, abs(t.low if t.low is not None else 0.0),
                            abs(t.high if t.high is not None else 0.0)) for t in targets]
    return np.asarray(v) <= np.asarray(slack)


class Counted:
    """``f`` in the normalised variables, counted and capped, the last calls cached."""

    def __init__(self, f: Callable[[np.ndarray], np.ndarray], base: np.ndarray,
                 scale: np.ndarray, max_evaluations: int, max_seconds: float) -> None:
        self.f, self.base, self.scale = f, base, scale
        self.max_evaluations, self.deadline = max_evaluations, time.monotonic() + max_seconds
        self.evaluations = 0
        self._cache: dict[bytes, np.ndarray] = {}
        self._jacobian: tuple[bytes, np.ndarray, np.ndarray] | None = None

    def points(self, u: np.ndarray) -> np.ndarray:
        """Outputs at the normalised points ``u`` of shape ``(m, n)``: ``(m, k)``."""
        u = np.asarray(u, dtype=float)
        if u.ndim == 1:
            u = u[None]
        if self.evaluations + len(u) > self.max_evaluations:
            raise _Capped("evaluations")
        if time.monotonic() > self.deadline:
            raise _Capped("seconds")
        self.evaluations += len(u)
        return np.asarray(self.f(self.base + u * self.scale), dtype=float).reshape(len(u), -1)

    def at(self, u: np.ndarray) -> np.ndarray:
        """Outputs at one normalised point (cached: optimizers ask twice; the last two
        points, as an answer and its point on the bounds are asked in turn)."""
        key = np.asarray(u, dtype=float).tobytes()
        if key not in self._cache:
            y = self.points(u)[0]
            self._cache = {**dict(list(self._cache.items())[-1:]), key: y}
        return self._cache[key]

    def jacobian(self, u: np.ndarray, lower: np.ndarray,
                 upper: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Outputs at ``u`` and their forward-difference Jacobian ``(k, n)``, one call
        (cached: SLSQP asks once per constraint)."""
        key = np.asarray(u, dtype=float).tobytes()
        if self._jacobian is None or self._jacobian[0] != key:
            n = len(u)
            step = np.where(u + _STEP <= upper, _STEP, -_STEP)
            y = self.points(np.vstack([u, u + np.diag(step)]))
            self._cache = {key: y[0]}
            self._jacobian = (key, y[0], ((y[1:n + 1] - y[0]) / step[:, None]).T)
        return self._jacobian[1], self._jacobian[2]


@dataclass
class Problem:
    """A problem in the normalised variables: its targets, objective and bounds, and
    the output columns it uses."""

    targets: list[Target]
    objective: Objective | None
    lower: np.ndarray            # normalised bounds
    upper: np.ndarray
    columns: list[int] = field(default_factory=list)
    low: list[float] = field(default_factory=list)     # the bounds as floats
    high: list[float] = field(default_factory=list)

    def __post_init__(self) -> None:
        used = {t.column for t in self.targets}
        if self.objective is not None:
            used.add(self.objective.column)
        self.columns = sorted(used)
        self.low, self.high = self.lower.tolist(), self.upper.tolist()


def solve(f: Callable[[np.ndarray], np.ndarray], base: np.ndarray, lower: np.ndarray,
          upper: np.ndarray,
          targets: list[Target], objective: Objective | None = None, *,
          max_evaluations: int = 10_000, max_seconds: float = 10.0,
          exact_only: bool = False, polish: bool = False) -> Solution | None:
    """The free parameters that meet ``targets`` with the best ``objective``.

    Parameters
    ----------
    f : callable
        Outputs at points: ``f(X)`` with ``X`` of shape ``(m, n)`` returns shape
        ``(m, k)``, one column per output [output units].
    base : array of shape (n,)
        The base values of the free parameters [their units].
    lower, upper : arrays of shape (n,)
        Bounds, ``lower < upper`` [their units]; the base may lie outside them.
    targets : list of Target
        The targets; all must be met for ``met``.
    objective : Objective, optional
        Default: the smallest normalised change ``sum(((x - base)/(upper - lower))^2)``.
    max_evaluations : int
        Most points evaluated in all [-].
    max_seconds : float
        Wall time after which no further call of ``f`` starts [s].
    exact_only : bool
        Answer None unless the problem is linear equalities with the default
        objective: the case whose work is bounded (one probe, a linear solve and one
        check), so that a caller may run it at once and hand others to a thread.
    polish : bool
        Search from the base alone, trying no other start, with fewer SLSQP
        iterations: for a base that meets the targets already and is near optimal (a
        lexicographic second solve's, from the first's answer), whose search costs
        one start, not all of them.

    Returns
    -------
    Solution
        ``met`` false when the targets cannot all be met within the bounds (then the
        point of least squared violation found) or when a cap stopped the search
        (then the best point found, ``stopped_by`` naming the cap). None for
        ``exact_only`` when the problem is not of that kind.
    """
    base = np.asarray(base, dtype=float)
    lower, upper = np.asarray(lower, dtype=float), np.asarray(upper, dtype=float)
    scale = upper - lower
    counted = Counted(f, base, scale, max_evaluations, max_seconds)
    problem = Problem(targets, objective, (lower - base) / scale, (upper - base) / scale)
    start = _clipped(np.zeros(len(base)), problem.low, problem.high)
    best: dict[str, Any] = {"u": start, "y": None, "linear": False}
    stopped_by = None

    def consider(u: np.ndarray) -> tuple[int, float]:
        """Evaluate ``u`` and keep it when it is the best so far: met first, then by
        objective; else by the sum of squared violations."""
        u = _clipped(np.asarray(u, dtype=float), problem.low, problem.high)
        y = counted.at(u)
        v = violations(targets, y)
        each = met_each(targets, v)
        rank = (0, objective_value(problem, u, y)) if each.all() else (
            1, float(np.sum(v ** 2)))
        if best["y"] is None or rank < best["rank"]:
            best.update(u=u, y=y, rank=rank, v=v, each=each)
        return rank

    equalities = objective is None and all(t.equals is not None for t in targets)
    if exact_only and not equalities:
        return None
    try:
        probed = affine(counted, problem, start)
        if probed is None and exact_only:
            return None
        if probed is not None:
            best["linear"] = True
            y0, slope = probed
            model = Model(counted, problem, (y0, slope, start))
            if equalities:
                consider(linear_equalities(problem, y0, slope, start))
            else:
                search(model, problem, start, consider, scale=objective_scale(problem, y0),
                       polish=polish)
        else:
            model = Model(counted, problem)
            y0 = counted.at(start)
            search(model, problem, start, consider, scale=objective_scale(problem, y0),
                   polish=polish)
    except _Capped as exc:
        stopped_by = exc.which
    if best["y"] is None:
        # capped before any point was evaluated: answer the base, clipped to the bounds
        y = np.asarray(f((base + start * scale)[None]), dtype=float)[0]
        counted.evaluations += 1
        v = violations(targets, y)
        best.update(y=y, v=v, each=met_each(targets, v))
    return Solution(x=base + best["u"] * scale, outputs=best["y"], violations=best["v"],
                    met=stopped_by is None and bool(best["each"].all()),
                    evaluations=counted.evaluations, linear=best["linear"],
                    stopped_by=stopped_by, targets_met=best["each"])


