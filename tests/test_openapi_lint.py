"""The committed OpenAPI document passes Redocly CLI (`recommended`) and Spectral
(`spectral:oas`) with no error and no warning.

The linters are the npm packages pinned in package-lock.json, installed with `npm ci`
(from npm's cache when warm). Outside CI the test is skipped when node or npm is
missing; in CI (``CI=true``; .ci/run installs them) that is a failure.
"""

from __future__ import annotations

import json
import os
import pathlib
import shutil
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
DOCUMENT = "openapi/openapi.json"
BIN = ROOT / "node_modules" / ".bin"
#: No telemetry and no update check: tests make no network calls.
ENV = {**os.environ, "REDOCLY_TELEMETRY": "off", "REDOCLY_SUPPRESS_UPDATE_NOTICE": "true",
       "NO_UPDATE_NOTIFIER": "1"}


@pytest.fixture(scope="session")
def node_tools() -> pathlib.Path:
    """``node_modules/.bin``, installed by ``npm ci`` when absent."""
    if shutil.which("node") is None or shutil.which("npm") is None:
        if os.environ.get("CI") == "true":
            pytest.fail("node and npm are needed in CI (.ci/run installs them)")
        pytest.skip("node or npm missing")
    if not (BIN / "redocly").exists() or not (BIN / "spectral").exists():
        run = subprocess.run(["npm", "ci", "--no-audit", "--no-fund"], cwd=ROOT, env=ENV,
                             capture_output=True, text=True, timeout=600)
        assert run.returncode == 0, run.stdout + run.stderr
    return BIN


def test_redocly_recommended_finds_nothing(node_tools):
    run = subprocess.run([str(node_tools / "redocly"), "lint", "--extends", "recommended",
                          "--format", "json", DOCUMENT], cwd=ROOT, env=ENV,
                         capture_output=True, text=True, timeout=300)
    report = json.loads(run.stdout)
    problems = [(p["ruleId"], p["message"]) for p in report["problems"]]
    assert report["totals"]["errors"] == report["totals"]["warnings"] == 0, problems
    assert run.returncode == 0, run.stderr


def test_spectral_oas_finds_nothing(node_tools, tmp_path):
    out = tmp_path / "spectral.json"
    run = subprocess.run([str(node_tools / "spectral"), "lint", "-r", ".spectral.yaml",
                          "--fail-severity", "hint", "--format", "json", "--output", str(out),
                          DOCUMENT], cwd=ROOT, env=ENV, capture_output=True, text=True,
                         timeout=300)
    results = json.loads(out.read_text())
    assert results == [], [(r["code"], r["message"]) for r in results]
    assert run.returncode == 0, run.stdout + run.stderr
