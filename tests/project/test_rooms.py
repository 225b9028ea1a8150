"""Rooms of a size a person reads: no module of the service or of the request models
over 500 lines (the explorer's scripts are held to 800 by tests/explorer)."""

import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_no_python_module_of_the_service_is_over_500_lines():
    sizes = {str(path.relative_to(ROOT)): len(path.read_text(encoding="utf-8").splitlines())
             for folder in ("service", "schemas") for path in (ROOT / folder).rglob("*.py")}
    assert {name: lines for name, lines in sizes.items() if lines > 500} == {}
