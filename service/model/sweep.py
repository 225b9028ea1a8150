"""Cartesian parameter grids, flattened so that one vectorized call evaluates them."""

from __future__ import annotations

from service.lazy import numpy as np

__all__ = ["axis_values", "grid"]


def axis_values(values=None, start=None, stop=None, num=None) -> np.ndarray:
    """An axis as a float array: ``values``, or ``num`` points from ``start`` to ``stop``."""
    if values is not None:
        return np.asarray(values, dtype=float)
    return np.linspace(start, stop, num)


def grid(axes: list[np.ndarray]) -> list[np.ndarray]:
    """Flattened Cartesian product of the axes, the first axis varying slowest."""
    return [mesh.ravel() for mesh in np.meshgrid(*axes, indexing="ij")]
