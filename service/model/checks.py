"""The checks of a steady state: every result finite, every wheel on the ground.

:func:`service.model.attitude.steady_state` runs them on its results before it
answers, so that an overflow or a lifted wheel is refused with the point it happens at.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from service.lazy import numpy as np

from .errors import ModelInputError, first_false_index, first_true_index

if TYPE_CHECKING:
    from .values import FloatArray

__all__ = ["UNDEFINED_WHEN_ZERO", "check_finite", "check_wheel_loads"]


#: Results that are NaN by definition where their denominator is zero (theta0, Fx, Fy, a
#: roll stiffness) or where the weight is unknown (wheel loads, gradients).
UNDEFINED_WHEN_ZERO = frozenset(
    {"front_effectiveness", "rear_effectiveness", "front_anti_percent", "rear_anti_percent",
     "front_wheel_load", "rear_wheel_load", "pitch_gradient", "bounce_gradient",
     "front_utilisation", "rear_utilisation", "lltd_front_percent",
     "roll_stiffness_front_percent"}
)


#: Elements of a result array above which :func:`_arrays_finite` checks each array on
#: its own: stacking copies every result, a cost that grows with the array while the
#: two numpy calls per result it saves do not.
_STACK_ELEMENTS = 4096


def _arrays_finite(result: Mapping[str, Any]) -> bool:
    """Whether every result is finite (the ratios of :data:`UNDEFINED_WHEN_ZERO` not
    infinite): short arrays stacked and checked in two numpy calls rather than two
    per result, long ones each on its own (no copy)."""
    strict: list[FloatArray] = []
    ratios: list[FloatArray] = []
    for name, value in result.items():
        undefined = name in UNDEFINED_WHEN_ZERO
        if type(value) is float:
            if math.isinf(value) if undefined else not math.isfinite(value):
                return False
        else:
            (ratios if undefined else strict).append(value)
    if max(map(np.size, strict + ratios), default=0) > _STACK_ELEMENTS:
        return (all(np.isfinite(v).all() for v in strict)
                and not any(np.isinf(v).any() for v in ratios))
    try:                    # arrays of one shape (the usual case): stacked in one call
        stacked = np.array(strict, dtype=float), np.array(ratios, dtype=float)
    except ValueError:      # of several shapes: flattened
        stacked = (np.concatenate([np.ravel(v) for v in strict] or [np.empty(0)]),
                   np.concatenate([np.ravel(v) for v in ratios] or [np.empty(0)]))
    return bool(np.isfinite(stacked[0]).all() and not np.isinf(stacked[1]).any())


def check_finite(result: Mapping[str, Any]) -> None:
    """Raise :class:`ModelInputError` if inputs of extreme magnitude overflowed.

    Every result must be finite, except the ratios of :data:`UNDEFINED_WHEN_ZERO`,
    which are NaN (not infinite) where their denominator vanishes.
    """
    if type(result.get("pitch")) is np.ndarray:    # arrays: all at once
        if _arrays_finite(result):
            return
    else:
        try:           # one point, all finite: the usual case (a sum keeps a NaN or
            if math.isfinite(sum(result.values())):       # an infinity of a term)
                return
        except (TypeError, ValueError):    # arrays among the results
            if _arrays_finite(result):
                return
    for name, value in result.items():
        if type(value) is float:            # one point: plain floats, no numpy
            index = 0 if (math.isinf(value) if name in UNDEFINED_WHEN_ZERO
                          else not math.isfinite(value)) else None
        elif name in UNDEFINED_WHEN_ZERO:      # arrays: located only when one is bad
            infinite = np.isinf(value)
            index = first_true_index(infinite) if infinite.any() else None
        else:
            finite = np.isfinite(value)
            index = None if finite.all() else first_false_index(finite)
        if index is not None:
            raise ModelInputError(
                f"the inputs are of a magnitude that makes {name} overflow to a "
                "non-finite number; use physical values",
                index=index,
            )


def check_wheel_loads(result: Mapping[str, Any]) -> None:
    """Raise :class:`ModelInputError` naming the axle where a wheel lifts off."""
    for axle in ("front", "rear"):
        index = first_true_index(result[f"{axle}_wheel_load"] < 0.0)   # NaN (unknown): no
        if index is not None:
            raise ModelInputError(
                f"the {axle} wheels would lift off (negative wheel load): the load "
                "transfer exceeds the static axle load", parameter=axle, index=index)
