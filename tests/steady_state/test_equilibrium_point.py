"""The one-point (plain float) path of the nonlinear steady state against the array
path: the same numbers and the same refusals over random cars with spring curves,
stops, derivative curves and tyres, conventional and coupled.

The array path is forced by giving the load as arrays of one point; it is itself
checked against hand-worked numbers and scipy in ``test_equilibrium.py``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from service.model import equilibrium, geometry, springs
from service.model.attitude import steady_state
from service.model.errors import ModelInputError
from service.model.geometry import Constant
from service.model.params import Axle, Body, Load, Vehicle
from service.model.springs import Linear, Stop, WithStops

rates = st.floats(min_value=1e3, max_value=1e6)
clearances = st.one_of(st.just(0.0), st.floats(min_value=1e-6, max_value=0.2))


@st.composite
def spring_curves(draw):
    """Tables through (0, 0), increasing, with 1 to 3 points each side of 0."""
    below = draw(st.lists(st.floats(1e-3, 0.1), min_size=0, max_size=2))
    above = draw(st.lists(st.floats(1e-3, 0.1), min_size=1, max_size=2))
    x = np.concatenate([-np.cumsum(below)[::-1], [0.0], np.cumsum(above)])
    slopes = draw(st.lists(rates, min_size=len(x) - 1, max_size=len(x) - 1))
    f = np.concatenate([[0.0], np.cumsum(np.diff(x) * slopes)])
    return springs.Curve(x, f - f[len(below)])


@st.composite
def axle_springs(draw):
    spring = draw(st.one_of(rates.map(Linear), spring_curves()))
    bump = draw(st.none() | st.builds(Stop, clearances, rates))
    rebound = draw(st.none() | st.builds(Stop, clearances, rates))
    return spring if bump is None and rebound is None else WithStops(spring, bump, rebound)


@st.composite
def geometries(draw):
    if draw(st.booleans()):
        return Constant(draw(st.floats(-0.6, 0.6)))
    x = np.cumsum(draw(st.lists(st.floats(1e-3, 0.1), min_size=2, max_size=4))) - 0.1
    return geometry.Curve(x, draw(st.lists(st.floats(-0.6, 0.6), min_size=len(x),
                                           max_size=len(x))))


@st.composite
def cars(draw):
    axles = [Axle(draw(axle_springs()), draw(geometries()),
                  tyre_stiffness=draw(st.none() | st.floats(5e4, 5e5))) for _ in range(2)]
    kc = draw(st.one_of(st.just(0.0), st.floats(-3e4, 3e4)))
    body = Body(draw(st.floats(0.8, 2.0)), draw(st.floats(0.8, 2.0)),
                draw(st.floats(0.2, 1.0)), draw(st.floats(500.0, 3000.0)))
    return Vehicle(body, axles[0], axles[1], kc)


def outcome(vehicle, load):
    """The results, or the refusal's (message, parameter, index)."""
    try:
        return steady_state(vehicle, load)
    except ModelInputError as error:
        return (str(error), error.parameter, error.index)


def same(x, y):
    return (x == y or (math.isnan(x) and math.isnan(y))
            or abs(x - y) <= 1e-12 * max(abs(x), abs(y)))


@pytest.mark.slow  # hypothesis over random nonlinear cars
@settings(max_examples=300, deadline=None)
@given(vehicle=cars(), fx=st.floats(-3e4, 1.5e4), share=st.floats(0.0, 1.0))
def test_one_point_equals_the_array_path(vehicle, fx, share):
    check_one_point_equals_the_array_path(vehicle, fx, share)


@settings(max_examples=40, deadline=None, derandomize=True)
@given(vehicle=cars(), fx=st.floats(-3e4, 1.5e4), share=st.floats(0.0, 1.0))
def test_one_point_equals_the_array_path_on_fixed_draws(vehicle, fx, share):
    # the same property on a fixed set of draws, in the fast suite: the two solvers
    # stay two (floats for one request, arrays for a sweep) and must agree
    check_one_point_equals_the_array_path(vehicle, fx, share)


def check_one_point_equals_the_array_path(vehicle, fx, share):
    """Results equal to a relative 1e-12 (:func:`same`), or the same refusal."""
    point = outcome(vehicle, Load(share * fx, (1.0 - share) * fx))
    array = outcome(vehicle, Load(np.array([share * fx]), np.array([(1.0 - share) * fx])))
    if isinstance(array, tuple):
        assert point == array               # the same 422: message, field and index
        return
    assert not isinstance(point, tuple), point
    assert point.keys() == array.keys()
    for key, value in point.items():
        assert type(value) is not np.ndarray, key       # one point: numbers, not arrays
        assert same(float(value), float(array[key][0])), (key, value, array[key][0])


