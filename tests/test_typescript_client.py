"""A TypeScript client works against a live server, typed from openapi/openapi.json.

Types come from openapi-typescript with its default options; tests/typescript/client.mts
calls every JSON operation through openapi-fetch and reads a 422 problem. It must
type-check under ``tsc --strict`` (see its tsconfig.json), then run without a failed
check. The npm packages are package-lock.json's (the ``node_tools`` fixture).
"""

from __future__ import annotations

import pathlib
import shutil
import subprocess

ROOT = pathlib.Path(__file__).resolve().parent.parent
SOURCES = ROOT / "tests" / "typescript"


def _run(command, cwd, env, timeout=300):
    run = subprocess.run([str(part) for part in command], cwd=cwd, env=env,
                         capture_output=True, text=True, timeout=timeout)
    assert run.returncode == 0, run.stdout + run.stderr
    return run.stdout


def test_typescript_client_type_checks_and_runs(node_tools, node_env, live_server, tmp_path):
    for name in ("client.mts", "tsconfig.json"):
        shutil.copy(SOURCES / name, tmp_path / name)
    # so that the program finds openapi-fetch and @types/node from the temporary folder
    (tmp_path / "node_modules").symlink_to(ROOT / "node_modules", target_is_directory=True)
    _run([node_tools / "openapi-typescript", ROOT / "openapi" / "openapi.json",
          "--output", tmp_path / "schema.d.mts"], tmp_path, node_env)
    _run([node_tools / "tsc", "-p", tmp_path], tmp_path, node_env)
    out = _run(["node", tmp_path / "build" / "client.mjs", live_server], tmp_path, node_env,
               timeout=120)
    assert out.strip() == "ok: 11 JSON operations and a 422 problem"
