"""``POST /v1/sensitivity``: Sobol' indices against the variance shares of a linear output."""

from __future__ import annotations

import pytest

from service.api.presets import preset_request
from tests.conftest import problem


def _body(**changes) -> dict:
    body = {"base": preset_request("paper-conventional"),
            "parameters": [{"parameter": "suspension.front.derivative", "min": -0.5, "max": 0.5},
                           {"parameter": "suspension.rear.derivative", "min": -0.2, "max": 0.6},
                           {"parameter": "suspension.front.damping", "min": 4000.0,
                            "max": 12000.0}],
            "outputs": ["pitch"], "samples": 1024, "seed": 1}
    body.update(changes)
    return body


async def test_pitch_in_the_two_derivatives_has_the_linear_variance_shares(client):
    # conventional axles: d1 = (Fx1 x1 - T)/K1, d2 = (Fx2 x2 + T)/K2, pitch = (d2 - d1)/L,
    # so pitch is linear with a1 = -Fx1/(K1 L), a2 = Fx2/(K2 L); damping has no effect.
    # Paper car at 0.6 g, lambda 1.5: Fx = -9000 N, Fx1 = -5400 N, Fx2 = -3600 N.
    wheelbase = 2.6
    a1, a2 = 5400.0 / (42000.0 * wheelbase), -3600.0 / (60000.0 * wheelbase)
    v1, v2 = a1**2 * 1.0**2 / 12.0, a2**2 * 0.8**2 / 12.0
    shares = {"suspension.front.derivative": v1 / (v1 + v2),
              "suspension.rear.derivative": v2 / (v1 + v2),
              "suspension.front.damping": 0.0}
    response = await client.post("/v1/sensitivity", json=_body())
    assert response.status_code == 200, response.text
    found = response.json()
    assert found["evaluations"] == 1024 * (3 + 2)
    indices = found["outputs"]["pitch"]
    for path, share in shares.items():
        for kind in ("first_order", "total"):
            width = indices[f"{kind}_confidence"][path]
            assert abs(indices[kind][path] - share) <= width + 1e-9, (path, kind)
    assert indices["first_order"]["suspension.front.damping"] == pytest.approx(0.0, abs=1e-12)
    again = (await client.post("/v1/sensitivity", json=_body())).json()
    assert again == found


async def test_sensitivity_of_a_cross_analysis_output(client):
    # the modes do not see the geometry: the pitch frequency's indices of a derivative are 0
    base = preset_request("paper-conventional")
    response = await client.post("/v1/sensitivity", json=_body(
        base=base, outputs=["modes.pitch.natural_frequency"], samples=64,
        parameters=[{"parameter": "suspension.front.derivative", "min": -0.5, "max": 0.5},
                    {"parameter": "suspension.front.stiffness", "min": 30000.0,
                     "max": 50000.0}]))
    assert response.status_code == 200, response.text
    indices = response.json()["outputs"]["modes.pitch.natural_frequency"]
    assert indices["total"]["suspension.front.derivative"] == pytest.approx(0.0, abs=1e-12)
    assert indices["total"]["suspension.front.stiffness"] > 0.9


@pytest.mark.parametrize("call_points", [None, 64])
async def test_a_refused_point_is_named_by_its_index_in_the_whole(client, call_points,
                                                                   monkeypatch):
    # the points in order: A, then B, then each A_B^(i), scipy's 30-bit scrambled Sobol'
    # set; the rear wheels of the paper car at 0.6 g lift off where the load transfer
    # 0.6 W h / L exceeds the static rear load W a / L, at h > a / 0.6 = 2 m
    import numpy as np
    from scipy.stats import qmc

    low, high, samples = 0.5, 2.02, 64
    unit = qmc.Sobol(d=4, bits=30, rng=np.random.default_rng(0)).random(samples)
    heights = low + (high - low) * np.concatenate([unit[:, 1], unit[:, 3]])  # A, B
    first = int(np.flatnonzero(heights > 1.2 / 0.6)[0])
    assert first >= samples                             # in B: after the A call's points
    if call_points is not None:                         # A and B in calls of their own
        monkeypatch.setattr("service.studies.sensitivity.CALL_POINTS", call_points)
    found = problem(await client.post("/v1/sensitivity", json=_body(
        outputs=["pitch_deg"], samples=samples, seed=0,
        parameters=[{"parameter": "suspension.front.derivative", "min": -0.5, "max": 0.5},
                    {"parameter": "vehicle.cg_height", "min": low, "max": high}])), 422)
    assert found["errors"][0]["loc"] == ["body", "base", "suspension", "rear"]
    assert f"point {first} (" in found["detail"], found["detail"]


BAD = [
    (_body(samples=1000), ["samples"], "power of 2"),
    (_body(parameters=[{"parameter": "vehicle.a", "min": 1.0, "max": 1.3}]), ["parameters"],
     "at least 2"),
    (_body(outputs=["ride.comfort.total"]), ["outputs", 0], "base.ride.road"),
    (_body(outputs=["effectiveness.front_percent"],
           base={**preset_request("paper-conventional"),
                 "longitudinal": {"force": 0.0, "force_ratio": 1.5}}),
     ["outputs", 0], "undefined"),
    (_body(parameters=[{"parameter": "vehicle.cg_height", "min": -1.0, "max": 0.6},
                       {"parameter": "vehicle.a", "min": 1.0, "max": 1.3}]),
     ["parameters", 0, "min"], "greater than 0"),
]


@pytest.mark.parametrize("body,loc,words", BAD, ids=[str(i) for i in range(len(BAD))])
async def test_bad_sensitivity_requests_are_422_at_the_field(client, body, loc, words):
    found = problem(await client.post("/v1/sensitivity", json=body), 422)
    assert any(e["loc"] == ["body", *loc] for e in found["errors"]), found
    assert words in found["detail"]


async def test_too_many_evaluations_is_a_422(client_with):
    async with client_with(sensitivity_max_evaluations=1000) as small:
        found = problem(await small.post("/v1/sensitivity", json=_body()), 422)
    assert found["errors"][0]["loc"] == ["body", "samples"]
