"""The fast paths of the whole car answer what the general batched path answers.

A point of a linear car on rigid tyres whose answer is plain (no lift near) skips the
batched systems (:mod:`service.model.whole_car_point`); a sweep's plain points do too
and only the rest go to the general path. Over random cars, through lift and
refusals, the answers equal the general path's (every key to 1e-12 of its own size or
its family's) and a refusal is the same (message, parameter and index).
"""

from __future__ import annotations

import math
from contextlib import contextmanager, nullcontext
from unittest import mock

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from service.model import whole_car as whole_car_module
from service.model import whole_car_matrix
from service.model.attitude import steady_state
from service.model.errors import ModelInputError
from service.model.geometry import Constant
from service.model.params import STANDARD_GRAVITY, Axle, Body, Load, Vehicle
from service.model.springs import Linear

pytestmark = pytest.mark.slow  # hypothesis

PSI = {"roll": (-1, 1, -1, 1), "warp": (1, -1, -1, 1)}
RELATIVE = 1e-12


def span(lo, hi):
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False, allow_subnormal=False)


#: Cars from ordinary to lifting a wheel or tipping (up to 1.6 g across).
CARS = st.fixed_dictionaries({
    "a": span(0.9, 1.7), "b": span(0.9, 1.7), "h": span(0.4, 0.8),
    "k1": span(20000.0, 80000.0), "k2": span(20000.0, 80000.0),
    "kc": st.one_of(st.just(0.0), span(0.0, 10000.0)),
    "tf": span(1.3, 1.7), "tr": span(1.3, 1.7),
    "bar_f": span(0.0, 30000.0), "bar_r": span(0.0, 15000.0),
    "hr_f": span(-0.05, 0.2), "hr_r": span(-0.05, 0.2),
    "x1": span(-0.5, 0.5), "x2": span(-0.5, 0.5), "mass": span(900.0, 2500.0),
    "roll": st.one_of(st.none(), span(0.0, 30000.0)), "warp": span(-5000.0, 5000.0),
    "ax": st.one_of(st.just(0.0), span(-1.0, 0.5)), "front": span(0.3, 0.8),
    "ay": st.one_of(st.just(0.0), span(-1.6, 1.6)), "lateral_front": span(0.3, 0.7),
})


def build(c, tyres=None):
    """The car (rigid tyres unless ``tyres``) and the load of a drawn dictionary."""
    ic = None if c["roll"] is None else sum(
        np.multiply.outer(k, np.outer(PSI[m], PSI[m]))
        for m, k in (("roll", c["roll"]), ("warp", c["warp"]))) / 4.0
    vehicle = Vehicle(
        Body(c["a"], c["b"], c["h"], mass=c["mass"]),
        Axle(Linear(c["k1"]), Constant(c["x1"]), tyre_stiffness=tyres, track=c["tf"],
             anti_roll_bar=c["bar_f"], roll_centre_height=c["hr_f"]),
        Axle(Linear(c["k2"]), Constant(c["x2"]), tyre_stiffness=tyres, track=c["tr"],
             anti_roll_bar=c["bar_r"], roll_centre_height=c["hr_r"]),
        c["kc"], ic)
    weight = c["mass"] * STANDARD_GRAVITY
    fx, fy = c["ax"] * weight, c["ay"] * weight
    return vehicle, Load(fx * c["front"], fx * (1 - c["front"]), fy * c["lateral_front"],
                         fy * (1 - c["lateral_front"]))


@contextmanager
def general_only():
    """Every point by the general batched path, every car by the full check."""
    with mock.patch.object(whole_car_module, "plain_rows", lambda *args, **kwargs: (False, [])), \
            mock.patch.object(whole_car_module, "point_rows", lambda *args: (False, ())), \
            mock.patch.object(whole_car_matrix, "_clearly_sound", lambda vehicle: False):
        yield


@contextmanager
def counting():
    """Count the points the fast path answers."""
    counts = {"plain": 0, "asked": 0}

    def spy(original):
        def counted(*args, **kwargs):
            plain, rows = original(*args, **kwargs)
            counts["plain"] += int(np.sum(plain))
            counts["asked"] += int(np.size(plain))
            return plain, rows
        return counted

    with mock.patch.object(whole_car_module, "plain_rows", spy(whole_car_module.plain_rows)), \
            mock.patch.object(whole_car_module, "point_rows", spy(whole_car_module.point_rows)):
        yield counts


def answer(vehicle, load):
    """The answer, or the refusal as (message, parameter, index)."""
    try:
        vehicle.check()
        return steady_state(vehicle, load)
    except ModelInputError as error:
        return (str(error), error.parameter, error.index)


