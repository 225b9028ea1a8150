"""GET /v1/presets and /v1/presets/{id}: the paper's Table 1 vehicles."""

from __future__ import annotations

import pytest

from schemas import Preset, SteadyStateRequest

G = 9.80665


async def test_list_has_both_paper_vehicles_ready_to_post(client):
    response = await client.get("/v1/presets")
    assert response.status_code == 200
    presets = response.json()
    assert [p["id"] for p in presets] == ["paper-conventional", "paper-coupled"]
    for preset in presets:
        Preset.model_validate(preset)
        request = SteadyStateRequest.model_validate(preset["request"])
        assert request.longitudinal.acceleration_g == -0.6
        assert request.vehicle.weight == 15000
        assert request.longitudinal.force_ratio == 1.5
        assert request.suspension.front.derivative == -0.5
        assert request.suspension.rear.derivative == 0.5
        assert request.suspension.front.damping == 8000
        assert request.suspension.rear.damping == 9000
        assert abs(request.vehicle.pitch_inertia - 25400 / G) < 0.05
        assert (await client.post("/v1/steady-state", json=preset["request"])).status_code == 200


async def test_table1_stiffnesses(client):
    conventional = (await client.get("/v1/presets/paper-conventional")).json()["request"]
    coupled = (await client.get("/v1/presets/paper-coupled")).json()["request"]
    assert (conventional["suspension"]["front"]["stiffness"],
            conventional["suspension"]["rear"]["stiffness"]) == (42000, 60000)
    assert "coupling_stiffness" not in conventional["suspension"]
    assert (coupled["suspension"]["front"]["stiffness"], coupled["suspension"]["rear"]["stiffness"],
            coupled["suspension"]["coupling_stiffness"]) == (30000, 40000, 16000)


async def test_unknown_preset_is_a_404_problem(client):
    response = await client.get("/v1/presets/lotus-seven")
    assert response.status_code == 404
    assert response.headers["content-type"] == "application/problem+json"
    assert "lotus-seven" in response.json()["detail"]


@pytest.mark.parametrize("preset_id", ["paper-conventional", "paper-coupled"])
@pytest.mark.parametrize("endpoint", ["samples", "sensitivity"])
async def test_the_study_bodies_range_around_the_presets_own_values(client, preset_id,
                                                                    endpoint):
    """Each study body is answered 200 as it is, its parameters span the vehicle's own
    values (the preset's request is the base, unchanged), and its answer holds every
    output it asks for."""
    preset = (await client.get(f"/v1/presets/{preset_id}")).json()
    body = preset["bodies"][endpoint]
    assert body["base"] == preset["request"]
    for parameter in body["parameters"]:
        *parents, last = parameter["parameter"].split(".")
        node = body["base"]
        for key in parents:
            node = node[key]
        own = node[last]
        assert parameter["min"] < own < parameter["max"], parameter
        if parameter.get("distribution") == "normal":
            assert parameter["mean"] == own
    assert "vehicle.wheelbase" in {p["parameter"] for p in body["parameters"]}
    response = await client.post(f"/v1/{endpoint}", json=body)
    assert response.status_code == 200, response.text[:500]
    answer = response.json()
    if endpoint == "samples":
        assert answer["size"] == body["sampling"]["count"]
        assert answer["summary"]["invalid"] == 0
        for output in body["outputs"]:
            stats = answer["summary"][output]
            assert stats["min"] <= stats["p05"] <= stats["p50"] <= stats["p95"] <= stats["max"]
    else:
        assert set(answer["outputs"]) == set(body["outputs"])
        dimension = len(body["parameters"])
        assert answer["evaluations"] == body["samples"] * (dimension + 2)   # Saltelli
