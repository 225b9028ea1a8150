"""The v1.1 tyre fields and outputs over HTTP: steady state, sweeps, errors."""

from __future__ import annotations

import pytest

from service.api.presets import preset_request


def with_tyres(preset="paper-conventional", front=200000.0, rear=180000.0):
    body = preset_request(preset)
    body["suspension"]["front"]["tyre_stiffness"] = front
    body["suspension"]["rear"]["tyre_stiffness"] = rear
    return body


async def test_a_request_without_tyres_keeps_its_numbers_and_gains_rigid_tyres(client):
    body = preset_request("paper-conventional")
    result = (await client.post("/v1/steady-state", json=body)).json()
    longitudinal = body["longitudinal"]
    assert result["front"]["tyre_deflection"] == 0 and result["rear"]["tyre_deflection"] == 0
    # load change = -+ Fx h/L, from the request's own numbers
    vehicle = body["vehicle"]
    transfer = result["longitudinal_force"] * vehicle["cg_height"] / (vehicle["a"] + vehicle["b"])
    assert result["front"]["load_change"] == pytest.approx(-transfer, rel=1e-12)
    assert result["rear"]["load_change"] == pytest.approx(transfer, rel=1e-12)
    assert longitudinal  # the preset is a braking case


async def test_tyres_add_their_deflection_to_the_body_motion(client):
    rigid = (await client.post("/v1/steady-state",
                               json=preset_request("paper-conventional"))).json()
    body = with_tyres()
    response = await client.post("/v1/steady-state", json=body)
    assert response.status_code == 200, response.text
    result = response.json()
    vehicle = body["vehicle"]
    wheelbase = vehicle["a"] + vehicle["b"]
    load_change = result["front"]["load_change"]
    t1, t2 = load_change / 200000.0, -load_change / 180000.0
    assert result["front"]["tyre_deflection"] == pytest.approx(t1, rel=1e-12)
    assert result["rear"]["tyre_deflection"] == pytest.approx(t2, rel=1e-12)
    assert result["front"]["deflection"] == rigid["front"]["deflection"]
    assert result["pitch"] == pytest.approx(rigid["pitch"] + (t2 - t1) / wheelbase, rel=1e-12)
    components = result["pitch_components"]
    assert sum(components.values()) == pytest.approx(result["pitch"], rel=1e-12)
    assert components["front_geometry"] == rigid["pitch_components"]["front_geometry"]


async def test_wheel_loads_and_gradients_need_the_weight(client):
    body = with_tyres()
    body["vehicle"]["weight"] = 15000.0
    body["vehicle"].pop("mass", None)
    body["longitudinal"] = {"acceleration_g": -0.5, "front_fraction": 0.6}
    result = (await client.post("/v1/steady-state", json=body)).json()
    vehicle = body["vehicle"]
    wheelbase = vehicle["a"] + vehicle["b"]
    assert result["front"]["wheel_load"] == pytest.approx(
        15000.0 * vehicle["b"] / wheelbase + result["front"]["load_change"], rel=1e-12)
    assert result["rear"]["wheel_load"] == pytest.approx(
        15000.0 * vehicle["a"] / wheelbase + result["rear"]["load_change"], rel=1e-12)
    assert result["gradients"]["pitch_deg_per_g"] == pytest.approx(result["pitch_deg"] / -0.5,
                                                                    rel=1e-12)
    assert result["gradients"]["bounce_per_g"] == pytest.approx(result["bounce"] / -0.5,
                                                                 rel=1e-12)
    body["vehicle"].pop("weight")
    body["longitudinal"] = {"force": -7500.0, "front_fraction": 0.6}
    result = (await client.post("/v1/steady-state", json=body)).json()
    assert result["front"]["wheel_load"] is None and result["rear"]["wheel_load"] is None
    assert result["gradients"] == {"pitch_deg_per_g": None, "bounce_per_g": None}


async def test_zero_force_has_null_gradients(client):
    body = with_tyres()
    body["vehicle"]["weight"] = 15000.0
    body["longitudinal"] = {"force": 0.0, "front_fraction": 0.6}
    result = (await client.post("/v1/steady-state", json=body)).json()
    assert result["gradients"] == {"pitch_deg_per_g": None, "bounce_per_g": None}
    assert result["front"]["wheel_load"] > 0


async def test_a_lifting_wheel_is_a_422_naming_the_axle(client):
    body = with_tyres()
    body["vehicle"]["weight"] = 15000.0
    body["longitudinal"] = {"acceleration_g": -5.0, "front_fraction": 0.6}
    response = await client.post("/v1/steady-state", json=body)
    assert response.status_code == 422
    assert response.headers["content-type"] == "application/problem+json"
    problem = response.json()
    assert any(e["loc"] == ["body", "suspension", "rear"] for e in problem["errors"]), problem


@pytest.mark.parametrize("value", [0.0, -1.0, True, "2e5"])
async def test_a_bad_tyre_stiffness_is_a_422_naming_it(client, value):
    body = with_tyres(front=value)
    response = await client.post("/v1/steady-state", json=body)
    assert response.status_code == 422
    locs = [e["loc"] for e in response.json()["errors"]]
    assert ["body", "suspension", "front", "tyre_stiffness"] in locs, locs


async def test_a_tyre_stiffness_sweep_equals_single_requests(client):
    base = with_tyres()
    values = [100000.0, 200000.0, 400000.0]
    axes = [{"parameter": "suspension.rear.tyre_stiffness", "values": values}]
    response = await client.post("/v1/sweeps", json={
        "base": base, "axes": axes, "outputs": ["pitch", "rear.tyre_deflection"]})
    assert response.status_code == 200, response.text
    columns = response.json()["columns"]
    for i, value in enumerate(values):
        single = with_tyres(rear=value)
        result = (await client.post("/v1/steady-state", json=single)).json()
        assert columns["pitch"][i] == pytest.approx(result["pitch"], rel=1e-14)
        assert columns["rear.tyre_deflection"][i] == pytest.approx(
            result["rear"]["tyre_deflection"], rel=1e-14)
