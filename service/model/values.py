"""The model's value types, at the bottom of the model: it imports no model module.

Every model module takes :data:`Value` and :data:`FloatArray` from here, so that the
modules that define parameters (``params``), geometry and springs need not import
each other for their annotations. They are names for the type checker alone: numpy
is not imported at run time (start-up loads it on first use, ``service.lazy``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, TypeAlias

if TYPE_CHECKING:
    import numpy as np
    import numpy.typing as npt

    #: A numpy array of floats (a sweep's values, a time series, a matrix).
    FloatArray: TypeAlias = npt.NDArray[np.floating[Any]]
    #: A model parameter: one number, or one per point of a sweep, a batch or a column.
    Value: TypeAlias = float | FloatArray

__all__ = ["FloatArray", "Value"]
