"""The linear path of :func:`service.model.design.solve`: the affine probe and the
linear solves.

Where every output a problem uses is affine in the free parameters, ``f`` is probed
once at the base, at a step along each parameter and at irregular combinations of the
steps (fixed weights); the affine prediction checked at the combinations gives the
exact linear model, on which equalities with the default objective are a minimum-norm
solve, a small quadratic program where that leaves the bounds, or the least squared
violation where they conflict.
"""

from __future__ import annotations

import functools
from typing import TYPE_CHECKING

from service.lazy import numpy as np

if TYPE_CHECKING:
    from .design import Counted, Problem

__all__ = ["AFFINE_RTOL", "affine", "linear_equalities"]

#: Relative agreement of the affine prediction with the outputs at the probes for
#: a problem to count as linear [-].
AFFINE_RTOL = 1e-11
#: Random combinations of the probe steps that test the affine prediction.
_COMBINATIONS = 2


@functools.cache
def _weights(rows: int, n: int) -> np.ndarray:
    """Fixed, irregular weights in [0.2, 0.8] of the steps in each combination (an
    additive recurrence of irrational steps: no two parameters alike, no random state)."""
    steps = np.sqrt(np.array([2.0, 3.0, 5.0, 7.0, 11.0, 13.0, 17.0, 19.0, 23.0])[:n])
    weights: np.ndarray = 0.2 + 0.6 * np.mod(np.outer(np.arange(1, rows + 1), steps), 1.0)
    return weights


@functools.cache
def _weight_rows(rows: int, n: int) -> tuple[tuple[float, ...], ...]:
    """The first ``n`` weights of each combination (:func:`_weights`) as floats."""
    # the weights are made on first use: no numpy at import
    return tuple(tuple(row[:n]) for row in _weights(rows, 9).tolist())


def affine(counted: Counted, problem: Problem,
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


def linear_equalities(problem: Problem, y0: np.ndarray, slope: np.ndarray,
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
