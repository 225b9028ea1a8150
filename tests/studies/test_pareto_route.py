"""``/v1/design`` with objectives: Pareto fronts against their analytic shape."""

from __future__ import annotations

import numpy as np
import pytest

from service.api.presets import preset_request
from tests.conftest import problem

# The paper's conventional car braking at 0.6 g, lambda 1.5: Fx = -9000 N, Fx1 = -5400 N,
# Fx2 = -3600 N, h = 0.6 m, L = 2.6 m, K1 = 42000, K2 = 60000 N/m, rear dX/dZ 0.5.
FX, FX1, FX2, H, L, K1, K2, X2 = -9000.0, -5400.0, -3600.0, 0.6, 2.6, 42000.0, 60000.0, 0.5


def hand_pitch(x1: float) -> float:
    """Conventional axles: d1 = (Fx1 x1 - Fx h/L)/K1, d2 = (Fx2 x2 + Fx h/L)/K2 and
    pitch = (d2 - d1)/L (eqs. of docs/DERIVATION.md, by hand)."""
    transfer = FX * H / L
    d1, d2 = (FX1 * x1 - transfer) / K1, (FX2 * X2 + transfer) / K2
    return (d2 - d1) / L


def hand_anti(x1: float) -> float:
    return 100.0 * (FX1 / FX) * x1 * L / H


def _body(**changes) -> dict:
    body = {"base": preset_request("paper-conventional"),
            "free": [{"parameter": "suspension.front.derivative", "min": -1.0, "max": 1.0}],
            "targets": [],
            "objectives": [{"minimize_abs": "pitch"}, {"minimize_abs": "front.anti_percent"}]}
    body.update(changes)
    return body


async def test_the_hand_pitch_is_the_services(client):
    point = preset_request("paper-conventional")
    point["suspension"]["front"]["derivative"] = 0.3
    one = (await client.post("/v1/steady-state", json=point)).json()
    assert one["pitch"] == pytest.approx(hand_pitch(0.3), rel=1e-12)
    assert one["front"]["anti_percent"] == pytest.approx(hand_anti(0.3), rel=1e-12)


async def test_pitch_against_anti_dive_is_the_straight_front_to_the_zero_pitch_derivative(
        client):
    # pitch and anti % are both affine in dX/dZ|1: between 0 (no anti-dive) and the
    # zero-pitch derivative x* the front is |pitch| = |p0| (1 - |anti|/|anti(x*)|)
    slope = hand_pitch(1.0) - hand_pitch(0.0)
    zero = -hand_pitch(0.0) / slope
    response = await client.post("/v1/design", json=_body())
    assert response.status_code == 200, response.text
    found = response.json()
    assert found["method"] == "epsilon-constraint" and found["stopped_by"] is None
    front = found["pareto"]
    assert len(front) >= 8
    p0, a_star = abs(hand_pitch(0.0)), abs(hand_anti(zero))
    for design in front:
        x1 = design["values"]["suspension.front.derivative"]
        assert min(0.0, zero) - 1e-6 <= x1 <= max(0.0, zero) + 1e-6
        pitch, anti = abs(design["outputs"]["pitch"]), abs(design["outputs"]["front.anti_percent"])
        assert pitch == pytest.approx(abs(hand_pitch(x1)), rel=1e-9, abs=1e-12)
        assert pitch == pytest.approx(p0 * (1 - anti / a_star), abs=1e-6 * p0)
    firsts = [abs(d["outputs"]["pitch"]) for d in front]
    assert firsts == sorted(firsts)                                  # by the first objective
    assert firsts[0] == pytest.approx(0.0, abs=1e-6 * p0)            # the zero-pitch end
    assert abs(front[-1]["outputs"]["front.anti_percent"]) == pytest.approx(0.0, abs=1e-3)
    again = (await client.post("/v1/design", json=_body())).json()
    assert again == found


async def test_targets_constrain_the_front(client):
    body = _body(targets=[{"output": "front.anti_percent", "min": -40.0, "max": 40.0}])
    found = (await client.post("/v1/design", json=body)).json()
    assert found["pareto"]
    assert all(abs(d["outputs"]["front.anti_percent"]) <= 40.0 + 1e-6 for d in found["pareto"])


def hand_pitch_both(x1: float, x2: float) -> float:
    """:func:`hand_pitch` with the rear derivative ``x2`` free too."""
    transfer = FX * H / L
    d1, d2 = (FX1 * x1 - transfer) / K1, (FX2 * x2 + transfer) / K2
    return (d2 - d1) / L


