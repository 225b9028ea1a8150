"""Anti % as an input: the geometry whose anti percentage is the one asked for."""

from __future__ import annotations

import pytest

from service.api.presets import preset_request
from tests.conftest import problem

# Table 1 of the paper: h = 0.6 m, L = a + b; the preset brakes at 0.6 g with lambda 1.5.


def _request(front: dict, rear: dict, longitudinal: dict | None = None) -> dict:
    body = preset_request("paper-conventional")
    for axle, spec in (("front", front), ("rear", rear)):
        body["suspension"][axle].pop("derivative")
        body["suspension"][axle].update(spec)
    if longitudinal is not None:
        body["longitudinal"] = longitudinal
    return body


def _hand_derivatives(body: dict, front_anti: float, rear_anti: float) -> tuple[float, float]:
    """GEOMETRY.md inverted by hand: front anti = 100 (Fx1/Fx) d1 L/h, rear
    anti = -100 (Fx2/Fx) d2 L/h, with Fx1/Fx = lambda/(1 + lambda)."""
    vehicle = body["vehicle"]
    h, wheelbase = vehicle["cg_height"], vehicle["a"] + vehicle["b"]
    ratio = body["longitudinal"]["force_ratio"]
    p = ratio / (1 + ratio)
    return front_anti / 100 * h / wheelbase / p, -rear_anti / 100 * h / wheelbase / (1 - p)


@pytest.mark.parametrize("front_anti,rear_anti", [(25.0, 40.0), (-130.0, -86.0), (0.0, 100.0)])
async def test_anti_percent_is_answered_and_everything_else_is_the_derivatives(
        client, front_anti, rear_anti):
    body = _request({"anti_percent": front_anti}, {"anti_percent": rear_anti})
    response = await client.post("/v1/steady-state", json=body)
    assert response.status_code == 200, response.text
    got = response.json()
    assert got["front"]["anti_percent"] == pytest.approx(front_anti, rel=1e-12, abs=1e-9)
    assert got["rear"]["anti_percent"] == pytest.approx(rear_anti, rel=1e-12, abs=1e-9)
    d1, d2 = _hand_derivatives(body, front_anti, rear_anti)
    plain = _request({"derivative": d1}, {"derivative": d2})
    expected = (await client.post("/v1/steady-state", json=plain)).json()

    def flat(tree, prefix=""):
        for key, value in tree.items():
            if isinstance(value, dict):
                yield from flat(value, f"{prefix}{key}.")
            else:
                yield f"{prefix}{key}", value

    for path, value in flat(expected):
        other = dict(flat(got))[path]
        if value is None:
            assert other is None, path
        else:
            assert other == pytest.approx(value, rel=1e-12, abs=1e-12), path


async def test_the_paper_derivatives_have_the_paper_anti_percentages(client):
    # the README's example: dX/dZ|1 = -0.5 is -130 % anti-dive, dX/dZ|2 = 0.5 is -86.67 %
    body = _request({"anti_percent": -130.0}, {"anti_percent": -86.0 - 2.0 / 3.0})
    got = (await client.post("/v1/steady-state", json=body)).json()
    assert got["front"]["derivative"] == pytest.approx(-0.5, rel=1e-12)
    assert got["rear"]["derivative"] == pytest.approx(0.5, rel=1e-12)


async def test_anti_percent_sweeps_like_a_number(client):
    base = _request({"anti_percent": 10.0}, {"derivative": 0.5})
    response = await client.post("/v1/sweeps", json={
        "base": base, "axes": [{"parameter": "suspension.front.anti_percent",
                                "values": [-50.0, 0.0, 35.0, 100.0]}],
        "outputs": ["front.anti_percent", "pitch"]})
    assert response.status_code == 200, response.text
    columns = response.json()["columns"]
    assert columns["front.anti_percent"] == pytest.approx([-50.0, 0.0, 35.0, 100.0], abs=1e-9)
    for anti, pitch in zip([-50.0, 0.0, 35.0, 100.0], columns["pitch"]):
        d1, _ = _hand_derivatives(base, anti, 0.0)
        plain = _request({"derivative": d1}, {"derivative": 0.5})
        one = (await client.post("/v1/steady-state", json=plain)).json()
        assert pitch == pytest.approx(one["pitch"], rel=1e-12)


@pytest.mark.parametrize("longitudinal,axle", [
    ({"acceleration_g": -0.6, "front_fraction": 0.0}, "front"),
    ({"acceleration_g": -0.6, "front_fraction": 1.0}, "rear"),
    ({"front_force": 1000.0, "rear_force": -1000.0}, "front"),
])
async def test_no_force_on_the_axle_is_a_422_at_the_field(client, longitudinal, axle):
    body = _request({"anti_percent": 20.0} if axle == "front" else {"derivative": -0.5},
                    {"anti_percent": 20.0} if axle == "rear" else {"derivative": 0.5},
                    longitudinal)
    body_ = problem(await client.post("/v1/steady-state", json=body), 422)
    assert body_["errors"][0]["loc"] == ["body", "suspension", axle, "anti_percent"]
    assert "anti_percent" in body_["detail"]


async def test_anti_percent_with_another_geometry_form_is_a_422(client):
    body = _request({"anti_percent": 20.0, "derivative": 0.1}, {"derivative": 0.5})
    found = problem(await client.post("/v1/steady-state", json=body), 422)
    assert found["errors"][0]["loc"][:3] == ["body", "suspension", "front"]
    assert "give one" in found["detail"]


async def test_a_sweep_point_with_no_axle_force_is_located(client):
    base = _request({"anti_percent": 20.0}, {"derivative": 0.5},
                    {"acceleration_g": -0.6, "front_fraction": 0.5})
    found = problem(await client.post("/v1/sweeps", json={
        "base": base, "axes": [{"parameter": "longitudinal.front_fraction",
                                "values": [0.5, 0.0]}]}), 422)
    assert found["errors"][0]["loc"] == ["body", "base", "suspension", "front", "anti_percent"]
    assert "grid point 1" in found["detail"]


async def test_anti_percent_is_free_in_design(client):
    # zero pitch with the front anti-dive free: pitch is affine in dX/dZ|1 and so in the
    # anti %, and the answer's derivative is the one that zeroes pitch with the rear fixed
    base = _request({"anti_percent": 10.0}, {"derivative": 0.5})
    response = await client.post("/v1/design", json={
        "base": base, "free": [{"parameter": "suspension.front.anti_percent",
                                "min": -500.0, "max": 500.0}],
        "targets": [{"output": "pitch", "equals": 0.0}]})
    assert response.status_code == 200, response.text
    found = response.json()
    assert found["met"]
    anti = found["values"]["suspension.front.anti_percent"]
    assert found["result"]["front"]["anti_percent"] == pytest.approx(anti, rel=1e-9)
    d1, _ = _hand_derivatives(base, anti, 0.0)
    plain = _request({"derivative": d1}, {"derivative": 0.5})
    one = (await client.post("/v1/steady-state", json=plain)).json()
    assert abs(one["pitch"]) < 1e-6
