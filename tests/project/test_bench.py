"""The benchmark script runs (tiny mode: a few seconds, no targets checked)."""

from __future__ import annotations

import os
import pathlib
import shutil
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


CAN_GET_WRK = shutil.which("wrk") or (os.geteuid() == 0 and shutil.which("apt-get"))


@pytest.mark.skipif(not CAN_GET_WRK and os.environ.get("CI") != "true",
                    reason="wrk is not installed and cannot be (.ci/run installs it)")
def test_bench_runs_in_tiny_mode():
    run = subprocess.run([sys.executable, "bench/run.py", "--tiny"], cwd=ROOT,
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stdout + run.stderr
    for line in ("single request: service/FastAPI floor req/s", "under load, 64 connections",
                 "objects: service/FastAPI floor time", "columns: service/FastAPI floor time",
                 "sweep, JSON: service/numpy+orjson time",
                 "design, linear two-field: design/steady-state req/s",
                 "design, nonlinear two-field", "sweep, npz: million points",
                 "start-up: import service.main / bare FastAPI", "memory of the service",
                 "ride, default grids: /v1/ride / steady-state req/s",
                 "response, 10 s 4-DOF at 1 ms: bump stop / none time",
                 "nonlinear (tyres, stops) / linear single request req/s",
                 "nonlinear/linear time"):
        assert line in run.stdout, run.stdout
