"""POST /v1/design over HTTP, against the paper's closed forms written here:
theta = Fx h (K1 + K2)/(L^2 K1 K2) - Fx1 D1/(L K1) + Fx2 D2/(L K2) and
Z = (b d1 + a d2)/L with d1 = (Fx1 D1 - Fx h/L)/K1, d2 = (Fx2 D2 + Fx h/L)/K2
(conventional suspension, eqs. (10)-(13) of the paper as corrected in docs/ERRATA.md)."""

from __future__ import annotations

import copy
import json
import math

import numpy as np
import pytest

from schemas import Problem
from schemas.design import DesignResponse
from service.api.presets import preset_request

# The paper's Table 1 car: W = 15000 N, a = 1.2 m, b = 1.4 m, h = 0.6 m, K1 = 42 kN/m,
# K2 = 60 kN/m; lambda = Fx1/Fx2 = 1.5, so Fx1 = 0.6 Fx and Fx2 = 0.4 Fx
W, A, B, H, K1, K2 = 15000.0, 1.2, 1.4, 0.6, 42000.0, 60000.0
L = A + B
DEG = 180 / math.pi
FRONT, REAR = "suspension.front.derivative", "suspension.rear.derivative"


def forces(z):
    fx = -z * W
    return fx, 0.6 * fx, 0.4 * fx


def pitch(z, d1, d2):
    """theta [rad] at braking rate z [g] with derivatives d1, d2."""
    fx, fx1, fx2 = forces(z)
    return fx * H * (K1 + K2) / (L * L * K1 * K2) - fx1 * d1 / (L * K1) + fx2 * d2 / (L * K2)


def bounce(z, d1, d2):
    fx, fx1, fx2 = forces(z)
    defl1 = (fx1 * d1 - fx * H / L) / K1
    defl2 = (fx2 * d2 + fx * H / L) / K2
    return (B * defl1 + A * defl2) / L


def base_at(z, **suspension):
    base = copy.deepcopy(preset_request("paper-conventional"))
    base["longitudinal"]["acceleration_g"] = -z
    for axle, values in suspension.items():
        base["suspension"][axle].update(values)
    return base


def body(base, free, targets, objective=None):
    out = {"base": base, "free": [{"parameter": p, "min": lo, "max": hi} for p, lo, hi in free],
           "targets": targets}
    if objective is not None:
        out["objective"] = objective
    return out


async def post(client, request, status=200):
    response = await client.post("/v1/design", json=request)
    assert response.status_code == status, response.text
    answer = response.json()
    if status == 200:
        DesignResponse.model_validate(answer)
    return answer


async def test_zero_pitch_at_0_8_g_with_the_least_change(client):
    z = 0.8
    answer = await post(client, body(base_at(z), [(FRONT, -1.0, 1.0), (REAR, -1.0, 1.0)],
                                     [{"output": "pitch_deg", "equals": 0.0}]))
    # theta = theta_b + c1 (D1 + 0.5) + c2 (D2 - 0.5), linear; with u = change/2 (both
    # ranges are 2 wide) the least |u| on theta = 0 is u = -theta_b g/|g|^2, g = 2 c
    _, fx1, fx2 = forces(z)
    c = np.array([-fx1 / (L * K1), fx2 / (L * K2)])
    g = 2.0 * c
    u = -pitch(z, -0.5, 0.5) * g / (g @ g)
    expected = np.array([-0.5, 0.5]) + 2.0 * u
    assert answer["met"] is True and answer["method"] == "linear"
    np.testing.assert_allclose([answer["values"][FRONT], answer["values"][REAR]], expected,
                               rtol=1e-9)
    assert abs(answer["result"]["pitch"]) < 1e-12
    assert answer["targets"] == [{"output": "pitch_deg", "value": pytest.approx(0, abs=1e-9),
                                  "met": True, "violation": 0.0}]
    assert answer["result"]["bounce"] == pytest.approx(bounce(z, *expected), rel=1e-12)


