"""The model's one exception, and helpers that locate the first bad point of an array."""

from __future__ import annotations

from typing import Any

from service.lazy import numpy as np

__all__ = ["ModelInputError", "first_true_index", "first_false_index"]


class ModelInputError(ValueError):
    """Inputs outside the model's domain.

    ``parameter`` names the offending model parameter by its path in the parameter
    objects of :mod:`service.model.params` (``"coupling_stiffness"``,
    ``"body.wheelbase"``, ``"front.spring"``, ``"load"``); ``""`` when no single
    parameter is at fault. The service maps it to the request field (the problem's
    ``loc``). ``index`` is the flat position of the first offending point when the
    parameters are arrays (a sweep), else None.
    """

    def __init__(self, message: str, parameter: str = "", index: int | None = None) -> None:
        super().__init__(message)
        self.parameter = parameter
        self.index = index


def first_true_index(bad: Any) -> int | None:
    """Flat index of the first True in ``bad`` (bool or bool array), else None."""
    if isinstance(bad, (bool, np.bool_)):
        return 0 if bad else None
    flat = np.flatnonzero(np.ravel(bad))
    return int(flat[0]) if flat.size else None


def first_false_index(ok: Any) -> int | None:
    """Flat index of the first False in ``ok`` (bool or bool array), else None."""
    if isinstance(ok, (bool, np.bool_)):
        return None if ok else 0
    return first_true_index(np.logical_not(ok))
