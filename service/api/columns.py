"""Evaluating column arrays (sweep grids, column requests) with located 422s."""

from __future__ import annotations

from service.lazy import numpy as np
from service.model import ModelInputError
from service.model.sweep import evaluate

from .problems import model_error

__all__ = ["array_leaves", "evaluate_located"]


def array_leaves(data: dict, prefix: str = "") -> dict[str, np.ndarray]:
    """Every list of numbers in nested ``data``, by dotted path, as a float array."""
    leaves = {}
    for key, value in data.items():
        if isinstance(value, dict):
            leaves.update(array_leaves(value, f"{prefix}{key}."))
        elif isinstance(value, list):
            leaves[prefix + key] = np.asarray(value, dtype=float)
    return leaves


def evaluate_located(body: dict, columns: dict[str, np.ndarray], prefix: tuple, what: str):
    """:func:`service.model.sweep.evaluate`, its errors naming the first bad ``what``.

    ``prefix`` locates ``body`` in the request (``("base",)`` for a sweep); ``what``
    names a point ("grid point", "row") in the message, with its column values.
    """
    try:
        return evaluate(body, columns)
    except ModelInputError as exc:
        index = exc.index or 0
        point = ", ".join(f"{path}={values[index]:g}" for path, values in columns.items())
        problem = model_error(exc, prefix=prefix)
        problem.detail = f"{what} {index} ({point}): {exc}"
        raise problem from None
