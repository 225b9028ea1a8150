"""Global sensitivity: Sobol' indices by Saltelli's scheme.

:func:`scipy.stats.sobol_indices` draws the two scrambled Sobol' matrices A and B of
``N`` points, evaluates the function at A, B and the ``D`` matrices ``A_B^(i)`` (A with
column i from B): ``N (D + 2)`` evaluations, the whole population in one call. Its
estimators are Saltelli et al. (2010) for the first order and Jansen's for the total
order. Confidence intervals come from its bootstrap over the N rows.

References
----------
.. [1] A. Saltelli et al., "Variance based sensitivity analysis of model output.
   Design and estimator for the total sensitivity index", Computer Physics
   Communications 181 (2010) 259-270.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from service.lazy import numpy as np

__all__ = ["SobolIndices", "sobol_sensitivity", "evaluations"]

#: Bootstrap resamples of the confidence intervals.
BOOTSTRAP_RESAMPLES = 100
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


def sobol_sensitivity(function: Callable, lows, highs, samples: int, seed: int,
                      resamples: int = BOOTSTRAP_RESAMPLES) -> SobolIndices:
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
        Seed of the Sobol' matrices and of the bootstrap.
    """
    from scipy.stats import sobol_indices, uniform

    lows, highs = np.asarray(lows, dtype=float), np.asarray(highs, dtype=float)
    dists = [uniform(loc=lo, scale=hi - lo) for lo, hi in zip(lows, highs)]
    calls: list = []

    def recorded(x):
        values = np.atleast_2d(function(x))
        calls.append(values)
        return values

    rng = np.random.default_rng(seed)
    with np.errstate(divide="ignore", invalid="ignore"):
        result = sobol_indices(func=recorded, n=samples, dists=dists, rng=rng)
    first, total = np.atleast_2d(result.first_order), np.atleast_2d(result.total_order)
    # the bootstrap over the N rows, each resample's indices by scipy's own estimator
    # (its dict form); scipy's BootstrapSobolResult re-enters the whole function per
    # resample, far slower
    f_a, f_b, f_ab = calls[0], calls[1], calls[2]
    dimensions = len(dists)
    f_ab = np.moveaxis(f_ab.reshape((-1, samples, dimensions)), -1, 0)   # (D, S, N)
    draws = np.empty((resamples, 2, *first.shape))
    for k in range(resamples):
        rows = rng.integers(0, samples, samples)
        with np.errstate(divide="ignore", invalid="ignore"):
            again = sobol_indices(func={"f_A": f_a[:, rows], "f_B": f_b[:, rows],
                                        "f_AB": f_ab[:, :, rows]}, n=samples)
        draws[k, 0], draws[k, 1] = (np.atleast_2d(again.first_order),
                                    np.atleast_2d(again.total_order))
    tail = (1.0 - CONFIDENCE_LEVEL) / 2.0 * 100.0
    low, high = np.percentile(draws, [tail, 100.0 - tail], axis=0)
    half = (high - low) / 2.0
    count = sum(values.shape[1] for values in calls)
    return SobolIndices(first, total, half[0], half[1], count)
