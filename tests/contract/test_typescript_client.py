"""Three TypeScript clients generated from openapi/openapi.json work against a live server.

The generators, each with its default options (package-lock.json's versions, the
``node_tools`` fixture):

- openapi-typescript types + openapi-fetch calls (tests/typescript/client.mts);
- @hey-api/openapi-ts with its fetch client (hey.mts);
- orval with its fetch client, one file (orval.mts).

Each program calls every operation of the document (bytes included: CSV as text, NPZ,
SVG and PNG as Blobs) and checks the answers (tests/typescript/checks.mts). The
generators must print no warning; ``tsc`` with strict, noUncheckedIndexedAccess and
exactOptionalPropertyTypes must find no error in the programs, the generated types or
the generated SDKs; the programs hold no cast; then each runs without a failed check.
hey-api's bundled fetch runtime (``hey/client``, ``hey/core``, copied as it ships) does
not satisfy exactOptionalPropertyTypes itself: its errors of that flag, and only those,
are let through and counted.
"""

from __future__ import annotations

import json
import pathlib
import re
import shutil
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[2]
SOURCES = ROOT / "tests" / "typescript"
PROGRAMS = ("client", "hey", "orval")
#: hey-api's own runtime, copied into its output: not code of the document's
_HEY_RUNTIME = ("hey/client/", "hey/core/")
#: exactOptionalPropertyTypes' errors: "... is not assignable ... with
#: 'exactOptionalPropertyTypes: true'"
_EXACT_OPTIONAL = {"TS2375", "TS2379"}


def _run(command, cwd, env, timeout=300, check=True):
    run = subprocess.run([str(part) for part in command], cwd=cwd, env=env,
                         capture_output=True, text=True, timeout=timeout)
    if check:
        assert run.returncode == 0, run.stdout + run.stderr
    return run


def _no_warning(run, generator):
    # the generator's words, without the paths it echoes (a checkout's may hold "warn")
    text = (run.stdout + run.stderr).replace(str(ROOT), "")
    assert not re.search(r"warn", text, re.I), f"{generator} warned:\n{text}"


def _code_lines(source: str):
    for line in source.splitlines():
        code = line.split("//", 1)[0]
        if code.strip() and not code.lstrip().startswith(("import", "*", "/*")):
            yield code


def test_the_programs_hold_no_cast():
    for name in (*PROGRAMS, "checks"):
        source = (SOURCES / f"{name}.mts").read_text()
        for code in _code_lines(source):
            # `x as T`, `<T>x`, non-null `x!`: the types must come from the generators
            assert not re.search(r"\bas\s+[\w{(\[]", code), (name, code)
            assert not re.search(r"[\w)\]]!(?=[.\[(),;]|$)", code), (name, code)
            assert "@ts-" not in code and "any" not in re.findall(r"\w+", code), (name, code)


def test_three_typescript_clients_call_every_operation(node_tools, node_env, live_server,
                                                       tmp_path):
    for name in (*PROGRAMS, "checks"):
        shutil.copy(SOURCES / f"{name}.mts", tmp_path / f"{name}.mts")
    shutil.copy(SOURCES / "tsconfig.json", tmp_path / "tsconfig.json")
    # generated .ts files are ES modules here; the programs find the npm packages
    (tmp_path / "package.json").write_text('{"type": "module"}\n')
    (tmp_path / "node_modules").symlink_to(ROOT / "node_modules", target_is_directory=True)
    document = ROOT / "openapi" / "openapi.json"

    run = _run([node_tools / "openapi-typescript", document, "--output",
                tmp_path / "schema.d.mts"], tmp_path, node_env)
    _no_warning(run, "openapi-typescript")
    (tmp_path / "openapi-ts.config.mjs").write_text(
        f"export default {{ input: {json.dumps(str(document))}, output: {{ path: './hey', "
        "importFileExtension: '.js' }, plugins: ['@hey-api/client-fetch'] };\n")
    run = _run([node_tools / "openapi-ts", "-f", "openapi-ts.config.mjs"], tmp_path, node_env)
    _no_warning(run, "@hey-api/openapi-ts")
    (tmp_path / "orval.config.mjs").write_text(
        f"export default {{ attitude: {{ input: {{ target: {json.dumps(str(document))} }}, "
        "output: { target: './orval/client.ts', client: 'fetch', mode: 'single', "
        f"baseUrl: {json.dumps(live_server)} }} }} }};\n")
    run = _run([node_tools / "orval", "--config", "orval.config.mjs"], tmp_path, node_env)
    _no_warning(run, "orval")

    # tsc emits whatever it finds; every error must be one let through (see above)
    run = _run([node_tools / "tsc", "-p", tmp_path], tmp_path, node_env, check=False)
    errors = re.findall(r"^(\S+)\(\d+,\d+\): error (TS\d+)", run.stdout, re.M)
    assert errors or run.returncode == 0, run.stdout + run.stderr
    ours = [error for error in errors
            if not (error[0].startswith(_HEY_RUNTIME) and error[1] in _EXACT_OPTIONAL)]
    assert not ours, run.stdout
    print(f"tsc: {len(errors)} errors, all exactOptionalPropertyTypes in hey-api's runtime")

    doc = json.loads(document.read_text())
    operations = sorted(op["operationId"] for item in doc["paths"].values()
                        for op in item.values())
    for name, label in zip(PROGRAMS, ("openapi-fetch", "hey-api", "orval"), strict=True):
        out = _run(["node", tmp_path / "build" / f"{name}.mjs", live_server], tmp_path,
                   node_env, timeout=180).stdout.strip()
        assert out == f"ok {label}: {len(operations)} operations: {','.join(operations)}", out
