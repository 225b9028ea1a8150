"""Cartesian parameter grids over a request's numbers, evaluated in one vectorized call."""

from __future__ import annotations

from service.lazy import numpy as np

from .attitude import first_true_index, steady_state
from .inputs import steady_state_inputs

__all__ = ["axis_values", "first_out_of_bounds", "grid", "evaluate"]


def axis_values(values=None, start=None, stop=None, num=None) -> np.ndarray:
    """An axis as a float array: ``values``, or ``num`` points from ``start`` to ``stop``."""
    if values is not None:
        return np.asarray(values, dtype=float)
    return np.linspace(start, stop, num)


def first_out_of_bounds(values: np.ndarray, gt=None, ge=None, lt=None, le=None):
    """Index of the first value outside the bounds (``> gt``, ``>= ge``, ...), else None."""
    bad = ~np.isfinite(values)
    if gt is not None:
        bad |= ~(values > gt)
    if ge is not None:
        bad |= ~(values >= ge)
    if lt is not None:
        bad |= ~(values < lt)
    if le is not None:
        bad |= ~(values <= le)
    return first_true_index(bad)


def grid(axes: list[np.ndarray]) -> list[np.ndarray]:
    """Flattened Cartesian product of the axes, the first axis varying slowest."""
    return [mesh.ravel() for mesh in np.meshgrid(*axes, indexing="ij")]


def _set(body: dict, path: str, value) -> None:
    *parents, last = path.split(".")
    node = body
    for key in parents:
        node = node[key]
    node[last] = value


def _copy_dicts(tree: dict) -> dict:
    """A copy of the nested dicts of ``tree``, sharing its leaves (no deep copy of lists)."""
    return {k: _copy_dicts(v) if isinstance(v, dict) else v for k, v in tree.items()}


def evaluate(body: dict, columns: dict[str, np.ndarray]):
    """Steady state of ``body`` with each dotted path of ``columns`` set to its array.

    Returns ``(inputs, result)`` of :func:`steady_state_inputs` and
    :func:`service.model.attitude.steady_state`; a :class:`ModelInputError` carries
    the flat ``index`` of the first invalid point.
    """
    body = _copy_dicts(body)
    for path, values in columns.items():
        _set(body, path, values)
    inputs = steady_state_inputs(body)
    return inputs, steady_state(**inputs)


