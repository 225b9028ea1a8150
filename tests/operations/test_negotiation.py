"""Content negotiation (RFC 9110, 12.5.1) and the operations of the non-JSON answers.

The plot, CSV and NPZ operations answer what the v1 ``Accept`` forms of the JSON
operations answer: the same bytes, or for NPZ the same numbers as the JSON columns.
"""

from __future__ import annotations

import csv
import io
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from starlette.requests import Request

from service.api.media import CSV, JSON, NPZ, PNG, SVG, negotiate
from service.api.presets import preset_request

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def _request(accept: str | None) -> Request:
    headers = [] if accept is None else [(b"accept", accept.encode())]
    return Request({"type": "http", "method": "POST", "path": "/", "headers": headers})


@pytest.mark.parametrize("accept,offered,chosen", [
    # the two cases: a q-value below JSON's loses
    ("application/json;q=1, image/png;q=0.1", (JSON, PNG, SVG), JSON),
    ("text/csv;q=0.1, application/json;q=0.9", (JSON, CSV, NPZ), JSON),
    # ... and above JSON's wins
    ("application/json;q=0.5, text/csv", (JSON, CSV, NPZ), CSV),
    ("image/png", (JSON, PNG, SVG), PNG),
    ("image/svg+xml", (JSON, PNG, SVG), SVG),
    ("application/x-npz", (JSON, CSV, NPZ), NPZ),
    # no header, */*, or nothing offered acceptable: the route's default, never a 406
    (None, (JSON, PNG, SVG), JSON),
    ("", (SVG, PNG), SVG),
    ("*/*", (JSON, CSV, NPZ), JSON),
    ("text/html", (JSON, CSV, NPZ), JSON),
    ("image/png;q=0", (SVG, PNG), SVG),
    # a browser's: JSON by */* at the same q as anything else
    ("text/html,application/xhtml+xml,application/xml;q=0.9,image/avif,image/webp,*/*;q=0.8",
     (JSON, PNG, SVG), JSON),
    # a type named outright beats a wildcard at the same q; the most specific range
    # gives a type its q
    ("*/*, image/png", (JSON, PNG, SVG), PNG),
    ("image/*;q=0.9, image/svg+xml;q=0.2, application/json;q=0.5", (JSON, PNG, SVG), PNG),
    ("image/*, image/png;q=0", (SVG, PNG), SVG),
    # equal q and specificity: the earlier offer
    ("image/png, image/svg+xml", (SVG, PNG), SVG),
    ("image/svg+xml, image/png", (JSON, PNG, SVG), PNG),
    # case, spaces and other parameters do not matter; a bad q leaves its range out
    ("Text/CSV ; charset=utf-8 ; Q=0.7, application/json;q=0.6", (JSON, CSV, NPZ), CSV),
    ("text/csv;q=high, application/json;q=0.1", (JSON, CSV, NPZ), JSON),
    ("text/csv;q=2", (JSON, CSV, NPZ), JSON),
    ("garbage, ;;, /, text/", (JSON, CSV, NPZ), JSON),
])
def test_negotiate(accept, offered, chosen):
    assert negotiate(_request(accept), offered) == chosen


RIDE = {"vehicle": {"mass": 1500.0, "pitch_inertia": 2100.0, "a": 1.2, "b": 1.5,
                    "cg_height": 0.55},
        "suspension": {"type": "conventional",
                       "front": {"stiffness": 30000.0, "damping": 2500.0},
                       "rear": {"stiffness": 35000.0, "damping": 2200.0}},
        "road": {"speed": 20.0, "class": "C"}}
BRAKING = {"vehicle": {"weight": 15000.0, "a": 1.2, "b": 1.4, "cg_height": 0.6},
           "distribution": {"front_fraction": 0.7},
           "decelerations": {"start": 0.5, "stop": 0.9, "num": 3}}
RESPONSE = {**preset_request("paper-conventional"),
            "simulation": {"duration": 1.0, "time_step": 0.01, "rise_time": 0.2}}
SWEEP = {"base": preset_request("paper-conventional"), "outputs": ["pitch", "bounce"],
         "axes": [{"parameter": "longitudinal.force_ratio", "values": [1.0, 1.5]},
                  {"parameter": "suspension.rear.derivative", "start": -0.5, "stop": 0.5,
                   "num": 3}]}
