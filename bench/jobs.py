"""Benchmark of the jobs, as ratios measured in one run (A and B alternating).

- a 10^7-point sweep as a job (computed and written as Parquet) against ten
  10^6-point synchronous sweeps (``.npz`` over HTTP), in points per second;
- job overhead: creation to the first chunk's start (the record's ``created`` to
  ``started``), and to the first chunk written, against a whole 10^6-point job;
- a ride-samples job (ISO 2631-1 comfort of sampled designs) on a Dask cluster of two
  workers against one (speedup): each chunk is computed on a worker and is small to
  send back, so the workers' cores are what the job waits for.

    python bench/jobs.py            # the full run (a few minutes)
    python bench/jobs.py --tiny     # seconds: keeps the script working, checks nothing

Everything runs on 127.0.0.1 and stops by itself; figures are min/median/max.
"""

from __future__ import annotations

import argparse
import datetime
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import httpx  # noqa: E402

from service.api.presets import preset_bodies, preset_request  # noqa: E402
from tests.jobs.live import dask_cluster, service  # noqa: E402

#: Points per chunk of the local jobs.
CHUNK = 200_000
OUTPUTS = ["bounce", "pitch_deg", "front.deflection", "rear.deflection", "front.anti_percent"]


def sweep(points: int, offset: float = 0.0) -> dict:
    """A linear sweep of ``points`` grid points (1000 force ratios by points/1000
    derivatives); ``offset`` moves the derivatives so that no two requests are alike."""
    return {"base": preset_request("paper-conventional"), "outputs": OUTPUTS,
            "axes": [{"parameter": "longitudinal.force_ratio", "start": 0.5, "stop": 2.0,
                      "num": 1000},
                     {"parameter": "suspension.rear.derivative", "start": -0.5 + offset,
                      "stop": 0.5, "num": points // 1000}]}


def ride_samples(count: int) -> dict:
    """Comfort of ``count`` designs sampled over the dampers and the c.g. height (the
    paper's conventional car with wheels on a class C road, as its preset's ride body)."""
    ride = preset_bodies("paper-conventional")["ride"]
    base = {**preset_request("paper-conventional"), "suspension": ride["suspension"],
            "ride": {"road": ride["road"], "seats": ride["seats"]}}
    return {"base": base, "outputs": ["ride.comfort.total"],
            "sampling": {"method": "sobol", "count": count, "seed": 1},
            "parameters": [{"parameter": "suspension.front.damping", "min": 4000.0,
                            "max": 12000.0},
                           {"parameter": "suspension.rear.damping", "min": 3000.0,
                            "max": 10000.0},
                           {"parameter": "vehicle.cg_height", "min": 0.5, "max": 0.7}]}


def _stamp(text: str) -> float:
    return datetime.datetime.fromisoformat(text.replace("Z", "+00:00")).timestamp()


def run_job(client: httpx.Client, body: dict, path: str = "/v1/sweeps", poll: float = 0.005
            ) -> tuple[float, float, float]:
    """Seconds from creation to the first chunk written, to successful, and from the
    record's creation to its start (the runner taking it); the status is asked every
    ``poll`` seconds (each answer costs the service some CPU: a job of seconds on a
    machine whose cores the workers fill is polled less often)."""
    start = time.perf_counter()
    response = client.post(path, json=body, headers={"Prefer": "respond-async"})
    assert response.status_code == 201, response.text
    location = response.headers["location"]
    first = None
    while True:
        status = client.get(location).json()
        if first is None and status["points"]["done"] > 0:
            first = time.perf_counter() - start
        if status["status"] in ("successful", "failed", "dismissed"):
            assert status["status"] == "successful", status
            elapsed = time.perf_counter() - start
            client.delete(location)                  # its results are not kept
            waited = _stamp(status["started"]) - _stamp(status["created"])
            return (first if first is not None else elapsed), elapsed, waited
        time.sleep(poll)


def synchronous(client: httpx.Client, points: int, count: int) -> float:
    start = time.perf_counter()
    for index in range(count):
        response = client.post("/v1/sweeps", json=sweep(points, 1e-6 * index),
                               headers={"Accept": "application/x-npz"})
        assert response.status_code == 200, response.text
    return time.perf_counter() - start


def spread(values: list[float]) -> str:
    return (f"{statistics.median(values):.3g} ({min(values):.3g}-{max(values):.3g}, "
            f"n={len(values)})")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--tiny", action="store_true", help="seconds; checks nothing")
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--no-dask", action="store_true", help="skip the Dask section")
    options = parser.parse_args()
    big, small, count = (10_000_000, 1_000_000, 10) if not options.tiny else (20_000, 2_000, 10)
    runs = options.runs if not options.tiny else 1
    with tempfile.TemporaryDirectory() as data, \
            service(data_dir=data, job_chunk_points=CHUNK, job_workers=1) as live, \
            httpx.Client(base_url=live.url, timeout=300) as client:
        run_job(client, sweep(small))                                   # warm up
        ratios, overheads, starts, job_rates, sync_rates = [], [], [], [], []
        for _ in range(runs):
            _, job_seconds, _ = run_job(client, sweep(big))
            sync_seconds = synchronous(client, small, count)
            job_rates.append(big / job_seconds)
            sync_rates.append(small * count / sync_seconds)
            ratios.append(job_rates[-1] / sync_rates[-1])
            first, whole, waited = run_job(client, sweep(small))
            overheads.append(first / whole)
            starts.append(waited / whole)
        print(f"sweep job of {big:.0e} points: {spread([r / 1e6 for r in job_rates])} M points/s")
        print(f"{count} synchronous sweeps of {small:.0e} (npz): "
              f"{spread([r / 1e6 for r in sync_rates])} M points/s")
        print(f"job / synchronous, points per second: {spread(ratios)}  (target >= 0.9)")
        print(f"job overhead, creation to start / a {small:.0e}-point job: "
              f"{spread(starts)}  (target < 0.05)")
        print(f"creation to first chunk written / a {small:.0e}-point job: "
              f"{spread(overheads)}  (includes computing that chunk: "
              f"{min(1.0, CHUNK / small):.2f} of the job)")
    if not options.no_dask:
        designs, chunk = (4096, 128) if not options.tiny else (128, 16)
        seconds: dict[int, list[float]] = {1: [], 2: []}
        for workers in (1, 2):
            with dask_cluster(workers) as cluster, tempfile.TemporaryDirectory() as data, \
                    service(data_dir=data, dask_scheduler=cluster.address,
                            job_chunk_points=chunk, job_chunks_in_flight=8) as live, \
                    httpx.Client(base_url=live.url, timeout=300) as client:
                # warm up: chunks on each worker (its first imports the model)
                run_job(client, ride_samples(designs // 4), "/v1/samples", 0.1)
                for _ in range(runs):
                    seconds[workers].append(
                        run_job(client, ride_samples(designs), "/v1/samples", 0.1)[1])
        speedups = [one / two for one, two in zip(seconds[1], seconds[2])]
        print(f"ride-samples job of {designs} designs ({chunk} a chunk) on Dask, "
              f"2 workers / 1 (time): {spread(speedups)}  (target >= 1.6; "
              f"1 worker {spread(seconds[1])} s)")
    return 0


if __name__ == "__main__":
    os.environ.setdefault("PYTHONPATH", str(ROOT))
    raise SystemExit(main())
