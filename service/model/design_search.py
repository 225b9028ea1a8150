"""The optimizer's path of :func:`service.model.design.solve`: feasibility by
``scipy.optimize.least_squares`` on the targets' violations from starts in a fixed
order, then SLSQP on the objective subject to the targets, on ``f`` or on the exact
linear model of a linear problem.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterator
from typing import TYPE_CHECKING, Any, TypeAlias

from service.lazy import numpy as np

if TYPE_CHECKING:
    from .design import Counted, Problem

__all__ = ["Model", "search", "objective_scale", "objective_value",
           "BOUND_TOLERANCE"]

#: An objective in ``(u, y)`` and its gradient in ``(u, y, jacobian)``.
_Fun: TypeAlias = "Callable[[np.ndarray, np.ndarray], Any]"
_Grad: TypeAlias = "Callable[[np.ndarray, np.ndarray, np.ndarray], Any]"
#: How near a bound, in the normalised variables (each field's range is 1), an
#: optimizer's answer that fails the targets is tried on that bound [-]. Bounded
#: ``least_squares`` ("trf") keeps its iterates strictly inside the bounds and stops
#: when its scaled gradient, about the squared residual there, is under ``gtol``: a
#: residual near ``sqrt(1e-15) ~ 3e-8`` output units, short of a target met only on
#: the bound by ``3e-8/slope`` (slope: the output's change over the range), which is
#: more than the targets' own slack allows. 1e-4 of the range covers slopes down to
#: 3e-4 output units; a point on the bound is kept only if it ranks better.
BOUND_TOLERANCE = 1e-4
#: SLSQP's iterations in a search, and in a polish (:func:`search`): a polish starts
#: at a point already met and near optimal (a lexicographic second solve's), where a
#: degenerate problem (its objective held at its best) would spend every iteration
#: on gains of rounding's order.
_ITERATIONS = 200
_POLISH_ITERATIONS = 10
#: Corners tried as starts beyond the base and the midpoint (the first in a fixed
#: order: 2^n grows too fast to try all for 8 free parameters).
_MAX_CORNERS = 16


def _residuals(problem: Problem, y: np.ndarray) -> np.ndarray:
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


def _residual_jacobian(problem: Problem, y: np.ndarray, jac: np.ndarray) -> np.ndarray:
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


class Model:
    """Outputs and Jacobians at normalised points: from ``f`` (counted), or from the
    exact linear model of a linear problem (free)."""

    def __init__(self, counted: Counted, problem: Problem,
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


def _feasible(model: Model, u0: np.ndarray) -> np.ndarray:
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


def _objective(problem: Problem, scale: float) -> tuple[_Fun, _Grad]:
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


def _optimal(model: Model, u0: np.ndarray, scale: float,
             iterations: int = _ITERATIONS) -> np.ndarray:
    """SLSQP on the objective subject to the targets, from the feasible ``u0``, for at
    most ``iterations`` iterations."""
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
                      constraints=constraints, options={"ftol": 1e-14, "maxiter": iterations})
    u_best: np.ndarray = np.clip(result.x, p.lower, p.upper)
    return u_best


def _starts(problem: Problem, base: np.ndarray) -> Iterator[np.ndarray]:
    """Starts in a fixed order: the base, the bounds' midpoint, then corners."""
    yield base
    yield (problem.lower + problem.upper) / 2
    corners = itertools.product(*zip(problem.lower, problem.upper))
    for corner in itertools.islice(corners, _MAX_CORNERS):
        yield np.array(corner)


def objective_scale(problem: Problem, y0: np.ndarray) -> float:
    """Magnitude of the objective's output at the start, for a well-scaled SLSQP."""
    if problem.objective is None:
        return 1.0
    value = abs(float(y0[problem.objective.column]))
    return value if np.isfinite(value) and value > 0 else 1.0


def objective_value(problem: Problem, u: np.ndarray, y: np.ndarray) -> float:
    o = problem.objective
    if o is None:
        return float(u @ u)
    value = float(y[o.column])
    return {"minimize": value, "maximize": -value, "minimize_abs": abs(value)}[o.sense]


def _onto_bounds(u: np.ndarray, low: list[float], high: list[float]) -> np.ndarray:
    """``u`` with each coordinate within :data:`BOUND_TOLERANCE` of a bound (or past
    it) set to that bound, on floats."""
    out = []
    for x, lo, hi in zip(u.tolist(), low, high):
        out.append(lo if x - lo <= BOUND_TOLERANCE else hi if hi - x <= BOUND_TOLERANCE
                   else x)
    return np.array(out)


def _accepted(consider: Callable[[np.ndarray], tuple[int, float]], problem: Problem,
              u: np.ndarray) -> tuple[tuple[int, float], np.ndarray]:
    """An optimizer's answer considered where it is (clipped to the bounds) and, when
    the targets fail there, on the bounds it is within tolerance of: the rank and the
    point that earned it."""
    u = np.clip(u, problem.lower, problem.upper)
    rank = consider(u)
    if rank[0] == 0:
        return rank, u
    on = _onto_bounds(u, problem.low, problem.high)
    if on.tobytes() == u.tobytes():
        return rank, u
    rank_on = consider(on)
    return (rank_on, on) if rank_on < rank else (rank, u)


def search(model: Model, problem: Problem, base_start: np.ndarray,
           consider: Callable[[np.ndarray], tuple[int, float]], scale: float,
           polish: bool = False) -> None:
    """Feasibility from each start in turn until one is met, then optimality; with
    ``polish``, from the base's start alone and with fewer SLSQP iterations.

    Each optimizer's answer counts where it is or on the bounds it is within
    tolerance of (:func:`_accepted`); where SLSQP's answer fails the targets,
    feasibility is restored from that answer (not from its start), so that a met
    point near the optimum competes with the start."""
    starts = iter([base_start]) if polish else _starts(problem, base_start)
    iterations = _POLISH_ITERATIONS if polish else _ITERATIONS
    for u0 in starts:
        rank, u = _accepted(consider, problem, _feasible(model, u0))
        if rank[0] == 0:
            if problem.objective is None and not problem.targets:
                return
            u_best = _optimal(model, u, scale, iterations)
            if _accepted(consider, problem, u_best)[0][0] != 0:
                _accepted(consider, problem, _feasible(model, u_best))
            return