async def test_both_derivatives_free_end_in_pareto_optimal_points(client):
    # |pitch| against |anti %| with D1 and D2 in [-1, 1]: anti depends on D1 alone and
    # pitch falls as D2 falls (Fx2 < 0) for any D1 in [0, x*], so every Pareto point
    # has D2 = -1, the bottom of its range: from D1 = x*, zero pitch with the least
    # anti (pitch(x*, -1) = 0), to D1 = 0, no anti with the least pitch. A zero-pitch
    # end with D2 above -1 has zero pitch too but more anti: weakly dominated
    body = _body(free=[{"parameter": "suspension.front.derivative", "min": -1.0, "max": 1.0},
                       {"parameter": "suspension.rear.derivative", "min": -1.0, "max": 1.0}])
    found = (await client.post("/v1/design", json=body)).json()
    assert found["stopped_by"] is None
    front = found["pareto"]
    assert len(front) >= 8
    c1 = hand_pitch_both(1.0, -1.0) - hand_pitch_both(0.0, -1.0)
    zero = -hand_pitch_both(0.0, -1.0) / c1
    assert 0 < zero < 1
    p0, a_star = abs(hand_pitch_both(0.0, -1.0)), abs(hand_anti(zero))
    for design in front:
        x1 = design["values"]["suspension.front.derivative"]
        assert design["values"]["suspension.rear.derivative"] == pytest.approx(-1.0, abs=1e-6)
        assert -1e-6 <= x1 <= zero + 1e-6
        pitch, anti = abs(design["outputs"]["pitch"]), abs(design["outputs"]["front.anti_percent"])
        assert pitch == pytest.approx(p0 * (1 - anti / a_star), abs=1e-6 * p0)
    first, last = front[0], front[-1]
    assert abs(first["outputs"]["pitch"]) == pytest.approx(0.0, abs=1e-6 * p0)
    assert abs(first["outputs"]["front.anti_percent"]) == pytest.approx(a_star, rel=1e-6)
    assert abs(last["outputs"]["front.anti_percent"]) == pytest.approx(0.0, abs=1e-6 * a_star)
    assert abs(last["outputs"]["pitch"]) == pytest.approx(p0, rel=1e-6)


def dominated_by_any(point: np.ndarray, others: np.ndarray, scale: np.ndarray) -> bool:
    """Whether a row of ``others`` is no worse than ``point`` in both objectives (to
    1e-9 of each objective's ``scale``: rounding) and better in one by more than 1e-6
    of its scale."""
    no_worse = np.all(others <= point + 1e-9 * scale, axis=1)
    better = np.any(others < point - 1e-6 * scale, axis=1)
    return bool(np.any(no_worse & better))


@pytest.mark.parametrize("changes", [{}, {"targets": [{"output": "front.anti_percent",
                                                       "min": -40.0, "max": 40.0}]}],
                         ids=["free", "anti limited"])
async def test_no_design_dominates_a_front_point(client, changes):
    # the invariant on the route's own examples: no two front points dominate each
    # other, and no design of a fine grid of D1 over its range (the objectives by hand)
    # that meets the targets dominates one
    body = _body(**changes)
    front = (await client.post("/v1/design", json=body)).json()["pareto"]
    assert front
    g = np.array([[abs(d["outputs"]["pitch"]), abs(d["outputs"]["front.anti_percent"])]
                  for d in front])
    grid = np.linspace(-1.0, 1.0, 200_001)
    pitch = np.abs(hand_pitch(0.0) + (hand_pitch(1.0) - hand_pitch(0.0)) * grid)
    anti = np.abs(hand_anti(1.0) * grid)
    meets = anti <= 40.0 if changes else np.ones_like(grid, dtype=bool)
    designs = np.column_stack([pitch, anti])[meets]
    scale = np.max(np.abs(designs), axis=0)
    for i, point in enumerate(g):
        assert not dominated_by_any(point, np.delete(g, i, axis=0), scale), point
        assert not dominated_by_any(point, designs, scale), point


BAD = [
    (_body(objectives=[{"minimize": "pitch"}]), ["objectives"], "at least 2"),
    (_body(objective={"minimize": "bounce"}), [], "not both"),
    (_body(objectives=[{"minimize": "pitch"}, {"minimize": "ride.comfort.total"}]),
     ["objectives", 1, "minimize"], "base.ride.road"),
    (_body(objectives=[{"minimize": "pitch"}, {"maximize": "pitch"}]), [], "different output"),
    ({**_body(), "objectives": None, "population": 4,
      "targets": [{"output": "pitch", "equals": 0.0}]}, [], "go with objectives"),
    ({**_body(), "objectives": None}, [], "at least one target"),
    ({**_body(), "generations": 50}, ["generations"], "epsilon-constraint sweep"),
    ({**_body(), "generations": 50, "objectives": None,
      "targets": [{"output": "pitch", "equals": 0.0}]}, ["generations"], "population"),
]


@pytest.mark.parametrize("body,loc,words", BAD, ids=[str(i) for i in range(len(BAD))])
async def test_bad_objectives_are_422(client, body, loc, words):
    found = problem(await client.post("/v1/design", json=body), 422)
    assert any(e["loc"][:len(loc) + 1] == ["body", *loc] for e in found["errors"]), found
    assert words in found["detail"]
