"""Nonlinear steady state (stops, spring and derivative curves) against hand-worked
numbers, the linear closed form and scipy's root finder on independently written
equations (docs/NONLINEAR.md)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import root

from service.model import geometry, springs
from service.model.attitude import closed_form, linear_parameters, steady_state
from service.model.errors import ModelInputError
from service.model.geometry import Constant
from service.model.params import Axle, Body, Load, Vehicle
from service.model.springs import Linear, Stop, WithStops

BODY = Body(1.2, 1.4, 0.6)            # L = 2.6 m
LOAD = Load(-5250.0, -2250.0)         # Fx = -7500 N; T = Fx h/L = -1730.769 N
T = -7500.0 * 0.6 / 2.6


def car(front_spring, rear_spring, front_geometry=None, rear_geometry=None, kc=0.0):
    return Vehicle(BODY, Axle(front_spring, front_geometry or Constant(0.0)),
                   Axle(rear_spring, rear_geometry or Constant(0.0)), kc)


# Front: K1 = 40000 N/m carries S1 = -T = 1730.769 N, so d1 = 0.0432692 m without stop.
# With a bump stop of 100000 N/m at clearance c: 40000 d + 100000 (d - c) = 1730.769.
@pytest.mark.parametrize("clearance,deflection,stop", [
    (1730.769230769 / 40000, 1730.769230769 / 40000, 0.0),          # just touching
    (0.03, (1730.769230769 + 3000.0) / 140000, 100000 * ((1730.769230769 + 3000.0) / 140000
                                                        - 0.03)),     # half engaged: 379.1 N
    (0.0, 1730.769230769 / 140000, 1730.769230769 / 140000 * 100000),  # engaged from static
], ids=["touching", "engaged", "from-static"])
def test_front_bump_stop_under_braking_by_hand(clearance, deflection, stop):
    vehicle = car(WithStops(Linear(40000.0), bump=Stop(clearance, 100000.0)), Linear(40000.0))
    result = steady_state(vehicle, LOAD)
    assert result["front_deflection"] == pytest.approx(deflection, rel=1e-9)
    assert result["front_stop_force"] == pytest.approx(stop, rel=1e-9, abs=1e-9)
    assert result["rear_deflection"] == pytest.approx(T / 40000.0, rel=1e-12)
    assert result["rear_stop_force"] == 0


def test_rear_rebound_stop_under_braking_by_hand():
    # S2 = T = -1730.769 N; 40000 d + 50000 (d + 0.02) = T: d = -2730.769/90000 = -0.0303419
    vehicle = car(Linear(40000.0), WithStops(Linear(40000.0), rebound=Stop(0.02, 50000.0)))
    result = steady_state(vehicle, LOAD)
    assert result["rear_deflection"] == pytest.approx(-0.0303419, abs=1e-7)
    assert result["rear_stop_force"] == pytest.approx(50000 * (-0.0303419 + 0.02), abs=1e-2)
    assert result["pitch"] == pytest.approx((-0.0303419 - 0.0432692) / 2.6, abs=1e-7)


@pytest.mark.parametrize("kc", [0.0, 6000.0, -6000.0])
def test_the_linear_limit_equals_the_closed_form(kc):
    line = springs.Curve([-0.2, -0.05, 0.0, 0.1], [-8000.0, -2000.0, 0.0, 4000.0])
    far = Stop(1.0, 1e6)
    vehicle = car(WithStops(line, far, far), WithStops(Linear(30000.0), far, far),
                  geometry.Curve([-0.1, 0.1], [0.2, 0.2]), Constant(-0.3), kc)
    linear = car(Linear(40000.0), Linear(30000.0), Constant(0.2), Constant(-0.3), kc)
    expected = closed_form(**linear_parameters(linear, LOAD))
    result = steady_state(vehicle, LOAD)
    for key, value in expected.items():
        assert result[key] == pytest.approx(value, rel=1e-9), key


def independent_residual(d, kc, curve1, stop1, reb2, curve_x):
    """The axle equilibria written out again, for scipy."""
    d1, d2 = d
    x, f = curve1
    slope_lo, slope_hi = (f[1] - f[0]) / (x[1] - x[0]), (f[-1] - f[-2]) / (x[-1] - x[-2])
    if d1 < x[0]:
        s1 = f[0] + slope_lo * (d1 - x[0])
    elif d1 > x[-1]:
        s1 = f[-1] + slope_hi * (d1 - x[-1])
    else:
        s1 = np.interp(d1, x, f)
    s1 += stop1[1] * max(d1 - stop1[0], 0.0)
    s2 = 30000.0 * d2 + reb2[1] * min(d2 + reb2[0], 0.0)
    x1 = np.interp(d1, *curve_x)
    return [s1 + kc * d2 - (-5250.0 * x1 - T), s2 + kc * d1 - (-2250.0 * -0.2 + T)]


@pytest.mark.parametrize("kc", [4000.0, -4000.0, 15000.0])
def test_coupled_with_stops_and_curves_equals_scipy_root(kc):
    curve1 = ([-0.1, 0.0, 0.03, 0.06], [-3000.0, 0.0, 1200.0, 3600.0])
    stop1, reb2 = (0.045, 150000.0), (0.025, 80000.0)
    curve_x = ([-0.05, 0.0, 0.05], [0.05, 0.1, 0.3])
    vehicle = car(WithStops(springs.Curve(*curve1), bump=Stop(*stop1)),
                  WithStops(Linear(30000.0), rebound=Stop(*reb2)),
                  geometry.Curve(*curve_x), Constant(-0.2), kc)
    result = steady_state(vehicle, LOAD)
    expected = root(independent_residual, [0.0, 0.0], args=(kc, curve1, stop1, reb2, curve_x),
                    method="hybr", options={"xtol": 1e-13})
    # hybr may report slow progress at a kink; what counts is that its point is a root
    assert np.max(np.abs(expected.fun)) < 1e-7
    assert result["front_deflection"] == pytest.approx(expected.x[0], rel=1e-8)
    assert result["rear_deflection"] == pytest.approx(expected.x[1], rel=1e-8)
    residual = independent_residual([result["front_deflection"], result["rear_deflection"]],
                                    kc, curve1, stop1, reb2, curve_x)
    assert np.all(np.abs(residual) <= 1e-9 * 4000.0)
    components = result["theta0"] + result["theta1"] + result["theta2"]
    assert components == pytest.approx(result["pitch"], rel=1e-12)


def test_symmetric_split_is_the_paper_split_for_a_linear_car():
    # a linear car forced through the nonlinear path (a stop out of reach)
    far = Stop(5.0, 1e5)
    vehicle = car(WithStops(Linear(40000.0), far), Linear(30000.0), Constant(0.3),
                  Constant(-0.2), 5000.0)
    linear = car(Linear(40000.0), Linear(30000.0), Constant(0.3), Constant(-0.2), 5000.0)
    expected = closed_form(**linear_parameters(linear, LOAD))
    result = steady_state(vehicle, LOAD)
    for key in ("theta0", "theta1", "theta2", "front_effectiveness", "rear_effectiveness"):
        assert result[key] == pytest.approx(expected[key], rel=1e-9), key


def test_a_sweep_equals_the_points_and_is_one_evaluation():
    clearance = np.array([0.0, 0.01, 0.03, 0.05, 0.2])
    forces = np.linspace(-12000.0, 4000.0, 5)
    vehicle = car(WithStops(Linear(40000.0), bump=Stop(clearance, 100000.0)),
                  WithStops(Linear(40000.0), rebound=Stop(0.02, 50000.0)))
    load = Load(0.7 * forces, 0.3 * forces)
    swept = steady_state(vehicle, load)
    for i in range(5):
        single = steady_state(car(WithStops(Linear(40000.0), bump=Stop(clearance[i], 1e5)),
                                  WithStops(Linear(40000.0), rebound=Stop(0.02, 50000.0))),
                              Load(0.7 * forces[i], 0.3 * forces[i]))
        for key in ("front_deflection", "rear_deflection", "pitch", "front_stop_force"):
            assert swept[key][i] == pytest.approx(single[key], rel=1e-12, abs=1e-15), key


def test_a_falling_net_rate_is_refused():
    # r1 = S1 - Fx1 D1 = 40000 d + 5250 D(d): a derivative falling at -10 /m gives a net
    # rate of 40000 - 52500 < 0 on that segment.
    vehicle = car(Linear(40000.0), Linear(40000.0), geometry.Curve([-0.1, 0.1], [1.0, -1.0]))
    with pytest.raises(ModelInputError) as error:
        steady_state(vehicle, LOAD)
    assert error.value.parameter == "front"


from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

rates = st.floats(min_value=1e3, max_value=1e6)
# clearances below a micrometre are left out: there the stop's own segment is lost to
# rounding (a known limit of the segment search, see the solver's notes)
clearances = st.one_of(st.just(0.0), st.floats(min_value=1e-6, max_value=0.2))


@pytest.mark.slow  # hypothesis
@settings(max_examples=100, deadline=None)
@given(k1=rates, k2=rates, kb=rates, kr=rates, cb=clearances, cr=clearances,
       bend=st.floats(min_value=0.2, max_value=5.0), share=st.floats(0.0, 1.0))
def test_pitch_is_monotone_in_the_deceleration(k1, k2, kb, kr, cb, cr, bend, share):
    # monotone springs, no geometry: braking harder compresses the front (d1 rises) and
    # extends the rear (d2 falls), so pitch = (d2 - d1)/L falls. (With geometry the two
    # deflections may move the same way and the pitch need not be monotone.)
    curve = springs.Curve([-0.1, 0.0, 0.05], [-0.1 * k1 * bend, 0.0, 0.05 * k1])
    vehicle = car(WithStops(curve, Stop(cb, kb), Stop(cr, kr)),
                  WithStops(Linear(k2), Stop(cb, kb), Stop(cr, kr)))
    fx = np.linspace(-20000.0, 0.0, 41)
    pitch = steady_state(vehicle, Load(share * fx, (1 - share) * fx))["pitch"]
    assert np.all(np.diff(pitch) >= -1e-12 * np.abs(pitch).max())


@pytest.mark.slow  # hypothesis
@settings(max_examples=100, deadline=None)
@given(k1=rates, k2=rates, kc=st.floats(-1e6, 1e6), cb=clearances, kb=rates,
       d0=st.floats(-3.0, 3.0), d1=st.floats(-3.0, 3.0), fx=st.floats(-5e4, 5e4))
def test_finite_answers_or_a_clear_error(k1, k2, kc, cb, kb, d0, d1, fx):
    vehicle = car(WithStops(Linear(k1), bump=Stop(cb, kb)), Linear(k2),
                  geometry.Curve([-0.05, 0.05], [d0, d1]), Constant(0.1), kc)
    try:
        vehicle.check()
        result = steady_state(vehicle, Load(0.6 * fx, 0.4 * fx))
    except ModelInputError as error:
        assert error.parameter in ("front", "rear", "coupling_stiffness")
        return
    for key, value in result.items():
        assert np.isfinite(value) or key.endswith(("effectiveness", "anti_percent",
                                                   "wheel_load", "gradient")), key


def test_symmetric_split_of_an_uncoupled_car_by_hand():
    """Front bump stop engaged and a front derivative, rear linear with a derivative.
    Each axle's balance is its own: S_i(d) = Fx_i x_i - (+/-)T, so the four cases of the
    split are made of each axle solved with its geometry on and off, written out here."""
    k1, k2, kb, c, x1, x2 = 40000.0, 40000.0, 100000.0, 0.02, 0.1, -0.2
    fx1, fx2, L = -5250.0, -2250.0, 2.6

    def front(x):          # 40000 d + 100000 max(d - c, 0) = Fx1 x - T
        force = fx1 * x - T
        d = force / k1
        return d if d <= c else (force + kb * c) / (k1 + kb)

    def rear(x):           # 40000 d = Fx2 x + T
        return (fx2 * x + T) / k2

    def th(f, r):
        return (rear(x2 if r else 0.0) - front(x1 if f else 0.0)) / L

    vehicle = car(WithStops(Linear(k1), bump=Stop(c, kb)), Linear(k2),
                  Constant(x1), Constant(x2))
    result = steady_state(vehicle, LOAD)
    assert result["pitch"] == pytest.approx(th(1, 1), rel=1e-12)
    assert result["theta0"] == pytest.approx(th(0, 0), rel=1e-12)
    assert result["theta1"] == pytest.approx(
        (th(1, 0) - th(0, 0) + th(1, 1) - th(0, 1)) / 2, rel=1e-9)
    assert result["theta2"] == pytest.approx(
        (th(0, 1) - th(0, 0) + th(1, 1) - th(1, 0)) / 2, rel=1e-9)
    assert front(x1) > c and front(0.0) > c      # the stop is engaged in both cases
