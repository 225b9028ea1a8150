"""Render the paper's Figures 3-16 (corrected) into docs/figures/ as SVG."""

from __future__ import annotations

import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from service.model.paper import study  # noqa: E402
from service.plots.figures import FIGURES, paper_figure  # noqa: E402


def main() -> int:
    target = ROOT / "docs" / "figures"
    target.mkdir(parents=True, exist_ok=True)
    cases = study()
    for number in FIGURES:
        (target / f"figure-{number:02d}.svg").write_bytes(paper_figure(number, cases, "svg"))
    print(f"wrote {len(FIGURES)} figures to {target.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
