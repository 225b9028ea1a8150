"""The paper's Figures 3-16, redrawn from its study with the corrected equations."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from .draw import Curve, draw, drawing

__all__ = ["FIGURES", "paper_figure"]

_QUANTITY = {"bounce": ("bounce", "steady-state bounce Z [mm]", 1000.0),
             "pitch": ("pitch_deg", "steady-state pitch theta [deg]", 1.0)}


def _spec() -> dict[int, tuple[str, str, float | None]]:
    figures: dict[int, tuple[str, str, float | None]] = {}
    for system, offset in (("conventional", 3), ("coupled", 10)):
        for k, quantity in enumerate(("bounce", "pitch")):
            for j, front in enumerate((-0.5, 0.0, 0.5)):
                figures[offset + 3 * k + j] = (system, quantity, front)
        figures[offset + 6] = (system, "effectiveness", None)
    return figures


#: Figure number -> (system, quantity, front derivative or None).
FIGURES = _spec()


@drawing
def paper_figure(number: int, cases: list[Mapping[str, Any]], fmt: str = "svg") -> bytes:
    """Draw Figure ``number`` (3-16) from the study's ``cases``."""
    system, quantity, front = FIGURES[number]
    rows = [c for c in cases if c["system"] == system]
    ratio_label = "brake force ratio lambda = Fx1/Fx2 [-]"
    if quantity == "effectiveness":
        curves = []
        for axle, key in (("front", "effectiveness_front_percent"),
                          ("rear", "effectiveness_rear_percent")):
            for value in (-0.5, 0.5):
                own = [c for c in rows if c[f"{axle}_derivative"] == value
                       and c["front_derivative" if axle == "rear" else "rear_derivative"] == 0.0]
                curves.append(Curve([c["force_ratio"] for c in own], [c[key] for c in own],
                                    f"{axle}, dX/dZ = {value:g}"))
        return draw(curves, xlabel=ratio_label, ylabel="effectiveness of the geometry [%]",
                    title=f"Fig. {number}: effectiveness of pitch attitude, {system} system",
                    fmt=fmt)
    key, ylabel, scale = _QUANTITY[quantity]
    curves = []
    for rear in (-0.5, 0.0, 0.5):
        own = [c for c in rows if c["front_derivative"] == front and c["rear_derivative"] == rear]
        curves.append(Curve([c["force_ratio"] for c in own], [c[key] * scale for c in own],
                            f"dX/dZ|2 = {rear:g}"))
    return draw(curves, xlabel=ratio_label, ylabel=ylabel,
                title=f"Fig. {number}: steady-state {quantity}, {system} system, "
                      f"dX/dZ|1 = {front:g}", fmt=fmt)
