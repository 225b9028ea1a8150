"""Sampling and summary statistics, against their definitions."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import stats

from service.studies.sampling import METHODS, Distribution, map_points, unit_points
from service.studies.summary import summarize


@pytest.mark.parametrize("method", ["sobol", "lhs"])
def test_each_of_n_bins_holds_one_point(method):
    # a scrambled Sobol' net of 2^m points and a Latin hypercube of N points are
    # stratified in each dimension: N equal bins, one point each
    for count in (64, 256):
        points = unit_points(method, count, 3, seed=7)
        for j in range(3):
            bins = np.floor(points[:, j] * count).astype(int)
            assert sorted(bins) == list(range(count))


@pytest.mark.parametrize("method", ["sobol", "halton", "lhs", "random"])
def test_the_same_seed_gives_the_same_points(method):
    first, again = unit_points(method, 100, 2, seed=3), unit_points(method, 100, 2, seed=3)
    other = unit_points(method, 100, 2, seed=4)
    assert np.array_equal(first, again)
    assert not np.array_equal(first, other)
    assert first.shape == (100, 2) and np.all((first >= 0) & (first < 1))


def test_uniform_and_truncated_normal_map_by_their_inverse_cdf():
    u = np.array([[0.1, 0.5], [0.5, 0.975], [0.9, 0.025]])
    uniform, normal = map_points(u, [Distribution("uniform", 2.0, 6.0),
                                     Distribution("normal", -np.inf, np.inf, 0.6, 0.02)])
    assert uniform == pytest.approx([2.4, 4.0, 5.6])
    # the untruncated normal: 0.6 + 0.02 * Phi^-1(u), Phi^-1(0.975) = 1.959964
    assert normal == pytest.approx([0.6, 0.6 + 0.02 * 1.959964, 0.6 - 0.02 * 1.959964],
                                   rel=1e-6)
    truncated = Distribution("normal", 0.58, 0.62, 0.6, 0.02).ppf(np.linspace(0, 1, 11))
    assert truncated[0] == pytest.approx(0.58) and truncated[-1] == pytest.approx(0.62)
    # the median of a symmetric truncation is the mean
    assert truncated[5] == pytest.approx(0.6)


def test_a_truncated_normal_sample_has_the_truncated_moments():
    points = unit_points("sobol", 4096, 1, seed=1)
    values = Distribution("normal", 0.55, 0.7, 0.6, 0.05).ppf(points[:, 0])
    reference = stats.truncnorm((0.55 - 0.6) / 0.05, (0.7 - 0.6) / 0.05, loc=0.6, scale=0.05)
    assert values.mean() == pytest.approx(reference.mean(), rel=1e-4)
    assert values.std() == pytest.approx(reference.std(), rel=1e-3)


def test_summary_is_numpys_statistics_of_the_defined_values():
    rng = np.random.default_rng(5)
    values = rng.normal(3.0, 2.0, 1001)
    values[[3, 50]] = np.nan
    defined = values[~np.isnan(values)]
    summary = summarize(values)
    assert summary["mean"] == pytest.approx(np.mean(defined))
    assert summary["std"] == pytest.approx(np.std(defined))
    assert summary["min"] == np.min(defined) and summary["max"] == np.max(defined)
    for key, q in (("p05", 5), ("p50", 50), ("p95", 95)):
        assert summary[key] == pytest.approx(np.percentile(defined, q))
    assert summarize([np.nan]) == dict.fromkeys(summary)



@pytest.mark.parametrize("method", METHODS)
@pytest.mark.filterwarnings("ignore:The balance properties of Sobol:UserWarning")
def test_rows_of_a_sample_are_those_rows_of_the_whole(method):
    # a chunk of a job draws its rows alone: the same numbers as the whole sample's,
    # which are scipy's and numpy's own draws
    from scipy.stats import qmc

    engines = {"sobol": qmc.Sobol, "halton": qmc.Halton, "lhs": qmc.LatinHypercube}
    for count, dimensions in ((1000, 3), (1024, 5), (7, 1)):
        whole = unit_points(method, count, dimensions, 42)
        reference = (np.random.default_rng(42).random((count, dimensions))
                     if method == "random" else
                     engines[method](d=dimensions, seed=42).random(count))
        assert np.array_equal(whole, reference)
        for start, stop in ((0, count), (0, 1), (100 % count, min(count, 333)),
                            (count - 1, count), (3, 3)):
            part = unit_points(method, count, dimensions, 42, (start, stop))
            assert np.array_equal(part, whole[start:stop]), (count, start, stop)
