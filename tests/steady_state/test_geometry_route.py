"""Instant centres in place of derivatives, over HTTP."""

from __future__ import annotations

import pytest

from service.api.presets import preset_request


def with_centres(front, rear):
    body = preset_request("paper-conventional")
    for axle, spec in (("front", front), ("rear", rear)):
        del body["suspension"][axle]["derivative"]
        body["suspension"][axle].update(spec)
    return body


async def test_svic_request_equals_the_derivative_request(client):
    body = with_centres({"instant_centre": {"distance": 2.0, "height": 0.3}},
                        {"instant_centre": {"distance": 2.5, "height": 0.6},
                         "torque_reaction": "inboard", "wheel_radius": 0.3})
    by_centre = await client.post("/v1/steady-state", json=body)
    assert by_centre.status_code == 200, by_centre.text
    result = by_centre.json()
    assert result["front"]["derivative"] == pytest.approx(0.15)
    assert result["rear"]["derivative"] == pytest.approx(-0.12)
    plain = preset_request("paper-conventional")
    plain["suspension"]["front"]["derivative"] = 0.15
    plain["suspension"]["rear"]["derivative"] = -0.12
    expected = (await client.post("/v1/steady-state", json=plain)).json()
    assert result["pitch"] == pytest.approx(expected["pitch"], rel=1e-12)
    assert result["bounce"] == pytest.approx(expected["bounce"], rel=1e-12)
    assert result["front"]["anti_percent"] == pytest.approx(expected["front"]["anti_percent"])


BAD = [
    ({"instant_centre": {"distance": 2.0, "height": 0.3}, "derivative": 0.1},
     ["suspension", "front"], "not both"),
    ({}, ["suspension", "front"], "derivative or instant_centre"),
    ({"instant_centre": {"distance": 0.0, "height": 0.3}},
     ["suspension", "front", "instant_centre", "distance"], "greater than 0"),
    ({"instant_centre": {"distance": -1.0, "height": 0.3}},
     ["suspension", "front", "instant_centre", "distance"], "greater than 0"),
    ({"instant_centre": {"distance": 2.0, "height": 0.3}, "torque_reaction": "inboard"},
     ["suspension", "front"], "needs wheel_radius"),
    ({"instant_centre": {"distance": 2.0, "height": 0.3}, "torque_reaction": "inboard",
      "wheel_radius": 0.0}, ["suspension", "front", "wheel_radius"], "greater than 0"),
    ({"instant_centre": {"distance": 2.0, "height": 0.3}, "torque_reaction": "sideways"},
     ["suspension", "front", "torque_reaction"], "'outboard' or 'inboard'"),
    ({"instant_centre": {"distance": 2.0}}, ["suspension", "front", "instant_centre", "height"],
     "required"),
    ({"derivative": 0.1, "torque_reaction": "inboard", "wheel_radius": 0.3},
     ["suspension", "front"], "go with instant_centre"),
]


@pytest.mark.parametrize("front,loc,words", BAD, ids=[str(i) for i in range(len(BAD))])
async def test_bad_geometry_is_a_422_naming_the_field(client, front, loc, words):
    body = with_centres(front, {"derivative": 0.5})
    response = await client.post("/v1/steady-state", json=body)
    assert response.status_code == 422
    problem = response.json()
    assert any(e["loc"] == ["body", *loc] for e in problem["errors"]), problem
    assert any(words in e["msg"] for e in problem["errors"]), problem
