"""Benchmarks: the service side by side with the framework floor, as ratios.

Every figure is a ratio against a bare baseline measured in the same run, A and B
alternating, because these machines are noisy: min/median/max over the runs.
Traffic goes to 127.0.0.1 only; every load is bounded in time and stops by itself.

    python bench/run.py           # full run, checks the targets (exit 1 if one is missed)
    python bench/run.py --tiny    # seconds: keeps the script working, checks nothing
"""

from __future__ import annotations

import argparse
import asyncio
import os
import re
import shutil
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import httpx  # noqa: E402
import numpy as np  # noqa: E402
import orjson  # noqa: E402

from bench.motion import bench_motion  # noqa: E402
from bench.whole_car import bench_whole_car  # noqa: E402
from service.api.presets import preset_request  # noqa: E402
from service.model.attitude import steady_state  # noqa: E402
from service.model.geometry import Constant  # noqa: E402
from service.model.params import Axle, Body, Load, Vehicle  # noqa: E402
from service.model.quantities import STEADY_STATE  # noqa: E402
from service.model.springs import Linear  # noqa: E402

LOCALHOST = "127.0.0.1"


# ---------------------------------------------------------------- processes

def free_port() -> int:
    with socket.socket() as s:
        s.bind((LOCALHOST, 0))
        return s.getsockname()[1]


def wait_for_port(port: int, process: subprocess.Popen, timeout: float = 30.0) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if process.poll() is not None:
            raise RuntimeError(f"server exited with {process.returncode}")
        try:
            with socket.create_connection((LOCALHOST, port), timeout=0.5):
                return
        except OSError:
            time.sleep(0.05)
    raise RuntimeError(f"nothing listens on port {port}")


def serve(app: str | None, port: int, env: dict | None = None) -> subprocess.Popen:
    """One uvicorn worker (uvloop, httptools) serving ``app`` on loopback.

    ``app=None`` runs the service's own start command, ``python -m service``, whose
    JSON access log is on (written to /dev/null here) unless ``env`` turns it off.
    """
    if app is None:
        command = [sys.executable, "-m", "service"]
        env = {"ATTITUDE_HOST": LOCALHOST, "ATTITUDE_PORT": str(port),
               "ATTITUDE_DRAIN_SECONDS": "0", **(env or {})}
    else:
        command = [sys.executable, "-m", "uvicorn", app, "--host", LOCALHOST, "--port",
                   str(port), "--workers", "1", "--loop", "uvloop", "--http", "httptools",
                   "--log-level", "warning", "--no-access-log"]
    process = subprocess.Popen(command, cwd=ROOT, env={**os.environ, **(env or {})},
                               stdout=subprocess.DEVNULL)
    wait_for_port(port, process)
    return process


