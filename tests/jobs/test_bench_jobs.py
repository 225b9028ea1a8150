"""bench/jobs.py keeps working: its tiny run (no figures checked)."""

from __future__ import annotations

import pathlib
import subprocess
import sys

import pytest

pytestmark = pytest.mark.slow

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_the_jobs_benchmark_runs():
    run = subprocess.run([sys.executable, str(ROOT / "bench" / "jobs.py"), "--tiny"],
                         capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "job / synchronous" in run.stdout and "2 workers / 1" in run.stdout
