"""Linear analyses (modes, ride) take every axle field of the steady state: a spring
curve by its static rate, the mean slope of the two segments meeting at 0, and stops
not at all (they act in the steady state and the time response only)."""

from __future__ import annotations

import copy

from service.api.presets import preset_request


def modal_body(preset="paper-conventional"):
    body = preset_request(preset)
    return {"vehicle": body["vehicle"], "suspension": body["suspension"]}


def frequencies(answer):
    return [mode["natural_frequency"] for mode in answer["modes"]]


async def test_spring_curve_enters_the_modes_by_its_static_rate(client):
    # segments meeting at 0: slopes 3000/0.1 = 30 kN/m and 5400/0.1 = 54 kN/m; mean 42 kN/m,
    # the preset's front stiffness
    curved = modal_body()
    front = curved["suspension"]["front"]
    front.pop("stiffness")
    front["spring_curve"] = {"deflection": [-0.2, -0.1, 0.0, 0.1, 0.3],
                             "force": [-10000.0, -3000.0, 0.0, 5400.0, 30000.0]}
    linear = (await client.post("/v1/modes", json=modal_body())).json()
    answer = await client.post("/v1/modes", json=curved)
    assert answer.status_code == 200, answer.text
    assert frequencies(answer.json()) == frequencies(linear)


async def test_stops_leave_modes_and_ride_unchanged(client):
    stopped = modal_body()
    for axle in ("front", "rear"):
        stopped["suspension"][axle]["bump_stop"] = {"clearance": 0.0, "stiffness": 5e5}
        stopped["suspension"][axle]["rebound_stop"] = {"clearance": 0.02, "stiffness": 5e5}
    for path, extra in (("/v1/modes", {}),
                        ("/v1/ride", {"road": {"speed": 20.0, "class": "C"}})):
        plain = await client.post(path, json={**modal_body(), **extra})
        with_stops = await client.post(path, json={**copy.deepcopy(stopped), **extra})
        assert plain.status_code == with_stops.status_code == 200, with_stops.text
        assert with_stops.json() == plain.json()
