"""Plausibility of every input quantity (issue 36, docs/WARNINGS.md): each rule at both
sides of its limit, at the field that holds the number; the issue's own examples; a
refusal blamed on the slip that caused it; the answer's own large travel under its
own code."""

from __future__ import annotations

import copy

import pytest

from service.api.presets import preset_request

G = 9.80665
#: The paper's cars: W 15 000 N, a 1.2 m, b 1.4 m; M (L/2)^2 of the pitch-inertia rule.
MASS = 15000.0 / G
REFERENCE_INERTIA = MASS * (2.6 / 2) ** 2


def _warnings(response) -> list[dict]:
    assert response.status_code == 200, response.text[:500]
    return response.json().get("warnings") or []


def _units_at(response, loc: list) -> list[dict]:
    return [w for w in _warnings(response) if w["code"] == "units" and w["loc"] == loc]


def _car(**vehicle) -> dict:
    """The paper-conventional steady-state request with ``vehicle`` fields replaced
    (its wheelbase left out, so that a and b may change)."""
    body = copy.deepcopy(preset_request("paper-conventional"))
    body["vehicle"].pop("wheelbase")
    body["vehicle"].update(vehicle)
    return body


# --- the issue's examples ------------------------------------------------------------------

async def test_the_issues_examples_each_warn_at_the_input(client):
    typed_a = await client.post("/v1/steady-state", json=_car(a=1200.0))
    found = _units_at(typed_a, ["body", "vehicle", "a"])
    assert found and "millimetres typed as metres" in found[0]["message"]

    weight = await client.post("/v1/steady-state", json=_car(weight=1500.0))
    found = _units_at(weight, ["body", "vehicle", "weight"])
    assert found and "mass in kg typed as a weight in N" in found[0]["message"]

    soft = preset_request("paper-conventional")
    soft["suspension"]["front"]["damping"] = 8.0
    found = _units_at(await client.post("/v1/modes", json=soft),
                      ["body", "suspension", "front", "damping"])
    assert found and "N s/mm" in found[0]["message"]

    ride = (await client.get("/v1/presets/paper-conventional")).json()["bodies"]["ride"]
    ride["road"]["speed"] = 250.0
    found = _units_at(await client.post("/v1/ride", json=ride), ["body", "road", "speed"])
    assert found and "km/h" in found[0]["message"]


# --- each rule at both sides of its limit --------------------------------------------------

@pytest.mark.parametrize(("name", "value", "warned"), [
    ("a", 20.0, False), ("a", 20.01, True),
    ("b", 19.99, False), ("b", 1400.0, True),
    ("cg_height", 20.0, False), ("cg_height", 20.001, True),
    ("wheelbase", 20.0, False), ("wheelbase", 20.01, True),
])
async def test_a_dimension_of_the_car_over_20_m(client, name, value, warned):
    # the modes: a tall or long car is answered, whatever its load transfer would be
    body = _car(**{name: value})
    if name in ("a", "b"):
        body["vehicle"]["wheelbase"] = body["vehicle"]["a"] + body["vehicle"]["b"]
    if name == "wheelbase":
        body["vehicle"].update(a=value - 1.4, b=1.4)
    found = _units_at(await client.post("/v1/modes", json=body), ["body", "vehicle", name])
    assert bool(found) is warned


async def test_a_wheelbase_in_millimetres_is_warned_as_well(client):
    body = _car(a=1200.0, b=1400.0, wheelbase=2600.0)
    warnings = _warnings(await client.post("/v1/modes", json=body))
    assert {tuple(w["loc"]) for w in warnings if w["code"] == "units"} == {
        ("body", "vehicle", "a"), ("body", "vehicle", "b"), ("body", "vehicle", "wheelbase")}


@pytest.mark.parametrize(("distance", "warned"), [(100.0, False), (100.1, True),
                                                  (2500.0, True)])
async def test_an_instant_centre_over_100_m(client, distance, warned):
    body = preset_request("paper-conventional")
    body["suspension"]["front"] = {"stiffness": 42000.0,
                                   "instant_centre": {"distance": distance, "height": 0.3}}
    found = _units_at(await client.post("/v1/steady-state", json=body),
                      ["body", "suspension", "front", "instant_centre", "distance"])
    assert bool(found) is warned


