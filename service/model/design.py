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
  point of least squared violation found.

Every step is deterministic: the same problem gives the same answer, unless the
wall-time cap stops the search (the evaluation cap is deterministic).
"""

from __future__ import annotations

import functools
import itertools
import math
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Any, TypeAlias

from service.lazy import numpy as np

#: An objective in ``(u, y)`` and its gradient in ``(u, y, jacobian)``.
_Fun: TypeAlias = "Callable[[np.ndarray, np.ndarray], Any]"
_Grad: TypeAlias = "Callable[[np.ndarray, np.ndarray, np.ndarray], Any]"

__all__ = ["Target", "Objective", "Solution", "solve", "violations", "met_each", "AFFINE_RTOL",
           "MET_RTOL"]

#: Relative agreement of the affine prediction with the outputs at the probes for
#: a problem to count as linear [-].
AFFINE_RTOL = 1e-11
#: How far an inequality may be exceeded and still count as met, relative to
#: ``max(1, |limit|)`` [-] (optimizers stop on their own tolerances).
MET_RTOL = 1e-9
#: Random combinations of the probe steps that test the affine prediction.
_COMBINATIONS = 2
#: Finite-difference step in the normalised variables [-].
_STEP = 1e-7
#: Corners tried as starts beyond the base and the midpoint (the first in a fixed
#: order: 2^n grows too fast to try all for 8 free parameters).
_MAX_CORNERS = 16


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


class _Counted:
    """``f`` in the normalised variables, counted and capped, the last call cached."""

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
        """Outputs at one normalised point (cached: optimizers ask twice)."""
        key = np.asarray(u, dtype=float).tobytes()
        if key not in self._cache:
            self._cache = {key: self.points(u)[0]}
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
class _Problem:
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


@functools.cache
def _weights(rows: int, n: int) -> np.ndarray:
    """Fixed, irregular weights in [0.2, 0.8] of the steps in each combination (an
    additive recurrence of irrational steps: no two parameters alike, no random state)."""
    steps = np.sqrt(np.array([2.0, 3.0, 5.0, 7.0, 11.0, 13.0, 17.0, 19.0, 23.0])[:n])
    return 0.2 + 0.6 * np.mod(np.outer(np.arange(1, rows + 1), steps), 1.0)


@functools.cache
def _weight_rows(rows: int, n: int) -> tuple[tuple[float, ...], ...]:
    """The first ``n`` weights of each combination (:func:`_weights`) as floats."""
    # the weights are made on first use: no numpy at import
    return tuple(tuple(row[:n]) for row in _weights(rows, 9).tolist())


def _affine(counted: _Counted, problem: _Problem,
            start: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """``(y0, A)`` with ``y(u) = y0 + A (u - start)`` when the outputs the problem uses
    are affine in ``u`` at the probes (to :data:`AFFINE_RTOL` of their size), else None.

    The normalised bounds are 1 wide, so a step of 0.5 up or down stays inside them
    from any start inside; the combinations take 0.2 to 0.8 of each step.
    """
    n = len(start)
    at = start.tolist()
    steps = [0.5 if high - x >= 0.5 else -0.5 for x, high in zip(at, problem.high)]
    # the base, a step along each parameter, the combinations (on floats: the same
    # products and sums as numpy's)
    weights = _weight_rows(_COMBINATIONS, n)
    combined = [[w * d for w, d in zip(row, steps)] for row in weights]
    probes = [at, *([x + (d if i == j else 0.0) for j, x in enumerate(at)]
                    for i, d in enumerate(steps)),
              *([x + c for x, c in zip(at, row)] for row in combined)]
    y = counted.points(np.array(probes))
    combinations = np.array(combined)
    y0 = y[0]
    step = np.array(steps)
    slope = (y[1:n + 1] - y0).T / step
    every = problem.columns == list(range(y.shape[1]))     # the usual case: no copies
    used = y if every else y[:, problem.columns]
    error = y0 + combinations @ slope.T - y[n + 1:]
    if not every:
        error = error[:, problem.columns]
    size = np.abs(used).max(axis=0) + np.abs(slope[problem.columns]).sum(axis=1) * 0.5
    if np.isfinite(used).all() and (np.abs(error) <= AFFINE_RTOL * size).all():
        return y0, slope
    return None


def _linear_equalities(problem: _Problem, y0: np.ndarray, slope: np.ndarray,
                       start: np.ndarray) -> np.ndarray:
    """The minimum-norm ``u`` of the equalities of a linear problem within bounds, or
    the least squared violation: ``u``."""
    rows = [t.column for t in problem.targets]
    a = slope[rows]
    c = np.array([t.equals for t in problem.targets]) - y0[rows] + a @ start
    u: np.ndarray = np.linalg.lstsq(a, c, rcond=None)[0]
    consistent = (np.abs(a @ u - c) <= 1e-12 * (1.0 + np.abs(c) + np.abs(a).sum(axis=1))).all()
    if consistent and all(lo <= x <= hi for x, lo, hi in zip(u.tolist(), problem.low,
                                                              problem.high)):
        return u
    if consistent:
        u_qp = _quadratic_program(a, c, problem.lower, problem.upper)
        if u_qp is not None:
            return u_qp
    from scipy.optimize import lsq_linear

    fit = lsq_linear(a, c, bounds=(problem.lower, problem.upper), method="bvls",
                     tol=1e-14, lsmr_tol=None)
    u_fit: np.ndarray = np.clip(fit.x, problem.lower, problem.upper)
    return u_fit


def _quadratic_program(a: np.ndarray, c: np.ndarray, lower: np.ndarray,
                       upper: np.ndarray) -> np.ndarray | None:
    """``min |u|^2`` subject to ``a u = c`` and the bounds, by SLSQP; None if it fails
    to meet the equalities to 1e-10 of their scale."""
    from scipy.optimize import minimize

    x0 = np.clip(np.linalg.lstsq(a, c, rcond=None)[0], lower, upper)
    result = minimize(lambda u: u @ u, x0, jac=lambda u: 2.0 * u, method="SLSQP",
                      bounds=list(zip(lower, upper)),
                      constraints=[{"type": "eq", "fun": lambda u: a @ u - c,
                                    "jac": lambda u: a}],
                      options={"ftol": 1e-15, "maxiter": 500})
    u = np.clip(result.x, lower, upper)
    scale = 1.0 + np.abs(c) + np.abs(a).sum(axis=1)
    return u if np.all(np.abs(a @ u - c) <= 1e-10 * scale) else None


def _residuals(problem: _Problem, y: np.ndarray) -> np.ndarray:
    """Signed violations whose squares sum to the squared violations: smooth where
    an equality is off its value (the tolerance is for 'met', not for the solve)."""
    out = []
    for t in problem.targets:
        value = y[t.column]
        if t.equals is not None:
            out.append(value - t.equals)
        else:
            low = 0.0 if t.low is None else min(0.0, value - t.low)
            high = 0.0 if t.high is None else max(0.0, value - t.high)
            out.append(low + high)
    r = np.asarray(out, dtype=float)
    return np.where(np.isfinite(r), r, 1e10)


def _residual_jacobian(problem: _Problem, y: np.ndarray, jac: np.ndarray) -> np.ndarray:
    rows = []
    for t in problem.targets:
        value, grad = y[t.column], jac[t.column]
        if t.equals is not None:
            rows.append(grad)
        else:
            active = ((t.low is not None and value < t.low)
                      or (t.high is not None and value > t.high))
            rows.append(grad if active else np.zeros_like(grad))
    jacobian: np.ndarray = np.nan_to_num(np.asarray(rows), nan=0.0, posinf=0.0, neginf=0.0)
    return jacobian


class _Model:
    """Outputs and Jacobians at normalised points: from ``f`` (counted), or from the
    exact linear model of a linear problem (free)."""

    def __init__(self, counted: _Counted, problem: _Problem,
                 linear: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None) -> None:
        self.counted, self.problem, self.linear = counted, problem, linear

    def value(self, u: np.ndarray) -> np.ndarray:
        if self.linear is not None:
            y0, slope, start = self.linear
            value: np.ndarray = y0 + slope @ (u - start)
            return value
        return self.counted.at(u)

    def value_and_jacobian(self, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        if self.linear is not None:
            return self.value(u), self.linear[1]
        return self.counted.jacobian(u, self.problem.lower, self.problem.upper)


def _feasible(model: _Model, u0: np.ndarray) -> np.ndarray:
    """The point of least squared violation that least_squares reaches from ``u0``."""
    from scipy.optimize import least_squares

    p = model.problem
    if not p.targets:
        return u0
    result = least_squares(
        lambda u: _residuals(p, model.value(u)),
        u0, jac=lambda u: _residual_jacobian(p, *model.value_and_jacobian(u)),
        bounds=(p.lower, p.upper), method="trf", xtol=1e-15, ftol=1e-15, gtol=1e-15,
        max_nfev=200)
    u_least: np.ndarray = np.clip(result.x, p.lower, p.upper)
    return u_least


def _objective(problem: _Problem, scale: float) -> tuple[_Fun, _Grad]:
    """The objective and its gradient in ``(u, y, jacobian)``."""
    o = problem.objective
    if o is None:
        return (lambda u, y: u @ u), (lambda u, y, jac: 2.0 * u)
    if o.sense == "minimize":
        return (lambda u, y: y[o.column] / scale), (lambda u, y, jac: jac[o.column] / scale)
    if o.sense == "maximize":
        return (lambda u, y: -y[o.column] / scale), (lambda u, y, jac: -jac[o.column] / scale)
    return ((lambda u, y: (y[o.column] / scale) ** 2),
            (lambda u, y, jac: 2.0 * y[o.column] * jac[o.column] / scale ** 2))


def _optimal(model: _Model, u0: np.ndarray, scale: float) -> np.ndarray:
    """SLSQP on the objective subject to the targets, from the feasible ``u0``."""
    from scipy.optimize import minimize

    p = model.problem
    fun, grad = _objective(p, scale)
    constraints = []
    for t in p.targets:
        c = t.column
        if t.equals is not None:
            constraints.append({"type": "eq", "fun": lambda u, c=c, e=t.equals:
                                model.value(u)[c] - e,
                                "jac": lambda u, c=c: model.value_and_jacobian(u)[1][c]})
        if t.low is not None:
            constraints.append({"type": "ineq", "fun": lambda u, c=c, lo=t.low:
                                model.value(u)[c] - lo,
                                "jac": lambda u, c=c: model.value_and_jacobian(u)[1][c]})
        if t.high is not None:
            constraints.append({"type": "ineq", "fun": lambda u, c=c, hi=t.high:
                                hi - model.value(u)[c],
                                "jac": lambda u, c=c: -model.value_and_jacobian(u)[1][c]})

    def f(u: np.ndarray) -> Any:
        return fun(u, model.value(u))

    def g(u: np.ndarray) -> Any:
        y, jac = model.value_and_jacobian(u)
        return grad(u, y, jac)

    result = minimize(f, u0, jac=g, method="SLSQP", bounds=list(zip(p.lower, p.upper)),
                      constraints=constraints, options={"ftol": 1e-14, "maxiter": 200})
    u_best: np.ndarray = np.clip(result.x, p.lower, p.upper)
    return u_best


def _starts(problem: _Problem, base: np.ndarray) -> Iterator[np.ndarray]:
    """Starts in a fixed order: the base, the bounds' midpoint, then corners."""
    yield base
    yield (problem.lower + problem.upper) / 2
    corners = itertools.product(*zip(problem.lower, problem.upper))
    for corner in itertools.islice(corners, _MAX_CORNERS):
        yield np.array(corner)


