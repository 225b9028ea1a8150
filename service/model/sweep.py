"""Cartesian parameter grids, flattened so that one vectorized call evaluates them."""

from __future__ import annotations

from typing import Any

from service.lazy import numpy as np

__all__ = ["axis_values", "grid"]


def axis_values(values: Any = None, start: float | None = None, stop: float | None = None,
                num: int | None = None) -> np.ndarray:
    """An axis as a float array: ``values``, or ``num`` points from ``start`` to ``stop``."""
    if values is not None:
        return np.asarray(values, dtype=float)
    if start is None or stop is None or num is None:
        raise ValueError("give values, or start, stop and num")
    return np.linspace(start, stop, num)


def grid(axes: list[np.ndarray]) -> list[np.ndarray]:
    """Flattened Cartesian product of the axes, the first axis varying slowest."""
    return [mesh.ravel() for mesh in np.meshgrid(*axes, indexing="ij")]
