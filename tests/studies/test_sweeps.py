"""POST /v1/sweeps and /v1/sweeps/plot."""

from __future__ import annotations

import asyncio
import csv
import io
import itertools
import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from service.api.presets import preset_request
from service.evaluate.results import OUTPUTS


def flat(response: dict, prefix="") -> dict:
    out = {}
    for key, value in response.items():
        if isinstance(value, dict):
            out.update(flat(value, f"{prefix}{key}."))
        else:
            out[prefix + key] = value
    return out


def set_path(body, path, value):
    *parents, last = path.split(".")
    for key in parents:
        body = body[key]
    body[last] = value


DISTRIBUTIONS = {
    "force_ratio": ({"force": -9000.0, "force_ratio": 1.5}, "longitudinal.force_ratio",
                    [0.5, 1.0, 1.7]),
    "front_fraction": ({"acceleration_g": -0.6, "front_fraction": 0.6},
                       "longitudinal.front_fraction", [0.0, 0.4, 1.0]),
    "axle_forces": ({"front_force": -5000.0, "rear_force": -3000.0}, "longitudinal.rear_force",
                    [-4000.0, 0.0, 2000.0]),
}


@pytest.mark.parametrize("preset", ["paper-conventional", "paper-coupled"])
@pytest.mark.parametrize("form", DISTRIBUTIONS)
async def test_columns_equal_single_requests_point_by_point(client, preset, form):
    longitudinal, parameter, values = DISTRIBUTIONS[form]
    base = preset_request(preset)
    base["longitudinal"] = longitudinal
    axes = [{"parameter": parameter, "values": values},
            {"parameter": "suspension.front.derivative", "start": -0.5, "stop": 0.5, "num": 3}]
    response = await client.post("/v1/sweeps", json={"base": base, "axes": axes})
    assert response.status_code == 200, response.text
    body = response.json()
    assert body["size"] == 9
    columns = body["columns"]
    assert set(columns) == {parameter, "suspension.front.derivative", *OUTPUTS}
    assert all(len(c) == 9 for c in columns.values())
    for i, (v, d) in enumerate(itertools.product(values, [-0.5, 0.0, 0.5])):  # first slowest
        assert columns[parameter][i] == v and columns["suspension.front.derivative"][i] == d
        single = preset_request(preset)
        single["longitudinal"] = dict(longitudinal)
        set_path(single, parameter, v)
        set_path(single, "suspension.front.derivative", d)
        one = (await client.post("/v1/steady-state", json=single)).json()
        one.pop("warnings", None)               # notes on the answer, not outputs
        expected = flat(one)
        for name, value in expected.items():
            got = columns[name][i]
            if value is None:
                assert got is None, name
            else:
                assert math.isclose(got, value, rel_tol=1e-12, abs_tol=1e-15), (name, got, value)


async def test_instant_centre_can_be_swept(client):
    base = preset_request("paper-conventional")
    base["suspension"]["front"] = {"stiffness": 42000.0,
                                   "instant_centre": {"distance": 2.0, "height": 0.1}}
    axes = [{"parameter": "suspension.front.instant_centre.height", "values": [0.0, 0.2, 0.4]},
            {"parameter": "suspension.front.instant_centre.distance", "values": [1.0, 2.0]}]
    response = await client.post("/v1/sweeps", json={"base": base, "axes": axes,
                                                     "outputs": ["front.derivative"]})
    assert response.status_code == 200
    columns = response.json()["columns"]
    expected = [h / d for h in (0.0, 0.2, 0.4) for d in (1.0, 2.0)]
    np.testing.assert_allclose(columns["front.derivative"], expected, rtol=1e-15)
    assert set(columns) == {"front.derivative", axes[0]["parameter"], axes[1]["parameter"]}


async def test_linspace_includes_both_ends(client):
    body = {"base": preset_request("paper-coupled"),
            "axes": [{"parameter": "vehicle.cg_height", "start": 0.4, "stop": 0.8, "num": 5}]}
    columns = (await client.post("/v1/sweeps", json=body)).json()["columns"]
    assert columns["vehicle.cg_height"][0] == 0.4 and columns["vehicle.cg_height"][-1] == 0.8


async def test_csv_parses_to_the_same_numbers(client):
    base = preset_request("paper-conventional")
    base["longitudinal"] = {"force": 0.0, "force_ratio": 1.0}      # null ratios as well
    body = {"base": base, "axes": [{"parameter": "longitudinal.force", "values": [0.0, -9000.0]},
                                   {"parameter": "vehicle.a", "values": [1.2]}]}
    del base["vehicle"]["wheelbase"]
    as_json = (await client.post("/v1/sweeps", json=body)).json()["columns"]
    response = await client.post("/v1/sweeps", json=body, headers={"accept": "text/csv"})
    assert response.status_code == 200
    assert response.headers["content-type"].startswith("text/csv")
    rows = list(csv.reader(io.StringIO(response.text)))
    assert rows[0] == list(as_json)
    assert len(rows) == 3
    for j, name in enumerate(rows[0]):
        for i in range(2):
            expected = as_json[name][i]
            assert (rows[i + 1][j] == "") if expected is None else float(rows[i + 1][j]) == expected