def solve(f: Callable[[np.ndarray], np.ndarray], base: np.ndarray, lower: np.ndarray,
          upper: np.ndarray,
          targets: list[Target], objective: Objective | None = None, *,
          max_evaluations: int = 10_000, max_seconds: float = 10.0,
          exact_only: bool = False) -> Solution | None:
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
    counted = _Counted(f, base, scale, max_evaluations, max_seconds)
    problem = _Problem(targets, objective, (lower - base) / scale, (upper - base) / scale)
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
        rank = (0, _objective_value(problem, u, y)) if each.all() else (
            1, float(np.sum(v ** 2)))
        if best["y"] is None or rank < best["rank"]:
            best.update(u=u, y=y, rank=rank, v=v, each=each)
        return rank

    equalities = objective is None and all(t.equals is not None for t in targets)
    if exact_only and not equalities:
        return None
    try:
        probed = _affine(counted, problem, start)
        if probed is None and exact_only:
            return None
        if probed is not None:
            best["linear"] = True
            y0, slope = probed
            model = _Model(counted, problem, (y0, slope, start))
            if equalities:
                consider(_linear_equalities(problem, y0, slope, start))
            else:
                _search(model, problem, start, consider, scale=_scale(problem, y0))
        else:
            model = _Model(counted, problem)
            y0 = counted.at(start)
            _search(model, problem, start, consider, scale=_scale(problem, y0))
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


def _scale(problem: _Problem, y0: np.ndarray) -> float:
    """Magnitude of the objective's output at the start, for a well-scaled SLSQP."""
    if problem.objective is None:
        return 1.0
    value = abs(float(y0[problem.objective.column]))
    return value if np.isfinite(value) and value > 0 else 1.0


def _objective_value(problem: _Problem, u: np.ndarray, y: np.ndarray) -> float:
    o = problem.objective
    if o is None:
        return float(u @ u)
    value = float(y[o.column])
    return {"minimize": value, "maximize": -value, "minimize_abs": abs(value)}[o.sense]


def _search(model: _Model, problem: _Problem, base_start: np.ndarray,
            consider: Callable[[np.ndarray], tuple[int, float]], scale: float) -> None:
    """Feasibility from each start in turn until one is met, then optimality."""
    for u0 in _starts(problem, base_start):
        u = _feasible(model, u0)
        if consider(u)[0] == 0:
            if problem.objective is None and not problem.targets:
                return
            consider(_optimal(model, u, scale))
            return
