"""Modes of inputs so extreme that the arithmetic overflows: a model error, never NaN."""

from __future__ import annotations

import pytest

from service.model import ModelInputError
from service.model.dynamics import modes, ride_indices

# The fuzzer's case: 1e308 kg on a 5e-324 m lever arm with a 5e-324 kg m^2 inertia
EXTREME = {"mass": 1.2255804607085001e308, "pitch_inertia": 5e-324, "a": 0.05, "b": 5e-324,
           "front_stiffness": 1.2, "rear_stiffness": 0.7}


@pytest.mark.parametrize("damping", [0.0, 100.0])
def test_overflowing_modes_are_a_model_error(damping):
    with pytest.raises(ModelInputError, match="overflow"):
        modes(**EXTREME, front_damping=damping, rear_damping=damping)
    with pytest.raises(ModelInputError, match="overflow"):
        ride_indices(**EXTREME)


def test_physical_inputs_still_give_modes():
    # M = 1600 kg, I = 1600*0.95^2 kg m^2, a = 1.3 m, b = 1.6 m: finite, as before
    result = modes(mass=1600.0, pitch_inertia=1600.0 * 0.95**2, a=1.3, b=1.6,
                   front_stiffness=38000.0, rear_stiffness=34000.0)
    assert all(mode.natural_frequency > 0 for mode in result)