def family(key):
    """The keys a key's size is measured among: forces, lengths and angles, percents,
    the rest alone."""
    if any(word in key for word in ("load", "force", "transfer")):
        return "force"
    if "deflection" in key or key in ("bounce", "pitch", "roll", "theta0", "theta1", "theta2"):
        return "motion"
    if "percent" in key:
        return "percent"
    return key


def assert_same(fast, general, weight, ax):
    """``fast`` equals ``general`` to :data:`RELATIVE` of each key's size (of its
    family's: a difference of large numbers is as exact as they are; the gradients per
    g of ``ax`` as the motions over ``ax``)."""
    assert type(fast) is type(general)
    if isinstance(general, tuple):
        assert fast == general
        return
    assert fast.keys() == general.keys()
    sizes = {"force": weight, "percent": 100.0}
    for key, value in general.items():
        size = np.max(np.abs(np.nan_to_num(np.asarray(value, dtype=float))))
        sizes[family(key)] = max(sizes.get(family(key), 0.0), float(size))
    for key, value in general.items():
        got, expected = np.asarray(fast[key], dtype=float), np.asarray(value, dtype=float)
        assert np.array_equal(np.isnan(got), np.isnan(expected)), key
        ratio = {"front_effectiveness": ("theta0", "motion"),
                 "rear_effectiveness": ("theta0", "motion"),
                 "lltd_front_percent": ("lateral_transfer", "force")}.get(key)
        if ratio is not None:
            # 100 x/y: a ratio, as exact as its denominator is large
            name, unit = ratio
            y = (np.asarray(general[name], dtype=float) if name in general else
                 np.asarray(general["front_" + name]) + np.asarray(general["rear_" + name]))
            scale = RELATIVE * sizes[unit] / np.where(y != 0, np.abs(y), 1.0)
            close = np.abs(got - expected) <= 100.0 * scale * (1.0 + np.abs(expected) / 100.0)
            assert np.all(close | np.isnan(expected)), key
            continue
        size = sizes[family(key)]
        if key in ("pitch_gradient", "bounce_gradient"):
            size = sizes["motion"] / np.where(ax != 0, np.abs(ax), 1.0)
        tolerance = RELATIVE * np.maximum(np.abs(expected), size)
        assert np.all((np.abs(got - expected) <= tolerance) | np.isnan(expected)), (
            key, got, expected)


