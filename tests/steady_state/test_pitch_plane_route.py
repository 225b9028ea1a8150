"""Grade, aerodynamics, traction and laden/unladen braking over HTTP.

Every expected number is computed here from MODEL_NOTES.md sections 1, 5 and 6 written
again (the whole car's force and moment balance solved as a linear system, the axle
equilibria solved with numpy), never taken from the service.
"""

from __future__ import annotations

import math
import pathlib
import re

import numpy as np
import pytest
from numpy.testing import assert_allclose

from schemas import SteadyStateResponse
from schemas.braking import StatesBrakingResponse
from service.api.presets import preset_request
from tests.conftest import problem

DOC = pathlib.Path(__file__).resolve().parents[2] / "docs" / "PITCH_PLANE.md"
W, A, B, H, L = 15000.0, 1.2, 1.4, 0.6, 2.6         # the paper's Table 1 car
K1, K2, D1, D2 = 42000.0, 60000.0, -0.5, 0.5
V200 = 200 / 3.6
AERO = {"speed": V200, "air_density": 1.204, "drag_area": 0.7, "drag_height": 0.5,
        "lift_area": {"front": 0.1, "rear": 0.15}}


def balance(*, along, grade=0.0, drag=0.0, hd=0.0, lift1=0.0, lift2=0.0, weight=W):
    """(N1, N2) from N1 + N2 + L1 + L2 = W cos(alpha) and the moments about the c.g.,
    a N1 - b N2 + h (X + D) + D (hd - h) + a L1 - b L2 = 0."""
    fx = along + drag
    return np.linalg.solve([[1.0, 1.0], [A, -B]],
                           [weight * math.cos(grade) - lift1 - lift2,
                            -(H * fx + drag * (hd - H) + A * lift1 - B * lift2)])


def attitude(fx1, fx2, n1, n2):
    """Conventional linear car: K_i d_i = Fx_i D_i + (N_i - static); theta, Z."""
    d1 = (fx1 * D1 + n1 - W * B / L) / K1
    d2 = (fx2 * D2 + n2 - W * A / L) / K2
    return {"front.deflection": d1, "rear.deflection": d2, "pitch": (d2 - d1) / L,
            "bounce": (B * d1 + A * d2) / L}


def flat(tree, prefix=""):
    out = {}
    for key, value in tree.items():
        if isinstance(value, dict):
            out.update(flat(value, f"{prefix}{key}."))
        else:
            out[prefix + key] = value
    return out


async def post_ok(client, path, body):
    response = await client.post(path, json=body)
    assert response.status_code == 200, response.text
    return response.json()


def paper(**changes):
    body = preset_request("paper-conventional")
    body.update(changes)
    return body


# --- the level, still-air limit ------------------------------------------------------------

NONLINEAR = {"stiffness": None, "spring_curve": {"deflection": [-0.1, 0.0, 0.05, 0.2],
                                                 "force": [-3000.0, 0.0, 2500.0, 12000.0]},
             "bump_stop": {"clearance": 0.06, "stiffness": 250000.0},
             "tyre_stiffness": 220000.0}


def _nonlinear():
    body = paper()
    front = {**body["suspension"]["front"], **NONLINEAR}
    del front["stiffness"]
    body["suspension"]["front"] = front
    body["suspension"]["rear"]["tyre_stiffness"] = 200000.0
    return body


@pytest.mark.parametrize("make", [lambda: paper(), lambda: preset_request("paper-coupled"),
                                  _nonlinear], ids=["conventional", "coupled", "nonlinear"])
async def test_level_still_air_is_todays_answer(client, make):
    today = flat(await post_ok(client, "/v1/steady-state", make()))
    still = {**make(), "road": {"grade_percent": 0.0},
             "aero": {"speed": 0.0, "drag_area": 0.7, "drag_height": 0.5,
                      "lift_area": {"front": 0.1, "rear": 0.2}}}
    answer = flat(await post_ok(client, "/v1/steady-state", still))
    assert answer.keys() == today.keys()
    for key, value in today.items():
        if value is None:
            assert answer[key] is None, key
        else:
            assert answer[key] == pytest.approx(value, rel=1e-12, abs=1e-15), key
    assert today["drag_force"] == 0.0 and today["front.aero_load"] == 0.0
    assert today["rear.aero_load"] == 0.0 and "traction" not in today