def sweep_body(**axis):
    return {"base": preset_request("paper-coupled"), "axes": [axis]}


BAD_SWEEPS = [
    (sweep_body(parameter="vehicle.colour", values=[1.0]), ["axes", 0, "parameter"],
     "vehicle.colour"),
    (sweep_body(parameter="suspension.type", values=[1.0]), ["axes", 0, "parameter"],
     "not a numeric field"),
    (sweep_body(parameter="suspension.front", values=[1.0]), ["axes", 0, "parameter"],
     "not a numeric field"),
    (sweep_body(parameter="vehicle.mass", values=[1000.0]), ["axes", 0, "parameter"],
     "not set in the base"),
    (sweep_body(parameter="suspension.front.stiffness", start=30000.0, stop=0.0, num=4),
     ["axes", 0, "start"], "greater than 0"),
    (sweep_body(parameter="suspension.coupling_stiffness", values=[0.0, 30000.0, 40000.0]),
     ["base", "suspension", "coupling_stiffness"], "grid point 2"),
    (sweep_body(parameter="longitudinal.force_ratio", values=[1.0, -0.5]),
     ["axes", 0, "values"], "greater than or equal to 0"),
    (sweep_body(parameter="vehicle.a", values=[1.2, 1.3]), ["base", "vehicle", "wheelbase"],
     "grid point 1"),
    (sweep_body(parameter="vehicle.a", start=1.0, stop=1.3, num=2_000_000), ["axes"],
     "limit of 1000000"),
    (sweep_body(parameter="vehicle.a", values=[1.2], start=1.0), ["axes", 0], "not both"),
    (sweep_body(parameter="vehicle.a", start=1.0, stop=2.0), ["axes", 0], "all of start"),
    ({"base": preset_request("paper-coupled"), "axes": []}, ["axes"], "at least 1"),
    ({**sweep_body(parameter="vehicle.a", values=[1.2]), "outputs": ["wobble"]}, ["outputs", 0],
     "wobble"),
    ({"base": preset_request("paper-coupled"),
      "axes": [{"parameter": "vehicle.a", "values": [1.2]}] * 2}, [], "repeated: vehicle.a"),
]


@pytest.mark.parametrize("body,loc,words", BAD_SWEEPS, ids=[str(i) for i in range(len(BAD_SWEEPS))])
async def test_bad_sweeps_are_422_naming_the_offender(client, body, loc, words):
    response = await client.post("/v1/sweeps", json=body)
    assert response.status_code == 422, response.text
    assert response.headers["content-type"] == "application/problem+json"
    problem = response.json()
    assert any(e["loc"] == ["body", *loc] for e in problem["errors"]), problem
    assert words in problem["detail"] or any(words in e["msg"] for e in problem["errors"])


async def test_grid_limit_is_a_setting(client_with):
    async with client_with(sweep_max_points=10) as c:
        body = sweep_body(parameter="vehicle.cg_height", start=0.4, stop=0.8, num=11)
        response = await c.post("/v1/sweeps", json=body)
    assert response.status_code == 422
    assert "limit of 10 points" in response.json()["detail"]


@pytest.mark.slow
async def test_million_point_sweep_keeps_healthz_answering(make_app, client_for):
    body = {"base": preset_request("paper-coupled"),
            "axes": [{"parameter": "longitudinal.force_ratio", "start": 0.5, "stop": 2.0,
                      "num": 1000},
                     {"parameter": "suspension.rear.derivative", "start": -0.5, "stop": 0.5,
                      "num": 1000}],
            "outputs": ["pitch", "bounce"]}
    async with client_for(make_app(), timeout=120) as c:
        sweep = asyncio.create_task(c.post("/v1/sweeps", json=body))
        answered_during = 0
        while not sweep.done():
            health = await c.get("/healthz")
            assert health.status_code == 200
            answered_during += not sweep.done()
            await asyncio.sleep(0.01)
        response = await sweep
    assert response.status_code == 200
    assert response.json()["size"] == 1_000_000
    assert answered_during >= 1


PLOT = {"base": preset_request("paper-conventional"),
        "axes": [{"parameter": "longitudinal.force_ratio", "values": [1.0, 1.2, 1.4, 1.5, 1.7]},
                 {"parameter": "suspension.rear.derivative", "values": [-0.5, 0.0, 0.5]},
                 {"parameter": "vehicle.cg_height", "values": [0.6]}],
        "x": "longitudinal.force_ratio", "y": "pitch_deg",
        "series": "suspension.rear.derivative"}


