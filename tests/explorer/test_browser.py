"""/docs and /redoc render in a real browser with no network: headless Chromium."""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile

import pytest

BROWSER = shutil.which("chromium") or shutil.which("chromium-browser")
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--no-first-run", "--disable-sync",
         "--virtual-time-budget=20000"]

if BROWSER is None and os.environ.get("CI") != "true":
    pytest.skip("Chromium is not installed here (.ci/run installs it)", allow_module_level=True)


def rendered(url: str) -> str:
    assert BROWSER, "Chromium is missing: CI must install Debian's chromium"
    with tempfile.TemporaryDirectory() as profile:
        run = subprocess.run([BROWSER, *FLAGS, f"--user-data-dir={profile}", "--dump-dom", url],
                             capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr[-2000:]
    return run.stdout


def test_swagger_ui_lists_the_operations(live_server):
    dom = rendered(live_server + "/docs")
    for path in ("/v1/steady-state", "/v1/steady-state/batch", "/v1/sweeps", "/v1/presets",
                 "/v1/modes"):
        assert f'data-path="{path}"' in dom, path
    assert "opblock-tag" in dom


def test_redoc_renders_the_operations(live_server):
    dom = rendered(live_server + "/redoc")
    assert "Steady-state bounce and pitch under a longitudinal force" in dom
    assert "redoc-wrap" in dom or "api-content" in dom
