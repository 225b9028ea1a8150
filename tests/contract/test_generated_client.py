"""A Python client generated from openapi/openapi.json calls every operation of a live server.

openapi-python-client reads only JSON, text/plain and application/octet-stream bodies:
it is told to read CSV and HTML as text and NPZ, SVG and PNG as files (its documented
``content_type_overrides``). It must print no warning; tests/python_client/calls.py
must type-check under ``mypy --strict`` (no cast, no ignore: errors are let through
only in the generator's fixed ``client.py``, whose context-manager methods do not meet
mypy's strict mode, and are counted), then call every operation without a failed check.
"""

from __future__ import annotations

import json
import os
import pathlib
import re
import shutil
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = pathlib.Path(sys.executable).parent
PROGRAM = ROOT / "tests" / "python_client" / "calls.py"
OVERRIDES = {"image/png": "application/octet-stream", "image/svg+xml": "application/octet-stream",
             "application/x-npz": "application/octet-stream",
             "application/vnd.apache.parquet": "application/octet-stream",
             "text/csv": "text/plain", "text/event-stream": "text/plain",
             "text/html": "text/plain"}


@pytest.fixture(scope="module")
def generated(tmp_path_factory) -> pathlib.Path:
    out = tmp_path_factory.mktemp("client")
    config = out / "config.yaml"
    config.write_text("content_type_overrides:\n" + "".join(
        f"  {media}: {read_as}\n" for media, read_as in OVERRIDES.items()))
    run = subprocess.run(
        [str(BIN / "openapi-python-client"), "generate", "--path",
         str(ROOT / "openapi" / "openapi.json"), "--output-path", str(out / "attitude_client"),
         "--meta", "none", "--config", str(config)],
        capture_output=True, text=True, env={**os.environ, "PATH": f"{BIN}:{os.environ['PATH']}"},
        timeout=300)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "Warning" not in run.stdout + run.stderr, run.stdout + run.stderr
    shutil.copy(PROGRAM, out / "calls.py")
    return out


def test_the_program_holds_no_cast():
    source = PROGRAM.read_text()
    assert "cast(" not in source and "type: ignore" not in source and "Any" not in source


def test_the_program_type_checks(generated):
    run = subprocess.run([str(BIN / "mypy"), "--strict", "--no-incremental", "calls.py"],
                         cwd=generated, capture_output=True, text=True, timeout=300,
                         env={**os.environ, "MYPYPATH": str(generated)})
    errors = re.findall(r"^(\S+?):\d+: error:", run.stdout, re.M)
    assert errors or run.returncode == 0, run.stdout + run.stderr
    assert set(errors) <= {"attitude_client/client.py"}, run.stdout


def test_the_generated_client_calls_every_operation(generated, live_server):
    run = subprocess.run([sys.executable, "calls.py", live_server], cwd=generated,
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stdout + run.stderr
    doc = json.loads((ROOT / "openapi" / "openapi.json").read_text())
    operations = sorted(op["operationId"] for item in doc["paths"].values()
                        for op in item.values())
    assert run.stdout.strip() == (f"ok openapi-python-client: {len(operations)} operations: "
                                  f"{','.join(operations)}")
