"""The committed openapi/openapi.json is what the app serves, and documents every number."""

from __future__ import annotations

import json
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent


def test_committed_document_is_current():
    run = subprocess.run([sys.executable, "scripts/update_openapi.py", "--check"], cwd=ROOT,
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr


async def test_served_document_equals_committed(client):
    committed = json.loads((ROOT / "openapi" / "openapi.json").read_text())
    response = await client.get("/openapi.json")
    assert response.status_code == 200
    assert response.json() == committed


def test_operation_ids_are_stable_and_unique():
    doc = json.loads((ROOT / "openapi" / "openapi.json").read_text())
    ids = [op["operationId"] for path in doc["paths"].values() for op in path.values()]
    assert len(ids) == len(set(ids))
    assert "steady_state_single" in ids and "steady_state_batch" in ids


def test_every_number_has_a_unit_in_its_description():
    doc = json.loads((ROOT / "openapi" / "openapi.json").read_text())
    missing = []
    for name, schema in doc["components"]["schemas"].items():
        for field, spec in schema.get("properties", {}).items():
            types = {spec.get("type")} | {s.get("type") for s in spec.get("anyOf", [])}
            if types & {"number", "integer"} and name not in {"Problem"}:
                description = spec.get("description", "")
                if not description.rstrip().endswith("]"):
                    missing.append(f"{name}.{field}")
    assert not missing, missing


def test_request_bodies_and_errors_are_documented():
    doc = json.loads((ROOT / "openapi" / "openapi.json").read_text())
    post = doc["paths"]["/v1/steady-state"]["post"]
    body = post["requestBody"]["content"]["application/json"]
    assert body["schema"] == {"$ref": "#/components/schemas/SteadyStateRequest"}
    assert set(body["examples"]) == {"paper-conventional", "paper-coupled"}
    for status in ("400", "413", "415", "422"):
        assert "application/problem+json" in post["responses"][status]["content"]



def test_every_reference_resolves():
    doc = json.loads((ROOT / "openapi" / "openapi.json").read_text())
    text = json.dumps(doc)
    names = set(re.findall(r'"#/components/schemas/([^"]+)"', text))
    assert names <= set(doc["components"]["schemas"]), names - set(doc["components"]["schemas"])


def test_sweep_outputs_are_the_registry_enum():
    from service.model.quantities import OUTPUTS

    doc = json.loads((ROOT / "openapi" / "openapi.json").read_text())
    outputs = doc["components"]["schemas"]["SweepRequest"]["properties"]["outputs"]
    items = next(s for s in outputs["anyOf"] if s.get("type") == "array")["items"]
    assert items["enum"] == list(OUTPUTS)
