"""The code passes the linters of ``make lint``, run as its lines run them: ruff with the
project's rules, mypy in strict mode over the service and the request models."""

import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = pathlib.Path(sys.executable).parent


def test_ruff_finds_nothing():
    run = subprocess.run([str(BIN / "ruff"), "check", "service", "schemas", "tests", "bench",
                          "scripts"], cwd=ROOT, capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr


@pytest.mark.slow
def test_mypy_strict_finds_nothing():
    run = subprocess.run([str(BIN / "mypy"), "--strict", "service", "schemas"], cwd=ROOT,
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