# --- the worked examples --------------------------------------------------------------------

def _doc_figures() -> str:
    return DOC.read_text(encoding="utf-8")


def _printed(value: float, digits: int) -> str:
    return f"{value:.{digits}f}"


async def test_worked_example_braking_down_an_8_percent_grade(client):
    """The paper's car, 0.6 g along the road, force_ratio 1.5, down 8 %."""
    alpha = math.atan(-0.08)
    along = W * (-0.6 + math.sin(alpha))           # X = M ax + W sin(alpha); no drag
    fx1, fx2 = 0.6 * along, 0.4 * along            # lambda 1.5: front share 0.6
    n1, n2 = balance(along=along, grade=alpha)
    expected = attitude(fx1, fx2, n1, n2)
    body = await post_ok(client, "/v1/steady-state", paper(road={"grade_percent": -8.0}))
    SteadyStateResponse.model_validate(body)
    got = flat(body)
    for key, value in expected.items():
        assert got[key] == pytest.approx(value, rel=1e-12), key
    assert got["longitudinal_force"] == pytest.approx(along, rel=1e-13)
    assert got["front.wheel_load"] == pytest.approx(n1, rel=1e-12)
    assert got["rear.wheel_load"] == pytest.approx(n2, rel=1e-12)
    # the brake balance of the same car there: z* = cos(alpha)(phi L - b)/h + sin(alpha)
    braking = await post_ok(client, "/v1/braking", {
        "vehicle": body_vehicle(), "distribution": {"force_ratio": 1.5},
        "road": {"grade_percent": -8.0}, "decelerations": {"start": 0.6, "stop": 0.6, "num": 1},
        "adhesion": [0.8]})
    critical = math.cos(alpha) * (0.6 * L - B) / H + math.sin(alpha)
    assert braking["critical_deceleration"] == pytest.approx(critical, rel=1e-13)
    brake = W * (0.6 - math.sin(alpha))
    f_rear = 0.4 * brake / n2
    assert braking["adhesion_utilisation"]["rear"][0] == pytest.approx(f_rear, rel=1e-12)
    doc = _doc_figures()
    for figure in (_printed(expected["pitch"] * 180 / math.pi, 3),
                   _printed(expected["bounce"] * 1000, 2), _printed(n1, 0), _printed(n2, 0),
                   _printed(critical, 3), _printed(f_rear, 3),
                   _printed(-along, 0)):
        assert figure in doc, figure


def body_vehicle():
    return {"weight": W, "a": A, "b": B, "cg_height": H}


async def test_worked_example_200_kmh_with_lift(client):
    """Cruising at 200 km/h (acceleration 0: the rear tyres carry the drag), rear drive
    on mu = 0.8: the drag's moment and the lift unload the axles."""
    q = 0.5 * 1.204 * V200 ** 2
    drag, lift1, lift2 = 0.7 * q, 0.1 * q, 0.15 * q
    along = 0.0
    n1, n2 = balance(along=along, drag=drag, hd=0.5, lift1=lift1, lift2=lift2)
    expected = attitude(0.0, along + drag, n1, n2)
    request = paper(aero=AERO, traction={"drive": "rear", "adhesion": 0.8},
                    longitudinal={"acceleration_g": 0.0})
    body = await post_ok(client, "/v1/steady-state", request)
    SteadyStateResponse.model_validate(body)
    got = flat(body)
    for key, value in expected.items():
        assert got[key] == pytest.approx(value, rel=1e-11), key
    assert got["drag_force"] == pytest.approx(drag, rel=1e-14)
    assert got["front.aero_load"] == pytest.approx(lift1, rel=1e-14)
    assert got["rear.aero_load"] == pytest.approx(lift2, rel=1e-14)
    assert got["front.wheel_load"] == pytest.approx(n1, rel=1e-12)
    # traction limit: the largest X with X + D = mu N2(X), solved here as a linear equation
    n2_0 = balance(along=0.0, drag=drag, hd=0.5, lift1=lift1, lift2=lift2)[1]
    slope = balance(along=1.0, drag=drag, hd=0.5, lift1=lift1, lift2=lift2)[1] - n2_0
    x_max = (0.8 * n2_0 - drag) / (1.0 - 0.8 * slope)
    assert got["traction.max_acceleration_g"] == pytest.approx(x_max / W, rel=1e-12)
    assert got["traction.limited_by"] == "rear" and got["traction.wheelspin"] is False
    assert got["traction.utilisation.rear"] == pytest.approx(drag / n2, rel=1e-12)
    doc = _doc_figures()
    for figure in (_printed(drag, 1), _printed(lift1, 1), _printed(lift2, 1),
                   _printed(n1, 0), _printed(n2, 0),
                   _printed(expected["pitch"] * 180 / math.pi, 3),
                   _printed(x_max / W, 4), _printed(0.8 * A / (L - 0.8 * H), 4)):
        assert figure in doc, figure


