"""Global sensitivity: Sobol' indices by Saltelli's scheme.

:func:`scipy.stats.sobol_indices` draws the two scrambled Sobol' matrices A and B of
``N`` points, evaluates the function at A, B and the ``D`` matrices ``A_B^(i)`` (A with
column i from B): ``N (D + 2)`` evaluations, the whole population in one call. Its
estimators are Saltelli et al. (2010) for the first order and Jansen's for the total
order. The confidence intervals are asymptotic (:func:`_half_widths`).

References
----------
.. [1] A. Saltelli et al., "Variance based sensitivity analysis of model output.
   Design and estimator for the total sensitivity index", Computer Physics
   Communications 181 (2010) 259-270.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from service.lazy import numpy as np

__all__ = ["SobolIndices", "sobol_sensitivity", "evaluations"]

#: The confidence level of the intervals [-].
CONFIDENCE_LEVEL = 0.95


def evaluations(samples: int, dimensions: int) -> int:
    """Points that :func:`sobol_sensitivity` evaluates, ``N (D + 2)`` [-]."""
    return samples * (dimensions + 2)


@dataclass(frozen=True)
class SobolIndices:
    """Indices of each output (rows) for each parameter (columns) [-], and the
    half-widths of their confidence intervals."""

    first_order: np.ndarray
    total: np.ndarray
    first_order_confidence: np.ndarray
    total_confidence: np.ndarray
    evaluations: int


@dataclass(frozen=True)
class _Uniform:
    """The uniform distribution on ``[loc, loc + scale]`` as
    :func:`scipy.stats.sobol_indices` uses it (its ``ppf``, ``q scale + loc`` as
    :data:`scipy.stats.uniform` has it), without a frozen scipy distribution's set-up
    (a few ms each, more than the steady states of thousands of points)."""

    loc: float
    scale: float

    def ppf(self, q):
        return q * self.scale + self.loc


def sobol_sensitivity(function: Callable, lows, highs, samples: int,
                      seed: int) -> SobolIndices:
    """Sobol' indices of ``function`` over independent uniform parameters.

    Parameters
    ----------
    function : callable
        ``function(x)`` with ``x`` of shape ``(D, n)`` (one column per design point)
        returns the outputs, shape ``(S, n)``.
    lows, highs : sequence of float
        Each parameter's range [as the parameter].
    samples : int
        N, a power of 2.
    seed : int
        Seed of the scrambled Sobol' matrices.
    """
    from scipy.stats import sobol_indices

    lows, highs = np.asarray(lows, dtype=float), np.asarray(highs, dtype=float)
    dists = [_Uniform(float(lo), float(hi - lo)) for lo, hi in zip(lows, highs)]
    calls: list = []

    def recorded(x):
        values = np.atleast_2d(function(x))
        calls.append(values)
        return values

    rng = np.random.default_rng(seed)
    with np.errstate(divide="ignore", invalid="ignore"):
        result = sobol_indices(func=recorded, n=samples, dists=dists, rng=rng)
    first, total = np.atleast_2d(result.first_order), np.atleast_2d(result.total_order)
    f_a, f_b = calls[0], calls[1]                                       # (S, N)
    f_ab = np.moveaxis(calls[2].reshape((-1, samples, len(dists))), -1, 0)   # (D, S, N)
    first_half, total_half = _half_widths(f_a, f_b, f_ab)
    count = sum(values.shape[1] for values in calls)
    return SobolIndices(first, total, first_half, total_half, count)


def _half_widths(f_a, f_b, f_ab):
    """Half-widths of the asymptotic confidence intervals of the indices, ``(S, D)``.

    Both estimators are a mean over the N rows divided by the variance V:
    ``S_i = mean(f_B (f_ABi - f_A))/V`` and ``ST_i = mean((f_A - f_ABi)^2 / 2)/V``
    (Saltelli et al. 2010, Table 2 (b) and (f)); by the central limit theorem each
    mean's standard error is the rows' standard deviation over sqrt(N), so the
    half-width is ``z std(terms) / (sqrt(N) V)``, ``z`` the normal quantile of
    :data:`CONFIDENCE_LEVEL` (V taken as known). One pass over the evaluations: a
    bootstrap would recompute the indices hundreds of times.
    """
    from scipy.stats import norm

    z = norm.ppf(0.5 + CONFIDENCE_LEVEL / 2.0)
    mean = np.mean([f_a, f_b], axis=(0, -1))[:, None]
    f_a, f_b, f_ab = f_a - mean, f_b - mean, f_ab - mean
    variance = np.var([f_a, f_b], axis=(0, -1))                          # (S,)
    n = f_a.shape[-1]
    with np.errstate(divide="ignore", invalid="ignore"):
        first = z * np.std(f_b * (f_ab - f_a), axis=-1) / (math.sqrt(n) * variance)
        total = z * np.std(0.5 * (f_a - f_ab) ** 2, axis=-1) / (math.sqrt(n) * variance)
    # a constant output has null indices, known exactly
    return (np.where(np.isfinite(first), first, 0.0).T,
            np.where(np.isfinite(total), total, 0.0).T)
