"""Sampled designs of the 2-DOF body or the 4-DOF half car, as arrays of
:func:`service.model.systems.ride_system`'s keywords (one value per design)."""

from __future__ import annotations

import numpy as np


def design_arrays(four_dof: bool, count: int, seed: int, least_damping: float = 1e3) -> dict:
    """``count`` designs drawn uniformly (seeded); dampers from ``least_damping`` to 6 kN s/m."""
    rng = np.random.default_rng(seed)
    given = {"mass": rng.uniform(1000, 2000, count),
             "pitch_inertia": rng.uniform(1500, 3500, count),
             "a": rng.uniform(1.0, 1.5, count), "b": rng.uniform(1.2, 1.7, count),
             "front_stiffness": rng.uniform(2e4, 5e4, count),
             "rear_stiffness": rng.uniform(2e4, 5e4, count),
             "coupling_stiffness": rng.uniform(-3e3, 3e3, count),
             "front_damping": rng.uniform(least_damping, 6e3, count),
             "rear_damping": rng.uniform(least_damping, 6e3, count)}
    if four_dof:
        given.update(front_unsprung_mass=rng.uniform(40, 90, count),
                     rear_unsprung_mass=rng.uniform(40, 90, count),
                     front_tyre_stiffness=rng.uniform(1.5e5, 3e5, count),
                     rear_tyre_stiffness=rng.uniform(1.5e5, 3e5, count),
                     front_tyre_damping=rng.uniform(0, 300, count),
                     rear_tyre_damping=rng.uniform(0, 300, count))
    return given