# --- traction ----------------------------------------------------------------------------------

@pytest.mark.parametrize("drive,textbook", [
    ("rear", lambda mu: mu * A / (L - mu * H)),
    ("front", lambda mu: mu * B / (L + mu * H)),
])
@pytest.mark.parametrize("mu", [0.3, 0.9])
async def test_textbook_traction_limits_and_wheelspin(client, drive, textbook, mu):
    limit = textbook(mu)
    for accel, spins in ((limit * 0.98, False), (limit * 1.02, True)):
        body = await post_ok(client, "/v1/steady-state", paper(
            traction={"drive": drive, "adhesion": mu}, longitudinal={"acceleration_g": accel}))
        traction = body["traction"]
        assert traction["max_acceleration_g"] == pytest.approx(limit, rel=1e-13)
        assert traction["limited_by"] == drive and traction["wheelspin"] is spins
        driven, idle = (body["rear"], body["front"]) if drive == "rear" else (body["front"],
                                                                            body["rear"])
        assert driven["longitudinal_force"] == pytest.approx(accel * W, rel=1e-13)
        assert idle["longitudinal_force"] == 0.0
        assert traction["utilisation"][drive] == pytest.approx(
            accel * W / driven["wheel_load"], rel=1e-13)
    at = await post_ok(client, "/v1/steady-state", paper(
        traction={"drive": drive, "adhesion": mu}, longitudinal={"acceleration_g": limit}))
    assert at["traction"]["utilisation"][drive] == pytest.approx(mu, rel=1e-12)


async def test_all_wheel_drive_takes_the_distribution(client):
    mu = 0.9
    phi = (B - mu * H) / L               # the front's share of the load at mu g
    body = await post_ok(client, "/v1/steady-state", paper(
        traction={"drive": "all", "adhesion": mu},
        longitudinal={"acceleration_g": 0.5, "front_fraction": phi}))
    assert body["traction"]["max_acceleration_g"] == pytest.approx(mu, rel=1e-12)
    assert body["traction"]["limited_by"] == "both"
    assert body["front"]["longitudinal_force"] == pytest.approx(0.5 * W * phi, rel=1e-13)


# --- every number sweepable, and through columns, batch and design ----------------------------

BASE = paper(road={"grade_percent": -8.0}, aero=AERO,
             traction={"drive": "rear", "adhesion": 0.8},
             longitudinal={"acceleration_g": 0.2})
SWEPT = [("road.grade_percent", [-8.0, 0.0, 6.0]), ("aero.speed", [0.0, 30.0, V200]),
         ("aero.air_density", [1.0, 1.204]), ("aero.drag_area", [0.3, 0.7]),
         ("aero.drag_height", [0.3, 0.6]), ("aero.lift_area.front", [-0.3, 0.1]),
         ("aero.lift_area.rear", [-0.4, 0.15]), ("traction.adhesion", [0.4, 1.0])]
OUTPUTS = ["pitch", "bounce", "drag_force", "front.aero_load", "rear.wheel_load",
           "traction.max_acceleration_g", "traction.utilisation.rear", "traction.wheelspin"]


def _set(body, path, value):
    *parents, last = path.split(".")
    node = body
    for key in parents:
        node = node[key]
    node[last] = value
    return body