async def test_a_derivative_at_its_bound_leaves_the_rest_to_the_other(client):
    # with both in [-0.5, 0.5] the least change above needs D1 > 0.5: D1 stays at 0.5
    # (the bound is active) and D2 solves theta = 0 alone
    z = 0.8
    answer = await post(client, body(base_at(z), [(FRONT, -0.5, 0.5), (REAR, -0.5, 0.5)],
                                     [{"output": "pitch_deg", "equals": 0.0}]))
    _, fx1, fx2 = forces(z)
    d2 = -(pitch(z, 0.5, 0.0)) / (fx2 / (L * K2))
    assert answer["met"] is True
    np.testing.assert_allclose([answer["values"][FRONT], answer["values"][REAR]], [0.5, d2],
                               rtol=1e-9, atol=1e-12)
    assert abs(pitch(z, 0.5, d2)) < 1e-15


async def test_zero_pitch_and_zero_bounce_is_the_2x2_solve(client):
    z = 0.6
    answer = await post(client, body(base_at(z), [(FRONT, -5.0, 5.0), (REAR, -5.0, 5.0)],
                                     [{"output": "pitch", "equals": 0.0, "tolerance": 0.0},
                                      {"output": "bounce", "equals": 0.0, "tolerance": 0.0}]))
    fx, fx1, fx2 = forces(z)
    matrix = np.array([[-fx1 / (L * K1), fx2 / (L * K2)],
                       [B * fx1 / (L * K1), A * fx2 / (L * K2)]])
    rhs = -np.array([fx * H * (K1 + K2) / (L * L * K1 * K2),
                     (-B * fx * H / L / K1 + A * fx * H / L / K2) / L])
    expected = np.linalg.solve(matrix, rhs)
    np.testing.assert_allclose([answer["values"][FRONT], answer["values"][REAR]], expected,
                               rtol=1e-9)
    assert abs(answer["result"]["pitch"]) < 1e-13 and abs(answer["result"]["bounce"]) < 1e-13
    assert answer["met"] is True and answer["method"] == "linear"


async def test_an_anti_dive_limit_that_binds(client):
    z = 0.6
    # the least change to zero pitch (both in [-1, 1]) has anti = 100 (Fx1/Fx) D1 L/h
    _, fx1, fx2 = forces(z)
    g = 2.0 * np.array([-fx1 / (L * K1), fx2 / (L * K2)])
    free_d1 = -0.5 + 2.0 * (-pitch(z, -0.5, 0.5) * g / (g @ g))[0]
    free_anti = 100 * 0.6 * free_d1 * L / H
    limit = round(free_anti - 10.0)
    answer = await post(client, body(base_at(z), [(FRONT, -1.0, 1.0), (REAR, -1.0, 1.0)],
                                     [{"output": "pitch_deg", "equals": 0.0},
                                      {"output": "front.anti_percent", "max": limit}]))
    # the problem is convex, so the limit is active: D1 from it, D2 from theta = 0
    d1 = limit * H / (100 * 0.6 * L)
    d2 = -(pitch(z, d1, 0.0)) / (fx2 / (L * K2))
    assert answer["met"] is True
    np.testing.assert_allclose([answer["values"][FRONT], answer["values"][REAR]], [d1, d2],
                               rtol=1e-8)
    assert answer["result"]["front"]["anti_percent"] == pytest.approx(limit, rel=1e-9)
    assert answer["targets"][1]["met"] is True


async def test_targets_out_of_reach_give_the_least_violation(client):
    # only D2 free, in [-1, 0]: theta = 0 needs D2 far below -1, so the best is -1
    z = 0.6
    _, fx1, fx2 = forces(z)
    needed = -pitch(z, -0.5, 0.0) / (fx2 / (L * K2))
    assert needed < -2
    answer = await post(client, body(base_at(z), [(REAR, -1.0, 0.0)],
                                     [{"output": "pitch_deg", "equals": 0.0}]))
    assert answer["met"] is False
    assert answer["values"][REAR] == pytest.approx(-1.0, abs=1e-12)
    shortfall = abs(pitch(z, -0.5, -1.0)) * DEG - 1e-6
    assert answer["targets"] == [{"output": "pitch_deg", "value": pytest.approx(
        pitch(z, -0.5, -1.0) * DEG, rel=1e-12), "met": False,
        "violation": pytest.approx(shortfall, rel=1e-12)}]


def centres(front_distance=2.0, front_height=0.1, rear_distance=2.5, rear_height=0.1):
    return {"front": {"derivative": None, "instant_centre": {"distance": front_distance,
                                                             "height": front_height}},
            "rear": {"derivative": None, "instant_centre": {"distance": rear_distance,
                                                            "height": rear_height}}}


