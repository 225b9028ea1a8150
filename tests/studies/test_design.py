"""The design solver on outputs written in the tests: linear ones against their
minimum-norm and KKT solutions worked by hand, nonlinear ones against grid searches."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from service.model.design import Objective, Target, _clipped, solve, violations
from service.model.design_linear import _weights


def affine(y0, slopes):
    """f(X) = y0 + X @ slopes.T: outputs affine in the free parameters."""
    y0, slopes = np.asarray(y0, float), np.atleast_2d(np.asarray(slopes, float))
    return lambda x: y0 + np.atleast_2d(x) @ slopes.T


def test_one_equality_two_free_is_the_minimum_norm_change():
    # y = 3 + 2 x1 - 4 x2, base (0, 0), bounds [-1, 1] and [-2, 2] (widths 2 and 4);
    # u = x/width: y = 3 + 4 u1 - 16 u2. Least |u| with y = 0: u = -3 g/|g|^2, g = (4, -16)
    g = np.array([4.0, -16.0])
    expected = -3.0 * g / (g @ g) * np.array([2.0, 4.0])
    s = solve(affine([3.0], [[2.0, -4.0]]), [0.0, 0.0], [-1.0, -2.0], [1.0, 2.0],
              [Target(0, equals=0.0)])
    assert s.met and s.linear
    np.testing.assert_allclose(s.x, expected, rtol=0, atol=1e-12)
    assert abs(s.outputs[0]) < 1e-12


def test_two_equalities_two_free_is_the_2x2_solve():
    a = np.array([[1.0, 2.0], [3.0, -1.0]])
    y0 = np.array([0.5, -1.0])
    target = np.array([1.0, 2.0])
    expected = np.linalg.solve(a, target - y0) + [0.1, 0.2]
    s = solve(lambda x: y0 + (np.atleast_2d(x) - [0.1, 0.2]) @ a.T, [0.1, 0.2],
              [-5.0, -5.0], [5.0, 5.0], [Target(0, equals=1.0), Target(1, equals=2.0)])
    assert s.met and s.linear
    np.testing.assert_allclose(s.x, expected, atol=1e-12)


def test_a_bound_that_binds_moves_the_rest_onto_the_other_field():
    # y = -1 + x1 + x2, base 0, bounds x1 in [-1, 0.2], x2 in [-1, 1] (widths 1.2, 2):
    # unconstrained u ~ g = (1.2, 2) gives x1 = 2.88/6.88 > 0.2, so x1 = 0.2 (KKT: the
    # bound is active) and x2 = 0.8
    s = solve(affine([-1.0], [[1.0, 1.0]]), [0.0, 0.0], [-1.0, -1.0], [0.2, 1.0],
              [Target(0, equals=0.0)])
    assert s.met and s.linear
    np.testing.assert_allclose(s.x, [0.2, 0.8], atol=1e-9)


def test_targets_out_of_reach_answer_the_least_squared_violation():
    # y = 1 + x, x in [-0.5, 0.5]: y = 0 needs x = -1, so the best point is x = -0.5,
    # violating by 0.5 - 1e-6
    s = solve(affine([1.0], [[1.0]]), [0.0], [-0.5], [0.5], [Target(0, equals=0.0)])
    assert not s.met
    np.testing.assert_allclose(s.x, [-0.5], atol=1e-12)
    np.testing.assert_allclose(s.violations, [0.5 - 1e-6], atol=1e-12)


def test_conflicting_equalities_split_the_difference():
    # y1 = x and y2 = x with targets 0 and 1: least squares at x = 0.5
    s = solve(affine([0.0, 0.0], [[1.0], [1.0]]), [0.0], [-2.0], [2.0],
              [Target(0, equals=0.0, tolerance=0.0), Target(1, equals=1.0, tolerance=0.0)])
    assert not s.met
    np.testing.assert_allclose(s.x, [0.5], atol=1e-9)


def test_an_inequality_that_binds():
    # y1 = x1 + x2 = 1, y2 = 2 x1 <= 0.4, least |x| from 0 (equal widths): without the
    # limit x = (0.5, 0.5), y2 = 1; with it x1 = 0.2, x2 = 0.8
    s = solve(affine([0.0, 0.0], [[1.0, 1.0], [2.0, 0.0]]), [0.0, 0.0], [-3.0, -3.0],
              [3.0, 3.0], [Target(0, equals=1.0), Target(1, high=0.4)])
    assert s.met and s.linear
    np.testing.assert_allclose(s.x, [0.2, 0.8], atol=1e-8)


def test_an_objective_on_a_linear_problem_ends_at_the_vertex():
    # maximise y2 = x1 - x2 with y1 = x1 + x2 = 1 and x in [0, 1]^2: x = (1, 0)
    s = solve(affine([0.0, 0.0], [[1.0, 1.0], [1.0, -1.0]]), [0.5, 0.5], [0.0, 0.0],
              [1.0, 1.0], [Target(0, equals=1.0)], Objective(1, "maximize"))
    assert s.met
    np.testing.assert_allclose(s.x, [1.0, 0.0], atol=1e-8)


def nonlinear(x):
    """y1 = x1 x2 (bilinear), y2 = x1^2 + x2^2."""
    x = np.atleast_2d(x)
    return np.column_stack([x[:, 0] * x[:, 1], x[:, 0] ** 2 + x[:, 1] ** 2])


def test_a_nonlinear_equality_against_a_grid_search():
    # x1 x2 = 0.5 closest (normalised) to the base (0.2, 1.0), bounds [0, 2] and [0, 4]
    base, lower, upper = np.array([0.2, 1.0]), np.array([0.0, 0.0]), np.array([2.0, 4.0])
    s = solve(nonlinear, base, lower, upper, [Target(0, equals=0.5)])
    assert s.met and not s.linear
    # grid search along the constraint curve x2 = 0.5/x1
    x1 = np.linspace(0.125, 2.0, 2_000_001)
    x2 = 0.5 / x1
    change = ((x1 - base[0]) / 2.0) ** 2 + ((x2 - base[1]) / 4.0) ** 2
    best = np.argmin(np.where(x2 <= 4.0, change, np.inf))
    np.testing.assert_allclose(s.x, [x1[best], x2[best]], atol=2e-6)


@pytest.mark.slow  # a grid search
def test_nonlinear_objective_with_an_inequality_against_a_grid_search():
    # least x1^2 + x2^2 with x1 x2 >= 1 on [0.1, 3]^2: x = (1, 1)
    s = solve(nonlinear, [2.5, 2.5], [0.1, 0.1], [3.0, 3.0], [Target(0, low=1.0)],
              Objective(1, "minimize"))
    g = np.linspace(0.1, 3.0, 2901)
    x1, x2 = np.meshgrid(g, g)
    ok = x1 * x2 >= 1.0
    value = np.where(ok, x1 ** 2 + x2 ** 2, np.inf)
    i = np.unravel_index(np.argmin(value), value.shape)
    assert s.met and not s.linear
    np.testing.assert_allclose(s.x, [x1[i], x2[i]], atol=2e-3)
    assert s.outputs[1] <= value[i] + 1e-9


def test_the_same_problem_gives_the_same_answer():
    args = (nonlinear, [0.2, 1.0], [0.0, 0.0], [2.0, 4.0], [Target(0, equals=0.5)])
    first, second = solve(*args), solve(*args)
    assert first.x.tobytes() == second.x.tobytes()
    assert first.evaluations == second.evaluations


def test_the_evaluation_cap_stops_the_search():
    s = solve(nonlinear, [0.2, 1.0], [0.0, 0.0], [2.0, 4.0], [Target(0, equals=0.5)],
              max_evaluations=10)
    assert s.stopped_by == "evaluations" and not s.met
    assert s.evaluations <= 11


def test_violations_of_each_kind():
    targets = [Target(0, equals=1.0, tolerance=0.1), Target(0, low=2.0), Target(0, high=0.5),
               Target(0, low=0.0, high=3.0)]
    np.testing.assert_allclose(violations(targets, np.array([1.5])), [0.4, 0.5, 1.0, 0.0])
    assert violations(targets, np.array([np.nan]))[0] == np.inf


@pytest.mark.parametrize("step", [1e-3, 0.3])
def test_a_slightly_curved_output_is_not_taken_for_linear(step):
    s = solve(lambda x: np.atleast_2d(x)[:, :1] + step * np.atleast_2d(x)[:, :1] ** 2,
              [0.0], [-1.0], [1.0], [Target(0, equals=0.5)])
    assert not s.linear and s.met
    np.testing.assert_allclose(s.x, [(-1 + np.sqrt(1 + 2 * step)) / (2 * step)], atol=1e-9)


# --- one point's bookkeeping on floats is numpy's, to the last bit --------------------

SIGNED = [0.0, -0.0, 0.5, -0.5, 1.0, -1.0, 1e-300, -1e-300, math.inf, -math.inf, math.nan]


def same_bits(a, b) -> bool:
    """Equal floats, zeros of the same sign, NaN where NaN."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    return a.shape == b.shape and bool(np.all(
        (a == b) & (np.signbit(a) == np.signbit(b)) | (np.isnan(a) & np.isnan(b))))


