"""``vehicle.wheelbase`` as a study parameter: a and b move with it, a/L held.

Each study's answer is compared with steady states posted point by point with a and b
scaled by hand (``a' = a L'/L``, ``b' = b L'/L``): the route that answers a single
request, which knows nothing of studies.
"""

from __future__ import annotations

import copy

import pytest

from service.api.presets import preset_request

LENGTHS = [2.3, 2.6, 2.95]


def scaled(request: dict, wheelbase: float) -> dict:
    """The steady-state request of the same car stretched to ``wheelbase`` by hand."""
    out = copy.deepcopy(request)
    vehicle = out["vehicle"]
    ratio = wheelbase / vehicle["wheelbase"]
    vehicle.update(a=vehicle["a"] * ratio, b=vehicle["b"] * ratio, wheelbase=wheelbase)
    return out


async def posted(client, request: dict) -> dict:
    response = await client.post("/v1/steady-state", json=request)
    assert response.status_code == 200, response.text
    return response.json()


@pytest.mark.parametrize("preset_id", ["paper-conventional", "paper-coupled"])
async def test_a_sweep_over_the_wheelbase_is_the_car_stretched_by_hand(client, preset_id):
    base = preset_request(preset_id)
    body = {"base": base, "axes": [{"parameter": "vehicle.wheelbase", "values": LENGTHS}],
            "outputs": ["pitch_deg", "bounce", "front.wheel_load", "rear.deflection"]}
    response = await client.post("/v1/sweeps", json=body)
    assert response.status_code == 200, response.text
    columns = response.json()["columns"]
    assert columns["vehicle.wheelbase"] == LENGTHS
    for i, length in enumerate(LENGTHS):
        expected = await posted(client, scaled(base, length))
        for path in ("pitch_deg", "bounce"):
            assert columns[path][i] == pytest.approx(expected[path], rel=1e-12, abs=1e-15)
        assert columns["front.wheel_load"][i] == pytest.approx(
            expected["front"]["wheel_load"], rel=1e-12)
        assert columns["rear.deflection"][i] == pytest.approx(
            expected["rear"]["deflection"], rel=1e-12)
    # a longer car pitches less under the same braking (load transfer W h z / L)
    assert columns["pitch_deg"][0] < columns["pitch_deg"][1] < columns["pitch_deg"][2] < 0


async def test_the_cg_keeps_its_place_as_a_fraction_of_the_wheelbase(client):
    """Static axle loads are W b/L and W a/L: with a/L held they do not change."""
    base = preset_request("paper-conventional")
    base["longitudinal"] = {"force": 0.0, "force_ratio": 1.5}
    body = {"base": base, "axes": [{"parameter": "vehicle.wheelbase", "values": LENGTHS}],
            "outputs": ["front.wheel_load", "rear.wheel_load"]}
    response = await client.post("/v1/sweeps", json=body)
    assert response.status_code == 200, response.text
    columns = response.json()["columns"]
    weight, a, b = 15000.0, base["vehicle"]["a"], base["vehicle"]["b"]
    assert columns["front.wheel_load"] == pytest.approx([weight * b / (a + b)] * 3, rel=1e-12)
    assert columns["rear.wheel_load"] == pytest.approx([weight * a / (a + b)] * 3, rel=1e-12)


async def test_with_a_set_too_b_is_the_rest_of_the_wheelbase(client):
    base = preset_request("paper-conventional")
    body = {"base": base, "axes": [{"parameter": "vehicle.wheelbase", "values": [2.8]},
                                   {"parameter": "vehicle.a", "values": [1.0, 1.5]}],
            "outputs": ["pitch_deg"]}
    response = await client.post("/v1/sweeps", json=body)
    assert response.status_code == 200, response.text
    for i, a in enumerate([1.0, 1.5]):
        by_hand = copy.deepcopy(base)
        by_hand["vehicle"].update(a=a, b=2.8 - a, wheelbase=2.8)
        expected = await posted(client, by_hand)
        assert response.json()["columns"]["pitch_deg"][i] == pytest.approx(
            expected["pitch_deg"], rel=1e-12)


async def test_samples_sensitivity_and_design_set_the_wheelbase_alike(client):
    base = preset_request("paper-conventional")
    samples = await client.post("/v1/samples", json={
        "base": base, "parameters": [{"parameter": "vehicle.wheelbase", "min": 2.4,
                                      "max": 2.8}],
        "sampling": {"method": "sobol", "count": 8, "seed": 1},
        "outputs": ["pitch_deg", "modes.pitch.natural_frequency"]})
    assert samples.status_code == 200, samples.text
    columns = samples.json()["columns"]
    for length, pitch in zip(columns["vehicle.wheelbase"][:3], columns["pitch_deg"][:3]):
        expected = await posted(client, scaled(base, length))
        assert pitch == pytest.approx(expected["pitch_deg"], rel=1e-12)

    sensitivity = await client.post("/v1/sensitivity", json={
        "base": base, "parameters": [{"parameter": "vehicle.wheelbase", "min": 2.4, "max": 2.8},
                                     {"parameter": "suspension.rear.derivative", "min": 0.4,
                                      "max": 0.6}],
        "outputs": ["front.wheel_load"], "samples": 64, "seed": 1})
    assert sensitivity.status_code == 200, sensitivity.text
    # the front load under braking moves with the wheelbase (W (b + h z)/L), not with a
    # rear derivative
    indices = sensitivity.json()["outputs"]["front.wheel_load"]["total"]
    assert indices["vehicle.wheelbase"] > 0.99
    assert indices["suspension.rear.derivative"] == pytest.approx(0.0, abs=1e-9)

    # the wheelbase that gives -3.5 deg: the answer's own steady state is the stretched car's
    design = await client.post("/v1/design", json={
        "base": base, "free": [{"parameter": "vehicle.wheelbase", "min": 2.2, "max": 3.4}],
        "targets": [{"output": "pitch_deg", "equals": -3.5, "tolerance": 1e-6}]})
    assert design.status_code == 200, design.text
    answer = design.json()
    assert answer["met"] is True
    length = answer["values"]["vehicle.wheelbase"]
    assert 2.6 < length < 3.4
    expected = await posted(client, scaled(base, length))
    assert answer["result"]["pitch_deg"] == pytest.approx(expected["pitch_deg"], rel=1e-9)
    assert expected["pitch_deg"] == pytest.approx(-3.5, abs=2e-6)


async def test_a_steady_state_and_a_column_request_still_refuse_a_wheelbase_off_a_plus_b(
        client):
    """Only a study moves a and b with the wheelbase: a request that gives all three
    must give them consistent."""
    base = preset_request("paper-conventional")
    base["vehicle"]["wheelbase"] = 2.8
    response = await client.post("/v1/steady-state", json=base)
    assert response.status_code == 422
    assert "wheelbase" in response.json()["detail"]
    columns = preset_request("paper-conventional")
    columns["vehicle"]["wheelbase"] = [2.6, 2.8]
    response = await client.post("/v1/steady-state/columns", json=columns)
    assert response.status_code == 422, response.text
    assert "wheelbase" in response.json()["detail"]