def base_with_centres(z, **kwargs):
    base = base_at(z)
    for axle, values in centres(**kwargs).items():
        del base["suspension"][axle]["derivative"]
        base["suspension"][axle]["instant_centre"] = values["instant_centre"]
    return base


FH = "suspension.front.instant_centre.height"
RH = "suspension.rear.instant_centre.height"
FD = "suspension.front.instant_centre.distance"


async def test_instant_centre_heights_are_linear(client):
    # D1 = h1/e1, D2 = -h2/e2 (outboard): pitch is linear in the heights
    z = 0.8
    answer = await post(client, body(base_with_centres(z), [(FH, -2.0, 2.0), (RH, -2.0, 2.0)],
                                     [{"output": "pitch_deg", "equals": 0.0}]))
    _, fx1, fx2 = forces(z)
    c = np.array([-fx1 / (L * K1) / 2.0, -fx2 / (L * K2) / 2.5])   # per metre of height
    # equal ranges: the least normalised change is the least change in metres
    expected = 0.1 - pitch(z, 0.1 / 2.0, -0.1 / 2.5) * c / (c @ c)
    assert np.all(np.abs(expected) < 2)
    assert answer["method"] == "linear" and answer["met"] is True
    np.testing.assert_allclose([answer["values"][FH], answer["values"][RH]], expected,
                               rtol=1e-9)


@pytest.mark.slow  # a grid search
async def test_a_nonlinear_design_against_a_grid_search(client):
    # free: the front SVIC distance e1 (D1 = h1/e1, not affine) and the rear SVIC height
    z = 0.8
    request = body(base_with_centres(z, front_height=0.8), [(FD, 1.0, 4.0), (RH, 0.0, 2.0)],
                   [{"output": "pitch_deg", "equals": 0.0, "tolerance": 1e-9}])
    answer = await post(client, request)
    assert answer["method"] == "optimizer" and answer["met"] is True
    # the grid: e1 on a fine grid; for each, the rear height with theta = 0 (linear in it)
    _, fx1, fx2 = forces(z)
    e1 = np.linspace(1.0, 4.0, 3_000_001)
    h2 = pitch(z, 0.8 / e1, 0.0) / (fx2 / (L * K2)) * 2.5
    change = ((e1 - 2.0) / 3.0) ** 2 + ((h2 - 0.1) / 2.0) ** 2
    best = np.argmin(np.where((h2 >= 0) & (h2 <= 2), change, np.inf))
    assert 0 < best < e1.size - 1
    np.testing.assert_allclose([answer["values"][FD], answer["values"][RH]],
                               [e1[best], h2[best]], atol=1e-5)
    assert abs(pitch(z, 0.8 / answer["values"][FD], -answer["values"][RH] / 2.5)) * DEG < 1e-8
    assert answer["evaluations"] < 500


async def test_the_same_request_gives_the_same_answer(client):
    request = body(base_with_centres(0.8, front_height=0.8), [(FD, 1.0, 4.0), (RH, 0.0, 2.0)],
                   [{"output": "pitch_deg", "equals": 0.0}],
                   {"minimize_abs": "bounce"})
    first = await client.post("/v1/design", json=request)
    second = await client.post("/v1/design", json=request)
    assert first.status_code == 200, first.text
    assert first.content == second.content


async def test_an_objective_with_the_targets(client):
    # maximise the front anti-dive with zero pitch and both derivatives in [-1, 1]:
    # D1 at its top, 1, while D2 = ... stays inside (checked), so the answer is D1 = 1
    z = 0.6
    _, fx1, fx2 = forces(z)
    d2 = -(pitch(z, 1.0, 0.0)) / (fx2 / (L * K2))
    assert -1 < d2 < 1
    answer = await post(client, body(base_at(z), [(FRONT, -1.0, 1.0), (REAR, -1.0, 1.0)],
                                     [{"output": "pitch_deg", "equals": 0.0}],
                                     {"maximize": "front.anti_percent"}))
    assert answer["met"] is True
    np.testing.assert_allclose([answer["values"][FRONT], answer["values"][REAR]], [1.0, d2],
                               rtol=1e-8)