def test_one_points_violations_are_those_of_the_rows_of_many():
    # the many-point path (numpy's maximum, abs and where on arrays) is the reference
    targets = [Target(0, equals=0.0), Target(0, equals=0.5, tolerance=0.5),
               Target(0, equals=-0.0, tolerance=0.0), Target(0, low=-0.0),
               Target(0, high=0.0), Target(0, low=-0.5, high=0.5), Target(0, low=0.0)]
    for value in SIGNED:
        one = violations(targets, np.array([value]))
        many = violations(targets, np.array([[value], [value]]))
        assert same_bits(one, many[1]), (value, one, many[1])


def test_the_clip_of_a_point_is_numpys():
    rows = list(itertools.product(SIGNED[:8] + [math.nan], SIGNED[:8], SIGNED[:8]))
    rows = [(x, lo, hi) for x, lo, hi in rows if lo <= hi]
    x, lo, hi = (np.array(c) for c in zip(*rows))
    for start in range(0, len(rows), 7):           # short vectors, as the solver clips
        part = slice(start, start + 7)
        assert same_bits(_clipped(x[part], lo[part].tolist(), hi[part].tolist()),
                         np.clip(x[part], lo[part], hi[part]))


def reference_linear_equalities(f, base, lower, upper, equals):
    """The linear equalities' answer as numpy arrays compute it: the start clipped to
    the normalised bounds, the probe (the start, a step of 0.5 along each parameter,
    towards the inside, and the solver's two combinations of the steps), the slopes,
    and numpy's least squares of the equalities."""
    base, lower, upper = (np.asarray(v, float) for v in (base, lower, upper))
    scale = upper - lower
    low, high = (lower - base) / scale, (upper - base) / scale
    start = np.clip(np.zeros_like(base), low, high)
    n = len(base)
    step = np.where(high - start >= 0.5, 0.5, -0.5)
    combinations = _weights(2, 9)[:, :n] * step
    probes = np.empty((n + 3, n))
    probes[:] = start
    probes[1:n + 1] += np.diag(step)
    probes[n + 1:] += combinations
    y = np.asarray(f(base + probes * scale))
    slope = (y[1:n + 1] - y[0]).T / step
    rows = list(range(len(equals)))
    a = slope[rows]
    c = np.array(equals) - y[0][rows] + a @ start
    u = np.linalg.lstsq(a, c, rcond=None)[0]
    if not ((u >= low).all() and (u <= high).all()):
        return None                            # the bounds bind: another path
    return base + np.clip(u, low, high) * scale


