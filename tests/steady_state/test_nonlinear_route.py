"""The v1.1 spring curve, stops and derivative curve over HTTP."""

from __future__ import annotations

import numpy as np
import pytest

from service.api.presets import preset_request


def base():
    body = preset_request("paper-conventional")
    body["vehicle"].pop("mass", None)
    body["vehicle"]["weight"] = 15000.0
    body["vehicle"].pop("pitch_inertia", None)
    body["vehicle"].update(a=1.2, b=1.4, cg_height=0.6)
    body["vehicle"].pop("wheelbase", None)
    front, rear = body["suspension"]["front"], body["suspension"]["rear"]
    front.update(stiffness=40000.0, derivative=0.0)
    rear.update(stiffness=40000.0, derivative=0.0)
    body["longitudinal"] = {"acceleration_g": -0.5, "front_fraction": 0.7}
    return body


async def post(client, body):
    return await client.post("/v1/steady-state", json=body)


async def test_a_front_bump_stop_by_hand(client):
    # S1 = -T = 7500*0.6/2.6 = 1730.769 N; 40000 d + 100000 (d - 0.03) = S1
    body = base()
    body["suspension"]["front"]["bump_stop"] = {"clearance": 0.03, "stiffness": 100000.0}
    result = (await post(client, body)).json()
    d1 = (7500 * 0.6 / 2.6 + 3000.0) / 140000.0
    assert result["front"]["deflection"] == pytest.approx(d1, rel=1e-9)
    assert result["front"]["stop_force"] == pytest.approx(100000.0 * (d1 - 0.03), rel=1e-9)
    assert result["rear"]["stop_force"] == 0


async def test_a_straight_spring_curve_equals_the_stiffness(client):
    linear = (await post(client, base())).json()
    body = base()
    front = body["suspension"]["front"]
    del front["stiffness"]
    front["spring_curve"] = {"deflection": [-0.1, 0.0, 0.2], "force": [-4000.0, 0.0, 8000.0]}
    del front["derivative"]
    front["derivative_curve"] = {"deflection": [-0.1, 0.1], "derivative": [0.0, 0.0]}
    result = (await post(client, body)).json()
    for key in ("bounce", "pitch"):
        assert result[key] == pytest.approx(linear[key], rel=1e-12)


@pytest.mark.parametrize("curve,words", [
    ({"deflection": [0.0], "force": [0.0]}, "at least 2"),
    ({"deflection": [-0.1, 0.0, 0.05], "force": [-100.0, 0.0, -5.0]}, "increasing"),
    ({"deflection": [0.0, -0.1], "force": [0.0, -100.0]}, "increasing"),
    ({"deflection": [-0.1, 0.1], "force": [-100.0, 100.0]}, "(0, 0)"),
])
async def test_a_broken_spring_curve_is_a_422_naming_it(client, curve, words):
    body = base()
    front = body["suspension"]["front"]
    del front["stiffness"]
    front["spring_curve"] = curve
    response = await post(client, body)
    assert response.status_code == 422
    problem = response.json()
    locs = [e["loc"][:4] for e in problem["errors"]]
    assert ["body", "suspension", "front", "spring_curve"] in locs, problem
    assert words in response.text


async def test_a_non_finite_curve_value_is_a_422(client):
    body = base()
    front = body["suspension"]["front"]
    front.pop("derivative")
    front["derivative_curve"] = {"deflection": [-0.1, 0.1], "derivative": [0.0, 1e400]}
    response = await client.post("/v1/steady-state", content=__import__("json").dumps(
        body).replace("Infinity", "1e999"), headers={"content-type": "application/json"})
    assert response.status_code == 422


async def test_a_negative_clearance_is_a_422_naming_it(client):
    body = base()
    body["suspension"]["rear"]["rebound_stop"] = {"clearance": -0.01, "stiffness": 1e5}
    response = await post(client, body)
    assert response.status_code == 422
    locs = [e["loc"] for e in response.json()["errors"]]
    assert ["body", "suspension", "rear", "rebound_stop", "clearance"] in locs


async def test_stiffness_and_curve_together_is_a_422(client):
    body = base()
    body["suspension"]["front"]["spring_curve"] = {"deflection": [0.0, 0.1],
                                                   "force": [0.0, 100.0]}
    assert (await post(client, body)).status_code == 422


async def test_a_non_unique_equilibrium_is_a_422_naming_the_axle(client):
    body = base()
    front = body["suspension"]["front"]
    front.pop("derivative")
    # net rate 40000 - Fx1*dD/dd = 40000 + 5250*(-10) < 0
    front["derivative_curve"] = {"deflection": [-0.1, 0.1], "derivative": [1.0, -1.0]}
    response = await post(client, body)
    assert response.status_code == 422
    assert any(e["loc"] == ["body", "suspension", "front"] for e in response.json()["errors"])


async def test_negative_coupling_against_the_closed_form(client):
    body = base()
    body["suspension"]["type"] = "coupled"
    body["suspension"]["coupling_stiffness"] = -10000.0
    response = await post(client, body)
    assert response.status_code == 200, response.text
    result = response.json()
    # closed form for Kc = -10000: D = K1 K2 - Kc^2, d = Ks^-1 f, f1 = -T, f2 = T
    t = -7500 * 0.6 / 2.6
    k1 = k2 = 40000.0
    kc = -10000.0
    det = k1 * k2 - kc * kc
    d1 = (k2 * -t - kc * t) / det
    d2 = (k1 * t - kc * -t) / det
    assert result["front"]["deflection"] == pytest.approx(d1, rel=1e-12)
    assert result["rear"]["deflection"] == pytest.approx(d2, rel=1e-12)
    body["suspension"]["coupling_stiffness"] = -40000.0          # Kc^2 = K1 K2
    response = await post(client, body)
    assert response.status_code == 422
    assert any(e["loc"] == ["body", "suspension", "coupling_stiffness"]
               for e in response.json()["errors"])


async def test_an_acceleration_sweep_with_stops_equals_single_requests(client):
    body = base()
    body["suspension"]["front"]["bump_stop"] = {"clearance": 0.03, "stiffness": 150000.0}
    body["suspension"]["rear"]["rebound_stop"] = {"clearance": 0.02, "stiffness": 80000.0}
    values = list(np.linspace(-1.0, 0.5, 16))
    axes = [{"parameter": "longitudinal.acceleration_g", "values": values}]
    response = await client.post("/v1/sweeps", json={"base": body, "axes": axes})
    assert response.status_code == 200, response.text
    columns = response.json()["columns"]
    for i, value in enumerate(values):
        single = base()
        single["suspension"] = body["suspension"]
        single["longitudinal"]["acceleration_g"] = value
        result = (await post(client, single)).json()
        assert columns["pitch"][i] == pytest.approx(result["pitch"], rel=1e-12, abs=1e-15)
        assert columns["front.stop_force"][i] == pytest.approx(result["front"]["stop_force"],
                                                               rel=1e-12, abs=1e-12)
    # the kink: the front deflection's slope in the deceleration rises where the bump stop
    # engages (front d1 = 0.03 m at S1 = 1200 N, i.e. 1200/(15000*0.6/2.6) = 0.347 g)
    slope = np.diff(columns["front.deflection"]) / np.diff(values)
    braking = np.array(values[1:]) < -0.4
    released = (np.array(values[:-1]) > -0.3) & (np.array(values[1:]) <= 0.0)
    assert np.all(np.abs(slope[braking]) < 0.5 * np.abs(slope[released]).min())
