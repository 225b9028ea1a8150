"""The worked trade-off study of docs/studies.md: ride comfort on a class C road
against pitch at 0.8 g, over the front spring, its damper and the anti-dive, with the
c.g. height's scatter.

Asks the service itself (in process, the public endpoints): ``POST /v1/design`` with two
objectives for the Pareto front, then ``POST /v1/samples`` at each front design with
the c.g. height normal (0.60 m, sd 20 mm) for the scatter of its pitch. Writes
docs/figures/trade-off.svg and prints the table of docs/studies.md.

    python scripts/trade_off_study.py
"""

from __future__ import annotations

import asyncio
import copy
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import httpx  # noqa: E402

from service.api.presets import preset_request  # noqa: E402
from service.main import create_app  # noqa: E402
from service.settings import Settings  # noqa: E402

WHEELS = {"front": {"unsprung_mass": 80.0, "tyre_stiffness": 220000.0, "tyre_damping": 150.0},
          "rear": {"unsprung_mass": 70.0, "tyre_stiffness": 220000.0, "tyre_damping": 150.0}}


def base() -> dict:
    point = preset_request("paper-conventional")
    point["longitudinal"] = {"acceleration_g": -0.8, "force_ratio": 1.5}
    for side in ("front", "rear"):
        point["suspension"][side].update(WHEELS[side])
    point["suspension"]["front"].pop("derivative")
    point["suspension"]["front"]["anti_percent"] = 20.0
    point["ride"] = {"road": {"speed": 25.0, "class": "C"},
                     "seats": [{"name": "driver", "x": 0.3}]}
    return point


FREE = [{"parameter": "suspension.front.stiffness", "min": 25000.0, "max": 60000.0},
        {"parameter": "suspension.front.damping", "min": 3000.0, "max": 12000.0},
        {"parameter": "suspension.front.anti_percent", "min": 0.0, "max": 40.0}]
DESIGN = {"base": base(), "free": FREE,
          "targets": [{"output": "ride.rms.front_suspension_travel", "max": 0.02}],
          "objectives": [{"minimize": "ride.comfort.total"}, {"minimize_abs": "pitch_deg"}],
          "population": 6}


def with_values(point: dict, values: dict) -> dict:
    point = copy.deepcopy(point)
    for path, value in values.items():
        *parents, last = path.split(".")
        node = point
        for key in parents:
            node = node[key]
        node[last] = value
    return point


async def study() -> tuple[dict, list[dict]]:
    # a study, not an interactive request: a larger time cap than the service's default
    settings = Settings(design_max_seconds=900.0, design_max_evaluations=20_000)
    transport = httpx.ASGITransport(app=create_app(settings))
    async with httpx.AsyncClient(transport=transport, base_url="http://study",
                                 timeout=600) as client:
        front = (await client.post("/v1/design", json=DESIGN)).json()
        scatter = []
        for design in front["pareto"]:
            sample = {"base": with_values(DESIGN["base"], design["values"]),
                      "parameters": [{"parameter": "vehicle.cg_height", "distribution": "normal",
                                      "mean": 0.6, "std": 0.02}],
                      "sampling": {"method": "sobol", "count": 256, "seed": 1},
                      "outputs": ["pitch_deg", "ride.comfort.total"]}
            scatter.append((await client.post("/v1/samples", json=sample)).json()["summary"])
    return front, scatter


def figure(front: dict, scatter: list[dict], path: pathlib.Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    comfort = [d["outputs"]["ride.comfort.total"] for d in front["pareto"]]
    pitch = [abs(d["outputs"]["pitch_deg"]) for d in front["pareto"]]
    low = [abs(s["pitch_deg"]["p95"]) for s in scatter]
    high = [abs(s["pitch_deg"]["p05"]) for s in scatter]
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(pitch, comfort, "o-", color="C0", label="Pareto front (h = 0.60 m)")
    for y, lo, hi in zip(comfort, low, high):
        ax.plot([min(lo, hi), max(lo, hi)], [y, y], color="C1", lw=3, alpha=0.6)
    ax.plot([], [], color="C1", lw=3, alpha=0.6, label="|pitch| p05-p95, h ~ N(0.60, 0.02) m")
    ax.set_xlabel("|pitch| at 0.8 g braking [deg]")
    ax.set_ylabel("ride.comfort.total, class C at 25 m/s [m/s^2]")
    ax.set_title("Comfort against pitch: front spring, damper, anti-dive 0-40 %")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, format="svg", metadata={"Date": None})
    plt.close(fig)


def main() -> int:
    front, scatter = asyncio.run(study())
    figure(front, scatter, ROOT / "docs" / "figures" / "trade-off.svg")
    print(f"evaluations {front['evaluations']}, method {front['method']}, "
          f"stopped_by {front['stopped_by']}")
    print("| K1 [N/m] | C1 [N s/m] | anti-dive [%] | comfort [m/s^2] | pitch [deg] "
          "| pitch p05..p95 [deg] |")
    print("|---|---|---|---|---|---|")
    for design, summary in zip(front["pareto"], scatter):
        v, o = design["values"], design["outputs"]
        print(f"| {v['suspension.front.stiffness']:.0f} | {v['suspension.front.damping']:.0f} "
              f"| {v['suspension.front.anti_percent']:.1f} | {o['ride.comfort.total']:.3f} "
              f"| {o['pitch_deg']:.2f} | {summary['pitch_deg']['p05']:.2f} .. "
              f"{summary['pitch_deg']['p95']:.2f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