def test_linear_equalities_are_numpys_to_the_last_bit():
    compared = 0
    for seed in range(40):
        rng = np.random.default_rng(seed)
        n, k = int(rng.integers(1, 9)), int(rng.integers(1, 3))
        k = min(k, n)
        slopes, y0 = rng.normal(size=(k, n)), rng.normal(size=k)
        base = rng.choice([0.0, -0.0, 0.3, -1.7], size=n)
        lower = base - rng.uniform(0.5, 3.0, size=n)
        upper = base + rng.uniform(0.5, 3.0, size=n)
        if seed % 4 == 0:                          # the base on a bound: a start of zero
            lower[0] = base[0]
        if seed % 4 == 1:                          # near the top: the probe steps down
            upper[-1] = base[-1] + 0.2
        f = affine(y0, slopes)
        # outputs of a point near the base: the least change to them is short
        near = np.clip(base + rng.uniform(-0.1, 0.1, size=n), lower, upper)
        equals = list(y0 + slopes @ near)
        s = solve(f, base, lower, upper, [Target(j, equals=e) for j, e in enumerate(equals)])
        assert s.linear and s.met and s.evaluations == n + 4
        reference = reference_linear_equalities(f, base, lower, upper, equals)
        if reference is None:                      # the bounds bind: inside them
            assert np.all(s.x >= lower) and np.all(s.x <= upper)
        else:
            assert same_bits(s.x, reference), seed
            compared += 1
    assert compared >= 25


# --- an answer on a bound ----------------------------------------------------------

def curved_in_the_first(x):
    """y1 = x1 + 0.1 x1^2 (rising on [-0.5, 1]), y2 = |x|^2."""
    x = np.atleast_2d(x)
    return np.column_stack([x[:, 0] + 0.1 * x[:, 0] ** 2, (x ** 2).sum(axis=1)])


