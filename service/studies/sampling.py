"""Sampled design points: quasi-random or random points of the unit cube, mapped
through each parameter's distribution.

The unit points come from :mod:`scipy.stats.qmc` (``Sobol`` and ``Halton`` scrambled,
``LatinHypercube``) or from numpy's ``default_rng`` (``random``), all seeded: the same
``(method, count, dimensions, seed)`` gives the same points. A uniform parameter is
``min + u (max - min)``; a normal one the inverse CDF of the normal truncated to
``[low, high]`` (:data:`scipy.stats.truncnorm`), which keeps the stratification of the
unit points.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from typing import TYPE_CHECKING

from service.lazy import numpy as np

if TYPE_CHECKING:
    import numpy.typing as npt

__all__ = ["METHODS", "Distribution", "unit_points", "map_points"]

#: The sampling methods.
METHODS = ("sobol", "halton", "lhs", "random")


def unit_points(method: str, count: int, dimensions: int, seed: int,
                rows: tuple[int, int] | None = None) -> npt.NDArray[np.float64]:
    """``(count, dimensions)`` points in the unit cube [-]; with ``rows = (start, stop)``
    those rows alone, the same numbers, drawn without the rows before them where the
    method allows (a chunk of a job draws its own points, not the whole sample's).

    Parameters
    ----------
    method : {"sobol", "halton", "lhs", "random"}
        Scrambled Sobol' (best with a power-of-2 ``count``), scrambled Halton, Latin
        hypercube (each of ``count`` equal bins of each dimension holds one point), or
        independent uniform draws.
    count, dimensions : int
        Number of points and of parameters, > 0.
    seed : int
        The scrambling or drawing seed.
    rows : (int, int), optional
        ``0 <= start <= stop <= count``. Sobol' and Halton skip to ``start``
        (``fast_forward``); ``random`` advances its generator by the draws before it
        (one 64-bit draw per number); a Latin hypercube, a whole of ``count`` points,
        is drawn whole and cut.
    """
    start, stop = rows if rows is not None else (0, count)
    if method == "random":
        bits = np.random.PCG64(seed)           # default_rng(seed)'s generator
        bits.advance(start * dimensions)
        return np.random.Generator(bits).random((stop - start, dimensions))
    from scipy.stats import qmc

    engines = {"sobol": qmc.Sobol, "halton": qmc.Halton, "lhs": qmc.LatinHypercube}
    if method not in engines:
        raise ValueError(f"unknown sampling method {method!r}")
    engine = engines[method](d=dimensions, seed=seed)
    points: npt.NDArray[np.float64]          # scipy ships no types: its arrays are Any
    with warnings.catch_warnings():          # Sobol' balance with a count not 2^m
        warnings.simplefilter("ignore", UserWarning)
        if method == "lhs":
            points = engine.random(count)[start:stop]
            return points
        if start:                            # scipy's Sobol' cannot skip 0 points
            engine.fast_forward(start)
        points = engine.random(stop - start)
        return points


@dataclass(frozen=True)
class Distribution:
    """One parameter's distribution: ``uniform`` on ``[low, high]``, or ``normal`` of
    ``mean`` and ``std`` truncated to ``[low, high]`` (either may be infinite)."""

    kind: str
    low: float
    high: float
    mean: float = math.nan
    std: float = math.nan

    def ppf(self, u: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
        """The values at the unit points ``u`` (the inverse CDF) [as the parameter]."""
        if self.kind == "uniform":
            return self.low + u * (self.high - self.low)
        from scipy.stats import truncnorm

        a, b = (self.low - self.mean) / self.std, (self.high - self.mean) / self.std
        values: npt.NDArray[np.float64] = truncnorm.ppf(u, a, b, loc=self.mean, scale=self.std)
        return values                        # scipy ships no types: its arrays are Any


def map_points(unit: npt.NDArray[np.float64],
               distributions: list[Distribution]) -> list[npt.NDArray[np.float64]]:
    """Each column of the unit points through its parameter's distribution."""
    return [distribution.ppf(unit[:, j]) for j, distribution in enumerate(distributions)]
