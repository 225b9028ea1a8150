"""Published data of [1]: Table 1's vehicles, Table 2's brake ratios, the study grid.

Units are SI. Table 1 prints damping as "N/ms" (it is N s/m) and the pitch inertia
as "25400 N/m^2": a weight moment of inertia ``W k^2`` [N m^2], so the mass moment
of inertia is ``25400/g = 2590.1 kg m^2`` (radius of gyration 1.30 m, dynamic index
1.01). Table 2's axle forces add up to about 1000 N, not to the 9000 N of the 0.6 g
stop of the text: only its ratios are used. See ``docs/ERRATA.md``.

References
----------
.. [1] "The effect of suspension geometry on a vehicle ride characteristics during
   deceleration and acceleration", Tables 1 and 2.
"""

from __future__ import annotations

import itertools
import math
from typing import TYPE_CHECKING, Any

from service.lazy import numpy as np

from .attitude import steady_state
from .geometry import Constant
from .params import STANDARD_GRAVITY, Axle, Body, Load, Vehicle
from .springs import Linear
from .sweep import grid

if TYPE_CHECKING:
    from .values import Value

__all__ = [
    "WEIGHT", "PITCH_INERTIA", "TABLE1", "TABLE2_FORCE_RATIOS", "STUDY_DERIVATIVES",
    "STUDY_ACCELERATION_G", "STUDY_ASSUMPTIONS", "table1_vehicle", "study_grid", "study",
]

#: Vehicle weight W [N] (Table 1).
WEIGHT = 15000.0
#: Pitch mass moment of inertia I_y = 25400 N m^2 / g [kg m^2] (Table 1, erratum 9).
PITCH_INERTIA = 25400.0 / STANDARD_GRAVITY
#: Deceleration of the paper's study [g] (negative: braking).
STUDY_ACCELERATION_G = -0.6
#: Table 2's brake force ratios lambda = Fx1/Fx2 [-].
TABLE2_FORCE_RATIOS = (1.0, 1.2, 1.4, 1.5, 1.7)
#: The suspension derivatives of the study, front and rear alike [-].
STUDY_DERIVATIVES = (-0.5, 0.0, 0.5)

#: Table 1, per system: stiffnesses [N/m], damping [N s/m], lengths [m].
TABLE1 = {
    "conventional": {
        "front_stiffness": 42000.0, "rear_stiffness": 60000.0, "coupling_stiffness": 0.0,
        "front_damping": 8000.0, "rear_damping": 9000.0,
        "a": 1.2, "b": 1.4, "wheelbase": 2.6, "cg_height": 0.6,
    },
    "coupled": {
        "front_stiffness": 30000.0, "rear_stiffness": 40000.0, "coupling_stiffness": 16000.0,
        "front_damping": 8000.0, "rear_damping": 9000.0,
        "a": 1.2, "b": 1.4, "wheelbase": 2.6, "cg_height": 0.6,
    },
}


def study_grid() -> Any:
    """The 90 cases of the paper's study as ``(system, lambda, dXdZ1, dXdZ2)`` tuples."""
    return list(itertools.product(
        TABLE1, TABLE2_FORCE_RATIOS, STUDY_DERIVATIVES, STUDY_DERIVATIVES
    ))


#: The study's stated assumptions (returned with its cases).
STUDY_ASSUMPTIONS = {
    "longitudinal_force": STUDY_ACCELERATION_G * WEIGHT,
    "acceleration_g": STUDY_ACCELERATION_G,
    "weight": WEIGHT,
    "force_ratio_definition": "lambda = Fx1/Fx2 (front over rear, the paper's Table 2); "
                              "Fx1 = lambda Fx/(1+lambda)",
    "force_ratios": list(TABLE2_FORCE_RATIOS),
    "derivatives": list(STUDY_DERIVATIVES),
    "equations": "corrected; see docs/ERRATA.md",
    "table1": TABLE1,
}


def table1_vehicle(system: str, front_derivative: Value = 0.0,
                   rear_derivative: Value = 0.0) -> Vehicle:
    """Table 1's vehicle of ``system`` with the given derivatives [-] (floats or arrays)."""
    t = TABLE1[system]
    return Vehicle(
        Body(t["a"], t["b"], t["cg_height"], WEIGHT / STANDARD_GRAVITY, PITCH_INERTIA),
        Axle(Linear(t["front_stiffness"]), Constant(front_derivative), t["front_damping"]),
        Axle(Linear(t["rear_stiffness"]), Constant(rear_derivative), t["rear_damping"]),
        t["coupling_stiffness"])


def study() -> list[dict[str, Any]]:
    """The paper's 90 cases, recomputed with the corrected equations.

    Each case: ``system``, ``force_ratio``, ``front_derivative``, ``rear_derivative``,
    ``bounce`` [m], ``pitch`` [rad], ``pitch_deg`` [deg],
    ``effectiveness_front_percent`` and ``effectiveness_rear_percent`` [%].
    """
    cases = []
    for system in TABLE1:
        ratios, fronts, rears = grid([np.asarray(TABLE2_FORCE_RATIOS),
                                      np.asarray(STUDY_DERIVATIVES),
                                      np.asarray(STUDY_DERIVATIVES)])
        load = Load.split(STUDY_ACCELERATION_G * WEIGHT, force_ratio=ratios)
        r = steady_state(table1_vehicle(system, fronts, rears), load)
        for i in range(ratios.size):
            cases.append({
                "system": system,
                "force_ratio": float(ratios[i]),
                "front_derivative": float(fronts[i]),
                "rear_derivative": float(rears[i]),
                "bounce": float(r["bounce"][i]),
                "pitch": float(r["pitch"][i]),
                "pitch_deg": math.degrees(r["pitch"][i]),
                "effectiveness_front_percent": float(r["front_effectiveness"][i]),
                "effectiveness_rear_percent": float(r["rear_effectiveness"][i]),
            })
    return cases
