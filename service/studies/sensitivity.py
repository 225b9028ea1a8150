"""Global sensitivity: Sobol' indices by Saltelli's scheme.

:func:`scipy.stats.sobol_indices`' scheme: two scrambled Sobol' matrices A and B of
``N`` points and the ``D`` matrices ``A_B^(i)`` (A with row i from B), ``N (D + 2)``
evaluations. Its estimators are Saltelli et al. (2010) for the first order and Jansen's
for the total order, on the outputs less the mean of their A and B values (scipy's
normalisation); a null variance gives null indices. The confidence intervals are
asymptotic (:func:`_half_widths`).

The work is a few passes over preallocated arrays: A and B drawn and scaled into one
array, the matrices laid out in one buffer and evaluated whole, at most
:data:`CALL_POINTS` points a call, their outputs written into one array, and the
estimators' terms formed and reduced in place.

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
from typing import TYPE_CHECKING, TypeAlias

from service.lazy import numpy as np

if TYPE_CHECKING:
    import numpy.typing as npt

    FloatArray: TypeAlias = npt.NDArray[np.float64]

__all__ = ["SobolIndices", "sobol_sensitivity", "sobol_matrices", "evaluations",
           "matrices_per_call", "SOBOL_BITS", "CALL_POINTS"]

#: The confidence level of the intervals [-].
CONFIDENCE_LEVEL = 0.95
#: Bits of the scrambled Sobol' engine [-]: scipy's default, for up to 2^30 points (far
#: above the service's cap on a sensitivity's evaluations), each coordinate resolved to
#: 2^-30 of its range. 64 bits, as ``scipy.stats.sobol_indices`` draws, scrambles a
#: 64 x 64 bit matrix per dimension: five times the set-up, for digits below 2^-30.
SOBOL_BITS = 30
#: Points of one call of the evaluated function at most, made of whole matrices of
#: Saltelli's scheme (a matrix of more points is one call). glibc maps large allocations
#: of their own: the working arrays of a much larger call, freed, go back to the system
#: and the next call page-faults them in again; fewer, larger calls save each call's
#: fixed cost. This size keeps the arrays in the heap (bench/run.py, ``--only studies``).
CALL_POINTS = 2**14


def evaluations(samples: int, dimensions: int) -> int:
    """Points that :func:`sobol_sensitivity` evaluates, ``N (D + 2)`` [-]."""
    return samples * (dimensions + 2)


def matrices_per_call(samples: int, dimensions: int) -> int:
    """Matrices of Saltelli's scheme (A, B, then the ``A_B^(i)``, ``N`` points each)
    that :func:`sobol_sensitivity` evaluates in one call: as many as
    :data:`CALL_POINTS` holds, at least one [-]."""
    return min(dimensions + 2, max(1, CALL_POINTS // samples))


@dataclass(frozen=True)
class SobolIndices:
    """Indices of each output (rows) for each parameter (columns) [-], and the
    half-widths of their confidence intervals."""

    first_order: FloatArray
    total: FloatArray
    first_order_confidence: FloatArray
    total_confidence: FloatArray
    evaluations: int


def sobol_matrices(lows: npt.ArrayLike, highs: npt.ArrayLike, samples: int,
                   seed: int) -> FloatArray:
    """Saltelli's A and B, shape ``(2, D, N)`` (one column per point).

    The first and the last ``D`` columns of one scrambled Sobol' set of ``2 D``
    dimensions and ``N`` points (``scipy.stats.qmc.Sobol`` with :data:`SOBOL_BITS`
    bits, seeded by ``numpy.random.default_rng(seed)``), each scaled to its parameter's
    range by the uniform distribution's quantile function, ``q (high - low) + low``.
    """
    from scipy.stats import qmc

    lows, highs = np.asarray(lows, dtype=float), np.asarray(highs, dtype=float)
    d, n = lows.size, samples
    unit = qmc.Sobol(d=2 * d, rng=np.random.default_rng(seed), bits=SOBOL_BITS).random(n).T
    a_b = np.empty((2, d, n))
    for k, matrix in enumerate(a_b):
        for j, row in enumerate(matrix):
            np.multiply(unit[k * d + j], highs[j] - lows[j], out=row)
            row += lows[j]
    return a_b


def sobol_sensitivity(function: Callable[[FloatArray], npt.ArrayLike], lows: npt.ArrayLike,
                      highs: npt.ArrayLike, samples: int, seed: int) -> SobolIndices:
    """Sobol' indices of ``function`` over independent uniform parameters.

    The points are A and B (:func:`sobol_matrices`) and the ``A_B^(i)``, A with row i
    from B; the indices are those of :func:`scipy.stats.sobol_indices` given the
    evaluations at them (its mean normalisation, its estimators and null variance),
    with the half-widths of their confidence intervals from the same terms.

    Parameters
    ----------
    function : callable
        ``function(x)`` with ``x`` of shape ``(D, M)`` (one column per design point)
        returns the outputs, shape ``(S, M)``; called on the matrices A, B, ``A_B^(1)``,
        ..., ``A_B^(D)`` in that order, whole matrices side by side (``M`` a multiple
        of N, at most :data:`CALL_POINTS` where N is no more). ``x`` is valid during
        the call only (the calls share one buffer).
    lows, highs : sequence of float
        Each parameter's range [as the parameter].
    samples : int
        N, a power of 2.
    seed : int
        Seed of the scrambled Sobol' matrices.
    """
    a, b = sobol_matrices(lows, highs, samples, seed)
    d, n = a.shape
    group = matrices_per_call(n, d)
    call = np.empty((d, group, n))
    values = np.empty(0)
    for start in range(0, d + 2, group):
        count = min(group, d + 2 - start)
        for k, matrix in enumerate(range(start, start + count)):
            if matrix < 2:                            # A, B
                call[:, k] = (a, b)[matrix]
            else:                                     # A_B^(i)
                call[:, k] = a
                call[matrix - 2, k] = b[matrix - 2]
        found = np.atleast_2d(function(call[:, :count].reshape(d, -1)))
        if not start:     # every output: matrix 0 at A, 1 at B, 2 + i at A_B^(i)
            values = np.empty((found.shape[0], d + 2, n))
        values[:, start:start + count] = found.reshape(-1, count, n)
    values -= np.mean(values[:, :2], axis=(1, 2))[:, None, None]
    variance = np.var(values[:, :2], axis=(1, 2))[:, None]
    f_a, f_b, change = values[:, :1], values[:, 1:2], values[:, 2:]
    change -= f_a                                     # f_AB^(i) - f_A, (S, D, N)
    first = np.multiply(f_b, change)                  # Saltelli et al. 2010, Table 2 (b)
    total = change
    total *= change
    total *= 0.5                                      # Table 2 (f), Jansen
    (first_mean, first_std), (total_mean, total_std) = _moments(first), _moments(total)
    with np.errstate(divide="ignore", invalid="ignore"):
        indices = (first_mean / variance, total_mean / variance)
    # null variance means null indices
    first_order, total_order = (np.where(np.isfinite(v), v, 0.0) for v in indices)
    first_half, total_half = _half_widths(first_std, total_std, variance, n)
    return SobolIndices(first_order, total_order, first_half, total_half, evaluations(n, d))


def _moments(terms: FloatArray) -> tuple[FloatArray, FloatArray]:
    """The mean and the standard deviation of ``terms`` over the last axis, as
    ``numpy.mean`` and ``numpy.std`` compute them; ``terms`` is overwritten."""
    mean = np.mean(terms, axis=-1, keepdims=True)
    terms -= mean
    terms *= terms
    return mean[..., 0], np.sqrt(np.mean(terms, axis=-1))


def _half_widths(first_std: FloatArray, total_std: FloatArray, variance: FloatArray,
                 samples: int) -> tuple[FloatArray, FloatArray]:
    """Half-widths of the asymptotic confidence intervals of the indices, ``(S, D)``,
    from the standard deviations of the estimators' terms over the N rows (of outputs
    less their mean) and the outputs' variance V ``(S, 1)``.

    Both estimators are a mean over the N rows divided by V:
    ``S_i = mean(f_B (f_ABi - f_A))/V`` and ``ST_i = mean((f_A - f_ABi)^2 / 2)/V``
    (Saltelli et al. 2010, Table 2 (b) and (f)); by the central limit theorem each
    mean's standard error is the rows' standard deviation over sqrt(N), so the
    half-width is ``z std(terms) / (sqrt(N) V)``, ``z`` the normal quantile of
    :data:`CONFIDENCE_LEVEL` (V taken as known). One pass over the evaluations: a
    bootstrap would recompute the indices hundreds of times.
    """
    with np.errstate(divide="ignore", invalid="ignore"):
        scale = _quantile() / (math.sqrt(samples) * variance)
        first, total = first_std * scale, total_std * scale
    # a constant output has null indices, known exactly
    return np.where(np.isfinite(first), first, 0.0), np.where(np.isfinite(total), total, 0.0)


@cache
def _quantile() -> float:
    """The normal quantile of :data:`CONFIDENCE_LEVEL`, two-sided [-]."""
    from scipy.stats import norm

    return float(norm.ppf(0.5 + CONFIDENCE_LEVEL / 2.0))
