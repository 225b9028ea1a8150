"""What a request costs (service/api/admission.py), bounded work, chunked evaluations,
and the minor edges of issue 19 (405 Allow, figure numbers, the bearer scheme, counts,
401 labels), in process."""

from __future__ import annotations

import pathlib
import threading

import numpy as np
import pytest

from schemas.fields import get_in
from service.api import admission
from service.api.admission import column_cost, table_elements
from service.api.presets import preset_request
from service.evaluate import columns
from service.evaluate.columns import CHUNK_ELEMENTS, chunk_points, evaluate_columns
from service.evaluate.results import OUTPUTS
from service.model import work
from tests.conftest import problem


def _sweep(first: int = 30, second: int = 7, curve: bool = False) -> dict:
    base = preset_request("paper-conventional")
    if curve:
        front = base["suspension"]["front"]
        del front["stiffness"]
        front["spring_curve"] = {"deflection": [-0.1, 0.0, 0.05, 0.2],
                                 "force": [-4000.0, 0.0, 2200.0, 9800.0]}
    return {"base": base, "axes": [
        {"parameter": "longitudinal.force_ratio", "start": 0.5, "stop": 2.0, "num": first},
        {"parameter": "suspension.rear.derivative", "start": -0.5, "stop": 0.5,
         "num": second}]}


def test_table_elements_counts_every_number_of_every_list():
    data = {"a": 1.0, "curve": {"deflection": [0, 1, 2], "force": [0, 5, 9]},
            "seats": [{"name": "x", "x": 1.0}, {"name": "y", "x": [1, 2]}],
            "nested": [[1, 2], [3]]}
    # 3 + 3 (the curve), 2 (a list inside a list of objects), 3 (lists of lists)
    assert table_elements(data) == 11
    assert table_elements(None) == 0 and table_elements({"k": 2.0}) == 0


def test_a_column_request_counts_its_tables_and_not_its_rows():
    from schemas.columns import ColumnsRequest
    from schemas.fields import array_leaves
    from service.evaluate.steady_state import column_breakpoints as _breakpoints

    body = preset_request("paper-conventional")
    body["longitudinal"]["force_ratio"] = [1.0, 1.5, 2.0, 2.5]          # a column of 4
    front = body["suspension"]["front"]
    front["stiffness"] = [3.0e4, 3.5e4, 4.0e4, 4.5e4]                     # another
    rear = body["suspension"]["rear"]
    del rear["stiffness"]
    rear["spring_curve"] = {"deflection": [-0.1, 0.0, 0.05, 0.2],         # a table: 8
                            "force": [-4000.0, 0.0, 2200.0, 9800.0]}
    data = ColumnsRequest.model_validate(body).model_dump()
    columns = array_leaves(data, ColumnsRequest)
    assert sorted(columns) == ["longitudinal.force_ratio", "suspension.front.stiffness"]
    assert _breakpoints(data, columns) == 8
    assert table_elements(data) == 8 + 4 + 4          # the rows, walked, are the rest
    assert get_in(data, "longitudinal.force_ratio") == [1.0, 1.5, 2.0, 2.5]  # untouched


def test_the_model_arrays_of_a_chunk_are_bounded_whatever_the_curve_length():
    # a chunk holds at most CHUNK_ELEMENTS point-breakpoint pairs, and at least a point
    for breakpoints in (0, 1, 42, 5050, 10**7):
        chunk = chunk_points(breakpoints)
        assert chunk >= 1
        assert chunk * max(breakpoints, 1) <= max(CHUNK_ELEMENTS, breakpoints)
    # so the breakpoints add a bounded amount to a big grid's cost ...
    extra = (column_cost(10**6, 31, 10_000, "application/json")
             - column_cost(10**6, 31, 0, "application/json"))
    assert 0 < extra <= (CHUNK_ELEMENTS * admission.PER_BREAKPOINT
                         + chunk_points(10_000) * admission.PER_CHUNK_POINT)
    # ... and the answer grows with the points and the columns, most for npz
    costs = {fmt: column_cost(10**6, 31, 0, fmt)
             for fmt in ("application/json", "text/csv", "application/x-npz")}
    assert costs["application/json"] < costs["text/csv"] < costs["application/x-npz"]
    assert column_cost(2 * 10**6, 31, 0, "text/csv") > 1.9 * column_cost(10**6, 31, 0, "text/csv")


