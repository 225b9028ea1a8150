"""A Python client generated from openapi/openapi.json works against a live server."""

from __future__ import annotations

import importlib
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
BIN = pathlib.Path(sys.executable).parent


@pytest.fixture(scope="module")
def generated(tmp_path_factory):
    out = tmp_path_factory.mktemp("client")
    # The generator reads only JSON, text/plain and application/octet-stream bodies:
    # it is told to read the images as the latter two.
    config = out / "config.yaml"
    config.write_text("content_type_overrides:\n  image/png: application/octet-stream\n"
                      "  image/svg+xml: text/plain\n")
    run = subprocess.run(
        [str(BIN / "openapi-python-client"), "generate", "--path",
         str(ROOT / "openapi" / "openapi.json"), "--output-path", str(out / "attitude_client"),
         "--meta", "none", "--config", str(config)],
        capture_output=True, text=True, env={**os.environ, "PATH": f"{BIN}:{os.environ['PATH']}"},
        timeout=300)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "Warning" not in run.stdout + run.stderr, run.stdout + run.stderr
    sys.path.insert(0, str(out))
    try:
        yield importlib.import_module("attitude_client")
    finally:
        sys.path.remove(str(out))


def test_generated_client_against_a_live_server(generated, live_server):
    from attitude_client.api.presets import get_preset, list_presets
    from attitude_client.api.steady_state import steady_state_batch, steady_state_single
    from attitude_client.models import (
        BatchRequest,
        Problem,
        SteadyStateRequest,
        SteadyStateResponse,
    )

    client = generated.Client(base_url=live_server, raise_on_unexpected_status=True)
    presets = list_presets.sync(client=client)
    assert [p.id for p in presets] == ["paper-conventional", "paper-coupled"]
    preset = get_preset.sync(client=client, preset_id="paper-conventional")
    result = steady_state_single.sync(client=client, body=preset.request)
    assert isinstance(result, SteadyStateResponse)
    assert abs(result.pitch - -0.068597) < 5e-7
    assert abs(result.effectiveness.front_percent - 76.47) < 5e-3

    body = BatchRequest(items=[p.request for p in presets])
    batch = steady_state_batch.sync(client=client, body=body)
    assert len(batch.results) == 2 and batch.results[1].bounce > 0

    bad = preset.request.to_dict()
    bad["vehicle"]["a"] = -1.0
    response = steady_state_single.sync_detailed(client=client,
                                                 body=SteadyStateRequest.from_dict(bad))
    assert response.status_code == 422
    problem = response.parsed
    assert isinstance(problem, Problem)
    assert problem.status == 422 and problem.errors[0].loc == ["body", "vehicle", "a"]


def test_generated_client_covers_every_json_operation(generated, live_server):
    # the operations tests/typescript/client.mts calls too, with the same checks
    from attitude_client.api.dynamics import time_response, vibration_modes
    from attitude_client.api.operations import healthz, readyz
    from attitude_client.api.paper import paper_study
    from attitude_client.api.presets import get_preset
    from attitude_client.api.steady_state import steady_state_columns, steady_state_single
    from attitude_client.api.sweeps import sweep
    from attitude_client.models import (
        ColumnsSteadyStateRequest,
        ModesRequest,
        SweepRequest,
        TimeResponseRequest,
    )

    client = generated.Client(base_url=live_server, raise_on_unexpected_status=True)
    assert healthz.sync(client=client).status == "ok"
    assert readyz.sync(client=client).status == "ready"
    request = get_preset.sync(client=client, preset_id="paper-conventional").request
    single = steady_state_single.sync(client=client, body=request)
    body = request.to_dict()

    columns_body = {**body, "longitudinal": {**body["longitudinal"], "force_ratio": [1.5, 1.0]}}
    columns = steady_state_columns.sync(
        client=client, body=ColumnsSteadyStateRequest.from_dict(columns_body))
    assert columns.size == 2
    assert abs(columns.columns["pitch"][0] - single.pitch) < 1e-12

    grid = sweep.sync(client=client, body=SweepRequest.from_dict({
        "base": body, "outputs": ["pitch"],
        "axes": [{"parameter": "longitudinal.force_ratio", "values": [1.0, 1.2, 1.4, 1.5, 1.7]},
                 {"parameter": "suspension.rear.derivative", "start": -0.5, "stop": 0.5,
                  "num": 3}]}))
    assert grid.size == 15 and len(grid.columns["pitch"]) == 15  # 5 x 3 grid points

    modal = vibration_modes.sync(client=client, body=ModesRequest.from_dict(
        {"vehicle": body["vehicle"], "suspension": body["suspension"]}))
    assert sorted(str(mode.name) for mode in modal.modes) == ["bounce", "pitch"]

    run = time_response.sync(client=client, body=TimeResponseRequest.from_dict(
        {**body, "simulation": {"duration": 1.0, "time_step": 0.01, "rise_time": 0.2}}))
    assert run.time[0] == 0 and len(run.time) == len(run.pitch)
    assert abs(run.time[-1] - 1.0) < 1e-9
    assert abs(run.steady_state.pitch - single.pitch) < 1e-9

    study = paper_study.sync(client=client)
    assert len(study.cases) == 90
    assert {str(case.system) for case in study.cases} == {"conventional", "coupled"}
