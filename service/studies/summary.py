"""Summary statistics of output columns."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from service.lazy import numpy as np

if TYPE_CHECKING:
    import numpy.typing as npt

__all__ = ["STATISTICS", "summarize"]

#: The statistics of a column, in answer order.
STATISTICS = ("mean", "std", "min", "max", "p05", "p50", "p95")


def summarize(values: npt.ArrayLike) -> dict[str, float | None]:
    """Mean, standard deviation (population, ``ddof = 0``), min, max and the 5th, 50th
    and 95th percentiles (numpy's linear interpolation) of the defined (not NaN)
    values; each None when none is defined."""
    array = np.asarray(values, dtype=float)
    defined = array[~np.isnan(array)]
    if defined.size == 0:
        return dict.fromkeys(STATISTICS)
    p05, p50, p95 = np.percentile(defined, [5.0, 50.0, 95.0])
    numbers = (defined.mean(), defined.std(), defined.min(), defined.max(), p05, p50, p95)
    return {name: (float(v) if math.isfinite(v) else None)
            for name, v in zip(STATISTICS, numbers)}