@pytest.mark.parametrize("curve", [False, True])
async def test_a_sweep_evaluated_in_chunks_answers_the_same_bytes(client, monkeypatch, curve):
    body = _sweep(curve=curve)
    whole = await client.post("/v1/sweeps", json=body)
    assert whole.status_code == 200, whole.text
    monkeypatch.setattr(columns, "CHUNK_POINTS", 7)     # 210 points in 30 chunks
    chunked = await client.post("/v1/sweeps", json=body)
    assert chunked.status_code == 200
    assert chunked.content == whole.content
    assert chunk_points(0) == 7


async def test_a_column_request_in_chunks_answers_the_same_bytes(client, monkeypatch):
    body = preset_request("paper-coupled")
    body["longitudinal"]["force_ratio"] = [1.0 + i / 50 for i in range(50)]
    whole = await client.post("/v1/steady-state/columns", json=body,
                              headers={"Accept": "text/csv"})
    monkeypatch.setattr(columns, "CHUNK_POINTS", 8)
    chunked = await client.post("/v1/steady-state/columns", json=body,
                                headers={"Accept": "text/csv"})
    assert whole.status_code == chunked.status_code == 200
    assert chunked.content == whole.content


def test_chunks_stop_at_the_first_check_once_cancelled():
    data = _sweep()["base"]
    size = 200
    cols = {"longitudinal.force_ratio": np.linspace(0.5, 2.0, size)}
    cancelled = threading.Event()
    cancelled.set()
    with work.bounded(cancelled=cancelled) as bound, pytest.raises(work.WorkCancelled):
        evaluate_columns(data, cols, ("base",), "grid point", size)
    assert bound.evaluations == size          # counted, then stopped
    with work.bounded(max_evaluations=99) as bound, pytest.raises(work.WorkLimitExceeded):
        columns.CHUNK_POINTS, saved = 50, columns.CHUNK_POINTS
        try:
            evaluate_columns(data, cols, ("base",), "grid point", size)
        finally:
            columns.CHUNK_POINTS = saved
    assert bound.evaluations == 100           # two chunks of 50: the cap passed at the 2nd


async def test_work_past_its_evaluation_cap_is_a_422_that_says_so(client_with):
    async with client_with(work_max_evaluations=100) as client:
        response = await client.post("/v1/sweeps", json=_sweep(30, 7))   # 210 points
    body = problem(response, 422)
    assert "more than 100 evaluations" in body["detail"]


async def test_work_past_its_deadline_is_a_503_that_says_so(client_with):
    async with client_with(request_deadline_seconds=1e-9) as client:
        response = await client.post("/v1/sweeps", json=_sweep(30, 7))
        ok = await client.post("/v1/steady-state", json=preset_request("paper-conventional"))
    body = problem(response, 503)
    assert "longer than its limit" in body["detail"]
    assert ok.status_code == 200              # a single steady state counts no work


async def test_the_budget_is_charged_in_bytes_while_computing(make_app, client_for):
    app = make_app()
    seen = []
    original = admission.Admission.hold

    def spy(self, cost, scope=None):
        seen.append(cost)
        return original(self, cost, scope)

    admission.Admission.hold = spy
    try:
        async with client_for(app) as client:
            small = await client.post("/v1/sweeps", json=_sweep(3, 3))
            npz = await client.post("/v1/sweeps", json=_sweep(300, 30),
                                    headers={"Accept": "application/x-npz"})
            curve = await client.post("/v1/sweeps", json=_sweep(300, 30, curve=True),
                                      headers={"Accept": "application/x-npz"})
    finally:
        admission.Admission.hold = original
    assert small.status_code == npz.status_code == curve.status_code == 200
    assert seen[0] < seen[1] < seen[2]
    # 9 000 points of npz columns (two axes, every output), and 8 breakpoint numbers
    # per point of the chunk
    assert seen[1] == column_cost(9000, 2 + len(OUTPUTS), 0, "application/x-npz")
    assert seen[2] - seen[1] == 9000 * 8 * admission.PER_BREAKPOINT
    assert app.state.admission.in_use == 0