@pytest.mark.parametrize("path,values", SWEPT, ids=[p for p, _ in SWEPT])
async def test_new_fields_sweep_as_single_requests(client, path, values):
    sweep = await post_ok(client, "/v1/sweeps", {"base": BASE, "outputs": OUTPUTS,
                                                 "axes": [{"parameter": path,
                                                           "values": values}]})
    for i, value in enumerate(values):
        import copy
        single = flat(await post_ok(client, "/v1/steady-state",
                                    _set(copy.deepcopy(BASE), path, value)))
        for name in OUTPUTS:
            expected = single[name]
            expected = float(expected) if isinstance(expected, bool) else expected
            assert sweep["columns"][name][i] == pytest.approx(expected, rel=1e-12), name


async def test_batch_and_columns_carry_the_new_fields(client):
    items = [paper(), BASE, paper(road={"grade_percent": 5.0})]
    batch = (await post_ok(client, "/v1/steady-state/batch", {"items": items}))["results"]
    for item, result in zip(items, batch):
        assert result == await post_ok(client, "/v1/steady-state", item)
    assert "traction" in batch[1] and "traction" not in batch[0]
    columns = paper(road={"grade_percent": [-8.0, 0.0, 4.0]}, aero={**AERO, "speed": [0.0, 20.0,
                                                                                      V200]})
    answer = await post_ok(client, "/v1/steady-state/columns", columns)
    for i, (grade, speed) in enumerate(zip([-8.0, 0.0, 4.0], [0.0, 20.0, V200])):
        single = flat(await post_ok(client, "/v1/steady-state", paper(
            road={"grade_percent": grade}, aero={**AERO, "speed": speed})))
        for name in ("pitch", "drag_force", "rear.aero_load", "front.wheel_load"):
            assert answer["columns"][name][i] == pytest.approx(single[name], rel=1e-12)


async def test_design_on_a_grade_with_aero(client):
    """Zero pitch at 200 km/h down 8 % braking at 0.6 g by the rear derivative: check it
    with the axle equilibria written here."""
    base = paper(road={"grade_percent": -8.0}, aero=AERO)
    answer = await post_ok(client, "/v1/design", {
        "base": base, "free": [{"parameter": "suspension.rear.derivative", "min": -4.0,
                                "max": 2.0}],
        "targets": [{"output": "pitch_deg", "equals": 0.0}]})
    assert answer["met"] is True
    alpha = math.atan(-0.08)
    q = 0.5 * 1.204 * V200 ** 2
    drag, lift1, lift2 = 0.7 * q, 0.1 * q, 0.15 * q
    along = W * (-0.6 + math.sin(alpha))
    fx = along + drag
    n1, n2 = balance(along=along, grade=alpha, drag=drag, hd=0.5, lift1=lift1, lift2=lift2)
    d1 = (0.6 * fx * D1 + n1 - W * B / L) / K1
    # d2 = d1 for zero pitch: K2 d1 = 0.4 Fx D2' + dW2
    derivative = (K2 * d1 - (n2 - W * A / L)) / (0.4 * fx)
    assert answer["values"]["suspension.rear.derivative"] == pytest.approx(derivative,
                                                                           rel=1e-7)


# --- braking: load states and grade ------------------------------------------------------------

LADEN = {"weight": 18000.0, "a": 1.45, "b": 1.15, "cg_height": 0.65}
UNLADEN = {"weight": 13000.0, "a": 1.05, "b": 1.55, "cg_height": 0.55}


@pytest.mark.parametrize("road", [None, {"grade_percent": -8.0}])
async def test_two_states_are_two_one_state_answers(client, road):
    common = {"distribution": {"front_fraction": 0.68}, "adhesion": [0.5, 0.9],
              "decelerations": {"start": 0.1, "stop": 0.9, "num": 9}, "category": "M1",
              **({"road": road} if road else {})}
    both = await post_ok(client, "/v1/braking", {
        **common, "states": [{"name": "laden", "vehicle": LADEN},
                             {"name": "unladen", "vehicle": UNLADEN}]})
    StatesBrakingResponse.model_validate(both)
    failures = []
    for state, vehicle in zip(both["states"], (LADEN, UNLADEN)):
        one = await post_ok(client, "/v1/braking", {**common, "vehicle": vehicle})
        assert state == {"name": state["name"], **one}
        failures += [{"state": state["name"], **f} for f in one["regulation"]["failures"]]
    assert both["regulation"]["failures"] == failures
    assert both["regulation"]["passes"] is all(s["regulation"]["passes"]
                                               for s in both["states"])


