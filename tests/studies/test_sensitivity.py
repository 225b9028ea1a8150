"""Sobol' indices against their closed forms."""

from __future__ import annotations

import numpy as np
import pytest

from service.studies import sensitivity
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


@pytest.mark.parametrize("outputs", [1, 2])
@pytest.mark.parametrize("call_points", [None, 1024, 256])
def test_the_points_and_indices_are_scipys(outputs, call_points, monkeypatch):
    # the points: scipy's 30-bit scrambled Sobol' set of 2 D dimensions on the same seed,
    # its first D columns A and its last B through scipy's uniform quantile function,
    # A_B^(i) A with row i from B; the indices: scipy.stats.sobol_indices (Saltelli 2010
    # first order, Jansen total) given the same evaluations
    from scipy.stats import qmc, sobol_indices, uniform

    lows, highs = np.array([-np.pi, -np.pi, -np.pi]), np.array([np.pi, np.pi, 2.0])
    d, n = lows.size, 512

    def ishigami(x):
        y = np.sin(x[0]) + 7 * np.sin(x[1]) ** 2 + 0.1 * x[2] ** 4 * np.sin(x[0])
        return np.vstack([y, x[0] * x[2] + x[1]][:outputs])

    seen: list = []

    def recorded(x):
        seen.append(np.array(x))
        return ishigami(x)

    if call_points is not None:       # two matrices a call; one (of more points) a call
        monkeypatch.setattr(sensitivity, "CALL_POINTS", call_points)
    ours = sobol_sensitivity(recorded, lows, highs, samples=n, seed=7)
    unit = qmc.Sobol(d=2 * d, bits=30, rng=np.random.default_rng(7)).random(n)
    a, b = (np.array([uniform(lo, hi - lo).ppf(unit[:, k + j])
                      for j, (lo, hi) in enumerate(zip(lows, highs))]) for k in (0, d))
    pages = [np.where((np.arange(d) == i)[:, None], b, a) for i in range(d)]
    # whole matrices a call, in the order A, B, A_B^(1), ..., A_B^(D)
    assert all(x.shape[1] % n == 0 and x.shape[1] <= max(n, sensitivity.CALL_POINTS)
               for x in seen)
    assert len(seen) == -(-(d + 2) // max(1, sensitivity.CALL_POINTS // n))
    np.testing.assert_allclose(np.hstack(seen), np.hstack([a, b, *pages]), rtol=1e-15,
                               atol=0)
    theirs = sobol_indices(func={"f_A": ishigami(a), "f_B": ishigami(b),
                                 "f_AB": np.array([ishigami(page) for page in pages])}, n=n)
    np.testing.assert_allclose(ours.first_order, np.atleast_2d(theirs.first_order),
                               rtol=0, atol=1e-12)
    np.testing.assert_allclose(ours.total, np.atleast_2d(theirs.total_order), rtol=0,
                               atol=1e-12)
    assert ours.first_order.shape == ours.first_order_confidence.shape == (outputs, 3)
    assert np.all(ours.first_order_confidence > 0) and np.all(ours.total_confidence > 0)


def test_a_constant_output_has_null_indices_and_widths():
    indices = sobol_sensitivity(lambda x: np.vstack([np.full(x.shape[1], 2.5), x[0]]),
                                [0.0, 0.0], [1.0, 1.0], samples=256, seed=2)
    for values in (indices.first_order, indices.total, indices.first_order_confidence,
                   indices.total_confidence):
        assert np.all(values[0] == 0.0)
    assert indices.total[1] == pytest.approx([1.0, 0.0], abs=0.02)
