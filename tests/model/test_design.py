"""The design solver on outputs written in the tests: linear ones against their
minimum-norm and KKT solutions worked by hand, nonlinear ones against grid searches."""

from __future__ import annotations

import numpy as np
import pytest

from service.model.design import Objective, Target, solve, violations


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
