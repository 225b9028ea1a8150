"""Record every documented answer of the service, or compare them with a recording.

A refactor that must leave every answer unchanged records before it and compares
after it, byte for byte::

    python scripts/golden.py record /tmp/golden
    python scripts/golden.py compare /tmp/golden

The requests are the OpenAPI document's examples for every operation (the presets'
bodies), each preset's ``bodies`` (one per endpoint), and the GET routes without path
parameters, each asked for JSON and, where the route offers them, CSV and NPZ. Job
routes are left out: their answers carry identifiers and times.
"""

from __future__ import annotations

import asyncio
import hashlib
import json
import pathlib
import sys

import httpx

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from service.main import create_app  # noqa: E402
from service.settings import Settings  # noqa: E402

#: Media types asked of every request; a route that does not offer one answers its
#: default or 406, and that answer is recorded too.
ACCEPTS = ("application/json", "text/csv")
SKIPPED = ("/v1/jobs", "/metrics")


def _requests(document: dict) -> list[tuple[str, str, object]]:
    """(method, path, body) of every example, in a stable order."""
    calls: list[tuple[str, str, object]] = []
    for path, item in sorted(document["paths"].items()):
        if path.startswith(SKIPPED):
            continue
        for method, operation in sorted(item.items()):
            if not isinstance(operation, dict):
                continue
            if method == "get" and "{" not in path:
                calls.append(("GET", path, None))
            content = operation.get("requestBody", {}).get("content", {})
            examples = content.get("application/json", {}).get("examples", {})
            for name in sorted(examples):
                calls.append((method.upper(), path, examples[name]["value"]))
    calls += [("GET", f"/v1/paper/figures/{number}", None) for number in (1, 5)]
    return calls


def _refused(calls: list[tuple[str, str, object]]) -> list[tuple[str, str, object]]:
    """Bad variants of the first body of each path: problems are answers too."""
    bad: list[tuple[str, str, object]] = []
    seen: set[str] = set()
    for method, path, body in calls:
        if method != "POST" or path in seen or not isinstance(body, dict):
            continue
        seen.add(path)
        bad.append((method, path, {**body, "unknown_field": 1}))
        if isinstance(body.get("vehicle"), dict):
            bad.append((method, path, {**body, "vehicle": {**body["vehicle"], "a": -1.0}}))
    return bad


async def _answers() -> dict[str, dict]:
    app = create_app(Settings())
    transport = httpx.ASGITransport(app=app)
    answers: dict[str, dict] = {}
    async with httpx.AsyncClient(transport=transport, base_url="http://testserver",
                                 timeout=600) as client:
        document = (await client.get("/openapi.json")).json()
        calls = _requests(document)
        presets = (await client.get("/v1/presets")).json()
        for preset in presets:
            calls.append(("GET", f"/v1/presets/{preset['id']}", None))
            for endpoint, body in sorted(preset.get("bodies", {}).items()):
                calls.append(("POST", f"/v1/{endpoint}", body))
        calls += _refused(calls)
        for method, path, body in calls:
            for accept in ACCEPTS:
                response = await client.request(method, path, json=body,
                                                headers={"accept": accept})
                key = hashlib.sha256(json.dumps([method, path, body, accept],
                                                sort_keys=True).encode()).hexdigest()[:16]
                answers[key] = {"call": f"{method} {path} ({accept})",
                                "status": response.status_code,
                                "type": response.headers.get("content-type", ""),
                                "body": response.content.decode("latin-1")}
    return answers


def main(argv: list[str]) -> int:
    if len(argv) != 3 or argv[1] not in ("record", "compare"):
        print(__doc__)
        return 2
    folder = pathlib.Path(argv[2])
    answers = asyncio.run(_answers())
    if argv[1] == "record":
        folder.mkdir(parents=True, exist_ok=True)
        for key, answer in answers.items():
            (folder / f"{key}.json").write_text(json.dumps(answer))
        print(f"recorded {len(answers)} answers in {folder}")
        return 0
    recorded = {path.stem: json.loads(path.read_text()) for path in folder.glob("*.json")}
    differ = sorted(recorded[key]["call"] for key in recorded
                    if key not in answers or answers[key] != recorded[key])
    new = sorted(answers[key]["call"] for key in answers if key not in recorded)
    for call in differ:
        print("differs:", call)
    for call in new:
        print("new:", call)
    print(f"{len(recorded) - len(differ)} of {len(recorded)} answers the same")
    return 1 if differ else 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv))