def test_one_point_of_a_sweep_is_not_taken_for_a_point():
    # a swept stop clearance (a breakpoint) and a swept stop stiffness: the array path
    clearance = np.array([0.01, 0.03])
    far = Stop(0.02, np.array([1e5, 2e5]))
    vehicle = Vehicle(Body(1.2, 1.4, 0.6), Axle(WithStops(Linear(4e4), Stop(clearance, 1e5)),
                                                Constant(0.0)),
                      Axle(WithStops(Linear(4e4), rebound=far), Constant(0.0)))
    d1, d2 = equilibrium.solve(vehicle, Load(-5250.0, -2250.0))
    assert np.shape(d1) == (2,) and np.shape(d2) == (2,)
    # front: 40000 d + 100000 (d - c) = 1730.769 for both clearances (engaged)
    transfer = 7500.0 * 0.6 / 2.6
    assert np.allclose(d1, (transfer + 1e5 * clearance) / 1.4e5, rtol=1e-12)
    # rear: 40000 d + k (d + 0.02) = -1730.769 with each rebound stiffness
    k = np.array([1e5, 2e5])
    assert np.allclose(d2, (-transfer - 0.02 * k) / (4e4 + k), rtol=1e-12)



any_rates = st.one_of(rates, st.floats(-1e6, 0.0), st.sampled_from([math.inf, math.nan]))


@st.composite
def any_axles(draw):
    """Axles whose rates may be anything: negative, zero, infinite or NaN stiffness,
    falling curves, derivative curves, or the linear springs with stops of the rule."""
    spring = draw(st.one_of(any_rates.map(Linear), spring_curves()))
    bump = draw(st.none() | st.builds(Stop, clearances, any_rates))
    rebound = draw(st.none() | st.builds(Stop, clearances, any_rates))
    spring = spring if bump is None and rebound is None else WithStops(spring, bump, rebound)
    return Axle(spring, draw(geometries()))


@pytest.mark.slow  # a long hypothesis sweep
@settings(max_examples=500, deadline=None)
@given(axle=any_axles(), force=st.one_of(st.floats(-3e4, 3e4), st.just(math.inf)),
       change=st.floats(-5e3, 5e3))
def test_an_axle_rising_by_its_parameters_passes_the_rate_check(axle, force, change):
    # what lets an uncoupled point skip the check: whenever the rule says the net rate
    # is positive, the check itself finds it positive on every segment
    table = equilibrium._point_segments(axle, force, change)
    assert table is not None
    points = table[0]
    if equilibrium._rising(axle, force, points):
        assert equilibrium._point_min_rate(axle, force, points, "front") > 0


def test_the_rule_takes_stops_and_leaves_what_may_fall():
    stops = WithStops(Linear(4e4), Stop(0.06, 2.5e5), Stop(0.04, 2.5e5))
    rising = Axle(stops, Constant(0.3))
    points = equilibrium._point_segments(rising, -5e3, 1.7e3)[0]
    assert equilibrium._rising(rising, -5e3, points)
    # a negative stiffness, a derivative curve and an infinite force: the check runs
    falling = Axle(WithStops(Linear(-4e4), Stop(0.06, 2.5e5)), Constant(0.3))
    with pytest.raises(ModelInputError, match="not unique"):
        equilibrium._solve_point(
            (("front", falling, -5e3, 1.7e3), ("rear", rising, -5e3, -1.7e3)),
            [equilibrium._point_segments(falling, -5e3, 1.7e3),
             equilibrium._point_segments(rising, -5e3, -1.7e3)], 0.0)
    curve = Axle(stops, geometry.Curve([-0.1, 0.1], [0.0, 0.6]))
    assert not equilibrium._rising(curve, -5e3, points)
    assert not equilibrium._rising(rising, math.inf, points)
    for bad in (math.inf, math.nan):                     # a breakpoint not finite
        assert not equilibrium._rising(rising, -5e3, [*points, bad])
    for bad in (-2.5e5, 0.0, math.inf, math.nan):        # a stop that may not rise
        for stop in (WithStops(Linear(4e4), Stop(0.06, bad), Stop(0.04, 2.5e5)),
                     WithStops(Linear(4e4), Stop(0.06, 2.5e5), Stop(0.04, bad))):
            assert not equilibrium._rising(Axle(stop, Constant(0.3)), -5e3, points)
        assert not equilibrium._rising(Axle(Linear(bad), Constant(0.3)), -5e3, points)
