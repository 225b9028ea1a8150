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
