"""The ride's transmissibilities against frequency, log-log."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from .draw import drawing, new_figure, save


@drawing
def plot_ride(result: Mapping[str, Any], fmt: str) -> bytes:
    """Panels of |output| per metre of road height against frequency [Hz]: body and seat
    accelerations, suspension travel, and (4-DOF) dynamic tyre loads."""
    curves = result["transmissibility"]
    tyres = curves["front_tyre_load"] is not None
    figure, axes = new_figure(rows=3 if tyres else 2)
    f = result["frequency"]
    panels = [
        (axes[0], [("bounce Z''", curves["bounce_acceleration"]),
                   ("pitch theta'' [rad/s^2 per m]", curves["pitch_acceleration"]),
                   *((f"seat {name}", values) for name, values in curves["seats"].items())],
         "acceleration [m/s^2 per m]"),
        (axes[1], [("front", curves["front_suspension_travel"]),
                   ("rear", curves["rear_suspension_travel"])], "suspension travel [m per m]"),
    ]
    if tyres:
        panels.append((axes[2], [("front", curves["front_tyre_load"]),
                                 ("rear", curves["rear_tyre_load"])],
                       "dynamic tyre load [N per m]"))
    for ax, lines, ylabel in panels:
        for label, values in lines:
            ax.loglog(f, values, label=label)
        ax.set_ylabel(ylabel, fontsize=8)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    axes[-1].set_xlabel("frequency f [Hz]")
    road = result["road"]
    surface = (f"ISO 8608 class {road['class']}" if road["class"] is not None
               else f"Gd(n0) = {road['roughness']:.3g} m^3, w = {road['waviness']:g}")
    axes[0].set_title(f"Transmissibility per metre of road height ({result['model']}, "
                      f"V = {road['speed']:g} m/s; {surface})", fontsize=10)
    figure.tight_layout()
    return save(figure, fmt)