async def test_states_pass_only_when_every_state_passes(client):
    # a share that suits the laden car (front above rear) but not the unladen one
    common = {"distribution": {"front_fraction": 0.68}, "category": "M1"}
    verdicts = {}
    for name, vehicle in (("laden", LADEN), ("unladen", UNLADEN)):
        verdicts[name] = (await post_ok(client, "/v1/braking", {**common, "vehicle": vehicle})
                          )["regulation"]["passes"]
    both = await post_ok(client, "/v1/braking", {
        **common, "states": [{"name": "laden", "vehicle": LADEN},
                             {"name": "unladen", "vehicle": UNLADEN}]})
    assert verdicts["laden"] != verdicts["unladen"], verdicts     # the case is mixed
    assert both["regulation"]["passes"] is False
    assert {f["state"] for f in both["regulation"]["failures"]} == {
        name for name, ok in verdicts.items() if not ok}


@pytest.mark.parametrize("grade", [-8.0, -25.0, 6.0])
async def test_graded_critical_deceleration(client, grade):
    alpha, phi = math.atan(grade / 100), 0.75
    body = await post_ok(client, "/v1/braking", {
        "vehicle": body_vehicle(), "distribution": {"front_fraction": phi},
        "road": {"grade_percent": grade}, "decelerations": {"start": 0.2, "stop": 0.9,
                                                            "num": 8}})
    critical = math.cos(alpha) * (phi * L - B) / H + math.sin(alpha)
    assert body["critical_deceleration"] == pytest.approx(critical, rel=1e-13)
    z = np.asarray(body["deceleration"])
    brake = W * (z - math.sin(alpha))
    n = np.array([balance(along=-x, grade=alpha) for x in brake])
    assert_allclose(body["axle_load"]["front"], n[:, 0], rtol=1e-12)
    assert_allclose(body["adhesion_utilisation"]["front"], phi * brake / n[:, 0], rtol=1e-12)
    assert_allclose(body["adhesion_utilisation"]["rear"], (1 - phi) * brake / n[:, 1],
                    rtol=1e-12)


# --- bad input ---------------------------------------------------------------------------------

BAD = [
    (paper(aero={**AERO, "air_density": 0.0}), ["aero", "air_density"], "greater than 0"),
    (paper(aero={**AERO, "air_density": -1.2}), ["aero", "air_density"], "greater than 0"),
    (paper(road={"grade_percent": 100.5}), ["road", "grade_percent"], "less than or equal"),
    (paper(road={"grade_percent": -101.0}), ["road", "grade_percent"], "greater than or equal"),
    (paper(traction={"drive": "rear", "adhesion": 0.0},
           longitudinal={"acceleration_g": 0.2}), ["traction", "adhesion"], "greater than 0"),
    (paper(traction={"drive": "front", "adhesion": 0.8}), ["longitudinal"],
     "give no distribution"),
    (paper(traction={"drive": "rear", "adhesion": 0.8},
           longitudinal={"force": 900.0, "front_force": None, "rear_force": None,
                         "front_fraction": 0.0}), ["longitudinal"], "give no distribution"),
    (paper(traction={"drive": "rear", "adhesion": 0.8},
           longitudinal={"front_force": 0.0, "rear_force": 500.0}), ["longitudinal"],
     "give no distribution"),
    (paper(traction={"drive": "all", "adhesion": 0.8}), ["longitudinal"], "for driving"),
    (paper(traction={"drive": "rear", "adhesion": 0.8},
           longitudinal={"acceleration_g": 0.0}, road={"grade_percent": -10.0}),
     ["traction"], "traction is for driving"),
    (paper(longitudinal={"acceleration_g": 0.2}), ["longitudinal"], "exactly one of"),
]


def _clean(body):
    longitudinal = body["longitudinal"]
    body["longitudinal"] = {k: v for k, v in longitudinal.items() if v is not None}
    return body


@pytest.mark.parametrize("body,loc,words", BAD, ids=[str(i) for i in range(len(BAD))])
async def test_bad_input_is_a_located_422(client, body, loc, words):
    result = problem(await client.post("/v1/steady-state", json=_clean(body)), 422)
    assert any(e["loc"] == ["body", *loc] for e in result["errors"]), result["errors"]
    assert words in result["detail"] or any(words in e["msg"] for e in result["errors"])


