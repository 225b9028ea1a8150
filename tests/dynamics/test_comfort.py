"""ISO 2631-1 weightings and comfort bands against the standard's numbers and by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from service.model.comfort import comfort_reactions, vibration_total_value, weighting_response


@pytest.mark.parametrize("frequency,factor", [
    # |Wk| check values (docs/DYNAMICS.md, from ISO 2631-1 Table 3)
    (0.5, 0.418), (1.0, 0.482), (4.0, 0.967), (6.3, 1.054), (20.0, 0.636), (80.0, 0.132),
])
def test_wk_matches_the_published_factors(frequency, factor):
    assert abs(weighting_response("Wk", frequency)) == pytest.approx(factor, rel=5e-3)


def butterworth(f, f1, f2):
    """|Hh Hl| by the Butterworth identities |H|^2 = 1/(1 + (f1/f)^4), 1/(1 + (f/f2)^4)."""
    return 1.0 / math.sqrt((1.0 + (f1 / f) ** 4) * (1.0 + (f / f2) ** 4))


def test_we_and_wd_by_hand():
    """We (f3 = f4 = 1 Hz) and Wd (2 Hz), Q4 = 0.63.

    At f = f4, s/w4 = i, so Ht = (1 + i)/(i/0.63) and |Ht| = 0.63 sqrt(2) = 0.89095.
    At f = 2 f4, s/w4 = 2i: |Ht| = |1 + 2i|/|-3 + 2i/0.63| = sqrt(5)/sqrt(9 + (2/0.63)^2).
    """
    at_corner = 0.63 * math.sqrt(2.0)
    assert abs(weighting_response("We", 1.0)) == pytest.approx(
        at_corner * butterworth(1.0, 0.4, 100.0), rel=1e-9)
    assert abs(weighting_response("Wd", 2.0)) == pytest.approx(
        at_corner * butterworth(2.0, 0.4, 100.0), rel=1e-9)
    octave = math.sqrt(5.0) / math.sqrt(9.0 + (2.0 / 0.63) ** 2)
    assert octave == pytest.approx(0.51193, abs=1e-5)
    assert abs(weighting_response("We", 2.0)) == pytest.approx(
        octave * butterworth(2.0, 0.4, 100.0), rel=1e-9)


def test_wk_phase_and_magnitude_equal_the_product_of_the_four_filters():
    """The polynomial form equals Hh Hl Ht Hs written directly from Annex A."""
    f = np.geomspace(0.05, 500.0, 200)
    s = 2j * np.pi * f
    w1, w2, w3, w4, w5, w6 = (2 * np.pi * x for x in (0.4, 100.0, 12.5, 12.5, 2.37, 3.35))
    hh = 1 / (1 + np.sqrt(2) * w1 / s + (w1 / s) ** 2)
    hl = 1 / (1 + np.sqrt(2) * s / w2 + (s / w2) ** 2)
    ht = (1 + s / w3) / (1 + s / (0.63 * w4) + (s / w4) ** 2)
    hs = (w5 / w6) ** 2 * (1 + s / (0.91 * w5) + (s / w5) ** 2) / (1 + s / (0.91 * w6)
                                                                  + (s / w6) ** 2)
    np.testing.assert_allclose(weighting_response("Wk", f), hh * hl * ht * hs, rtol=1e-9)


@pytest.mark.parametrize("total,reactions", [
    (0.0, ["not uncomfortable"]),
    (0.2, ["not uncomfortable"]),
    (0.315, ["a little uncomfortable"]),
    (0.55, ["a little uncomfortable", "fairly uncomfortable"]),
    (0.7, ["fairly uncomfortable"]),
    (0.9, ["fairly uncomfortable", "uncomfortable"]),
    (1.3, ["uncomfortable", "very uncomfortable"]),
    (2.2, ["very uncomfortable", "extremely uncomfortable"]),
    (5.0, ["extremely uncomfortable"]),
])
def test_annex_c_bands_overlap(total, reactions):
    assert comfort_reactions(total) == reactions


def test_vibration_total_value():
    assert vibration_total_value([3.0, 4.0]) == pytest.approx(5.0)
    # a seat: vertical 1 m/s^2, pitch 2.5 rad/s^2 with k = 0.4 m/rad: sqrt(1 + 1)
    assert vibration_total_value([1.0, 2.5], [1.0, 0.4]) == pytest.approx(math.sqrt(2.0))
