"""The documentation's generated parts are current."""

from __future__ import annotations

import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent


def test_errata_table_is_current():
    run = subprocess.run([sys.executable, "scripts/errata_effects.py", "--check"], cwd=ROOT,
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
