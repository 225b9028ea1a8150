"""Measure what heavy requests cost a live `python -m service`: the peak memory of the
process tree (from /proc), the worker's CPU time, the worst /healthz latency meanwhile,
and what admission charged at its highest (MiB; points on a checkout before
admission by bytes).

Each case runs against a fresh service (one worker, default settings but for a budget
large enough to admit it alone), so that one case's freed memory is not the next one's
baseline. ``--root`` serves another checkout (e.g. main, for a before/after table).

    python scripts/measure_costs.py [--root DIR] [--only NAME ...]

These figures size the budget: docs/operations.md, "Sizing the budget".
"""

from __future__ import annotations

import argparse
import os
import pathlib
import subprocess
import sys
import threading
import time

import httpx
import orjson

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from service.api.presets import preset_request  # noqa: E402


def curve(points: int, stiffness: float = 42000.0) -> dict:
    """A progressive spring curve of ``points`` breakpoints through (0, 0)."""
    below = min(50, points // 3)
    deflection = [0.3 * (i - below) / points for i in range(points)]
    return {"deflection": deflection,
            "force": [stiffness * d * (1 + 10 * d * d) for d in deflection]}


def car(points: int = 0, preset: str = "paper-conventional") -> dict:
    body = preset_request(preset)
    if points:
        front = body["suspension"]["front"]
        front.pop("stiffness", None)
        front["spring_curve"] = curve(points)
    return body


def grid(base: dict, first: int, second: int) -> dict:
    return {"base": base, "axes": [
        {"parameter": "longitudinal.force_ratio", "start": 0.5, "stop": 2.0, "num": first},
        {"parameter": "suspension.rear.derivative", "start": -0.5, "stop": 0.5,
         "num": second}]}


WHEELS = {"front": {"unsprung_mass": 80.0, "tyre_stiffness": 220000.0, "tyre_damping": 150.0},
          "rear": {"unsprung_mass": 70.0, "tyre_stiffness": 220000.0, "tyre_damping": 150.0}}


def four_dof() -> dict:
    body = preset_request("paper-conventional")
    for side in ("front", "rear"):
        body["suspension"][side].update(WHEELS[side])
        body["suspension"][side]["damping"] = 3000.0
    return body


def batch(items: int) -> dict:
    out = []
    for i in range(items):
        item = car()
        front = item["suspension"]["front"]
        front.pop("stiffness", None)
        k = 40000.0 + i
        front["spring_curve"] = {"deflection": [-0.1, 0.0, 0.2], "force": [-0.1 * k, 0.0,
                                                                           0.2 * k * 1.1]}
        out.append(item)
    return {"items": out}


def response_on_rough_road() -> dict:
    body = four_dof()
    body.pop("longitudinal", None)
    body["road"] = {"speed": 50.0, "class": "H"}
    body["simulation"] = {"duration": 1999.0, "time_step": 0.02}
    return body


def wide_ride() -> dict:
    body = four_dof()
    body.pop("longitudinal", None)
    body["road"] = {"speed": 25.0, "class": "C"}
    body["seats"] = [{"name": f"s{i}", "x": -1.0 + 0.1 * i} for i in range(16)]
    body["frequencies"] = {"start": 0.5, "stop": 50.0, "num": 2000}
    body["band"] = {"low": 0.0001, "high": 80.0}
    return body


def columns(rows: int) -> dict:
    body = car()
    body["longitudinal"]["force_ratio"] = [1.0 + i / rows for i in range(rows)]
    return body


JSON = {"Accept": "application/json"}
CASES = {
    "sweep 1M json": ("/v1/sweeps", lambda: grid(car(), 1000, 1000), JSON),
    "sweep 1M csv": ("/v1/sweeps", lambda: grid(car(), 1000, 1000), {"Accept": "text/csv"}),
    "sweep 1M npz": ("/v1/sweeps", lambda: grid(car(), 1000, 1000),
                     {"Accept": "application/x-npz"}),
    "sweep 1M, 21-point curve, npz": ("/v1/sweeps", lambda: grid(car(21), 1000, 1000),
                                      {"Accept": "application/x-npz"}),
    "sweep 6000, 5050-point curve": ("/v1/sweeps", lambda: grid(car(5050), 6000, 1), JSON),
    "sweep plot, 5050-point curve": ("/v1/sweeps/plot", lambda: {
        **grid(car(5050), 1000, 20), "x": "longitudinal.force_ratio",
        "series": "suspension.rear.derivative", "y": "pitch"}, {"Accept": "image/svg+xml"}),
    "batch 2000, distinct curves": ("/v1/steady-state/batch", lambda: batch(2000), JSON),
    "columns 500k rows": ("/v1/steady-state/columns", lambda: columns(500_000), JSON),
    "response 4-DOF, class H road 2M points": ("/v1/response", response_on_rough_road, JSON),
    "ride 16 seats, 2000 f, band from 1e-4 Hz": ("/v1/ride", wide_ride, JSON),
}


def _status(pid: int) -> dict[str, int]:
    with open(f"/proc/{pid}/status") as f:
        return {k: int(v.split()[0]) for k, v in (line.split(":", 1) for line in f)
                if k in ("VmRSS", "VmHWM")}


def _cpu(pid: int) -> float:
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def _worker(process) -> int:
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline:
        with open(f"/proc/{process.pid}/task/{process.pid}/children") as f:
            pids = f.read().split()
        if pids:
            return int(pids[0])
        time.sleep(0.1)
    raise RuntimeError("no worker")


def _serve(root: pathlib.Path, port: int):
    env = {**os.environ, "PYTHONPATH": str(root), "ATTITUDE_HOST": "127.0.0.1",
           "ATTITUDE_PORT": str(port), "ATTITUDE_LOG_LEVEL": "warning",
           "ATTITUDE_DRAIN_SECONDS": "0", "ATTITUDE_MEMORY_IN_FLIGHT_MIB": "100000",
           "ATTITUDE_POINTS_IN_FLIGHT": "100000000", "ATTITUDE_REQUEST_DEADLINE_SECONDS": "600"}
    process = subprocess.Popen([sys.executable, "-m", "service"], cwd=root, env=env,
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    url = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        try:
            if httpx.get(url + "/healthz", timeout=1).status_code == 200:
                return process, url
        except httpx.HTTPError:
            time.sleep(0.2)
    process.kill()
    raise RuntimeError("the service did not start")


def _charged(text: str) -> float | None:
    """What admission holds: MiB (``admission_bytes_in_flight``), or points before."""
    for line in text.splitlines():
        if line.startswith("admission_bytes_in_flight "):
            return float(line.split()[1]) / 2**20
        if line.startswith("admission_points_in_flight "):
            return float(line.split()[1])
    return None


def measure(root: pathlib.Path, name: str, port: int) -> dict:
    route, make, headers = CASES[name]
    body = orjson.dumps(make())
    process, url = _serve(root, port)
    try:
        worker = _worker(process)
        httpx.get(url + "/healthz")
        with open(f"/proc/{worker}/clear_refs", "w") as f:
            f.write("5")                      # the peak (VmHWM) restarts from now
        idle = _status(worker)["VmRSS"] + _status(process.pid)["VmRSS"]
        cpu = _cpu(worker)
        stop, worst, charged = threading.Event(), [0.0], [0.0]

        def probe():
            with httpx.Client(timeout=120) as client:
                while not stop.is_set():
                    start = time.perf_counter()
                    client.get(url + "/healthz")
                    worst[0] = max(worst[0], time.perf_counter() - start)
                    value = _charged(client.get(url + "/metrics").text)
                    charged[0] = max(charged[0], value or 0.0)
                    time.sleep(0.02)

        thread = threading.Thread(target=probe)
        thread.start()
        start = time.perf_counter()
        response = httpx.post(url + route, content=body, timeout=900,
                              headers={"Content-Type": "application/json", **headers})
        seconds = time.perf_counter() - start
        stop.set()
        thread.join()
        peak = _status(worker)["VmHWM"] + _status(process.pid)["VmRSS"]
        return {"case": name, "status": response.status_code, "seconds": round(seconds, 2),
                "peak_mib": round(peak / 1024), "over_idle_mib": round((peak - idle) / 1024),
                "cpu_s": round(_cpu(worker) - cpu, 2), "healthz_worst_s": round(worst[0], 3),
                "charged": round(charged[0]),
                "answer_mb": round(len(response.content) / 1e6, 1)}
    finally:
        process.terminate()
        process.wait(timeout=60)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--root", type=pathlib.Path, default=ROOT)
    parser.add_argument("--only", nargs="*", default=None)
    parser.add_argument("--port", type=int, default=8765)
    args = parser.parse_args()
    for name in args.only or CASES:
        print(orjson.dumps(measure(args.root.resolve(), name, args.port)).decode(), flush=True)


if __name__ == "__main__":
    main()