async def test_the_evaluation_cap_answers_met_false(client_with):
    request = body(base_with_centres(0.8, front_height=0.8), [(FD, 1.0, 4.0), (RH, 0.0, 2.0)],
                   [{"output": "pitch_deg", "equals": 0.0}])
    async with client_with(design_max_evaluations=10) as capped:
        answer = await post(capped, request)
    assert answer["met"] is False and answer["stopped_by"] == "evaluations"
    assert answer["evaluations"] <= 12


def problem(response):
    assert response.status_code == 422, response.text
    assert response.headers["content-type"] == "application/problem+json"
    answer = response.json()
    Problem.model_validate(answer)
    return answer["errors"][0]


GOOD = body(base_at(0.6), [(FRONT, -1.0, 1.0)], [{"output": "pitch_deg", "equals": 0.0}])


def changed(path, value):
    request = copy.deepcopy(GOOD)
    *parents, last = path
    node = request
    for key in parents:
        node = node[key]
    node[last] = value
    return request


@pytest.mark.parametrize("request_body, loc, words", [
    (changed(["free", 0, "parameter"], "suspension.front.stiffnes"), ["free", 0, "parameter"],
     "not a field"),
    (changed(["free", 0, "parameter"], "suspension.front.torque_reaction"),
     ["free", 0, "parameter"], "not a numeric field"),
    (changed(["free", 0, "parameter"], "vehicle.mass"), ["free", 0, "parameter"],
     "not set in the base"),
    (changed(["free", 0], {"parameter": "suspension.front.stiffness", "min": -1.0,
                           "max": 5e4}), ["free", 0, "min"], "greater than 0"),
    (changed(["free", 0], {"parameter": "longitudinal.force_ratio", "min": 1.0,
                           "max": 0.5}), ["free", 0, "max"], "above min"),
    (changed(["free", 0], {"parameter": "longitudinal.force_ratio", "min": 1.0,
                           "max": 1.0}), ["free", 0, "max"], "above min"),
    (changed(["targets", 0], {"output": "pitch_degrees", "equals": 0.0}),
     ["targets", 0, "output"], ""),
    (changed(["targets", 0], {"output": "pitch_deg"}), ["targets", 0], "give equals"),
    (changed(["targets", 0], {"output": "pitch_deg", "equals": 0, "max": 1.0}),
     ["targets", 0], "not both"),
    (changed(["free"], [{"parameter": FRONT, "min": -1.0, "max": 1.0}] * 9), ["free"],
     "at most 8"),
    (changed(["free"], [{"parameter": FRONT, "min": -1.0, "max": 1.0}] * 2), ["free"],
     "repeated"),
    (changed(["free"], []), ["free"], "at least 1"),
    (changed(["objective"], {"minimize": "bounce", "maximize": "pitch"}), ["objective"],
     "exactly one"),
    (changed(["free", 0, "min"], math.inf), ["free", 0, "min"], "finite"),
])
async def test_bad_input_is_a_located_422(client, request_body, loc, words):
    response = await client.post("/v1/design", content=json.dumps(request_body),
                                 headers={"content-type": "application/json"})
    error = problem(response)
    assert error["loc"] == ["body", *loc], error
    assert words.lower() in error["msg"].lower(), error


async def test_a_design_point_the_model_refuses_is_a_located_422(client):
    # the base gives the wheelbase: moving a alone breaks a + b = L at the probes
    request = body(base_at(0.6), [("vehicle.a", 1.0, 1.5)],
                   [{"output": "pitch_deg", "equals": 0.0}])
    error = problem(await client.post("/v1/design", json=request))
    assert error["loc"] == ["body", "base", "vehicle", "wheelbase"]
    assert "design point" in (await client.post("/v1/design", json=request)).json()["detail"]


async def test_the_time_cap_answers_met_false(client_with):
    async with client_with(design_max_seconds=1e-9) as capped:
        answer = await post(capped, GOOD)
    assert answer["met"] is False and answer["stopped_by"] == "seconds"
    # the clipped base is answered: D1 = -0.5 as in the base
    assert answer["values"] == {FRONT: -0.5}
    assert answer["result"]["pitch"] == pytest.approx(pitch(0.6, -0.5, 0.5), rel=1e-12)


