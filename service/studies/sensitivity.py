"""Global sensitivity: Sobol' indices by Saltelli's scheme.

:func:`scipy.stats.sobol_indices`' scheme: the two scrambled Sobol' matrices A and B of
``N`` points, the function evaluated at A, B and the ``D`` matrices ``A_B^(i)`` (A with
column i from B): ``N (D + 2)`` evaluations, the ``A_B`` population in one call. Its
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
from functools import cache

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


def sobol_sensitivity(function: Callable, lows, highs, samples: int,
                      seed: int) -> SobolIndices:
    """Sobol' indices of ``function`` over independent uniform parameters.

    The points are scipy's (``sample_A_B``: one scrambled Sobol' set of ``2 D``
    dimensions seeded by ``numpy.random.default_rng(seed)``, its first ``D`` columns A
    and its last B, scaled to the ranges; ``A_B`` as ``sobol_indices`` lays it out); the
    indices are :func:`scipy.stats.sobol_indices`' of those evaluations (its mean
    normalisation and null variance), by a method computing Saltelli's terms once and
    the half-widths of their confidence intervals from the same terms.

    Parameters
    ----------
    function : callable
        ``function(x)`` with ``x`` of shape ``(D, n)`` (one column per design point)
        returns the outputs, shape ``(S, n)``; called three times: on A, on B, and on
        the ``D`` matrices ``A_B^(i)`` together.
    lows, highs : sequence of float
        Each parameter's range [as the parameter].
    samples : int
        N, a power of 2.
    seed : int
        Seed of the scrambled Sobol' matrices.
    """
    from scipy.stats import qmc, sobol_indices

    lows, highs = np.asarray(lows, dtype=float), np.asarray(highs, dtype=float)
    d, n = lows.size, samples
    points = qmc.Sobol(d=2 * d, rng=np.random.default_rng(seed), bits=64).random(n).T
    a_b = points.reshape(2, d, n) * (highs - lows)[:, None]    # the ppf, q scale + loc
    a_b += lows[:, None]
    a, b = a_b
    ab = np.repeat(a, d, axis=1)            # point j of A_B^(i) at column j d + i
    for i in range(d):
        ab[i, i::d] = b[i]
    f_a, f_b = np.atleast_2d(function(a)), np.atleast_2d(function(b))
    f_ab = np.moveaxis(np.atleast_2d(function(ab)).reshape((-1, n, d)), -1, 0)  # (D, S, N)
    widths: list = []

    def saltelli(f_A, f_B, f_AB):
        """Saltelli et al. (2010), Table 2 (b) and (f), as scipy's ``saltelli_2010``."""
        variance = np.var([f_A, f_B], axis=(0, -1))
        first, total = f_B * (f_AB - f_A), (f_A - f_AB) ** 2
        widths.extend(_half_widths(first, total, variance))
        return ((np.mean(first, axis=-1) / variance).T,
                (0.5 * np.mean(total, axis=-1) / variance).T)

    with np.errstate(divide="ignore", invalid="ignore"):
        result = sobol_indices(func={"f_A": f_a, "f_B": f_b, "f_AB": f_ab}, n=n,
                               method=saltelli)
    first, total = np.atleast_2d(result.first_order), np.atleast_2d(result.total_order)
    first_half, total_half = widths
    return SobolIndices(first, total, first_half, total_half, evaluations(n, d))


def _half_widths(first, total, variance):
    """Half-widths of the asymptotic confidence intervals of the indices, ``(S, D)``,
    from the estimators' terms ``(D, S, N)`` (of outputs less their mean) and the
    outputs' variance V ``(S,)``.

    Both estimators are a mean over the N rows divided by V:
    ``S_i = mean(f_B (f_ABi - f_A))/V`` and ``ST_i = mean((f_A - f_ABi)^2 / 2)/V``
    (Saltelli et al. 2010, Table 2 (b) and (f)); by the central limit theorem each
    mean's standard error is the rows' standard deviation over sqrt(N), so the
    half-width is ``z std(terms) / (sqrt(N) V)``, ``z`` the normal quantile of
    :data:`CONFIDENCE_LEVEL` (V taken as known). One pass over the evaluations: a
    bootstrap would recompute the indices hundreds of times.
    """
    z, root = _quantile(), math.sqrt(first.shape[-1])
    first = z * np.std(first, axis=-1) / (root * variance)
    total = z * np.std(0.5 * total, axis=-1) / (root * variance)
    # a constant output has null indices, known exactly
    return (np.where(np.isfinite(first), first, 0.0).T,
            np.where(np.isfinite(total), total, 0.0).T)


@cache
def _quantile() -> float:
    """The normal quantile of :data:`CONFIDENCE_LEVEL`, two-sided [-]."""
    from scipy.stats import norm

    return float(norm.ppf(0.5 + CONFIDENCE_LEVEL / 2.0))
