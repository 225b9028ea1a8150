"""The layers stay apart: importing one loads none of the layers it must not know."""

import pathlib
import subprocess
import sys

import pytest

#: Every module of the physics, found on disk (a new one is checked with no edit here).
MODEL = ", ".join(f"service.model.{path.stem}" for path in sorted(
    (pathlib.Path(__file__).resolve().parents[2] / "service" / "model").glob("*.py"))
    if path.stem != "__init__")

pytestmark = pytest.mark.slow  # fresh interpreters


@pytest.mark.parametrize("modules,forbidden", [
    # the physics knows nothing of HTTP or of the schemas
    (MODEL, ("fastapi", "pydantic", "starlette")),
    # the schemas are Pydantic models only; of the service they read the quantity
    # registry alone (service.model.quantities, which imports nothing)
    ("schemas", ("fastapi", "starlette", "numpy", "service.lazy", "service.model.attitude",
                 "service.model.params", "service.api")),
    # start-up loads neither plotting nor scipy nor sympy, nor numpy before its first use
    # (service.lazy registers the module "numpy" unexecuted: its core is the sign of a
    # use), nor pydantic's v1 layer (FastAPI loads it to analyse a typed parameter)
    ("service.main", ("matplotlib", "scipy", "sympy", "numpy._core", "pydantic.v1")),
])
def test_imports_stay_within_their_layer(modules, forbidden):
    code = (f"import sys, {modules}; "
            f"bad = sorted(m for m in {forbidden!r} if m in sys.modules); "
            "print(bad); raise SystemExit(1 if bad else 0)")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
