"""POST /v1/braking: the worked example over HTTP, the attitude, the plot, bad input."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from schemas.braking import BrakingResponse
from service.api.presets import preset_request
from tests.conftest import problem

JSON = {"content-type": "application/json"}
# W = 15000 N, a = 1.2 m, b = 1.4 m, h = 0.6 m, phi = 0.7 (lambda = 0.7/0.3)
VEHICLE = {"weight": 15000.0, "a": 1.2, "b": 1.4, "cg_height": 0.6}
BODY = {"vehicle": VEHICLE, "distribution": {"front_fraction": 0.7},
        "decelerations": {"start": 0.5, "stop": 0.9, "num": 3},
        "adhesion": [0.5, 0.8], "category": "M1"}


async def test_worked_example(client):
    response = await client.post("/v1/braking", json=BODY)
    assert response.status_code == 200, response.text
    body = response.json()
    BrakingResponse.model_validate(body)
    assert body["critical_deceleration"] == pytest.approx(0.7)        # (1.82 - 1.4)/0.6
    assert body["deceleration"] == pytest.approx([0.5, 0.7, 0.9])
    # N1 = 15000 (1.4 + 0.6 z)/2.6, N2 = 15000 (1.2 - 0.6 z)/2.6
    assert body["axle_load"]["front"] == pytest.approx([15000 * 1.7 / 2.6, 15000 * 1.82 / 2.6,
                                                        15000 * 1.94 / 2.6])
    assert body["axle_load"]["rear"] == pytest.approx([15000 * 0.9 / 2.6, 15000 * 0.78 / 2.6,
                                                       15000 * 0.66 / 2.6])
    assert body["adhesion_utilisation"]["front"] == pytest.approx([0.91 / 1.7, 0.7,
                                                                   1.638 / 1.94])
    assert body["adhesion_utilisation"]["rear"] == pytest.approx([0.39 / 0.9, 0.7,
                                                                  0.702 / 0.66])
    assert body["ideal_front_fraction"] == pytest.approx([1.7 / 2.6, 0.7, 1.94 / 2.6])
    assert body["locks_first"] == ["front", "both", "rear"]
    assert body["efficiency"] == pytest.approx([1.7 / 1.82, 1.0, 0.66 / 0.78])
    assert body["max_deceleration"] == [
        {"adhesion": 0.5, "deceleration": pytest.approx(0.7 / 1.52), "locks": "front"},
        {"adhesion": 0.8, "deceleration": pytest.approx(0.96 / 1.26), "locks": "rear"}]
    assert body["regulation"] == {"category": "M1", "passes": False, "failures": [
        {"rule": "front_above_rear", "from": pytest.approx(0.705), "to": pytest.approx(0.8)}]}
    assert body["attitude"] is None


async def test_force_ratio_means_front_over_rear(client):
    by_fraction = (await client.post("/v1/braking", json=BODY)).json()
    by_ratio = (await client.post("/v1/braking", json={
        **BODY, "distribution": {"force_ratio": 0.7 / 0.3}})).json()
    assert by_ratio["critical_deceleration"] == pytest.approx(by_fraction["critical_deceleration"])
    for axle in ("front", "rear"):
        assert by_ratio["adhesion_utilisation"][axle] == pytest.approx(
            by_fraction["adhesion_utilisation"][axle], rel=1e-12)


async def test_defaults_and_mass_instead_of_weight(client):
    body = {"vehicle": {"mass": 15000.0 / 9.80665, "a": 1.2, "b": 1.4, "cg_height": 0.6},
            "distribution": {"front_fraction": 0.75}, "category": "N1"}
    result = (await client.post("/v1/braking", json=body)).json()
    assert result["deceleration"] == pytest.approx(np.linspace(0.05, 1.0, 20).tolist())
    assert [m["adhesion"] for m in result["max_deceleration"]] == [0.3, 0.5, 0.8, 1.0]
    assert result["axle_load"]["front"][0] == pytest.approx(15000 * (1.4 + 0.03) / 2.6)
    assert result["regulation"] == {"category": "N1", "passes": True, "failures": []}
    no_weight = {**body, "vehicle": {"a": 1.2, "b": 1.4, "cg_height": 0.6}}
    assert (await client.post("/v1/braking", json=no_weight)).json()["axle_load"] is None


async def test_attitude_against_an_independent_solve(client):
    suspension = preset_request("paper-conventional")["suspension"]
    response = await client.post("/v1/braking", json={**BODY, "suspension": suspension})
    assert response.status_code == 200, response.text
    attitude = response.json()["attitude"]
    k1, k2 = suspension["front"]["stiffness"], suspension["rear"]["stiffness"]
    d1, d2 = suspension["front"]["derivative"], suspension["rear"]["derivative"]
    a, b, h = 1.2, 1.4, 0.6
    # K q = Q of the paper (eqs. (7)-(10), errata applied), q = (Z, theta), braking Fx < 0
    stiffness = np.array([[k1 + k2, -a * k1 + b * k2], [-a * k1 + b * k2, a * a * k1 + b * b * k2]])
    for i, z in enumerate((0.5, 0.7, 0.9)):
        fx = -z * 15000.0
        fx1, fx2 = 0.7 * fx, 0.3 * fx
        q = [fx1 * d1 + fx2 * d2, -a * fx1 * d1 + b * fx2 * d2 + fx * h]
        bounce, pitch = np.linalg.solve(stiffness, q)
        assert attitude["bounce"][i] == pytest.approx(bounce, rel=1e-9)
        assert attitude["pitch_deg"][i] == pytest.approx(math.degrees(pitch), rel=1e-9)
    assert attitude["pitch_deg"][0] < 0                      # nose down under braking


@pytest.mark.slow  # figures
@pytest.mark.parametrize("accept,media", [("image/svg+xml", "image/svg+xml"),
                                          ("image/png", "image/png")])
async def test_plot(client, accept, media):
    response = await client.post("/v1/braking", json=BODY, headers={"accept": accept})
    assert response.status_code == 200
    assert response.headers["content-type"] == media
    if media == "image/png":
        assert response.content.startswith(b"\x89PNG")
    else:
        ET.fromstring(response.content)
        text = response.text
        for words in ("k = z", "R13 k-line", "front f1", "rear f2", "z* = 0.7"):
            assert words in text, words


class _Delete:
    """The field removed (its test id reads ``<deleted>``, the same in every process)."""

    def __repr__(self) -> str:
        return "<deleted>"


DELETE = _Delete()

# (path, new value, expected loc after "body", words expected in the message)
INVALID = [
    (("decelerations", "stop"), 2.0, ["decelerations"], "rear axle would carry no load"),
    (("decelerations", "stop"), 2.5, ["decelerations"], "a/h = 2"),
    (("decelerations", "start"), 0.0, ["decelerations", "start"], "greater than 0"),
    (("decelerations", "start"), 1.0, ["decelerations"], "stop must not be below start"),
    (("decelerations", "num"), 0, ["decelerations", "num"], "greater than or equal to 1"),
    (("decelerations", "num"), 2.5, ["decelerations", "num"], "valid integer"),
    (("decelerations", "stop"), "0.9", ["decelerations", "stop"], "valid number"),
    (("distribution",), {"front_fraction": 0.7, "force_ratio": 2.33}, ["distribution"],
     "exactly one of 'front_fraction', 'force_ratio'"),
    (("distribution",), {}, ["distribution"], "exactly one"),
    (("distribution", "front_fraction"), 1.2, ["distribution", "front_fraction"],
     "less than or equal to 1"),
    (("distribution",), {"force_ratio": -1.0}, ["distribution", "force_ratio"],
     "greater than or equal to 0"),
    (("distribution",), {"front_share": 0.7}, ["distribution", "front_share"], "Extra"),
    (("distribution",), DELETE, ["distribution"], "required"),
    (("adhesion",), [], ["adhesion"], "at least 1"),
    (("adhesion",), [0.5, -0.1], ["adhesion", 1], "greater than 0"),
    (("adhesion",), [0.5, 2.5], ["adhesion", 1], "less than or equal to 2"),
    (("adhesion",), [True], ["adhesion", 0], "valid number"),
    (("category",), "M2", ["category"], "'M1' or 'N1'"),
    (("category",), None, ["category"], "'M1' or 'N1'"),
    (("vehicle", "a"), 0.0, ["vehicle", "a"], "greater than 0"),
    (("vehicle", "cg_height"), True, ["vehicle", "cg_height"], "valid number"),
    (("vehicle", "wheelbase"), 2.7, ["vehicle", "wheelbase"], "a + b"),
    (("vehicle", "mass"), 1500.0, ["vehicle"], "not both"),
    (("vehicle",), DELETE, ["vehicle"], "required"),
    (("colour",), "red", ["colour"], "Extra"),
    (("suspension",), {"type": "conventional", "front": {"stiffness": 4e4, "derivative": 0.1}},
     ["suspension", "rear"], "required"),
]


@pytest.mark.parametrize("path,value,loc,words", INVALID,
                         ids=[f"{'.'.join(p)}={v!r}"[:60] for p, v, *_ in INVALID])
async def test_bad_input_is_a_located_422(client, path, value, loc, words):
    body = {**BODY, "vehicle": dict(VEHICLE), "distribution": dict(BODY["distribution"]),
            "decelerations": dict(BODY["decelerations"])}
    *parents, last = path
    node = body
    for key in parents:
        node = node[key]
    if value is DELETE:
        del node[last]
    else:
        node[last] = value
    result = problem(await client.post("/v1/braking", json=body), 422)
    assert result["errors"][0]["loc"] == ["body", *loc], result
    assert words in result["errors"][0]["msg"], result


async def test_front_only_braking_that_would_tip_the_car(client):
    body = {**BODY, "vehicle": {"weight": 15000.0, "a": 0.5, "b": 2.1, "cg_height": 0.6},
            "distribution": {"front_fraction": 1.0}, "adhesion": [0.3, 1.0],
            "decelerations": {"start": 0.1, "stop": 0.5, "num": 5}}
    result = problem(await client.post("/v1/braking", json=body), 422)
    assert result["errors"][0]["loc"] == ["body", "adhesion", 1]
    assert "lift off" in result["errors"][0]["msg"]


async def test_attitude_needs_weight_or_mass(client):
    suspension = preset_request("paper-conventional")["suspension"]
    body = {**BODY, "vehicle": {"a": 1.2, "b": 1.4, "cg_height": 0.6}, "suspension": suspension}
    result = problem(await client.post("/v1/braking", json=body), 422)
    assert result["errors"][0]["loc"] == ["body", "vehicle"]
    assert "weight" in result["errors"][0]["msg"]


async def test_suspension_errors_name_the_suspension(client):
    suspension = {**preset_request("paper-coupled")["suspension"], "coupling_stiffness": 4e5}
    result = problem(await client.post("/v1/braking", json={**BODY, "suspension": suspension}),
                     422)
    assert result["errors"][0]["loc"] == ["body", "suspension", "coupling_stiffness"]


async def test_nan_is_refused(client):
    text = ('{"vehicle": {"weight": 15000, "a": NaN, "b": 1.4, "cg_height": 0.6}, '
            '"distribution": {"front_fraction": 0.7}}')
    result = problem(await client.post("/v1/braking", content=text, headers=JSON), 422)
    assert result["errors"][0]["loc"] == ["body", "vehicle", "a"]


async def test_overflowing_numbers_are_a_422(client):
    body = {**BODY, "vehicle": {"weight": 1e308, "a": 1e308, "b": 1e308, "cg_height": 1.0}}
    problem(await client.post("/v1/braking", json=body), 422)


async def test_malformed_and_non_json_bodies(client):
    problem(await client.post("/v1/braking", content=b"{not json", headers=JSON), 400)
    problem(await client.post("/v1/braking", content=b"{}",
                              headers={"content-type": "text/plain"}), 415)
    result = problem(await client.post("/v1/braking", content=b"[]", headers=JSON), 422)
    assert result["errors"][0]["loc"] == ["body"]


async def test_no_critical_deceleration_is_null(client):
    # phi = 0.5: phi L = 1.3 < b = 1.4, the rear is over-braked at every rate
    body = {**BODY, "distribution": {"front_fraction": 0.5}}
    result = (await client.post("/v1/braking", json=body)).json()
    assert result["critical_deceleration"] is None
    assert result["locks_first"] == ["rear", "rear", "rear"]