async def test_a_coupled_suspension_against_its_closed_form(client):
    # paper-coupled: 1K1 = 30 kN/m, 2K2 = 40 kN/m, Kc = 16 kN/m, D = K1 K2 - Kc^2; eq. (22):
    # theta = Fx h (K1 + K2 + 2 Kc)/(L^2 D) - Fx1 (K2 + Kc) D1/(L D) + Fx2 (K1 + Kc) D2/(L D)
    base = preset_request("paper-coupled")
    k1, k2, kc = (base["suspension"]["front"]["stiffness"],
                  base["suspension"]["rear"]["stiffness"], base["suspension"]["coupling_stiffness"])
    assert (k1, k2, kc) == (30000.0, 40000.0, 16000.0)
    vehicle = base["vehicle"]
    assert (vehicle["weight"], vehicle["a"], vehicle["b"], vehicle["cg_height"]) == (W, A, B, H)
    det = k1 * k2 - kc * kc
    fx, fx1, fx2 = forces(0.6)
    c = np.array([-fx1 * (k2 + kc) / (L * det), fx2 * (k1 + kc) / (L * det)])
    theta_base = fx * H * (k1 + k2 + 2 * kc) / (L * L * det) + c @ [-0.5, 0.5]
    expected = np.array([-0.5, 0.5]) - theta_base * c / (c @ c)    # equal ranges
    answer = await post(client, body(base, [(FRONT, -2.0, 2.0), (REAR, -2.0, 2.0)],
                                     [{"output": "pitch", "equals": 0.0}]))
    assert answer["method"] == "linear" and answer["met"] is True
    np.testing.assert_allclose([answer["values"][FRONT], answer["values"][REAR]], expected,
                               rtol=1e-9)


async def test_the_search_on_a_nonlinear_car_leaves_out_the_split_it_does_not_need(
        client, monkeypatch):
    # a coupled car whose front bump stop engages: its pitch's symmetric split costs
    # solves of their own. The search's evaluations ask for the pitch alone and leave the
    # split out; the answer is the same, byte for byte, as with the split at every
    # evaluation (and the answer's own steady state carries the split)
    base = preset_request("paper-coupled")
    base["longitudinal"]["acceleration_g"] = -0.8
    base["suspension"]["front"]["bump_stop"] = {"clearance": 0.01, "stiffness": 4e5}
    request = body(base, [(FRONT, -1.0, 1.0), (REAR, -1.0, 1.0)],
                   [{"output": "pitch_deg", "equals": 0.0}])
    first = await client.post("/v1/design", json=request)
    assert first.status_code == 200, first.text
    answer = first.json()
    assert answer["met"] is True and answer["result"]["front"]["stop_force"] > 0
    components = answer["result"]["pitch_components"]
    assert all(value is not None for value in components.values()), components
    import service.evaluate.design as design
    monkeypatch.setattr(design, "needs_split", lambda names: True)
    second = await client.post("/v1/design", json=request)
    assert second.content == first.content


async def test_a_limit_met_only_at_the_top_of_a_range_is_met_there(client):
    # anti % = 100 (Fx1/Fx) D1 L/h falls with h: with D1 = 0.003 at 0.6 g (0.67 % at
    # h = 0.7 m, small enough that the target's slack is 1e-9 %), anti <= its value at
    # 0.7 m holds on [0.5, 0.7] only at h = 0.7, the top of the range; the other free
    # fields leave anti as it is, so the least change keeps them at their base values
    # (the search's corner starts all have h = 0.5)
    z, d1 = 0.6, 0.003
    base = base_at(z, front={"derivative": d1})
    limit = 100.0 * 0.6 * d1 * L / 0.7
    free = [("vehicle.cg_height", 0.5, 0.7), (REAR, -0.5, 0.5),
            ("suspension.front.stiffness", 30000.0, 50000.0),
            ("suspension.rear.stiffness", 50000.0, 70000.0),
            ("suspension.front.damping", 5000.0, 10000.0)]
    answer = await post(client, body(base, free, [{"output": "front.anti_percent",
                                                   "max": limit}]))
    assert answer["met"] is True and answer["method"] == "optimizer"
    values = answer["values"]
    assert values["vehicle.cg_height"] == pytest.approx(0.7, rel=1e-15)
    assert answer["targets"][0]["value"] == pytest.approx(limit, rel=1e-12)
    assert answer["targets"][0]["violation"] <= 1e-12
    for path, start in [(REAR, 0.5), ("suspension.front.stiffness", K1),
                        ("suspension.rear.stiffness", K2), ("suspension.front.damping", 8000.0)]:
        assert values[path] == pytest.approx(start, rel=1e-6), path
