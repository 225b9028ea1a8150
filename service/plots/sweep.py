"""A sweep as curves: output ``y`` against axis ``x``, one curve per ``series`` value."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    import numpy.typing as npt

from .draw import Curve, draw, drawing
from .labels import label, unit


def _fixed(base: Mapping[str, Any], parameters: Mapping[str, npt.NDArray[np.float64]], x: str,
           series: str | None) -> str:
    """The fixed parameters of the plot, for its subtitle."""
    suspension, longitudinal = base["suspension"], base["longitudinal"]
    parts = {"suspension.type": suspension["type"]}
    for section, values in (("longitudinal", longitudinal),
                            ("suspension.front", suspension["front"]),
                            ("suspension.rear", suspension["rear"])):
        for key in ("force", "acceleration_g", "force_ratio", "front_fraction", "front_force",
                    "rear_force", "derivative"):
            if values.get(key) is not None:
                parts[f"{section}.{key}"] = values[key]
    for path, values in parameters.items():
        if path not in (x, series):
            parts[path] = values[0]
        else:
            parts.pop(path, None)
    return ", ".join(f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}"
                     for k, v in parts.items())


@drawing
def plot_sweep(parameters: Mapping[str, npt.NDArray[np.float64]],
               values: npt.NDArray[np.float64], *, x: str, y: str, series: str | None,
               base: Mapping[str, Any], fmt: str) -> bytes:
    """Draw the sweep; ``parameters`` are the grid columns, ``values`` the output ``y``."""
    xs = parameters[x]
    if series is None:
        curves = [Curve(xs, values)]
    else:
        curves = []
        for level in np.unique(parameters[series]):
            mask = parameters[series] == level
            curves.append(Curve(xs[mask], values[mask], f"{series} = {level:g} [{unit(series)}]"))
    return draw(curves, xlabel=label(x), ylabel=label(y), title=f"{y} against {x}",
                subtitle="fixed: " + _fixed(base, parameters, x, series), fmt=fmt)