COLUMNS = {**preset_request("paper-conventional")}
COLUMNS["longitudinal"] = {**COLUMNS["longitudinal"], "force_ratio": [1.0, 1.5, 2.0]}


@pytest.mark.parametrize("path,body", [("/v1/ride", RIDE), ("/v1/braking", BRAKING),
                                       ("/v1/response", RESPONSE)])
async def test_q_values_on_the_json_operations(client, path, body):
    low = await client.post(path, json=body,
                            headers={"accept": "application/json;q=1, image/png;q=0.1"})
    assert low.status_code == 200 and low.headers["content-type"] == JSON
    assert isinstance(low.json(), dict)
    high = await client.post(path, json=body,
                             headers={"accept": "application/json;q=0.1, image/png"})
    assert high.status_code == 200 and high.content.startswith(PNG_MAGIC)


@pytest.mark.parametrize("path,body", [("/v1/sweeps", SWEEP),
                                       ("/v1/steady-state/columns", COLUMNS)])
async def test_q_values_on_the_column_operations(client, path, body):
    answer = await client.post(path, json=body,
                               headers={"accept": "text/csv;q=0.1, application/json;q=0.9"})
    assert answer.status_code == 200 and answer.headers["content-type"] == JSON
    assert set(answer.json()) == {"size", "columns"}
    answer = await client.post(path, json=body,
                               headers={"accept": "text/csv;q=0.9, application/json;q=0.1"})
    assert answer.headers["content-type"].startswith(CSV)


@pytest.mark.slow  # figures
@pytest.mark.parametrize("path,body", [("/v1/ride", RIDE), ("/v1/braking", BRAKING),
                                       ("/v1/response", RESPONSE)])
async def test_plot_operations_draw_what_the_v1_accept_forms_draw(client, path, body):
    svg = await client.post(path + "/plot", json=body)
    assert svg.status_code == 200 and svg.headers["content-type"] == SVG
    assert ET.fromstring(svg.content).tag.endswith("svg")
    old = await client.post(path, json=body, headers={"accept": SVG})
    assert old.headers["content-type"] == SVG and old.content == svg.content
    png = await client.post(path + "/plot", json=body, headers={"accept": PNG})
    assert png.status_code == 200 and png.headers["content-type"] == PNG
    assert png.content.startswith(PNG_MAGIC)
    # JSON is not among a plot's answers: a client asking only for it gets the default
    default = await client.post(path + "/plot", json=body, headers={"accept": JSON})
    assert default.headers["content-type"] == SVG


@pytest.mark.parametrize("path,body", [("/v1/ride", RIDE), ("/v1/braking", BRAKING),
                                       ("/v1/response", RESPONSE)])
async def test_plot_operations_refuse_what_their_json_operation_refuses(client, path, body):
    bad = {**body, "vehicle": {**body["vehicle"], "a": -1.0}}
    for target in (path, path + "/plot"):
        answer = await client.post(target, json=bad)
        assert answer.status_code == 422, target
        assert answer.headers["content-type"] == "application/problem+json"
        assert answer.json()["errors"][0]["loc"] == ["body", "vehicle", "a"]


@pytest.mark.parametrize("path,body", [("/v1/sweeps", SWEEP),
                                       ("/v1/steady-state/columns", COLUMNS)])
async def test_csv_and_npz_operations_hold_the_json_columns(client, path, body):
    columns = (await client.post(path, json=body)).json()["columns"]
    size = len(next(iter(columns.values())))
    assert size == (6 if path == "/v1/sweeps" else 3)

    text = await client.post(path + "/csv", json=body)
    assert text.status_code == 200 and text.headers["content-type"].startswith(CSV)
    old = await client.post(path, json=body, headers={"accept": CSV})
    assert old.content == text.content
    rows = list(csv.reader(io.StringIO(text.text)))
    assert rows[0] == list(columns) and len(rows) == size + 1
    for index, name in enumerate(rows[0]):
        parsed = [float(row[index]) if row[index] else None for row in rows[1:]]
        assert parsed == columns[name], name

    npz = await client.post(path + "/npz", json=body)
    assert npz.status_code == 200 and npz.headers["content-type"] == NPZ
    with np.load(io.BytesIO(npz.content)) as archive:
        assert archive.files == list(columns)
        for name, values in columns.items():
            expected = np.array([np.nan if v is None else v for v in values])
            assert np.array_equal(archive[name], expected, equal_nan=True), name
