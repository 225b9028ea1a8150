"""Brake balance: the axles' adhesion utilisation against the braking rate, with the
line k = z and the bounds of UN ECE R13 Annex 10."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from service.model.braking import FRONT_ABOVE_REAR, K_LINE

from .draw import drawing, new_figure, save


@drawing
def plot_braking(result: Mapping[str, Any], fmt: str) -> bytes:
    """Draw f1 and f2 against z, k = z, the k-line bound and the category's band.

    Parameters
    ----------
    result : dict
        The answer of :func:`service.model.braking.brake_balance`.
    fmt : {'svg', 'png'}
        The image format.
    """
    z = np.asarray(result["deceleration"])
    utilisation = result["adhesion_utilisation"]
    category = result["regulation"]["category"]
    rule = FRONT_ABOVE_REAR[category]
    line = K_LINE
    figure, (axes,) = new_figure()

    axes.axvspan(rule["from"], rule["to"], color="tab:green", alpha=0.07,
                 label=f"{category}: front above rear, z {rule['from']:g} to {rule['to']:g}")
    for failure in result["regulation"]["failures"]:
        axes.axvspan(failure["from"], failure["to"], ymax=0.03, color="tab:red", alpha=0.8)
    top = max(float(z.max()), rule["to"])
    axes.plot([0, top], [0, top], color="grey", linewidth=1, label="k = z (ideal)")
    # the k-line: z >= z0 + slope (k - k_min), i.e. k <= k_min + (z - z0)/slope
    rates = np.array([line["z0"] + line["slope"] * (k - line["k_min"])
                      for k in (line["k_min"], line["k_max"])])
    axes.plot(rates, [line["k_min"], line["k_max"]], color="black", linestyle="--",
              linewidth=1, label=f"R13 k-line: z = {line['z0']:g} + {line['slope']:g} "
                                 f"(k - {line['k_min']:g})")
    if rule["inversion"] is not None:
        low, high = rule["inversion"]
        axes.plot([low, high], [low + rule["margin"], high + rule["margin"]], color="black",
                  linestyle=":", linewidth=1.5,
                  label=f"inversion limit k = z + {rule['margin']:g}")
    axes.plot(z, utilisation["front"], marker="o", markersize=3, label="front f1")
    axes.plot(z, utilisation["rear"], marker="o", markersize=3, label="rear f2")
    critical = result["critical_deceleration"]
    if critical is not None and critical <= top:
        axes.axvline(critical, color="tab:purple", linewidth=1, linestyle="-.",
                     label=f"z* = {critical:.3g} (both lock)")
    verdict = "passes" if result["regulation"]["passes"] else "fails (red: failing rates)"
    axes.set_title(f"Adhesion utilisation; UN ECE R13 {category} {verdict}", fontsize=11)
    axes.set_xlabel("braking rate z [g]")
    axes.set_ylabel("adhesion utilisation k [-]")
    axes.set_xlim(0, top)
    highest = max(float(np.max(utilisation["front"])), float(np.max(utilisation["rear"])))
    axes.set_ylim(0, 1.05 * max(top, min(highest, 1.5 * top)))
    axes.grid(True, alpha=0.3)
    axes.legend(fontsize=7, loc="upper left")
    figure.tight_layout()
    return save(figure, fmt)
