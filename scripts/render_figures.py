"""Render the paper's Figures 3-16 (corrected), and the README's brake-balance and ride
examples, into docs/figures/ as SVG."""

from __future__ import annotations

import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from service.model.braking import brake_balance  # noqa: E402
from service.model.paper import study  # noqa: E402
from service.model.sweep import axis_values  # noqa: E402
from service.plots.braking import plot_braking  # noqa: E402
from service.plots.figures import FIGURES, paper_figure  # noqa: E402
from service.plots.ride import plot_ride  # noqa: E402

#: The README's brake-balance example: the request's defaults (20 rates 0.05..1 g, M1).
BRAKING_EXAMPLE = {"a": 1.2, "b": 1.4, "cg_height": 0.6, "front_fraction": 0.7,
                   "weight": 15000.0, "adhesion": [0.3, 0.5, 0.8, 1.0]}


def ride_example() -> dict:
    """The ride of ``POST /v1/ride``'s documented 4-DOF example, as the route answers it."""
    from schemas.ride import RideRequest
    from service.api.ride import _EXAMPLES, _ride

    body = RideRequest.model_validate(_EXAMPLES["four-dof"]["value"])
    return _ride(body.model_dump())


def main() -> int:
    target = ROOT / "docs" / "figures"
    target.mkdir(parents=True, exist_ok=True)
    cases = study()
    for number in FIGURES:
        (target / f"figure-{number:02d}.svg").write_bytes(paper_figure(number, cases, "svg"))
    balance = brake_balance(**BRAKING_EXAMPLE, decelerations=axis_values(start=0.05, stop=1.0,
                                                                          num=20))
    (target / "braking.svg").write_bytes(plot_braking(balance, "svg"))
    (target / "ride.svg").write_bytes(plot_ride(ride_example(), "svg"))
    print(f"wrote {len(FIGURES)} figures, braking.svg and ride.svg to "
          f"{target.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
