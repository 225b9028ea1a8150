"""The committed OpenAPI document passes Redocly CLI (`recommended`) and Spectral
(`spectral:oas`) with no error and no warning.

The linters are the npm packages pinned in package-lock.json (the ``node_tools``
fixture of conftest.py).
"""

from __future__ import annotations

import json
import pathlib
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[2]
DOCUMENT = "openapi/openapi.json"


def test_redocly_recommended_finds_nothing(node_tools, node_env):
    run = subprocess.run([str(node_tools / "redocly"), "lint", "--extends", "recommended",
                          "--format", "json", DOCUMENT], cwd=ROOT, env=node_env,
                         capture_output=True, text=True, timeout=300)
    report = json.loads(run.stdout)
    problems = [(p["ruleId"], p["message"]) for p in report["problems"]]
    assert report["totals"]["errors"] == report["totals"]["warnings"] == 0, problems
    assert run.returncode == 0, run.stderr


def test_spectral_oas_finds_nothing(node_tools, node_env, tmp_path):
    out = tmp_path / "spectral.json"
    run = subprocess.run([str(node_tools / "spectral"), "lint", "-r", ".spectral.yaml",
                          "--fail-severity", "hint", "--format", "json", "--output", str(out),
                          DOCUMENT], cwd=ROOT, env=node_env, capture_output=True, text=True,
                         timeout=300)
    results = json.loads(out.read_text())
    assert results == [], [(r["code"], r["message"]) for r in results]
    assert run.returncode == 0, run.stdout + run.stderr
