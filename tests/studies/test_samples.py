"""``POST /v1/samples``: seeded sampled studies, their summary and their 422s."""

from __future__ import annotations

import io

import numpy as np
import pytest

from service.api.presets import preset_request
from tests.conftest import problem, samples_body


async def test_samples_are_seeded_stratified_and_equal_the_steady_state(client):
    response = await client.post("/v1/samples", json=samples_body())
    assert response.status_code == 200, response.text
    found = response.json()
    columns = found["columns"]
    assert found["size"] == 256 and found["summary"]["invalid"] == 0
    stiffness = np.array(columns["suspension.front.stiffness"])
    bins = np.floor((stiffness - 38000.0) / 8000.0 * 256).astype(int)
    assert sorted(bins) == list(range(256))            # one point per bin of 1/256
    again = (await client.post("/v1/samples", json=samples_body())).json()
    assert again["columns"] == columns
    for i in (0, 17, 255):
        point = preset_request("paper-conventional")
        point["suspension"]["front"]["stiffness"] = columns["suspension.front.stiffness"][i]
        point["vehicle"]["cg_height"] = columns["vehicle.cg_height"][i]
        one = (await client.post("/v1/steady-state", json=point)).json()
        assert columns["pitch_deg"][i] == pytest.approx(one["pitch_deg"], rel=1e-12)
    pitch = np.array(columns["pitch_deg"])
    summary = found["summary"]["pitch_deg"]
    assert summary["mean"] == pytest.approx(pitch.mean())
    assert summary["std"] == pytest.approx(pitch.std())
    assert summary["p95"] == pytest.approx(np.percentile(pitch, 95))
    assert summary["min"] == pitch.min() and summary["max"] == pitch.max()
    heights = np.array(columns["vehicle.cg_height"])
    assert heights.mean() == pytest.approx(0.6, abs=1e-3)
    assert heights.std() == pytest.approx(0.02, rel=0.05)


@pytest.mark.parametrize("accept,check", [
    ("text/csv", lambda content: content.startswith(b"suspension.front.stiffness,")),
    ("application/x-npz",
     lambda content: len(np.load(io.BytesIO(content))["pitch_deg"]) == 256),
])
async def test_columns_in_other_media(client, accept, check):
    response = await client.post("/v1/samples", json=samples_body(), headers={"Accept": accept})
    assert response.status_code == 200
    assert response.headers["content-type"].startswith(accept)
    assert check(response.content)


async def test_parquet_columns_equal_the_json_columns(client):
    import pyarrow.parquet as pq

    response = await client.post("/v1/samples", json=samples_body(),
                                 headers={"Accept": "application/vnd.apache.parquet"})
    assert response.status_code == 200
    assert response.headers["content-type"] == "application/vnd.apache.parquet"
    table = pq.read_table(io.BytesIO(response.content))
    columns = (await client.post("/v1/samples", json=samples_body())).json()["columns"]
    assert table.column_names == list(columns)
    assert table.column("pitch_deg").to_pylist() == columns["pitch_deg"]


def _coupled_body(**changes) -> dict:
    # [[K1, Kc], [Kc, K2]] is positive definite only while Kc^2 < K1 K2
    base = preset_request("paper-coupled")
    k1 = base["suspension"]["front"]["stiffness"]
    k2 = base["suspension"]["rear"]["stiffness"]
    limit = (k1 * k2) ** 0.5
    body = {"base": base,
            "parameters": [{"parameter": "suspension.coupling_stiffness",
                            "min": -1.5 * limit, "max": -0.2 * limit}],
            "sampling": {"method": "lhs", "count": 100, "seed": 2},
            "outputs": ["pitch"]}
    body.update(changes)
    return body, limit


async def test_indefinite_designs_in_a_sample(client):
    body, limit = _coupled_body()
    found = problem(await client.post("/v1/samples", json=body), 422)
    assert found["errors"][0]["loc"] == ["body", "base", "suspension", "coupling_stiffness"]
    assert "sample point" in found["detail"]
    body["on_invalid"] = "skip"
    response = await client.post("/v1/samples", json=body)
    assert response.status_code == 200, response.text
    kept = response.json()
    coupling = np.array(kept["columns"]["suspension.coupling_stiffness"])
    assert np.all(np.abs(coupling) < limit)
    # a Latin hypercube puts one point in each hundredth of the range: the indefinite
    # part, |Kc| >= sqrt(K1 K2), is (1.5 - 1)/1.3 of it
    expected = int(np.ceil((1.5 * limit - limit) / (1.3 * limit) * 100))
    assert abs(kept["summary"]["invalid"] - expected) <= 1
    assert kept["size"] + kept["summary"]["invalid"] == 100


BAD = [
    (samples_body(outputs=["wobble"]), ["outputs", 0], "not an output"),
    (samples_body(outputs=["ride.comfort.total"]), ["outputs", 0], "base.ride.road"),
    (samples_body(parameters=[{"parameter": "vehicle.cg_height", "distribution": "normal",
                        "mean": 0.6}]), ["parameters", 0], "needs mean and std"),
    (samples_body(parameters=[{"parameter": "vehicle.cg_height", "distribution": "lognormal",
                        "mean": 0.6, "std": 0.1}]), ["parameters", 0, "distribution"], ""),
    (samples_body(parameters=[{"parameter": "vehicle.cg_height", "min": 0.7, "max": 0.5}]),
     ["parameters", 0], "above min"),
    (samples_body(parameters=[{"parameter": "vehicle.cg_height", "min": -0.1, "max": 0.5}]),
     ["parameters", 0, "min"], "greater than 0"),
    (samples_body(parameters=[{"parameter": "vehicle.colour", "min": 0.1, "max": 0.5}]),
     ["parameters", 0, "parameter"], "not a field"),
    (samples_body(sampling={"method": "grid", "count": 4}), ["sampling", "method"], ""),
    (samples_body(sampling={"method": "sobol", "count": 0}), ["sampling", "count"], ""),
]


@pytest.mark.parametrize("body,loc,words", BAD, ids=[str(i) for i in range(len(BAD))])
async def test_bad_samples_are_422_at_the_field(client, body, loc, words):
    found = problem(await client.post("/v1/samples", json=body), 422)
    assert any(e["loc"] == ["body", *loc] for e in found["errors"]), found
    assert words in found["detail"]


async def test_too_many_points_is_a_422(client_with):
    async with client_with(samples_max_points=100) as small:
        found = problem(await small.post("/v1/samples", json=samples_body()), 422)
    assert found["errors"][0]["loc"] == ["body", "sampling", "count"]
    assert "over the limit of 100" in found["detail"]