@pytest.mark.parametrize(("weight", "warned"), [(2000.0, False), (1999.9, True),
                                                (15000.0, False)])
async def test_a_weight_under_2000_n(client, weight, warned):
    found = _units_at(await client.post("/v1/steady-state", json=_car(weight=weight)),
                      ["body", "vehicle", "weight"])
    assert bool(found) is warned


async def test_a_small_force_is_no_slip(client):
    # forces in general have no rule: a gentle braking force of 50 N is real
    body = preset_request("paper-conventional")
    body["longitudinal"] = {"force": -50.0, "force_ratio": 1.5}
    assert not _warnings(await client.post("/v1/steady-state", json=body))


@pytest.mark.parametrize(("damping", "warned"), [(100.0, False), (99.9, True), (0.0, False),
                                                 (9000.0, False)])
async def test_a_damping_under_100_n_s_per_m(client, damping, warned):
    body = preset_request("paper-conventional")
    body["suspension"]["rear"]["damping"] = damping
    found = _units_at(await client.post("/v1/modes", json=body),
                      ["body", "suspension", "rear", "damping"])
    assert bool(found) is warned


@pytest.mark.parametrize(("speed", "warned"), [(100.0, False), (100.01, True)])
async def test_a_speed_over_100_m_per_s(client, speed, warned):
    ride = (await client.get("/v1/presets/paper-conventional")).json()["bodies"]["ride"]
    ride["road"]["speed"] = speed
    found = _units_at(await client.post("/v1/ride", json=ride), ["body", "road", "speed"])
    assert bool(found) is warned
    body = preset_request("paper-conventional")
    body["aero"] = {"speed": speed, "drag_area": 0.7, "drag_height": 0.5}
    found = _units_at(await client.post("/v1/steady-state", json=body),
                      ["body", "aero", "speed"])
    assert bool(found) is warned


@pytest.mark.parametrize(("ratio", "warned"), [(1.0, False), (2.999, False), (3.001, True),
                                               (0.1001, False), (0.0999, True), (1e6, True)])
async def test_a_pitch_inertia_outside_a_tenth_to_three_times_m_l_half_squared(client, ratio,
                                                                            warned):
    body = preset_request("paper-conventional")
    body["vehicle"]["pitch_inertia"] = ratio * REFERENCE_INERTIA
    found = _units_at(await client.post("/v1/modes", json=body),
                      ["body", "vehicle", "pitch_inertia"])
    assert bool(found) is warned
    # the same from the mass instead of the weight
    del body["vehicle"]["weight"]
    body["vehicle"]["mass"] = MASS
    found = _units_at(await client.post("/v1/modes", json=body),
                      ["body", "vehicle", "pitch_inertia"])
    assert bool(found) is warned
    if ratio > 3:
        assert "kg mm^2" in found[0]["message"]


async def test_an_inertia_is_not_blamed_for_the_slip_of_a_length(client):
    # a in millimetres makes M (L/2)^2 huge: the slip is a's, said once, at a
    body = _car(a=1200.0)
    warnings = [w for w in _warnings(await client.post("/v1/modes", json=body))
                if w["code"] == "units"]
    assert [w["loc"] for w in warnings] == [["body", "vehicle", "a"]]


async def test_load_states_are_checked_each_at_its_vehicle(client):
    vehicle = {"weight": 15000.0, "a": 1.2, "b": 1.4, "cg_height": 0.6,
               "pitch_inertia": 2590.0}
    body = {"states": [{"name": "laden", "vehicle": vehicle},
                       {"name": "unladen", "vehicle": {**vehicle, "weight": 1100.0,
                                                       "pitch_inertia": 2.59e9}}],
            "distribution": {"front_fraction": 0.7}}
    warnings = _warnings(await client.post("/v1/braking", json=body))
    assert [w["loc"] for w in warnings if w["code"] == "units"] == [
        ["body", "states", 1, "vehicle", "weight"]]     # the inertia echoes the weight's slip


# --- a refusal names the slip --------------------------------------------------------------