async def test_every_heavy_route_is_under_admission(client, monkeypatch):
    calls = []
    original = admission.Admission.hold

    def spy(self, cost, scope=None):
        calls.append(scope["path"])
        return original(self, cost, scope)

    monkeypatch.setattr(admission.Admission, "hold", spy)
    car = preset_request("paper-conventional")
    ride = {"vehicle": car["vehicle"], "suspension": car["suspension"],
            "road": {"speed": 20.0, "class": "C"}}
    braking = {"vehicle": car["vehicle"], "distribution": {"force_ratio": 1.5},
               "suspension": car["suspension"]}
    design = {"base": car, "free": [{"parameter": "suspension.front.derivative",
                                     "min": -0.5, "max": 0.5}],
              "targets": [{"output": "pitch_deg", "equals": 0.0}]}
    response = {**car, "simulation": {"duration": 1.0, "time_step": 0.01}}
    columns_body = {**car, "longitudinal": {**car["longitudinal"], "force_ratio": [1.0, 1.5]}}
    for path, body in [("/v1/ride", ride), ("/v1/braking", braking), ("/v1/design", design),
                       ("/v1/response", response), ("/v1/sweeps", _sweep(3, 3)),
                       ("/v1/steady-state/batch", {"items": [car, car]}),
                       ("/v1/steady-state/columns", columns_body)]:
        answer = await client.post(path, json=body)
        assert answer.status_code == 200, (path, answer.text)
        assert calls[-1] == path


async def test_options_on_a_probe_allows_get_and_head(client):
    response = await client.options("/healthz")
    assert response.status_code == 405
    assert response.headers["allow"] == "GET, HEAD"
    assert (await client.options("/v1/sweeps")).headers["allow"] == "POST"


@pytest.mark.parametrize("number", ["3020917", "9" * 5000, "-17"])
async def test_an_integer_that_is_no_figure_is_a_404(client, number):
    body = problem(await client.get(f"/v1/paper/figures/{number}"), 404)
    assert "Figures 3 to 16" in body["detail"] and len(body["detail"]) < 100


async def test_the_bearer_scheme_is_case_insensitive(make_app, client_for):
    app = make_app(api_key="s3cret")
    async with client_for(app) as client:
        for scheme in ("Bearer", "bearer", "BEARER"):
            ok = await client.get("/v1/presets", headers={"Authorization": f"{scheme} s3cret"})
            assert ok.status_code == 200, scheme
        problem(await client.get("/v1/presets", headers={"Authorization": "bearer nope"}), 401)
        problem(await client.get("/v1/presets", headers={"Authorization": "Basic s3cret"}), 401)
        problem(await client.get("/v1/presets/nothing"), 401)
        metrics = (await client.get("/metrics")).text
    assert 'route="/v1/presets",status="401"' in metrics
    assert 'route="/v1/presets/{preset_id}",status="401"' in metrics
    assert 'route="unmatched"' not in metrics


async def test_a_sample_count_over_the_cap_is_printed_as_an_integer(client):
    body = {**preset_request("paper-conventional"),
            "simulation": {"duration": 1000.0, "time_step": 0.01}}
    detail = problem(await client.post("/v1/response", json=body), 422)["detail"]
    # 1000 / 0.01 + 1 samples
    assert "100001 samples are over the cap of 100000" in detail, detail
    assert "e+" not in detail


def test_the_operations_page_states_the_measured_costs():
    # the sizing section of docs/operations.md and the estimators give the same constants
    text = (pathlib.Path(__file__).resolve().parents[2] / "docs" / "operations.md").read_text()
    section = text.split("### Sizing the budget", 1)[1].split("\n## ", 1)[0]
    for name in ("PER_BREAKPOINT", "PER_CHUNK_POINT", "PER_ITEM", "PER_SAMPLE_SERIES",
                 "PER_RIDE_POINT_SERIES"):
        assert f"{getattr(admission, name):,} B".replace(",", " ") in section, name
    for fmt, size in admission.PER_COLUMN.items():
        assert f"{fmt}: {size} B" in section, fmt
