"""The symmetric split of a nonlinear car's pitch is solved only when an output needs it.

The split costs solves of its own (two per point uncoupled, four coupled); the pitch,
bounce and every other output come from the full car's solve alone. Counted by
wrapping the equilibrium solver; the values compared with the split's own run (which
tests/steady_state/test_equilibrium.py checks against independent solves).
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np
import pytest

from service.model import attitude
from service.model.geometry import Constant, Curve
from service.model.params import Axle, Body, Load, Vehicle
from service.model.quantities import OUTPUTS, needs_split
from service.model.springs import Curve as SpringCurve
from service.model.springs import Linear, Stop, WithStops, spring_parameters
from service.model.symmetric_split import Remembered, split_axles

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


# --- which springs the split remembers: every parameter a float, found by the fields ---

def _sentinels(cls):
    """An instance of a spring or stop dataclass whose every field holds its own object."""
    return cls(*(object() for _ in fields(cls)))


@pytest.mark.parametrize("cls", [Linear, Stop])
def test_every_field_of_a_spring_or_stop_is_a_parameter(cls):
    spring = _sentinels(cls)
    assert spring_parameters(spring) == [getattr(spring, f.name) for f in fields(cls)]


def test_the_parameters_reach_into_the_springs_and_stops_held():
    inner, bump, rebound = _sentinels(Linear), _sentinels(Stop), _sentinels(Stop)
    found = spring_parameters(WithStops(inner, bump, rebound))
    assert found == [*spring_parameters(inner), *spring_parameters(bump),
                     *spring_parameters(rebound)]
    assert spring_parameters(WithStops(inner)) == spring_parameters(inner)   # no stops
    # a curve's points are a table, one array for every point: no parameter of a sweep
    assert spring_parameters(SpringCurve([-0.05, 0.0, 0.05], [-2000.0, 0.0, 2500.0])) == []


def test_a_new_spring_field_swept_is_not_taken_for_a_point():
    @dataclass(frozen=True)
    class Preloaded(Linear):
        preload: object = 0.0

    def remembered(spring):
        car = Vehicle(BODY, Axle(WithStops(spring, bump=Stop(0.03, 1e5)), Constant(0.3)),
                      Axle(Linear(30000.0), Constant(-0.2)))
        return [type(axle.spring) is Remembered for axle in split_axles(car)]

    assert remembered(Preloaded(40000.0, 150.0)) == [True, True, True, True]
    assert remembered(Preloaded(40000.0, np.array([0.0, 150.0]))) == [False] * 4
