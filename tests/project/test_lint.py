"""The code passes ruff with the project's rules, as ``make lint`` runs it (``make lint``,
which ``.ci/run`` runs before the tests, also holds mypy --strict and the import
contracts)."""

import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = pathlib.Path(sys.executable).parent


def test_ruff_finds_nothing():
    run = subprocess.run([str(BIN / "ruff"), "check", "service", "schemas", "tests", "bench",
                          "scripts"], cwd=ROOT, capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
