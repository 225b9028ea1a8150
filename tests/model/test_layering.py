"""The physics knows nothing of HTTP: importing it loads neither FastAPI nor Pydantic."""

import subprocess
import sys


def test_model_imports_no_web_framework():
    code = ("import sys, service.model, service.model.geometry, service.model.paper; "
            "bad = sorted(m for m in ('fastapi', 'pydantic', 'starlette') if m in sys.modules); "
            "print(bad); raise SystemExit(1 if bad else 0)")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr


def test_schemas_import_no_web_framework_or_numpy():
    code = ("import sys, schemas; "
            "bad = sorted(m for m in ('fastapi', 'starlette', 'numpy', 'service') "
            "if m in sys.modules); print(bad); raise SystemExit(1 if bad else 0)")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr


def test_start_up_loads_no_plotting_or_scipy():
    code = ("import sys, service.main; "
            "bad = sorted(m for m in ('matplotlib', 'scipy', 'sympy') if m in sys.modules); "
            "print(bad); raise SystemExit(1 if bad else 0)")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
