"""Property-based fuzzing of every operation with schemathesis: in-process and live.

Checks: no 5xx, responses conform to the documented schema, content types match.
The limits are set small (they are settings), so that generated grids, time runs,
samples, sensitivity evaluations, designs and jobs stay quick (a generated sensitivity
of modes outputs may evaluate 10^6 points at the default limit, one modal solve each).
The schemas are loaded by fixtures, when the tests run: collecting this module builds
nothing (each operation is a subtest of its test).

The in-process test also runs schemathesis's coverage cases (its explicit phase: for
every operation some 1 300 to 2 000 deterministic cases from the schema's bounds, types,
required fields and enums, most of them invalid on purpose), once per request body
schema: the other answer forms of a request (CSV, npz, Parquet, a plot of the same body)
and the live test run generated cases only. Their coverage cases would be the same
requests again (the committed document is the served one, tests/contract/test_openapi.py), about
20 minutes of a run for nothing the first form's run does not check. A sweep's plot
takes the sweep's body and three fields of what to draw (``x``, ``y``, ``series``): its
coverage cases were the sweep's again, each drawn (1 700 drawings, 2 minutes); those
three fields' refusals are tests/studies/test_sweeps.py's.
"""

from __future__ import annotations

import json
import os
import pathlib

import pytest
import schemathesis
from hypothesis import HealthCheck, Phase, settings
from schemathesis.checks import not_a_server_error
from schemathesis.specs.openapi.checks import (
    content_type_conformance,
    response_schema_conformance,
)

from tests.conftest import running_service

ROOT = pathlib.Path(__file__).resolve().parents[2]
LIMITS = {"sweep_max_points": 2000, "response_max_samples": 2000, "batch_max_items": 50,
          "samples_max_points": 2000, "sensitivity_max_evaluations": 2000,
          "design_max_evaluations": 500, "design_max_seconds": 1.0, "job_max_points": 2000}
CHECKS = (not_a_server_error, response_schema_conformance, content_type_conformance)
#: No shrink phase: a failure is reported as found (with its curl line), not first
#: reduced to a smallest example, which can take minutes per failing operation.
FUZZ = settings(max_examples=int(os.environ.get("FUZZ_EXAMPLES", "25")), deadline=None,
                suppress_health_check=list(HealthCheck), derandomize=True,
                phases=(Phase.explicit, Phase.generate))


@pytest.fixture(scope="module")
def in_process_schema():
    """The app's own document, served in-process by an app with the small limits."""
    from service.main import create_app
    from service.settings import Settings

    return schemathesis.openapi.from_asgi("/openapi.json", create_app(Settings(**LIMITS)))


@pytest.fixture(scope="module")
def committed_schema():
    """The committed openapi/openapi.json, the contract clients are generated from."""
    return schemathesis.openapi.from_dict(
        json.loads((ROOT / "openapi" / "openapi.json").read_text()))


@pytest.fixture(scope="module")
def small_live_server():
    with running_service(**LIMITS) as url:
        yield url


@pytest.fixture(autouse=True)
def _node_id_for_schemathesis(request):
    """schemathesis's fixture-loaded schemas (4.32) name each operation's subtest through
    ``Node._nodeid``, an attribute pytest 9 no longer has: give it one."""
    if not hasattr(request.node, "_nodeid"):
        request.node._nodeid = request.node.nodeid


def _answer_forms() -> list[str]:
    """The paths that answer another path's request in another form (``/csv``, ``/npz``,
    ``/parquet``, ``/plot``): the same request body schema as a shorter path's, or, below
    that path (``/v1/sweeps/plot`` below ``/v1/sweeps``), its schema with properties added
    (what to draw), each of the shorter schema's properties the same."""
    document = json.loads((ROOT / "openapi" / "openapi.json").read_text())
    schemas = document["components"]["schemas"]

    def extends(longer: str, shorter: str) -> bool:
        wide, narrow = schemas[longer.rsplit("/", 1)[1]], schemas[shorter.rsplit("/", 1)[1]]
        properties = wide.get("properties", {})
        return all(properties.get(name) == value
                   for name, value in narrow.get("properties", {}).items())

    first: dict[str, str] = {}
    forms = []
    for path in sorted(document["paths"], key=len):
        body = document["paths"][path].get("post", {}).get("requestBody", {})
        ref = body.get("content", {}).get("application/json", {}).get("schema", {}).get("$ref")
        if ref is None:
            continue
        if ref in first or any(path.startswith(other + "/") and extends(ref, other_ref)
                               for other_ref, other in first.items()):
            forms.append(path)
        first.setdefault(ref, path)
    return forms


#: Their coverage cases are the first form's (the same bodies, the same validation, the
#: same 422s): they run generated cases only.
ANSWER_FORMS = "^(" + "|".join(_answer_forms()) + ")$"

in_process = schemathesis.pytest.from_fixture("in_process_schema")
committed = schemathesis.pytest.from_fixture("committed_schema")


@in_process.exclude(path_regex=ANSWER_FORMS).parametrize()
@FUZZ
def test_every_operation_in_process(case):
    case.call_and_validate(checks=CHECKS)


@in_process.include(path_regex=ANSWER_FORMS).parametrize()
@settings(FUZZ, phases=(Phase.generate,))
def test_every_answer_form_in_process(case):
    case.call_and_validate(checks=CHECKS)


@committed.parametrize()
@settings(FUZZ, max_examples=max(1, FUZZ.max_examples // 3), phases=(Phase.generate,))
def test_every_operation_live(case, small_live_server):
    case.call_and_validate(base_url=small_live_server, checks=CHECKS)