@pytest.mark.slow  # a figure
async def test_plot_svg_has_labels_with_units_and_a_legend(client):
    response = await client.post("/v1/sweeps/plot", json=PLOT)
    assert response.status_code == 200
    assert response.headers["content-type"] == "image/svg+xml"
    root = ET.fromstring(response.content)
    assert root.tag.endswith("svg")
    text = response.text
    for words in ("longitudinal.force_ratio [-]", "pitch_deg [deg]",
                  "suspension.rear.derivative = 0.5 [-]", "vehicle.cg_height=0.6"):
        assert words in text, words


@pytest.mark.slow  # a figure
async def test_plot_png_signature_and_size(client):
    response = await client.post("/v1/sweeps/plot", json=PLOT, headers={"accept": "image/png"})
    assert response.status_code == 200
    assert response.headers["content-type"] == "image/png"
    png = response.content
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")
    assert (width, height) == (700, 450)


@pytest.mark.parametrize("change,loc", [
    ({"x": "vehicle.b"}, ["x"]),
    ({"y": "wobble"}, ["y"]),
    ({"series": "longitudinal.force_ratio"}, ["series"]),
    ({"series": None}, ["axes", 1]),
    ({"axes": [{"parameter": "longitudinal.force_ratio", "start": 0.5, "stop": 2.0,
                "num": 30_000}], "series": None}, ["axes"]),
])
async def test_bad_plots_are_422(client, change, loc):
    response = await client.post("/v1/sweeps/plot", json={**PLOT, **change})
    assert response.status_code == 422
    assert response.json()["errors"][0]["loc"] == ["body", *loc]


async def test_npz_holds_the_same_columns_as_json(client):
    body = {"base": preset_request("paper-coupled"),
            "axes": [{"parameter": "longitudinal.force_ratio", "values": [1.0, 1.5]},
                     {"parameter": "suspension.front.derivative", "values": [-0.5, 0.5]}]}
    as_json = (await client.post("/v1/sweeps", json=body)).json()["columns"]
    response = await client.post("/v1/sweeps", json=body,
                                 headers={"accept": "application/x-npz"})
    assert response.status_code == 200
    assert response.headers["content-type"] == "application/x-npz"
    with np.load(io.BytesIO(response.content)) as archive:
        assert set(archive.files) == set(as_json)
        for name, values in as_json.items():
            expected = np.array([np.nan if v is None else v for v in values])
            assert np.array_equal(archive[name], expected, equal_nan=True)


async def test_column_request_equals_single_requests(client):
    body = preset_request("paper-coupled")
    body["longitudinal"]["force_ratio"] = [1.0, 1.5, 1.7]
    body["suspension"]["rear"]["derivative"] = [0.5, 0.0, -0.5]
    response = await client.post("/v1/steady-state/columns", json=body)
    assert response.status_code == 200
    answer = response.json()
    assert answer["size"] == 3 and set(answer["columns"]) == set(OUTPUTS)
    for i, (ratio, rear) in enumerate([(1.0, 0.5), (1.5, 0.0), (1.7, -0.5)]):
        single = preset_request("paper-coupled")
        single["longitudinal"]["force_ratio"] = ratio
        single["suspension"]["rear"]["derivative"] = rear
        one = (await client.post("/v1/steady-state", json=single)).json()
        one.pop("warnings", None)               # notes on the answer, not outputs
        expected = flat(one)
        for name, value in expected.items():
            got = answer["columns"][name][i]
            assert (got is None) if value is None else math.isclose(got, value, rel_tol=1e-12,
                                                                   abs_tol=1e-15), name


async def test_column_request_errors_name_the_row_and_the_array(client):
    body = preset_request("paper-coupled")
    body["suspension"]["coupling_stiffness"] = [0.0, 16000.0, 50000.0]
    response = await client.post("/v1/steady-state/columns", json=body)
    assert response.status_code == 422
    problem = response.json()
    assert "row 2" in problem["detail"]
    assert problem["errors"][0]["loc"] == ["body", "suspension", "coupling_stiffness"]
    body["suspension"]["coupling_stiffness"] = [0.0, 16000.0]
    body["vehicle"]["a"] = [1.2, 1.2, 1.2]
    del body["vehicle"]["wheelbase"]
    response = await client.post("/v1/steady-state/columns", json=body)
    assert response.status_code == 422
    assert "one value per row" in response.json()["detail"]
    body["vehicle"]["a"] = [1.2, -1.0]
    response = await client.post("/v1/steady-state/columns", json=body)
    assert response.status_code == 422
    assert response.json()["errors"][0]["loc"] == ["body", "vehicle", "a", 1]