def rss_mib(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return float("nan")


# ---------------------------------------------------------------- load

def ensure_wrk() -> str:
    found = shutil.which("wrk")
    if found:
        return found
    if os.geteuid() == 0 and shutil.which("apt-get"):
        subprocess.run(["apt-get", "install", "-y", "-qq", "wrk"], check=False,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        if not shutil.which("wrk"):
            subprocess.run(["apt-get", "update", "-qq"], check=False,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            subprocess.run(["apt-get", "install", "-y", "-qq", "wrk"], check=False,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    found = shutil.which("wrk")
    if not found:
        raise SystemExit("bench needs wrk (Debian package 'wrk')")
    return found


_UNITS = {"us": 1e-3, "ms": 1.0, "s": 1e3}


def wrk(url: str, body_file: Path, seconds: float, connections: int) -> dict:
    """Requests per second, p99 latency [ms] and failures of a bounded wrk run."""
    run = subprocess.run(
        [ensure_wrk(), "-t1", f"-c{connections}", f"-d{max(1, round(seconds))}s",
         "--timeout", "10s", "--latency", "-s", str(ROOT / "bench" / "post.lua"), url],
        capture_output=True, text=True, env={**os.environ, "BODY_FILE": str(body_file)},
        timeout=seconds + 60)
    out = run.stdout
    rps = float(re.search(r"Requests/sec:\s+([\d.]+)", out).group(1))
    p99 = re.search(r"99%\s+([\d.]+)(us|ms|s)\b", out)
    failures = sum(int(n) for n in re.findall(r"(?:connect|read|write|timeout) (\d+)", out))
    non2xx = re.search(r"Non-2xx or 3xx responses: (\d+)", out)
    return {"rps": rps, "p99_ms": float(p99.group(1)) * _UNITS[p99.group(2)] if p99 else None,
            "failures": failures + (int(non2xx.group(1)) if non2xx else 0)}


def timed_posts(url: str, body: bytes, count: int) -> list[float]:
    """Wall time of each of ``count`` sequential POSTs, response read in full [s]."""
    times = []
    with httpx.Client(timeout=120) as client:
        for _ in range(count):
            start = time.perf_counter()
            response = client.post(url, content=body, headers={"content-type": "application/json"})
            response.read()
            times.append(time.perf_counter() - start)
            assert response.status_code == 200, response.text[:300]
    return times


# ---------------------------------------------------------------- in-process ASGI

async def asgi_post(app, path: str, body: bytes, accept: str = "application/json") -> bytes:
    """Drive the ASGI app directly (no network): the whole app path, in this process."""
    chunks: list[bytes] = []
    sent = False

    async def receive():
        nonlocal sent
        if not sent:
            sent = True
            return {"type": "http.request", "body": body, "more_body": False}
        await asyncio.Event().wait()     # the client stays: a streamed answer is read whole
        return {"type": "http.disconnect"}

    status = {}

    async def send(message):
        if message["type"] == "http.response.start":
            status["code"] = message["status"]
        elif message["type"] == "http.response.body":
            chunks.append(message.get("body", b""))

    scope = {"type": "http", "asgi": {"version": "3.0"}, "http_version": "1.1",
             "method": "POST", "scheme": "http", "path": path, "raw_path": path.encode(),
             "query_string": b"", "root_path": "", "client": (LOCALHOST, 1),
             "server": (LOCALHOST, 80),
             "headers": [(b"content-type", b"application/json"), (b"accept", accept.encode()),
                         (b"content-length", str(len(body)).encode())]}
    await app(scope, receive, send)
    assert status.get("code") == 200, b"".join(chunks)[:300]
    return b"".join(chunks)


async def asgi_post_size(app, path: str, body: bytes, accept: str) -> int:
    """Length of the answer of :func:`asgi_post`.

    (The coroutine given to ``asyncio.run`` must not return a large object: Python
    3.11's runner may format its task's repr, result included, on the way out.)
    """
    return len(await asgi_post(app, path, body, accept))


def sweep_baseline(force_ratio, rear_derivative, base: dict) -> bytes:
    """The same columns from the model itself, with no HTTP, validation or request
    handling: the model's steady state on numpy arrays, the registry's outputs, orjson."""
    v, s = base["vehicle"], base["suspension"]
    vehicle = Vehicle(Body(v["a"], v["b"], v["cg_height"]),
                      Axle(Linear(s["front"]["stiffness"]), Constant(s["front"]["derivative"])),
                      Axle(Linear(s["rear"]["stiffness"]), Constant(rear_derivative)),
                      s.get("coupling_stiffness") or 0.0)
    load = Load.split(base["longitudinal"]["acceleration_g"] * v["weight"],
                      force_ratio=force_ratio)
    result = steady_state(vehicle, load)
    size = force_ratio.size
    columns = {"longitudinal.force_ratio": force_ratio,
               "suspension.rear.derivative": rear_derivative}
    for q in STEADY_STATE:
        value = np.asarray(q.get(vehicle, load, result), dtype=float)
        columns[q.path] = value if value.shape == (size,) else np.full(size, value)
    return orjson.dumps({"size": size, "columns": columns}, option=orjson.OPT_SERIALIZE_NUMPY)


# ---------------------------------------------------------------- report

def spread(values: list[float]) -> str:
    return (f"min {min(values):.3f}  median {statistics.median(values):.3f}  "
            f"max {max(values):.3f}")


class Report:
    def __init__(self, check: bool) -> None:
        self.check = check
        self.missed: list[str] = []
        self.targets: list[str] = []      # every ratio with a target, for the summary

    def ratio(self, name: str, ratios: list[float], target: float | None, higher: bool) -> None:
        verdict = ""
        if target is not None:
            ok = (statistics.median(ratios) >= target) if higher else (
                statistics.median(ratios) <= target)
            verdict = f"  target {'>=' if higher else '<='} {target:g}: " + (
                "met" if ok else "MISSED")
            if not ok and self.check:
                self.missed.append(name)
            self.targets.append(f"{name:<48} {spread(ratios)}{verdict}")
        print(f"{name:<48} {spread(ratios)}{verdict}", flush=True)

    def summary(self) -> None:
        """Every ratio that has a target, beside it, once more at the end."""
        print("\ntargets (ratios in this run: min / median / max; the median is checked):")
        for line in self.targets:
            print(f"  {line}", flush=True)

    def value(self, name: str, text: str) -> None:
        print(f"{name:<48} {text}", flush=True)


# ---------------------------------------------------------------- benchmarks

def bench_requests(report: Report, args, ports: dict, tmp: Path) -> None:
    single = tmp / "single.json"
    single.write_bytes(orjson.dumps(preset_request("paper-conventional")))
    floor = f"http://{LOCALHOST}:{ports['floor']}/floor"
    bare = f"http://{LOCALHOST}:{ports['bare']}/floor"
    route = f"http://{LOCALHOST}:{ports['route']}/floor"
    service = f"http://{LOCALHOST}:{ports['service']}/v1/steady-state"
    logged = f"http://{LOCALHOST}:{ports['logged']}/v1/steady-state"
    unlogged = f"http://{LOCALHOST}:{ports['unlogged']}/v1/steady-state"
    urls = {"service": service, "bare route": f"{route}/raw/steady-state",
            "FastAPI floor": f"{floor}/fastapi/steady-state",
            "typed floor": f"{floor}/typed/steady-state",
            "raw floor": f"{floor}/raw/steady-state", "bare typed": f"{bare}/typed/steady-state",
            "service, JSON access log on": logged,
            "service, JSON access log off": unlogged}
    rps = {name: [] for name in urls}
    with httpx.Client(timeout=120) as client:       # each server up and warm before wrk
        for url in urls.values():
            client.post(url, content=single.read_bytes(),
                        headers={"content-type": "application/json"})
    for _ in range(args.runs):
        for name, url in urls.items():
            rps[name].append(wrk(url, single, args.seconds, 16)["rps"])
    for name, values in rps.items():
        report.value(f"single request: {name} [req/s]", spread(values))

    def ratios(name, of="service"):
        return [s / f if f else float("nan") for s, f in zip(rps[of], rps[name])]

    report.ratio("single request: service/bare route req/s", ratios("bare route"), 0.75,
                 higher=True)
    report.ratio("single request: service/FastAPI floor req/s", ratios("FastAPI floor"), None,
                 higher=True)
    report.ratio("single request: service/typed floor req/s", ratios("typed floor"), None,
                 higher=True)
    report.ratio("single request: service/raw floor req/s", ratios("raw floor"), None,
                 higher=True)
    report.ratio("single request: service/bare FastAPI typed req/s", ratios("bare typed"),
                 None, higher=True)
    report.ratio("single request: access log on/off req/s",
                 ratios("service, JSON access log off", of="service, JSON access log on"),
                 0.95, higher=True)

    load = wrk(service, single, args.seconds * 2, 64)
    report.value("under load, 64 connections", f"{load['rps']:.0f} req/s, p99 "
                 f"{load['p99_ms']:.2f} ms, failed requests {load['failures']}")
    if load["failures"] and report.check:
        report.missed.append("under load")


def batch_bodies(count: int) -> tuple[bytes, bytes]:
    items = []
    for i in range(count):
        item = preset_request("paper-coupled")
        item["longitudinal"]["force_ratio"] = 1.0 + (i % 8) / 10
        item["suspension"]["rear"]["derivative"] = (i % 11) / 10 - 0.5
        items.append(item)
    objects = orjson.dumps({"items": items})
    return objects, orjson.dumps(columns_body(items))


def columns_body(items: list[dict]) -> dict:
    """The same items as one column request: every number that varies as an array.

    The items must share their structure (suspension type, forms of input).
    """
    def merge(nodes):
        first = nodes[0]
        if isinstance(first, dict):
            keys = set().union(*nodes)
            return {k: merge([n.get(k) for n in nodes]) for k in sorted(keys)}
        if all(n == first for n in nodes) or not isinstance(first, float):
            return first
        return list(nodes)

    return merge(items)


def bench_batch(report: Report, args, ports: dict) -> None:
    service_port, floor_port = ports["service"], ports["floor"]
    objects, columns = batch_bodies(args.batch)
    with httpx.Client(timeout=300) as client:
        answer = client.post(f"http://{LOCALHOST}:{service_port}/v1/steady-state/batch",
                             content=objects, headers={"content-type": "application/json"})
        assert answer.status_code == 200, answer.text[:300]
    service = f"http://{LOCALHOST}:{service_port}/v1/steady-state"
    floor = f"http://{LOCALHOST}:{floor_port}/floor"
    route = f"http://{LOCALHOST}:{ports['route']}/floor"
    runs = {"objects bare": [], "objects": [], "objects typed": [], "objects raw": [],
            "columns": [], "columns typed": []}
    for _ in range(args.runs):
        def median_time(url, body):
            return statistics.median(timed_posts(url, body, 3))
        bare = median_time(f"{route}/raw/batch", objects)
        fastapi = median_time(f"{floor}/fastapi/batch", objects)
        typed = median_time(f"{floor}/typed/batch", objects)
        raw = median_time(f"{floor}/raw/batch", objects)
        ours = median_time(f"{service}/batch", objects)
        fastapi_columns = median_time(f"{floor}/fastapi/columns", columns)
        typed_columns = median_time(f"{floor}/typed/columns", columns)
        ours_columns = median_time(f"{service}/columns", columns)
        runs["objects bare"].append(ours / bare)
        runs["objects"].append(ours / fastapi)
        runs["objects typed"].append(ours / typed)
        runs["objects raw"].append(ours / raw)
        runs["columns"].append(ours_columns / fastapi_columns)
        runs["columns typed"].append(ours_columns / typed_columns)
    report.value(f"batch of {args.batch}: body sizes", f"objects {len(objects) / 1e6:.2f} MB, "
                 f"columns {len(columns) / 1e6:.2f} MB, answer {len(answer.content) / 1e6:.2f} MB")
    report.ratio(f"batch of {args.batch}, objects: service/bare route time",
                 runs["objects bare"], 2.0, higher=False)
    report.ratio(f"batch of {args.batch}, objects: service/FastAPI floor time",
                 runs["objects"], None, higher=False)
    report.ratio(f"batch of {args.batch}, objects: service/typed floor time",
                 runs["objects typed"], None, higher=False)
    report.ratio(f"batch of {args.batch}, objects: service/raw floor time",
                 runs["objects raw"], None, higher=False)
    report.ratio(f"batch of {args.batch}, columns: service/FastAPI floor time",
                 runs["columns"], 1.5, higher=False)
    report.ratio(f"batch of {args.batch}, columns: service/typed floor time",
                 runs["columns typed"], None, higher=False)


def bench_sweep(report: Report, args) -> None:
    from service.main import create_app
    from service.settings import Settings

    app = create_app(Settings())
    side = int(round(args.sweep ** 0.5))
    base = preset_request("paper-conventional")
    body = orjson.dumps({"base": base, "axes": [
        {"parameter": "longitudinal.force_ratio", "start": 0.5, "stop": 2.0, "num": side},
        {"parameter": "suspension.rear.derivative", "start": -0.5, "stop": 0.5, "num": side}]})
    ratios, rates, times = [], {"json": [], "csv": [], "npz": []}, {}
    media = {"json": "application/json", "csv": "text/csv", "npz": "application/x-npz"}
    for _ in range(args.runs):
        start = time.perf_counter()
        ratio_grid, rear_grid = [m.ravel() for m in np.meshgrid(
            np.linspace(0.5, 2.0, side), np.linspace(-0.5, 0.5, side), indexing="ij")]
        baseline = sweep_baseline(ratio_grid, rear_grid, base)
        floor = time.perf_counter() - start
        for name, accept in media.items():
            start = time.perf_counter()
            size = asyncio.run(asgi_post_size(app, "/v1/sweeps", body, accept))
            elapsed = time.perf_counter() - start
            rates[name].append(side * side / elapsed / 1e6)
            times[name] = (elapsed, size)
            if name == "json":
                ratios.append(elapsed / floor)
    report.value(f"sweep of {side * side} points, sizes",
                 ", ".join(f"{k} {v[1] / 1e6:.1f} MB in {v[0]:.2f} s" for k, v in times.items())
                 + f"; numpy+orjson baseline {len(baseline) / 1e6:.1f} MB")
    report.ratio("sweep, JSON: service/numpy+orjson time", ratios, 1.5, higher=False)
    for name in media:
        report.ratio(f"sweep, {name}: million points per second", rates[name],
                     2.0 if name == "npz" else None, higher=True)
    bench_live_sweep(report, body, side * side)


def bench_live_sweep(report: Report, body: bytes, points: int) -> None:
    """The streamed JSON sweep through `python -m service`: time and the worker's peak
    memory (VmHWM): streaming keeps that peak well below the size of the whole answer."""
    port = free_port()
    process = serve(None, port)
    try:
        with httpx.Client(base_url=f"http://{LOCALHOST}:{port}", timeout=300) as client:
            client.get("/healthz")
            (worker,) = Path(f"/proc/{process.pid}/task/{process.pid}/children"
                             ).read_text().split()
            idle = rss_mib(int(worker))
            start = time.perf_counter()
            size = len(client.post("/v1/sweeps", content=body,
                                   headers={"content-type": "application/json"}).content)
            elapsed = time.perf_counter() - start
        peak = next(int(line.split()[1]) / 1024 for line in
                    Path(f"/proc/{worker}/status").read_text().splitlines()
                    if line.startswith("VmHWM:"))
    finally:
        process.terminate()
        process.wait(timeout=30)
    report.value(f"sweep of {points} points, streamed JSON over HTTP",
                 f"{size / 1e6:.0f} MB in {elapsed:.2f} s; worker peak {peak:.0f} MiB "
                 f"({idle:.0f} MiB idle)")


def design_bodies() -> tuple[dict, dict]:
    """A linear design (zero pitch at 0.8 g, both derivatives free) and a nonlinear one
    (the front instant centre's distance and the rear one's height free)."""
    base = preset_request("paper-conventional")
    base["longitudinal"]["acceleration_g"] = -0.8
    linear = {"base": base, "targets": [{"output": "pitch_deg", "equals": 0.0}],
              "free": [{"parameter": "suspension.front.derivative", "min": -1.0, "max": 1.0},
                       {"parameter": "suspension.rear.derivative", "min": -1.0, "max": 1.0}]}
    centres = orjson.loads(orjson.dumps(base))
    for axle, distance, height in (("front", 2.0, 0.8), ("rear", 2.5, 0.1)):
        del centres["suspension"][axle]["derivative"]
        centres["suspension"][axle]["instant_centre"] = {"distance": distance, "height": height}
    nonlinear = {"base": centres, "targets": [{"output": "pitch_deg", "equals": 0.0}],
                 "free": [{"parameter": "suspension.front.instant_centre.distance",
                           "min": 1.0, "max": 4.0},
                          {"parameter": "suspension.rear.instant_centre.height",
                           "min": 0.0, "max": 2.0}]}
    return linear, nonlinear


def bench_design(report: Report, args, ports: dict, tmp: Path) -> None:
    root = f"http://{LOCALHOST}:{ports['service']}/v1"
    single, linear_file = tmp / "single.json", tmp / "design.json"
    single.write_bytes(orjson.dumps(preset_request("paper-conventional")))
    linear, nonlinear = design_bodies()
    linear_file.write_bytes(orjson.dumps(linear))
    ratios = []
    for _ in range(args.runs):
        steady = wrk(f"{root}/steady-state", single, args.seconds, 16)["rps"]
        design = wrk(f"{root}/design", linear_file, args.seconds, 16)["rps"]
        ratios.append(design / steady)
    report.ratio("design, linear two-field: design/steady-state req/s", ratios, 0.3,
                 higher=True)
    body = orjson.dumps(nonlinear)
    answer = httpx.post(f"{root}/design", content=body,
                        headers={"content-type": "application/json"}, timeout=120).json()
    times = timed_posts(f"{root}/design", body, max(3, args.runs * 4))
    report.value("design, nonlinear two-field", f"met {answer['met']}, "
                 f"{answer['evaluations']} evaluations, median "
                 f"{statistics.median(times) * 1e3:.1f} ms per request")


def in_process_ratios(app, path: str, bodies: list[bytes], accept: str, runs: int) -> list:
    """Per run, the in-process time of posting ``bodies[1]`` over that of ``bodies[0]``:
    the CPU time of this process (all its threads, so the work a route runs off the
    event loop counts; other load on the machine does not)."""
    ratios = []
    for _ in range(runs):
        elapsed = []
        for body in bodies:
            start = time.process_time()
            asyncio.run(asgi_post_size(app, path, body, accept))
            elapsed.append(time.process_time() - start)
        ratios.append(elapsed[1] / elapsed[0])
    return ratios


def nonlinear_request() -> dict:
    """The paper's conventional car with tyres and bump and rebound stops that engage
    under its 0.6 g stop (front bump, rear rebound): the nonlinear solve's case."""
    body = preset_request("paper-conventional")
    for axle in ("front", "rear"):
        body["suspension"][axle].update(
            tyre_stiffness=220000.0, bump_stop={"clearance": 0.06, "stiffness": 250000.0},
            rebound_stop={"clearance": 0.04, "stiffness": 250000.0})
    return body


def bench_nonlinear(report: Report, args, ports: dict, tmp: Path) -> None:
    """A nonlinear single request against the linear one (req/s), and a nonlinear
    sweep against the linear sweep of the same size, in process (time)."""
    root = f"http://{LOCALHOST}:{ports['service']}/v1"
    linear_file, nonlinear_file = tmp / "linear.json", tmp / "nonlinear.json"
    linear_file.write_bytes(orjson.dumps(preset_request("paper-conventional")))
    nonlinear_file.write_bytes(orjson.dumps(nonlinear_request()))
    ratios = []
    for _ in range(args.runs):
        linear = wrk(f"{root}/steady-state", linear_file, args.seconds, 16)["rps"]
        nonlinear = wrk(f"{root}/steady-state", nonlinear_file, args.seconds, 16)["rps"]
        ratios.append(nonlinear / linear)
    report.ratio("nonlinear (tyres, stops) / linear single request req/s", ratios, 0.8,
                 higher=True)

    from service.main import create_app
    from service.settings import Settings

    app = create_app(Settings())
    points = args.sweep // 10
    side = int(round(points ** 0.5))
    axes = [{"parameter": "longitudinal.acceleration_g", "start": -1.0, "stop": 0.5,
             "num": side},
            {"parameter": "suspension.rear.derivative", "start": -0.5, "stop": 0.5,
             "num": side}]
    bodies = [orjson.dumps({"base": base, "axes": axes, "outputs": ["pitch", "bounce"]})
              for base in (preset_request("paper-conventional"), nonlinear_request())]
    ratios = in_process_ratios(app, "/v1/sweeps", bodies, "application/x-npz", args.runs)
    report.ratio(f"sweep of {side * side} points, nonlinear/linear time", ratios, 3.0,
                 higher=False)


def bench_ride(report: Report, args) -> None:
    """``/v1/ride`` (default grids, 4-DOF example) against one steady-state request,
    both in process through the whole app, alternating: the ratio of requests per
    second; and the model's own compute time for the ride."""
    from schemas.ride import RideRequest
    from service.api.ride import EXAMPLES
    from service.evaluate.adapters import ride_params
    from service.main import create_app
    from service.model.ride import ride
    from service.model.systems import ride_system_of
    from service.settings import Settings

    app = create_app(Settings())
    ride_request = EXAMPLES["four-dof"]["value"]
    ride_body = orjson.dumps(ride_request)
    steady_body = orjson.dumps(preset_request("paper-conventional"))
    count = 3 if args.tiny else 20

    async def rate(path, body):
        start = time.perf_counter()
        for _ in range(count):
            await asgi_post(app, path, body)
        return count / (time.perf_counter() - start)

    asyncio.run(asgi_post(app, "/v1/ride", ride_body))         # validators built on first use
    asyncio.run(asgi_post(app, "/v1/steady-state", steady_body))
    ratios, computes = [], []
    vehicle, inputs = ride_params(RideRequest.model_validate(ride_request).model_dump())
    system = ride_system_of(vehicle)
    for _ in range(args.runs):
        steady = asyncio.run(rate("/v1/steady-state", steady_body))
        riding = asyncio.run(rate("/v1/ride", ride_body))
        ratios.append(riding / steady)
        start = time.perf_counter()
        ride(system, **inputs)
        computes.append((time.perf_counter() - start) * 1000)
    report.ratio("ride, default grids: /v1/ride / steady-state req/s", ratios, 0.05, higher=True)
    report.value("ride, in-process compute of the model", f"{spread(computes)} ms")


def bench_stops(report: Report, args) -> None:
    """A 10 s 4-DOF braking response at 1 ms samples with a bump stop (integrated
    numerically, contacts as events) against the same run without it (exact), both
    through the app in process, alternating: the time ratio."""
    from service.api.dynamics import RESPONSE_EXAMPLES
    from service.main import create_app
    from service.settings import Settings

    app = create_app(Settings())
    linear = dict(RESPONSE_EXAMPLES["four-dof-bump"])
    linear.pop("road")
    linear["longitudinal"] = {"acceleration_g": -0.6, "force_ratio": 1.5}
    linear["simulation"] = {"duration": 1.0 if args.tiny else 10.0, "time_step": 0.001,
                            "rise_time": 0.2}
    stops = {**linear, "suspension": {**linear["suspension"], "front": {
        **linear["suspension"]["front"], "bump_stop": {"clearance": 0.01, "stiffness": 3e5}}}}
    bodies = [orjson.dumps(linear), orjson.dumps(stops)]
    ratios = in_process_ratios(app, "/v1/response", bodies, "application/json", args.runs)
    report.ratio("response, 10 s 4-DOF at 1 ms: bump stop / none time", ratios, 20.0,
                 higher=False)


def _raw_body_route(app, path: str, model, answer) -> None:
    """Add to ``app`` at ``path`` a route that reads its body itself: the bytes
    validated by ``model.model_validate_json`` (no bounded validation, no FastAPI body
    parameter), then ``answer(body)``: the least a typed route could do."""
    from fastapi.routing import APIRoute
    from starlette.requests import Request
    from starlette.responses import Response

    async def endpoint(request):
        body = model.model_validate_json(await request.body())
        return Response(answer(body), media_type="application/json")

    endpoint.__annotations__ = {"request": Request, "return": Response}

    app.router.routes.insert(0, APIRoute(path, endpoint, methods=["POST"]))


def in_process_pair_ratios(app, paths: list[str], body: bytes, count: int,
                           runs: int) -> list:
    """Per run, the in-process CPU time (of this thread: other load on the machine
    does not blur it) of ``count`` posts of ``body`` to ``paths[1]`` over that of
    ``paths[0]``, the two alternating within one event loop."""
    async def timed(path: str) -> float:
        start = time.thread_time()
        for _ in range(count):
            await asgi_post(app, path, body)
        return time.thread_time() - start

    async def run() -> list:
        ratios = []
        for _ in range(runs):
            base = await timed(paths[0])
            ratios.append(await timed(paths[1]) / base)
        return ratios

    return asyncio.run(run())


def bench_body(report: Report, args) -> None:
    """The single request with its typed body, read and validated once by JsonRoute
    (the model instance handed to FastAPI as it is), against a route that validates
    the raw bytes itself and computes the same, in process, alternating: the time
    ratio: it shows what a typed body costs over validating the bytes by hand (validating
    from bytes is why JsonRoute hands FastAPI a model rather than decoded objects). That
    a large body is validated once is counted by tests/operations/test_body_bounds.py."""
    from schemas import SteadyStateRequest
    from service.evaluate.adapters import steady_state_params
    from service.evaluate.results import steady_state_json
    from service.main import create_app
    from service.settings import Settings

    app = create_app(Settings())

    def single(body) -> bytes:
        vehicle, load = steady_state_params(body.model_dump(exclude_none=True))
        return steady_state_json(vehicle, load, steady_state(vehicle, load))

    _raw_body_route(app, "/bench/raw/steady-state", SteadyStateRequest, single)
    count = 200 if args.tiny else 2_000
    body = orjson.dumps(preset_request("paper-conventional"))
    ratios = in_process_pair_ratios(app, ["/bench/raw/steady-state", "/v1/steady-state"],
                                    body, count, args.runs)
    report.ratio("single request, typed body / raw-body route time", ratios, 1.1,
                 higher=False)


def import_time(code: str) -> float:
    start = time.perf_counter()
    subprocess.run([sys.executable, "-c", code], cwd=ROOT, check=True)
    return time.perf_counter() - start


def bench_startup(report: Report, args) -> None:
    """``import service.main`` over a bare FastAPI app's start-up, both from bytecode:
    the image's install compiles the project's modules as it does FastAPI's, where a
    checkout run with PYTHONDONTWRITEBYTECODE=1 would compile every module's source at
    every start (about 0.3 of the ratio on the 2-core machine)."""
    subprocess.run([sys.executable, "-m", "compileall", "-q", "service", "schemas"],
                   cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    ratios = []
    for _ in range(max(3, args.runs)):
        bare = import_time("import fastapi; fastapi.FastAPI()")
        ours = import_time("import service.main")
        ratios.append(ours / bare)
    report.ratio("start-up: import service.main / bare FastAPI", ratios, 1.5, higher=False)


def bench_studies(report: Report, args) -> None:
    """Populations of designs, in process through the whole app, A and B alternating,
    every request on one event loop (as a server's worker serves them: a new loop per
    request would start a new worker thread for each):
    comfort of many designs in one sweep against one ``/v1/ride`` request each (designs
    per second); the modes of as many in one sweep against one ``/v1/modes`` request
    each (designs per second); a sample of steady-state points against a sweep of as many (time);
    a sensitivity request against the evaluation of its N (D + 2) points alone, in calls of
    the request's sizes (time)."""
    from schemas.points import DesignPoint
    from service.api.ride import EXAMPLES
    from service.evaluate.analyses import evaluate_outputs, plan_outputs
    from service.main import create_app
    from service.settings import Settings
    from service.studies.sensitivity import matrices_per_call

    runner = asyncio.Runner()
    app = create_app(Settings(points_in_flight=10_000_000, request_deadline_seconds=300.0))
    ride_request = EXAMPLES["four-dof"]["value"]
    point = {**preset_request("paper-conventional"), "suspension": ride_request["suspension"],
             "ride": {"road": ride_request["road"], "seats": ride_request["seats"]}}
    designs = 20 if args.tiny else 10_000
    singles = 5 if args.tiny else 200          # /v1/ride requests timed per run
    sweep_body = orjson.dumps({"base": point, "outputs": ["ride.comfort.total"], "axes": [
        {"parameter": "suspension.front.damping", "start": 4000.0, "stop": 12000.0,
         "num": designs}]})

    def one_per_damping(request: dict) -> list[bytes]:
        """``singles`` bodies of ``request``, its front damping over the sweep's range."""
        bodies = []
        for damping in np.linspace(4000.0, 12000.0, singles):
            one = orjson.loads(orjson.dumps(request))
            one["suspension"]["front"]["damping"] = float(damping)
            bodies.append(orjson.dumps(one))
        return bodies

    ride_bodies = one_per_damping(ride_request)

    async def timed(path, bodies, accept):
        start = time.perf_counter()
        for body in bodies:
            await asgi_post_size(app, path, body, accept)
        return time.perf_counter() - start

    def seconds(path, bodies, accept="application/json") -> float:
        return runner.run(timed(path, bodies, accept))

    seconds("/v1/ride", ride_bodies[:1])
    seconds("/v1/sweeps", [orjson.dumps({**orjson.loads(sweep_body), "axes": [
        {"parameter": "suspension.front.damping", "values": [5000.0, 6000.0]}]})])
    def per_design(path, bodies, sweep) -> tuple[list, float, float]:
        """Designs per second of one sweep over those of one request each, per run; and
        the last run's seconds per design of each."""
        ratios = []
        for _ in range(args.runs):
            per_request = seconds(path, bodies) / len(bodies)
            per_point = seconds("/v1/sweeps", [sweep]) / designs
            ratios.append(per_request / per_point)
        return ratios, per_request, per_point

    ratios, per_request, per_design_s = per_design("/v1/ride", ride_bodies, sweep_body)
    report.ratio(f"comfort of {designs} designs: one sweep / one /v1/ride each, designs/s",
                 ratios, 10.0, higher=True)
    report.value("  (target 20x)", f"/v1/ride {per_request * 1000:.2f} ms per design, sweep "
                                  f"{per_design_s * 1000:.2f} ms per design (last run)")

    modes_point = {"vehicle": ride_request["vehicle"], "suspension": ride_request["suspension"]}
    modes_sweep = orjson.dumps({"base": {**point, **modes_point}, "outputs": [
        "modes.bounce.natural_frequency", "modes.pitch.damping_ratio",
        "modes.front_wheel_hop.natural_frequency"], "axes": [
        {"parameter": "suspension.front.damping", "start": 4000.0, "stop": 12000.0,
         "num": designs}]})
    modes_bodies = one_per_damping(modes_point)
    seconds("/v1/modes", modes_bodies[:1])
    ratios, per_request, per_design_s = per_design("/v1/modes", modes_bodies, modes_sweep)
    report.ratio(f"modes of {designs} designs: one sweep / one /v1/modes each, designs/s",
                 ratios, 10.0, higher=True)
    report.value("  (modes)", f"/v1/modes {per_request * 1000:.2f} ms per design, sweep "
                              f"{per_design_s * 1000:.2f} ms per design (last run)")

    count = 1000 if args.tiny else 100_000
    npz = "application/x-npz"
    steady = preset_request("paper-conventional")
    samples_body = orjson.dumps({"base": steady, "sampling": {"method": "sobol", "count": count,
                                                             "seed": 1},
                                 "parameters": [{"parameter": "suspension.front.stiffness",
                                                 "min": 38000.0, "max": 46000.0}]})
    grid_body = orjson.dumps({"base": steady, "axes": [
        {"parameter": "suspension.front.stiffness", "start": 38000.0, "stop": 46000.0,
         "num": count}]})
    seconds("/v1/samples", [samples_body], npz)
    seconds("/v1/sweeps", [grid_body], npz)
    ratios = []
    for _ in range(args.runs):
        grid = seconds("/v1/sweeps", [grid_body], npz)
        sampled = seconds("/v1/samples", [samples_body], npz)
        ratios.append(sampled / grid)
    report.ratio(f"samples of {count} steady states / a sweep of as many, time", ratios, 1.2,
                 higher=False)

    rng = np.random.default_rng(0)

    def sensitivity_ratios(request: dict, parameters: list, outputs: list, n: int) -> list:
        """A sensitivity request's time over its N (D + 2) evaluations alone, per run."""
        body = orjson.dumps({"base": request, "parameters": parameters, "outputs": outputs,
                             "samples": n, "seed": 1})
        base = DesignPoint.model_validate(request).model_dump()
        plan = plan_outputs(base, outputs, lambda i: [i])

        # the N (D + 2) points in calls of the request's sizes: its matrices (A, B, the
        # D matrices A_B) side by side, as many a call as the request evaluates
        matrices = len(parameters) + 2
        group = matrices_per_call(n, len(parameters))
        sizes = [min(group, matrices - first) * n for first in range(0, matrices, group)]

        def evaluations_alone() -> float:
            start = time.perf_counter()
            for size in sizes:
                columns = {p["parameter"]: rng.uniform(p["min"], p["max"], size)
                           for p in parameters}
                evaluate_outputs(base, columns, plan, size)
            return time.perf_counter() - start

        seconds("/v1/sensitivity", [body])
        ratios = []
        for _ in range(args.runs):
            alone = evaluations_alone()
            whole = seconds("/v1/sensitivity", [body])
            ratios.append(whole / alone)
        report.value(f"  ({', '.join(outputs)})", f"request {whole * 1000:.1f} ms, "
                                                  f"evaluations alone {alone * 1000:.1f} ms "
                                                  "(last run)")
        return ratios

    n = 256 if args.tiny else 8192
    parameters = [{"parameter": "suspension.front.derivative", "min": -0.5, "max": 0.5},
                  {"parameter": "suspension.rear.derivative", "min": -0.5, "max": 0.5},
                  {"parameter": "vehicle.cg_height", "min": 0.5, "max": 0.7}]
    ratios = sensitivity_ratios(steady, parameters, ["pitch_deg", "bounce"], n)
    report.ratio(f"sensitivity, {n * (len(parameters) + 2)} evaluations: request / "
                 "evaluations alone", ratios, 1.10, higher=False)

    # Sobol' indices at scale against the same number of points asked as a sample: the
    # indices' own work (the scrambled matrices, the estimators) over the evaluations
    for n in ([2**8] if args.tiny else [2**14, 2**16]):
        points = n * (len(parameters) + 2)
        sensitivity = orjson.dumps({"base": steady, "parameters": parameters,
                                    "outputs": ["pitch_deg", "bounce"], "samples": n,
                                    "seed": 1})
        sample = orjson.dumps({"base": steady, "parameters": parameters,
                               "outputs": ["pitch_deg", "bounce"],
                               "sampling": {"method": "sobol", "count": points, "seed": 1}})
        seconds("/v1/sensitivity", [sensitivity])
        seconds("/v1/samples", [sample], npz)
        ratios = []
        for _ in range(args.runs):
            sampled = seconds("/v1/samples", [sample], npz)
            indices = seconds("/v1/sensitivity", [sensitivity])
            ratios.append(indices / sampled)
        report.ratio(f"sensitivity at N = 2^{n.bit_length() - 1} ({points} evaluations) / "
                     "a sample of as many points (npz), time", ratios, 1.10, higher=False)

    n = 16 if args.tiny else 256
    parameters = [{"parameter": "suspension.front.damping", "min": 4000.0, "max": 12000.0},
                  {"parameter": "suspension.rear.damping", "min": 4000.0, "max": 12000.0}]
    ratios = sensitivity_ratios(point, parameters, ["ride.comfort.total"], n)
    report.ratio(f"ride sensitivity (comfort, 4-DOF), {n * (len(parameters) + 2)} evaluations: "
                 "request / evaluations alone", ratios, 1.10, higher=False)
    runner.close()


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tiny", action="store_true", help="a few seconds; check nothing")
    parser.add_argument("--only", choices=["requests", "batch", "design", "nonlinear", "startup",
                                           "sweep", "ride", "stops", "body", "studies",
                                           "wholecar", "motion"],
                        action="append", help="run only these parts (repeatable)")
    args = parser.parse_args(argv)
    parts = set(args.only or ["requests", "batch", "design", "nonlinear", "startup", "sweep",
                              "ride", "stops", "body", "studies", "wholecar", "motion"])
    args.runs, args.seconds = (1, 1) if args.tiny else (5, 3)
    args.batch, args.sweep = (100, 10_000) if args.tiny else (10_000, 1_000_000)
    report = Report(check=not args.tiny)

    print(f"machine: {os.cpu_count()} cores, python {sys.version.split()[0]}; "
          f"{'tiny mode' if args.tiny else 'full run'}", flush=True)
    objects, columns = batch_bodies(args.batch)
    ports = {name: free_port()
             for name in ("service", "floor", "bare", "route", "logged", "unlogged")}
    service = serve("service.main:app", ports["service"])
    idle_rss = rss_mib(service.pid)
    others = []
    answers_file = Path(tempfile.mkstemp(suffix=".json")[1])
    try:
        answers = {}
        with httpx.Client(base_url=f"http://{LOCALHOST}:{ports['service']}", timeout=120) as c:
            answers["steady"] = len(c.post("/v1/steady-state",
                                           json=preset_request("paper-conventional")).content)
            for name, body in (("batch", objects), ("columns", columns)):
                answers[name] = c.post(f"/v1/steady-state/{name}", content=body,
                                       headers={"content-type": "application/json"}).json()
        answers_file.write_bytes(orjson.dumps(answers))
        floor_env = {"FLOOR_ANSWERS": str(answers_file)}
        others = [serve("bench.floor:app", ports["floor"], floor_env),
                  serve("bench.floor:bare", ports["bare"], floor_env),
                  serve("bench.floor:starlette", ports["route"], floor_env),
                  serve(None, ports["logged"]),
                  serve(None, ports["unlogged"], {"ATTITUDE_ACCESS_LOG": "false"})]
        if "requests" in parts:
            with tempfile.TemporaryDirectory() as tmp:
                bench_requests(report, args, ports, Path(tmp))
        if "batch" in parts:
            bench_batch(report, args, ports)
        if "design" in parts:
            with tempfile.TemporaryDirectory() as tmp:
                bench_design(report, args, ports, Path(tmp))
        if "nonlinear" in parts:
            with tempfile.TemporaryDirectory() as tmp:
                bench_nonlinear(report, args, ports, Path(tmp))
        if "startup" in parts:
            bench_startup(report, args)
            report.value("memory of the service (RSS)", f"idle after start {idle_rss:.1f} MiB, "
                         f"after the runs above {rss_mib(service.pid):.1f} MiB")
    finally:
        for process in (service, *others):
            process.terminate()
        for process in (service, *others):
            try:
                process.wait(timeout=30)
            except subprocess.TimeoutExpired:   # deaf to SIGTERM (compiling): killed
                process.kill()
                process.wait()
        answers_file.unlink()
    if "sweep" in parts:
        bench_sweep(report, args)
    if "ride" in parts:
        bench_ride(report, args)
    if "stops" in parts:
        bench_stops(report, args)
    if "body" in parts:
        bench_body(report, args)
    if "studies" in parts:
        bench_studies(report, args)
    if "wholecar" in parts:
        bench_whole_car(report, args, in_process_ratios)
    if "motion" in parts:
        bench_motion(report, args, asgi_post_size)
    report.summary()
    if report.missed:
        print("missed: " + ", ".join(report.missed))
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
