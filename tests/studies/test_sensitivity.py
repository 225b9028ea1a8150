"""Sobol' indices against their closed forms."""

from __future__ import annotations

import numpy as np
import pytest

from service.studies.sensitivity import evaluations, sobol_sensitivity


def test_indices_of_a_linear_function_are_its_variance_shares():
    # y = sum a_i x_i with independent uniform x_i: V_i = a_i^2 (hi - lo)^2 / 12, and
    # S1_i = ST_i = V_i / sum V_j; a parameter with no effect has 0
    a = np.array([2.0, -1.0, 0.5, 0.0])
    lows, highs = np.array([0.0, 1.0, -2.0, 0.0]), np.array([1.0, 4.0, 2.0, 5.0])
    variances = a**2 * (highs - lows) ** 2 / 12.0
    shares = variances / variances.sum()
    indices = sobol_sensitivity(lambda x: (a @ x)[None], lows, highs, samples=4096, seed=3)
    assert indices.evaluations == evaluations(4096, 4) == 4096 * 6
    for got, width in ((indices.first_order[0], indices.first_order_confidence[0]),
                       (indices.total[0], indices.total_confidence[0])):
        assert np.all(np.abs(got - shares) <= np.maximum(width, 1e-12) + 0.01)
        assert got[3] == pytest.approx(0.0, abs=1e-9)


def test_an_interaction_shows_in_the_total_order_only():
    # y = x1 x2 on [-1, 1]^2: no first-order effect (E[y|x_i] = 0), all of the variance
    # in the interaction, so ST_1 = ST_2 = 1
    indices = sobol_sensitivity(lambda x: (x[0] * x[1])[None], [-1.0, -1.0], [1.0, 1.0],
                                samples=4096, seed=1)
    assert indices.first_order[0] == pytest.approx([0.0, 0.0], abs=0.03)
    assert indices.total[0] == pytest.approx([1.0, 1.0], abs=0.03)
