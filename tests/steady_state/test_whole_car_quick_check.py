"""The quick check of a whole car without coupling or interconnection (its matrices'
minors in closed form) against the quick check by cofactors and the full check.

The cofactor check is reached with an interconnection of zeros (the same corner
matrix); the full one with the quick check patched out. Whatever either quick check
says, a car is refused or passed as the full check alone decides.
"""

from __future__ import annotations

from unittest import mock

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from service.model import whole_car_matrix
from service.model.errors import ModelInputError
from service.model.geometry import Constant
from service.model.params import STANDARD_GRAVITY, Axle, Body, Vehicle
from service.model.springs import Linear

A, B, H, TRACK = 1.2, 1.4, 0.6, 1.5
K1, K2, BAR_R, HR_F, HR_R = 42000.0, 60000.0, 2000.0, 0.05, 0.10


def car(bar_f: float, mass: float = 1500.0, k1: float = K1,
        interconnection: object = None) -> Vehicle:
    return Vehicle(
        Body(A, B, H, mass=mass),
        Axle(Linear(k1), Constant(-0.5), track=TRACK, anti_roll_bar=bar_f,
             roll_centre_height=HR_F),
        Axle(Linear(K2), Constant(0.5), track=TRACK, anti_roll_bar=BAR_R,
             roll_centre_height=HR_R),
        0.0, interconnection)


def bar_for_roll_margin(mass: float, margin: float) -> float:
    """The front bar that leaves the body's roll stiffness ``margin`` (a share of it)
    over the c.g. shift: ``K_phi = K1 t^2/4 + Kbf + K2 t^2/4 + Kbr`` (MODEL_NOTES
    section 7) against ``W (h - (b h_rf + a h_rr)/L)``."""
    shift = mass * STANDARD_GRAVITY * (H - (B * HR_F + A * HR_R) / (A + B))
    springs = (K1 + K2) * TRACK * TRACK / 4.0 + BAR_R
    return shift * (1.0 + margin) - springs


def outcome(vehicle: Vehicle) -> tuple[str, str | None, int | None] | None:
    try:
        vehicle.check()
    except ModelInputError as error:
        return str(error), error.parameter, error.index
    return None


MASSIVE = 15000.0
CASES = {
    # (vehicle, quick verdict, parameter refused by the full check or None)
    "sound": (car(8000.0), True, None),
    "a front bar of -9e4 N m/rad": (car(-9.0e4), False, "front.anti_roll_bar"),
    "no front spring": (car(8000.0, k1=0.0), False, "front.spring"),
    # the roll stiffness 1e-8 of itself over the shift: sound, but too close to tell
    # from rounding quickly; the full check passes it
    "roll just over the shift": (car(bar_for_roll_margin(MASSIVE, 1e-8), MASSIVE), False,
                                 None),
    "roll just under the shift": (car(bar_for_roll_margin(MASSIVE, -1e-3), MASSIVE), False,
                                  "front.anti_roll_bar"),
    # a bar so stiff that the front pair's unit-diagonal minor 1 - r^2 (r = bf/(kf + bf))
    # is about 1e-6: under the quick check's margin, over the full check's
    "a bar of 1e11 N m/rad": (car(1.0e11), False, None),
}


@pytest.mark.parametrize("name", list(CASES))
def test_the_closed_form_quick_check_agrees_with_the_full_check(name):
    vehicle, quick, refused = CASES[name]
    assert whole_car_matrix._clearly_sound(vehicle) is quick
    if name != "roll just over the shift":   # its roll margin is the closed form's own
        zeros = car(vehicle.front.anti_roll_bar, vehicle.body.mass,
                    vehicle.front.spring.static_rate, np.zeros((4, 4)))
        assert whole_car_matrix._clearly_sound(zeros) is quick
    with mock.patch.object(whole_car_matrix, "_clearly_sound", lambda v: False):
        full = outcome(vehicle)
    assert outcome(vehicle) == full
    assert (None if full is None else full[1]) == refused


def span(lo: float, hi: float) -> st.SearchStrategy[float]:
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False, allow_subnormal=False)


@pytest.mark.slow       # hypothesis
@settings(derandomize=True, max_examples=300, deadline=None)
@given(span(-9.0e4, 3.0e4), span(0.0, 8.0e4), span(300.0, 20000.0))
def test_the_closed_form_agrees_with_the_cofactors_over_cars(bar_f, k1, mass):
    # sound cars, cars whose roll falls short of the c.g. shift and cars whose front
    # pair has no roll stiffness (a bar under -K1 t^2/4): away from the margins the two
    # quick checks agree, and what they pass the full check passes
    vehicle = car(bar_f, mass, k1)
    zeros = car(bar_f, mass, k1, np.zeros((4, 4)))
    quick = whole_car_matrix._clearly_sound(vehicle)
    assert quick is whole_car_matrix._clearly_sound(zeros)
    with mock.patch.object(whole_car_matrix, "_clearly_sound", lambda v: False):
        full = outcome(vehicle)
    if quick:
        assert full is None
    assert outcome(vehicle) == full


@pytest.mark.parametrize("unsprung", [(None, None), (40.0, None), (40.0, 35.0)])
def test_the_quick_checks_roll_shift_is_the_sprung_weight_over_the_roll_axis(unsprung):
    """``W_s h1``: the body's mass less the unsprung masses given, times g, times the
    c.g.'s height over the roll axis ``(b h_rf + a h_rr)/L`` (MODEL_NOTES section 7)."""
    import dataclasses

    vehicle = car(8000.0)
    vehicle = dataclasses.replace(
        vehicle, front=dataclasses.replace(vehicle.front, unsprung_mass=unsprung[0]),
        rear=dataclasses.replace(vehicle.rear, unsprung_mass=unsprung[1]))
    sprung = 1500.0 - sum(m for m in unsprung if m is not None)
    expected = sprung * STANDARD_GRAVITY * (H - (B * HR_F + A * HR_R) / (A + B))
    assert whole_car_matrix._roll_shift(vehicle) == pytest.approx(expected, rel=1e-14)


@pytest.mark.parametrize("where", ["a", "track", "spring", "bar", "roll_centre", "cg"])
def test_a_number_that_is_not_a_float_is_left_to_the_full_check(where):
    """The quick check reads plain floats only: a numpy number anywhere sends the car
    to the full check, which passes the same sound car."""
    import dataclasses

    vehicle = car(8000.0)
    assert whole_car_matrix._clearly_sound(vehicle) is True
    number = np.float64
    front = vehicle.front
    if where == "a":
        vehicle = dataclasses.replace(vehicle, body=Body(number(A), B, H, mass=1500.0))
    elif where == "cg":
        vehicle = dataclasses.replace(vehicle, body=Body(A, B, number(H), mass=1500.0))
    elif where == "track":
        front = dataclasses.replace(front, track=number(TRACK))
    elif where == "spring":
        front = dataclasses.replace(front, spring=Linear(number(K1)))
    elif where == "bar":
        front = dataclasses.replace(front, anti_roll_bar=number(8000.0))
    else:
        front = dataclasses.replace(front, roll_centre_height=number(HR_F))
    vehicle = dataclasses.replace(vehicle, front=front)
    assert whole_car_matrix._clearly_sound(vehicle) is False
    assert outcome(vehicle) is None
