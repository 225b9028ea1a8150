"""Suspension derivatives from side-view instant centres."""

from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

from service.model.attitude import closed_form
from service.model.errors import ModelInputError
from service.model.geometry import derivative_from_anti, derivative_from_svic, svic_slope


def test_outboard_line_starts_at_the_contact_patch():
    assert svic_slope(2.0, 0.5) == pytest.approx(0.25)
    assert derivative_from_svic("front", 2.0, 0.5) == pytest.approx(0.25)
    assert derivative_from_svic("rear", 2.0, 0.5) == pytest.approx(-0.25)


def test_inboard_line_starts_at_the_wheel_centre():
    assert svic_slope(2.0, 0.5, "inboard", 0.3) == pytest.approx(0.1)
    assert derivative_from_svic("rear", 2.0, 0.1, "inboard", 0.3) == pytest.approx(0.1)
    with pytest.raises(ValueError):
        svic_slope(2.0, 0.5, "inboard")
    with pytest.raises(ValueError):
        svic_slope(2.0, 0.5, "sideways")


def test_arrays_broadcast():
    heights = np.array([0.0, 0.2, 0.4])
    assert_allclose(derivative_from_svic("front", 2.0, heights), heights / 2.0)


def test_published_anti_dive_example():
    """60 % front braking, h = 600 mm, L = 2550 mm, SVIC line at 5.6 deg: 25 % anti-dive.

    (Worked example of the front anti-dive percentage, ``%AD = p tan(phi) L/h``, as in
    Milliken & Milliken, Race Car Vehicle Dynamics, section 17.)
    """
    distance = 1.8
    x1 = derivative_from_svic("front", distance, distance * math.tan(math.radians(5.6)))
    r = closed_form(a=1.0, b=1.55, cg_height=0.6, front_stiffness=30000.0,
                     rear_stiffness=30000.0, front_force=-6000.0, rear_force=-4000.0,
                     front_derivative=x1, rear_derivative=0.0)
    assert r["front_anti_percent"] == pytest.approx(25.0, abs=0.05)


def test_anti_squat_of_a_rear_drive_car_with_half_shafts():
    L, h, radius = 2.7, 0.55, 0.31
    distance, height = 3.0, 0.52
    x2 = derivative_from_svic("rear", distance, height, "inboard", radius)
    r = closed_form(a=1.3, b=1.4, cg_height=h, front_stiffness=25000.0,
                     rear_stiffness=28000.0, front_force=0.0, rear_force=5000.0,
                     front_derivative=0.0, rear_derivative=x2)
    phi = math.atan2(height - radius, distance)
    assert r["rear_anti_percent"] == pytest.approx(math.tan(phi) * L / h * 100, rel=1e-12)


@pytest.mark.parametrize("front_share", [0.55, 0.7])
def test_svics_on_the_hundred_percent_lines_hold_the_body_level(front_share):
    a, b, h, fx = 1.2, 1.4, 0.6, -9000.0
    L = a + b
    # the 100 % lines: tan(phi1) = h/(p L) at the front, tan(phi2) = h/((1-p) L) at the rear
    x1 = derivative_from_svic("front", 1.5, 1.5 * h / (front_share * L))
    x2 = derivative_from_svic("rear", 1.5, 1.5 * h / ((1 - front_share) * L))
    for kc in (0.0, 16000.0):
        r = closed_form(a=a, b=b, cg_height=h, front_stiffness=30000.0, rear_stiffness=40000.0,
                         coupling_stiffness=kc, front_force=front_share * fx,
                         rear_force=(1 - front_share) * fx, front_derivative=x1,
                         rear_derivative=x2)
        assert r["front_anti_percent"] == pytest.approx(100)
        assert r["rear_anti_percent"] == pytest.approx(100)
        assert abs(r["bounce"]) < 1e-15 and abs(r["pitch"]) < 1e-15


def test_derivative_from_anti_inverts_the_milliken_example():
    # docs/GEOMETRY.md: 60 % front braking, h = 0.6 m, L = 2.55 m, tan 5.6 deg is 25 % anti-dive
    anti = 0.6 * math.tan(math.radians(5.6)) * 2.55 / 0.6 * 100
    d1 = derivative_from_anti("front", anti, -6000.0, -10000.0, 0.6, 2.55)
    assert d1 == pytest.approx(math.tan(math.radians(5.6)), rel=1e-12)
    d2 = derivative_from_anti("rear", anti, -4000.0, -10000.0, 0.6, 2.55)
    assert d2 == pytest.approx(-0.6 / 0.4 * math.tan(math.radians(5.6)), rel=1e-12)


def test_derivative_from_anti_refuses_an_axle_without_force():
    with pytest.raises(ModelInputError) as caught:
        derivative_from_anti("rear", 10.0, np.array([-1.0, 0.0]), -2.0, 0.6, 2.5)
    assert caught.value.parameter == "rear.anti_percent" and caught.value.index == 1
