"""The symmetric split of a nonlinear car's pitch is solved only when an output needs it.

The split costs solves of its own (two per point uncoupled, four coupled); the pitch,
bounce and every other output come from the full car's solve alone. Counted by
wrapping the equilibrium solver; the values compared with the split's own run (which
tests/model/test_equilibrium.py checks against independent solves).
"""

from __future__ import annotations

import numpy as np
import pytest

from service.model import attitude
from service.model.geometry import Constant, Curve
from service.model.params import Axle, Body, Load, Vehicle
from service.model.quantities import OUTPUTS, needs_split
from service.model.springs import Linear, Stop, WithStops

BODY = Body(1.2, 1.4, 0.6)
FORCES = np.linspace(-12000.0, 4000.0, 7)
LOAD = Load(0.7 * FORCES, 0.3 * FORCES)
SPLIT_KEYS = ("theta0", "theta1", "theta2", "front_effectiveness", "rear_effectiveness")


def vehicle(kc: float, rear_geometry=None) -> Vehicle:
    return Vehicle(BODY, Axle(WithStops(Linear(40000.0), bump=Stop(0.03, 1e5)), Constant(0.3)),
                   Axle(WithStops(Linear(30000.0), rebound=Stop(0.02, 5e4)),
                        rear_geometry or Constant(-0.2)), kc)


@pytest.fixture
def solves(monkeypatch):
    calls = []
    original = attitude.solve_axles

    def counted(*args):
        calls.append(1)
        return original(*args)

    monkeypatch.setattr(attitude, "solve_axles", counted)
    return calls


@pytest.mark.parametrize("kc,with_split", [(0.0, 2), (5000.0, 4)], ids=["uncoupled", "coupled"])
def test_the_split_is_solved_only_when_asked(solves, kc, with_split):
    full = attitude.steady_state(vehicle(kc), LOAD)
    assert len(solves) == with_split
    solves.clear()
    bare = attitude.steady_state(vehicle(kc), LOAD, split=False)
    assert len(solves) == 1
    assert not set(SPLIT_KEYS) & set(bare)
    assert set(bare) == set(full) - set(SPLIT_KEYS)
    for key, value in bare.items():
        np.testing.assert_array_equal(value, full[key], err_msg=key)


def test_a_coupled_car_with_a_derivative_curve_still_solves_the_split(solves):
    # its net rates with the geometry off differ from the full car's, so the split's
    # solves keep their checks
    curve = Curve([-0.1, 0.1], [-0.3, 0.1])
    attitude.steady_state(vehicle(5000.0, curve), LOAD, split=False)
    assert len(solves) == 4


def test_which_outputs_need_the_split():
    assert needs_split(None)
    assert not needs_split(["pitch", "bounce", "front.deflection", "gradients.pitch_deg_per_g"])
    for path in ("pitch_components.load_transfer", "pitch_components.front_geometry",
                 "pitch_components.rear_geometry", "effectiveness.front_percent",
                 "effectiveness.rear_percent"):
        assert needs_split(["pitch", path]), path
    assert sum(needs_split([path]) for path in OUTPUTS) == 5
