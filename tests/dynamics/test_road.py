"""ISO 8608 roads, bumps and tables against the standard and independent estimates."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.signal import welch

from service.model.errors import ModelInputError
from service.model.road import (
    check_table,
    class_roughness,
    cosine_bump,
    displacement_psd,
    random_profile,
    tabulated_profile,
    temporal_psd,
)

#: ISO 8608 Table 1, geometric mean Gd(n0) of each class [1e-6 m^3], n0 = 0.1 cycles/m.
ISO_8608_TABLE_1 = {"A": 16, "B": 64, "C": 256, "D": 1024, "E": 4096, "F": 16384,
                    "G": 65536, "H": 262144}


@pytest.mark.parametrize("name,value", ISO_8608_TABLE_1.items())
def test_class_values(name, value):
    assert class_roughness(name) == pytest.approx(value * 1e-6, rel=1e-12)


@pytest.mark.parametrize("name", ["I", "c", "", None])
def test_unknown_class(name):
    with pytest.raises(ModelInputError) as error:
        class_roughness(name)
    assert error.value.parameter == "road.class"


def test_psd_in_space_and_time():
    gd0 = 256e-6
    assert displacement_psd(0.1, gd0) == pytest.approx(gd0)
    assert displacement_psd(1.0, gd0) == pytest.approx(gd0 / 100)       # w = 2, ten times n0
    assert displacement_psd(0.2, gd0, waviness=3.0) == pytest.approx(gd0 / 8)
    # at 20 m/s, 2 Hz is 0.1 cycles/m: G = Gd(n0)/V
    assert temporal_psd(2.0, 20.0, gd0) == pytest.approx(gd0 / 20)


def test_random_profile_has_the_class_psd():
    """Welch's estimate of a class C profile within 10 % of Gd over 0.05-2 cycles/m."""
    gd0, spacing = 256e-6, 0.05
    distance, height = random_profile(20000.0, spacing, gd0, seed=7)
    assert distance[0] == 0 and distance[-1] >= 20000.0
    n, estimate = welch(height, fs=1.0 / spacing, nperseg=8192)
    inside = (n >= 0.05) & (n <= 2.0)
    ratio = estimate[inside] / displacement_psd(n[inside], gd0)
    # average over bands a tenth of a decade wide: the estimate of one bin scatters
    edges = np.geomspace(0.05, 2.0, 17)
    which = np.digitize(n[inside], edges)
    for band in np.unique(which):
        assert np.mean(ratio[which == band]) == pytest.approx(1.0, abs=0.10)
    # the variance is the integral of Gd over the band (Parseval)
    expected, _ = quad(lambda x: displacement_psd(x, gd0), 0.011, 2.83)
    assert np.var(height) == pytest.approx(expected, rel=0.03)


def test_random_profile_is_deterministic_per_seed():
    first = random_profile(500.0, 0.1, 64e-6, seed=3)[1]
    again = random_profile(500.0, 0.1, 64e-6, seed=3)[1]
    other = random_profile(500.0, 0.1, 64e-6, seed=4)[1]
    np.testing.assert_array_equal(first, again)
    assert not np.allclose(first, other)


def test_cosine_bump_and_pothole():
    x = np.array([4.0, 5.0, 5.15, 5.3, 5.45, 5.6, 6.0])
    bump = cosine_bump(x, start=5.0, length=0.6, height=0.05)
    # h (1 - cos(2 pi u))/2 at u = 0, 1/4, 1/2, 3/4, 1: 0, h/2, h, h/2, 0
    np.testing.assert_allclose(bump, [0, 0, 0.025, 0.05, 0.025, 0, 0], atol=1e-15)
    np.testing.assert_allclose(cosine_bump(x, 5.0, 0.6, -0.03), -0.6 * bump, atol=1e-15)


def test_table_is_linear_and_zero_outside():
    d, h = [1.0, 2.0, 4.0], [0.0, 0.02, -0.01]
    np.testing.assert_allclose(tabulated_profile([0.5, 1.5, 3.0, 4.0, 5.0], d, h),
                               [0.0, 0.01, 0.005, -0.01, 0.0])


@pytest.mark.parametrize("distance,height,field", [
    ([0.0, 1.0, 1.0], [0, 0, 0], "distance"),
    ([0.0, 2.0, 1.0], [0, 0, 0], "distance"),
    ([0.0], [0.0], "distance"),
    ([0.0, 1.0], [0.0], "height"),
    ([0.0, 1.0], [0.0, math.nan], "height"),
])
def test_bad_tables(distance, height, field):
    with pytest.raises(ModelInputError) as error:
        check_table(distance, height)
    assert error.value.parameter == f"road.profile.{field}"