async def test_grade_needs_the_weight(client):
    body = paper(road={"grade_percent": 5.0}, longitudinal={"force": -900.0,
                                                            "front_fraction": 0.6})
    del body["vehicle"]["weight"]
    result = problem(await client.post("/v1/steady-state", json=body), 422)
    assert "road needs vehicle.weight" in result["detail"]


_TRACTION_OUT = "traction.max_acceleration_g"


@pytest.mark.parametrize("path, extra, loc", [
    ("/v1/sweeps", {"outputs": [_TRACTION_OUT],
                    "axes": [{"parameter": "vehicle.cg_height", "values": [0.5]}]},
     ["outputs", 0]),
    ("/v1/sweeps/plot", {"x": "vehicle.cg_height", "y": _TRACTION_OUT,
                         "axes": [{"parameter": "vehicle.cg_height", "values": [0.5, 0.6]}]},
     None),
    ("/v1/samples", {"outputs": ["pitch_deg", _TRACTION_OUT], "sampling": {"count": 4},
                     "parameters": [{"parameter": "vehicle.cg_height", "min": 0.5,
                                     "max": 0.6}]}, ["outputs", 1]),
    ("/v1/sensitivity", {"outputs": [_TRACTION_OUT], "samples": 8, "parameters": [
        {"parameter": "vehicle.cg_height", "min": 0.5, "max": 0.6},
        {"parameter": "vehicle.a", "min": 1.0, "max": 1.2}]}, ["outputs", 0]),
    ("/v1/design", {"free": [{"parameter": "vehicle.cg_height", "min": 0.5, "max": 0.6}],
                    "objectives": [{"minimize": "pitch_deg"},
                                   {"maximize": _TRACTION_OUT}]},
     ["objectives", 1, "maximize"]),
])
async def test_traction_outputs_need_traction(client, path, extra, loc):
    """A traction output of a base without ``traction`` is a 422 at that output, from
    every study route (never a 500 for want of the traction answer)."""
    result = problem(await client.post(path, json={"base": paper(), **extra}), 422)
    assert "set base.traction" in result["detail"], result
    if loc is not None:
        assert any(e["loc"] == ["body", *loc] for e in result["errors"]), result["errors"]


async def test_braking_bad_states(client):
    vehicle = body_vehicle()
    for body, words in (
            ({"states": [{"name": "laden", "vehicle": vehicle}]}, "at least 2"),
            ({"states": [{"name": "x", "vehicle": vehicle}] * 5}, "at most 4"),
            ({"states": [{"name": "x", "vehicle": vehicle}] * 2}, "repeated"),
            ({"vehicle": vehicle, "states": [{"name": "a", "vehicle": vehicle},
                                             {"name": "b", "vehicle": vehicle}]},
             "exactly one"),
            ({"vehicle": vehicle, "road": {"grade_percent": 8.0},
              "decelerations": {"start": 0.05, "stop": 2.5, "num": 4}}, "no load")):
        result = problem(await client.post("/v1/braking", json={
            "distribution": {"front_fraction": 0.7}, **body}), 422)
        assert words in result["detail"] or any(words in e["msg"] for e in result["errors"]), \
            result
    bad = {**vehicle, "wheelbase": 3.0}
    result = problem(await client.post("/v1/braking", json={
        "distribution": {"front_fraction": 0.7},
        "states": [{"name": "laden", "vehicle": vehicle}, {"name": "unladen",
                                                           "vehicle": bad}]}), 422)
    assert result["errors"][0]["loc"] == ["body", "states", 1, "vehicle", "wheelbase"]
    assert re.search("unladen", result["detail"])


async def test_all_wheel_drive_with_no_force_is_a_422(client):
    body = paper(traction={"drive": "all", "adhesion": 0.8},
                 longitudinal={"front_force": 0.0, "rear_force": 0.0})
    result = problem(await client.post("/v1/steady-state", json=body), 422)
    assert result["errors"][0]["loc"] == ["body", "longitudinal"]
    assert "undefined with no force" in result["detail"]
