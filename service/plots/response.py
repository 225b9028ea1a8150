"""A time response: bounce and pitch against time, with their steady states."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    import numpy.typing as npt

from .draw import drawing, new_figure, save


@drawing
def plot_response(time: npt.ArrayLike, bounce: npt.ArrayLike, pitch: npt.ArrayLike,
                  steady: Mapping[str, Any], fmt: str) -> bytes:
    """Two panels: bounce [mm] and pitch [deg] against time [s]; steady states dashed."""
    figure, (top, bottom) = new_figure(rows=2)
    for axes, values, scale, name, unit, key in (
            (top, bounce, 1000.0, "bounce Z (down positive)", "mm", "bounce"),
            (bottom, pitch, 180.0 / math.pi, "pitch theta (nose-up positive)", "deg", "pitch")):
        axes.plot(time, np.asarray(values) * scale, label=name)
        axes.axhline(steady[key] * scale, linestyle="--", color="grey",
                     label=f"steady state {steady[key] * scale:.3g} {unit}")
        axes.set_ylabel(f"{name} [{unit}]")
        axes.grid(True, alpha=0.3)
        axes.legend(fontsize=8)
    bottom.set_xlabel("time t [s]")
    top.set_title("Response from rest to the longitudinal force", fontsize=11)
    figure.tight_layout()
    return save(figure, fmt)
