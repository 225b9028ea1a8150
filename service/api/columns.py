"""Evaluating column arrays (sweep grids, column requests) with located 422s."""

from __future__ import annotations

from schemas.fields import with_values
from service.lazy import numpy as np
from service.model.attitude import steady_state
from service.model.errors import ModelInputError

from .adapters import steady_state_params
from .problems import model_error

__all__ = ["evaluate_located"]


def evaluate_located(data: dict, columns: dict[str, np.ndarray], prefix: tuple, what: str,
                     offset: int = 0):
    """The steady state of request ``data`` with each dotted path of ``columns`` set to
    its array: ``(vehicle, load, result)``, in one vectorized call.

    A model error becomes a 422 naming the first bad ``what`` ("grid point", "row")
    with its column values; ``prefix`` locates ``data`` in the request (``("base",)``
    for a sweep); ``offset`` is the index of the columns' first element in the whole
    (a chunk of a job names the point as the whole request would).
    """
    try:
        vehicle, load = steady_state_params(with_values(data, columns))
        return vehicle, load, steady_state(vehicle, load)
    except ModelInputError as exc:
        index = exc.index or 0
        point = ", ".join(f"{path}={values[index]:g}" for path, values in columns.items())
        problem = model_error(exc, prefix=prefix)
        problem.detail = f"{what} {index + offset} ({point}): {exc}"
        raise problem from None
