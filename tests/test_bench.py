"""The benchmark script runs (tiny mode: a few seconds, no targets checked)."""

from __future__ import annotations

import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent


def test_bench_runs_in_tiny_mode():
    run = subprocess.run([sys.executable, "bench/run.py", "--tiny"], cwd=ROOT,
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stdout + run.stderr
    for line in ("single request: service/FastAPI floor req/s", "under load, 64 connections",
                 "objects: service/FastAPI floor time", "columns: service/FastAPI floor time",
                 "sweep, JSON: service/numpy+orjson time", "sweep, npz: million points",
                 "start-up: import service.main / bare FastAPI", "memory of the service"):
        assert line in run.stdout, run.stdout
