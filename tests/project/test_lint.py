"""The code stays free of unused names, syntax errors and unsorted imports (ruff)."""

import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_ruff_finds_nothing():
    ruff = pathlib.Path(sys.executable).parent / "ruff"
    run = subprocess.run([str(ruff), "check", "--select", "F,E9,I", "service", "schemas",
                          "tests", "bench", "scripts"], cwd=ROOT, capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