@pytest.mark.parametrize("target", [Target(0, low=1.1), Target(0, equals=1.1, tolerance=0.0)],
                         ids=["limit", "equality"])
@pytest.mark.parametrize("objective", [None, Objective(1, "minimize")], ids=["least", "min"])
def test_a_target_met_only_on_a_bound_is_met_there(target, objective):
    # y1 >= 1.1 (or = 1.1) holds on [-0.5, 1]^5 only at x1 = 1, the top of its range: the
    # least change from 0, and the least |x|^2, is (1, 0, 0, 0, 0); no corner start of
    # the search lies there (the first 16 have x1 = -0.5)
    n = 5
    s = solve(curved_in_the_first, np.zeros(n), np.full(n, -0.5), np.ones(n), [target],
              objective)
    assert s.met and not s.linear and s.stopped_by is None
    assert s.x[0] == 1.0                             # on the bound, not short of it
    np.testing.assert_allclose(s.x[1:], 0.0, atol=1e-6)
    assert s.violations[0] <= 1e-12
    assert np.all(s.x >= -0.5) and np.all(s.x <= 1.0)
    assert s.evaluations < 1000


def test_a_limit_met_only_on_the_lower_bound_is_met_there():
    # y1 = x1 + 0.1 x1^2 <= -0.475 holds on [-0.5, 1] only at x1 = -0.5
    n = 5
    s = solve(curved_in_the_first, np.zeros(n), np.full(n, -0.5), np.ones(n),
              [Target(0, high=-0.475)])
    assert s.met and s.x[0] == -0.5
    np.testing.assert_allclose(s.x[1:], 0.0, atol=1e-6)


def test_targets_out_of_reach_past_a_bound_answer_the_bound_unmet():
    # y1 >= 1.2 is out of reach (y1 <= 1.1 on the box): not met, and the point of least
    # violation is on the bound x1 = 1, violating by 0.1 (not the start, x1 = 0)
    n = 3
    s = solve(curved_in_the_first, np.zeros(n), np.full(n, -0.5), np.ones(n),
              [Target(0, low=1.2)])
    assert not s.met and s.stopped_by is None
    assert s.x[0] == 1.0
    np.testing.assert_allclose(s.violations, [0.1], atol=1e-12)


def test_an_answer_past_a_bound_by_the_optimizers_tolerance_is_clipped_and_met(monkeypatch):
    # an optimizer whose answer oversteps the top of x1's range by 1e-9 (of the range):
    # the point clipped to the bound meets y1 >= 1.1 (met only at x1 = 1), so it is the
    # answer, on the bound
    import service.model.design_search as search

    found = search._feasible

    def overstepping(model, u0):
        u = found(model, u0).copy()
        u[0] = model.problem.upper[0] + 1e-9
        return u

    monkeypatch.setattr(search, "_feasible", overstepping)
    n = 5
    s = solve(curved_in_the_first, np.zeros(n), np.full(n, -0.5), np.ones(n),
              [Target(0, low=1.1)])
    assert s.met and s.x[0] == 1.0
    np.testing.assert_allclose(s.x[1:], 0.0, atol=1e-6)


def test_an_optimum_that_fails_the_targets_is_not_answered_by_its_start(monkeypatch):
    # least y2 = |x|^2 with y1 = x1 + 0.1 x1^2 >= 0.21 on [-1, 1]^2, from the feasible
    # base (0.9, 0.9): SLSQP made to end short of the limit (infeasible by 1e-6 of the
    # range in x1), so that its answer fails the target; feasibility restored from
    # that answer gives a met point far better than SLSQP's start, which is not answered
    import service.model.design_search as search

    optimal = search._optimal
    starts = []

    def short(model, u0, scale, *args):
        starts.append(np.array(u0, dtype=float))
        u = optimal(model, u0, scale, *args).copy()
        u[0] -= 1e-6
        return u

    monkeypatch.setattr(search, "_optimal", short)
    s = solve(curved_in_the_first, [0.9, 0.9], [-1.0, -1.0], [1.0, 1.0],
              [Target(0, low=0.21)], Objective(1, "minimize"))
    assert s.met
    assert s.outputs[0] >= 0.21 - 1e-9
    start = 0.9 + starts[0] * 2.0                 # SLSQP's start in the fields' units
    np.testing.assert_allclose(start, [0.9, 0.9], atol=1e-6)
    assert s.outputs[1] < 0.25 * float(start @ start)
