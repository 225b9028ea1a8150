"""POST /v1/modes and POST /v1/response."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import pytest

from schemas import ModesResponse, TimeResponse
from service.api.presets import preset_request

SIMULATION = {"duration": 6.0, "time_step": 0.005, "rise_time": 0.2}


def modal_body(preset):
    body = preset_request(preset)
    return {"vehicle": body["vehicle"], "suspension": body["suspension"]}


@pytest.mark.parametrize("preset", ["paper-conventional", "paper-coupled"])
async def test_modes_of_both_presets(client, preset):
    response = await client.post("/v1/modes", json=modal_body(preset))
    assert response.status_code == 200
    body = response.json()
    ModesResponse.model_validate(body)
    first, second = body["modes"]
    assert first["natural_frequency"] < second["natural_frequency"]
    assert {first["name"], second["name"]} == {"bounce", "pitch"}
    assert body["ride"]["dynamic_index"] == pytest.approx(1.0079, abs=1e-4)
    for mode in body["modes"]:
        assert mode["damping_ratio"] > 0


async def test_worked_example_over_http(client):
    body = {"vehicle": {"mass": 1600.0, "pitch_inertia": 1600.0 * 0.95**2, "a": 1.3, "b": 1.6,
                        "cg_height": 0.5},
            "suspension": {"type": "conventional", "front": {"stiffness": 38000.0},
                           "rear": {"stiffness": 34000.0}}}
    result = (await client.post("/v1/modes", json=body)).json()
    bounce, pitch = result["modes"]
    assert bounce["name"] == "bounce"
    assert bounce["natural_frequency"] == pytest.approx(1.0655, abs=5e-5)
    assert bounce["node"] == pytest.approx(-17.31, abs=5e-3)
    assert pitch["natural_frequency"] == pytest.approx(1.6303, abs=5e-5)
    assert pitch["node"] == pytest.approx(0.052, abs=5e-4)
    assert bounce["damping_ratio"] == 0 and pitch["damping_ratio"] == 0


@pytest.mark.parametrize("drop", ["pitch_inertia", "weight"])
async def test_dynamics_need_inertia_and_mass(client, drop):
    body = modal_body("paper-conventional")
    del body["vehicle"][drop]
    response = await client.post("/v1/modes", json=body)
    assert response.status_code == 422
    problem = response.json()
    assert problem["errors"][0]["loc"] == ["body", "vehicle"]
    assert "pitch_inertia" in problem["detail"]
    response = await client.post("/v1/response", json={**preset_request("paper-coupled"),
                                                      "vehicle": body["vehicle"],
                                                      "longitudinal": {"force": -9000.0,
                                                                       "force_ratio": 1.5},
                                                      "simulation": SIMULATION})
    assert response.status_code == 422


@pytest.mark.parametrize("preset", ["paper-conventional", "paper-coupled"])
async def test_response_settles_to_the_steady_state_endpoint(client, preset):
    body = {**preset_request(preset), "simulation": SIMULATION}
    response = await client.post("/v1/response", json=body)
    assert response.status_code == 200
    result = response.json()
    TimeResponse.model_validate(result)
    steady = (await client.post("/v1/steady-state", json=preset_request(preset))).json()
    assert result["steady_state"] == {"bounce": steady["bounce"], "pitch": steady["pitch"]}
    assert len(result["time"]) == 1201 and result["time"][-1] == pytest.approx(6.0)
    assert result["bounce"][0] == 0 and result["pitch"][0] == 0
    for key in ("bounce", "pitch"):
        assert abs(result[key][-1] - steady[key]) <= 0.005 * abs(steady[key])
        assert result["settling_time"][key] is not None
    assert result["settles"] is True


async def test_undamped_response_says_it_never_settles(client):
    body = {**preset_request("paper-conventional"), "simulation": SIMULATION}
    body["suspension"]["front"].pop("damping")
    body["suspension"]["rear"]["damping"] = 0.0
    result = (await client.post("/v1/response", json=body)).json()
    assert result["settles"] is False
    assert result["settling_time"] == {"bounce": None, "pitch": None}


async def test_sample_cap_is_a_setting(client_with):
    async with client_with(response_max_samples=100) as c:
        response = await c.post("/v1/response", json={**preset_request("paper-coupled"),
                                                      "simulation": SIMULATION})
    assert response.status_code == 422
    assert "cap of 100 samples" in response.json()["detail"]


@pytest.mark.parametrize("simulation,loc", [
    ({"duration": 0.0, "time_step": 0.01}, ["simulation", "duration"]),
    ({"duration": 1.0, "time_step": -0.01}, ["simulation", "time_step"]),
    ({"duration": 1.0, "time_step": 2.0}, ["simulation"]),
    ({"duration": 1.0, "time_step": 0.01, "rise_time": -1.0}, ["simulation", "rise_time"]),
])
async def test_bad_simulations_are_422(client, simulation, loc):
    response = await client.post("/v1/response", json={**preset_request("paper-coupled"),
                                                      "simulation": simulation})
    assert response.status_code == 422
    assert any(e["loc"] == ["body", *loc] for e in response.json()["errors"])


@pytest.mark.slow  # a figure
async def test_response_plot_shows_the_dive_settling(client):
    body = {**preset_request("paper-conventional"), "simulation": SIMULATION}
    response = await client.post("/v1/response", json=body, headers={"accept": "image/svg+xml"})
    assert response.status_code == 200 and response.headers["content-type"] == "image/svg+xml"
    assert ET.fromstring(response.content).tag.endswith("svg")
    assert "time t [s]" in response.text and "steady state" in response.text
    png = await client.post("/v1/response", json=body, headers={"accept": "image/png"})
    assert png.content[:8] == b"\x89PNG\r\n\x1a\n"
