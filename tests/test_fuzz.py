"""Property-based fuzzing of every operation with schemathesis: in-process and live.

Checks: no 5xx, responses conform to the documented schema, content types match.
The limits are set small (they are settings), so that generated grids, time runs,
samples, sensitivity evaluations, designs and jobs stay quick (a generated sensitivity
of modes outputs may evaluate 10^6 points at the default limit, one modal solve each).
The schemas are loaded by fixtures, when the tests run: collecting this module builds
nothing (each operation is a subtest of its test).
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

from .conftest import running_service

ROOT = pathlib.Path(__file__).resolve().parent.parent
LIMITS = {"sweep_max_points": 2000, "response_max_samples": 2000, "batch_max_items": 50,
          "samples_max_points": 2000, "sensitivity_max_evaluations": 2000,
          "design_max_evaluations": 500, "design_max_seconds": 1.0, "job_max_points": 2000}
CHECKS = (not_a_server_error, response_schema_conformance, content_type_conformance)
#: No shrink phase: a failure is reported as found (with its curl line), not first
#: reduced to a smallest example, which took minutes per failing operation.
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


in_process = schemathesis.pytest.from_fixture("in_process_schema")
committed = schemathesis.pytest.from_fixture("committed_schema")


@in_process.parametrize()
@FUZZ
def test_every_operation_in_process(case):
    case.call_and_validate(checks=CHECKS)


@committed.parametrize()
@settings(FUZZ, max_examples=max(1, FUZZ.max_examples // 3))
def test_every_operation_live(case, small_live_server):
    case.call_and_validate(base_url=small_live_server, checks=CHECKS)