@settings(derandomize=True, max_examples=300, deadline=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(CARS, st.sampled_from([None, 250000.0]))
def test_a_point_equals_the_general_path(c, tyres):
    vehicle, load = build(c, tyres)
    fast = answer(vehicle, load)
    with general_only():
        general = answer(vehicle, load)
    assert_same(fast, general, c["mass"] * STANDARD_GRAVITY, c["ax"])


@settings(derandomize=True, max_examples=60, deadline=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(CARS, min_size=2, max_size=12), st.booleans())
def test_a_sweep_equals_the_general_path_through_lift_and_refusals(cars, interconnected):
    for c in cars:
        c["roll"] = (c["roll"] or 0.0) if interconnected else None
    arrays = {key: (None if cars[0][key] is None else np.array([c[key] for c in cars]))
              for key in cars[0]}
    vehicle, load = build(arrays)
    fast = answer(vehicle, load)
    with general_only():
        general = answer(vehicle, load)
    assert_same(fast, general, float(np.max(arrays["mass"])) * STANDARD_GRAVITY, arrays["ax"])


def paper_car(lateral_g):
    """The paper's conventional car on rigid tyres with tracks and bars, in a braking
    turn of ``lateral_g`` (MODEL_NOTES section 7's lift example beyond about 1 g)."""
    c = {"a": 1.2, "b": 1.4, "h": 0.6, "k1": 42000.0, "k2": 60000.0, "kc": 0.0,
         "tf": 1.5, "tr": 1.5, "bar_f": 30000.0, "bar_r": 2000.0, "hr_f": 0.05,
         "hr_r": 0.10, "x1": -0.5, "x2": 0.5, "mass": 15000.0 / STANDARD_GRAVITY,
         "roll": None, "warp": 0.0, "ax": -0.3, "front": 0.6, "ay": lateral_g,
         "lateral_front": 1.4 / 2.6}
    return build(c)


def test_the_plain_turn_takes_the_fast_path_and_the_lift_the_general_one():
    # on four wheels at 0.5 g, the rear right wheel lifted at 1.1 g (section 7)
    with counting() as counts:
        turn = steady_state(*paper_car(0.5))
    assert counts == {"plain": 1, "asked": 1} and turn["rear_right_lifted"] == 0.0
    with counting() as counts:
        lift = steady_state(*paper_car(1.1))
    assert counts == {"plain": 0, "asked": 1} and lift["rear_right_lifted"] == 1.0
    assert lift["rear_right_wheel_load"] == 0.0
    vehicle, _ = paper_car(0.0)
    weight = 15000.0
    g = np.linspace(0.5, 1.1, 7)
    load = Load(-0.3 * weight * 0.6, -0.3 * weight * 0.4, g * weight * 1.4 / 2.6,
                g * weight * 1.2 / 2.6)
    with counting() as counts:
        sweep = steady_state(vehicle, load)
    assert counts["asked"] == 7 and 0 < counts["plain"] < 7
    assert sweep["rear_right_lifted"][0] == 0.0 and sweep["rear_right_lifted"][-1] == 1.0
    for i, lateral_g in enumerate(g):
        single = steady_state(*paper_car(float(lateral_g)))
        for key, value in single.items():
            if math.isnan(value):
                assert math.isnan(sweep[key][i]), key
            else:
                assert sweep[key][i] == pytest.approx(value, rel=1e-12, abs=1e-12), key


@pytest.mark.parametrize("bar_f, warp, refused", [
    (8000.0, 0.0, None),                      # sound: the quick check passes it
    (-9.0e4, 0.0, "front.anti_roll_bar"),     # roll short of the c.g. shift
    (8000.0, -4.0e5, "interconnection"),      # warp of no stiffness
])
def test_the_quick_check_of_a_car_agrees_with_the_full_one(bar_f, warp, refused):
    c = {"a": 1.2, "b": 1.4, "h": 0.6, "k1": 42000.0, "k2": 60000.0, "kc": 0.0,
         "tf": 1.5, "tr": 1.5, "bar_f": bar_f, "bar_r": 2000.0, "hr_f": 0.05, "hr_r": 0.10,
         "x1": -0.5, "x2": 0.5, "mass": 1500.0, "roll": 0.0, "warp": warp, "ax": -0.3,
         "front": 0.6, "ay": 0.3, "lateral_front": 0.5}
    vehicle, _ = build(c)
    assert whole_car_matrix._clearly_sound(vehicle) is (refused is None)
    outcomes = []
    for patch in (mock.patch.object(whole_car_matrix, "_clearly_sound", lambda v: False),
                  nullcontext()):
        with patch:
            try:
                vehicle.check()
                outcomes.append(None)
            except ModelInputError as error:
                outcomes.append((str(error), error.parameter, error.index))
    assert outcomes[0] == outcomes[1]
    assert (outcomes[0] is None) is (refused is None)
    if refused is not None:
        assert outcomes[0][1] == refused


def test_a_refusal_in_a_sweep_names_its_point_among_all():
    # the car tips (two wheels off) at 1.6 g: the point's index in the whole sweep,
    # though the plain points before it took the fast path
    vehicle, _ = paper_car(0.0)
    weight = 15000.0
    g = np.array([0.2, 0.4, 1.1, 2.5, 0.3])
    load = Load(0.0 * g, 0.0 * g, g * weight * 1.4 / 2.6, g * weight * 1.2 / 2.6)
    with pytest.raises(ModelInputError) as raised:
        steady_state(vehicle, load)
    assert raised.value.index == 3 and raised.value.parameter == "lateral"


def test_one_interconnection_for_a_whole_sweep_equals_the_general_path():
    # one (4, 4) interconnection for every point: the plain points elementwise with
    # it as floats, the lifted one (rear right, near 1.1 g) and the tipping one (1.3 g)
    # by the general path, the refusal at its index in the whole sweep
    c = {"a": 1.2, "b": 1.4, "h": 0.6, "k1": 42000.0, "k2": 60000.0, "kc": 500.0,
         "tf": 1.5, "tr": 1.5, "bar_f": 8000.0, "bar_r": 2000.0, "hr_f": 0.05, "hr_r": 0.10,
         "x1": -0.5, "x2": 0.5, "mass": 1500.0, "roll": 3000.0, "warp": -1000.0, "ax": -0.3,
         "front": 0.6, "ay": 0.0, "lateral_front": 0.5}
    vehicle, _ = build(c)
    assert np.shape(vehicle.interconnection) == (4, 4)
    weight = 1500.0 * STANDARD_GRAVITY

    def load(g):
        return Load(-0.18 * weight, -0.12 * weight, g * weight / 2, g * weight / 2)

    g = np.linspace(-0.2, 1.3, 9)
    fast = answer(vehicle, load(g))
    with general_only():
        general = answer(vehicle, load(g))
    assert fast == general and fast[2] == 7
    g = g[:6]
    fast = answer(vehicle, load(g))
    with general_only():
        general = answer(vehicle, load(g))
    assert_same(fast, general, weight, -0.3)
    assert list(fast["rear_right_lifted"]) == [0.0] * 5 + [1.0]
