"""Non-dominated designs, and fronts against fronts known in closed form."""

from __future__ import annotations

import numpy as np
import pytest

from service.model.design import Objective, Target
from service.studies.pareto import design_front, minimised, nondominated

BOTH = [Objective(0, "minimize"), Objective(1, "minimize")]


def test_nondominated_keeps_the_front_and_one_of_equal_rows():
    g = np.array([[1.0, 5.0], [2.0, 3.0], [2.0, 4.0], [3.0, 1.0], [1.0, 5.0 + 1e-14],
                  [4.0, 4.0]])
    assert nondominated(g).tolist() == [True, True, False, True, False, False]


def front(f, base, lower, upper, objectives=BOTH, targets=(), steps=12):
    found = design_front(f, np.asarray(base, float), np.asarray(lower, float),
                         np.asarray(upper, float), list(targets), objectives, steps,
                         max_evaluations=100_000, max_seconds=60.0)
    assert found.stopped_by is None
    x = np.array([x for x, _ in found.designs])
    g = minimised(np.array([values for _, values in found.designs]),
                  [o.sense for o in objectives])
    return x, g


def two_quadratics(a, b, c, d):
    """f1 = (x - a)^2 + (y - b)^2, f2 = (x - c)^2 + (y - d)^2."""
    def f(points):
        p = np.atleast_2d(points)
        return np.column_stack([(p[:, 0] - a) ** 2 + (p[:, 1] - b) ** 2,
                                (p[:, 0] - c) ** 2 + (p[:, 1] - d) ** 2])
    return f


def distance_to_pareto_set(points, a, b, c, d):
    """Distance of each point to the Pareto set of the two quadratics on [0, 1]^2: the
    minimisers of w f1 + (1 - w) f2, w in [0, 1], are the box's projections
    (clips) of the weighted centres (a, b) w + (c, d)(1 - w), a segment where the
    centres lie in the box."""
    t = np.linspace(0.0, 1.0, 200_001)
    centres = np.clip(np.column_stack([a + t * (c - a), b + t * (d - b)]), 0.0, 1.0)
    return np.array([np.min(np.hypot(*(centres - p).T)) for p in points])


@pytest.mark.parametrize("c, d", [(0.8, 0.6), (1.4, 0.6)], ids=["inside", "past the box"])
def test_two_quadratics_trace_the_segment_between_their_minima(c, d):
    a, b = 0.2, 0.3
    x, g = front(two_quadratics(a, b, c, d), [0.5, 0.9], [0.0, 0.0], [1.0, 1.0])
    assert len(x) >= 10
    assert np.all(distance_to_pareto_set(x, a, b, c, d) <= 1e-5)
    assert np.all(g[1:, 0] > g[:-1, 0])                       # sorted by the first
    assert nondominated(g).all()
    # the ends are the individual minima: (a, b), and (c, d) projected onto the box
    end = np.clip([c, d], 0.0, 1.0)
    np.testing.assert_allclose(x[0], [a, b], atol=1e-5)
    np.testing.assert_allclose(x[-1], end, atol=1e-5)
    assert g[0, 0] <= 1e-9
    assert g[-1, 1] <= (c - end[0]) ** 2 + (d - end[1]) ** 2 + 1e-9
    # on the segment inside the box sqrt(f1) + sqrt(f2) is the centres' distance
    inside = np.all((x > 1e-9) & (x < 1 - 1e-9), axis=1)
    np.testing.assert_allclose(np.sqrt(g[inside, 0]) + np.sqrt(g[inside, 1]),
                               np.hypot(c - a, d - b), atol=1e-5)


def test_a_linear_trade_off_ends_at_its_corners_with_no_weakly_dominated_point():
    # f1 = x, f2 = 1 - x + y on [0, 1]^2: y is free to take any value at the least f1
    # (x = 0), but every y > 0 is beaten in f2 at no cost: the front is y = 0,
    # f1 + f2 = 1, from (0, 1) to (1, 0), every point of it Pareto optimal
    def f(points):
        p = np.atleast_2d(points)
        return np.column_stack([p[:, 0], 1.0 - p[:, 0] + p[:, 1]])

    x, g = front(f, [0.5, 0.5], [0.0, 0.0], [1.0, 1.0])
    assert len(x) >= 10
    np.testing.assert_allclose(g[0], [0.0, 1.0], atol=1e-9)
    np.testing.assert_allclose(g[-1], [1.0, 0.0], atol=1e-9)
    np.testing.assert_allclose(g.sum(axis=1), 1.0, atol=1e-9)
    np.testing.assert_allclose(x[:, 1], 0.0, atol=1e-9)
    assert nondominated(g).all()
    # the grid's even steps in f2 (11 between 1 and 0)
    np.testing.assert_allclose(np.diff(g[:, 1]), -1.0 / 11.0, atol=1e-9)


def test_a_maximized_objective_and_a_target_bound_the_front():
    # maximise f1 = x and minimise f2 = 1 - x + y under the target x <= 0.6: both
    # gain as x grows and f2 gains as y falls, so the objectives do not conflict and
    # the front is the one point (0.6, 0); any other point the sweep finds is dominated
    def f(points):
        p = np.atleast_2d(points)
        return np.column_stack([p[:, 0], 1.0 - p[:, 0] + p[:, 1]])

    x, g = front(f, [0.2, 0.5], [0.0, 0.0], [1.0, 1.0],
                 objectives=[Objective(0, "maximize"), Objective(1, "minimize")],
                 targets=[Target(0, high=0.6)])
    assert len(x) == 1
    np.testing.assert_allclose(x[0], [0.6, 0.0], atol=1e-9)
    np.testing.assert_allclose(g[0], [-0.6, 0.4], atol=1e-9)