async def test_a_lift_off_at_a_600_m_cg_is_blamed_on_the_cg_height(client):
    response = await client.post("/v1/steady-state", json=_car(cg_height=600.0))
    assert response.status_code == 422
    problem = response.json()
    first = problem["errors"][0]
    assert first["loc"] == ["body", "vehicle", "cg_height"]
    assert "600 m: millimetres typed as metres?" in first["msg"]
    assert problem["detail"].startswith("vehicle.cg_height: 600 m: millimetres typed as metres?")
    # the refusal's own reason is still given, after the suspected slip
    assert "lift off" in first["msg"]
    assert problem["errors"][1]["loc"] == ["body", "suspension", "rear"]


async def test_a_real_lift_off_is_still_blamed_on_the_axle(client):
    # no slip: 3 g of braking lifts the rear wheels of a plausible car
    body = preset_request("paper-conventional")
    body["longitudinal"]["acceleration_g"] = -3.0
    response = await client.post("/v1/steady-state", json=body)
    assert response.status_code == 422
    assert [e["loc"] for e in response.json()["errors"]] == [["body", "suspension", "rear"]]


async def test_a_braking_refusal_at_a_600_m_cg_is_blamed_on_the_cg_height(client):
    body = {"vehicle": {"weight": 15000.0, "a": 1.2, "b": 1.4, "cg_height": 600.0},
            "distribution": {"front_fraction": 0.7}}
    response = await client.post("/v1/braking", json=body)
    assert response.status_code == 422
    errors = response.json()["errors"]
    assert errors[0]["loc"] == ["body", "vehicle", "cg_height"]
    assert "millimetres typed as metres?" in errors[0]["msg"]
    assert errors[1]["loc"] == ["body", "decelerations"]
    states = {"states": [{"name": "laden", "vehicle": body["vehicle"]},
                         {"name": "unladen", "vehicle": {**body["vehicle"], "cg_height": 0.55}}],
              "distribution": body["distribution"]}
    response = await client.post("/v1/braking", json=states)
    assert response.status_code == 422
    assert response.json()["errors"][0]["loc"] == ["body", "states", 0, "vehicle", "cg_height"]


# --- the answer's own travel -----------------------------------------------------------------

async def test_the_coupled_car_braking_at_0_8_g_has_a_large_travel_and_no_unit_slip(client):
    body = preset_request("paper-coupled")
    body["longitudinal"]["acceleration_g"] = -0.8
    response = await client.post("/v1/steady-state", json=body)
    warnings = _warnings(response)
    # the front deflection solves [[K1, Kc], [Kc, K2]] d = (F1, F2), the axles' vertical
    # loads: -Fx h/L plus Fx1 dX/dZ|1 in front, +Fx h/L plus Fx2 dX/dZ|2 behind
    fx, fx1, fx2 = -0.8 * 15000.0, -0.8 * 15000.0 * 0.6, -0.8 * 15000.0 * 0.4
    f1, f2 = -fx * 0.6 / 2.6 + fx1 * -0.5, fx * 0.6 / 2.6 + fx2 * 0.5
    k1, k2, kc = 30000.0, 40000.0, 16000.0
    front = (k2 * f1 - kc * f2) / (k1 * k2 - kc * kc)
    assert response.json()["front"]["deflection"] == pytest.approx(front, rel=1e-9)
    assert front > 0.3
    assert [w["code"] for w in warnings] == ["large_travel"]
    assert warnings[0]["loc"] == ["response", "front", "deflection"]


async def test_a_batch_item_refused_for_a_slip_is_blamed_at_that_item(client):
    items = [preset_request("paper-conventional") for _ in range(3)]
    items[2]["vehicle"]["cg_height"] = 600.0
    response = await client.post("/v1/steady-state/batch", json={"items": items})
    assert response.status_code == 422
    errors = response.json()["errors"]
    assert errors[0]["loc"] == ["body", "items", 2, "vehicle", "cg_height"]
    assert errors[1]["loc"] == ["body", "items", 2, "suspension", "rear"]
    # no slip: the axle, as before
    items[2]["vehicle"]["cg_height"] = 0.6
    items[2]["longitudinal"]["acceleration_g"] = -3.0
    response = await client.post("/v1/steady-state/batch", json={"items": items})
    assert [e["loc"] for e in response.json()["errors"]] == [
        ["body", "items", 2, "suspension", "rear"]]
