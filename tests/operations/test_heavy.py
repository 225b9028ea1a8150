"""Heavy traffic against a live `python -m service` with its default settings: admission
by estimated bytes, work stopped when its client leaves, streamed answers and the write
timeout, plots drawn at once; memory and CPU from /proc (loopback, bounded in count).

Latencies are judged against a baseline measured in the same test (the machine is
shared), never against an absolute time.
"""

from __future__ import annotations

import socket
import threading
import time

import httpx
import orjson
import pytest

from service.api.presets import preset_request
from tests.conftest import serving

from .test_hostile import Probe, baseline_latency, tree_memory, worker_cpu

WRITE_TIMEOUT = 2.0
#: The bound of issue 19 on the process tree's peak with default settings [MiB].
TREE_LIMIT_MIB = 1.2 * 1024
#: How much worse /healthz may answer under load than idle [s] (issue 19: 0.25 s).
MARGIN = 0.25

#: A 1 000 x 1 000 grid: 1 M points, a 519 MB JSON answer, 248 MB as npz.
SWEEP = {"base": preset_request("paper-coupled"), "axes": [
    {"parameter": "longitudinal.force_ratio", "start": 0.5, "stop": 2.0, "num": 1000},
    {"parameter": "suspension.rear.derivative", "start": -0.5, "stop": 0.5, "num": 1000}]}
POINTS = 1_000_000


def with_curve(body: dict, points: int) -> dict:
    """``body`` (a sweep) with a front spring curve of ``points`` breakpoints."""
    body = orjson.loads(orjson.dumps(body))
    front = body["base"]["suspension"]["front"]
    front.pop("stiffness", None)
    below = min(50, points // 3)            # (0, 0) among the first 100 breakpoints
    deflection = [0.3 * (i - below) / points for i in range(points)]
    front["spring_curve"] = {"deflection": deflection,
                             "force": [42000.0 * d * (1 + 10 * d * d) for d in deflection]}
    return body


@pytest.fixture(scope="module")
def service():
    """The service with its default settings, but for a short write timeout."""
    with serving(write_timeout_seconds=WRITE_TIMEOUT) as live:
        yield live


def test_three_concurrent_million_point_npz_sweeps_stay_under_the_bound(service):
    """Admission charges an npz sweep what it costs in bytes (the format's per-column
    cost), so three 1 M-point npz sweeps at once either fit the budget or wait and get a
    503 with Retry-After: the process tree stays under the bound."""
    url, process = service
    results = []

    def one():
        with httpx.Client(timeout=300) as client:
            response = client.post(url + "/v1/sweeps", json=SWEEP,
                                   headers={"Accept": "application/x-npz"})
            results.append((response.status_code, response.headers.get("retry-after"),
                            len(response.content)))

    threads = [threading.Thread(target=one) for _ in range(3)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(timeout=300)
    peak = tree_memory(process)["peak"] / 1024
    statuses = [status for status, _, _ in results]
    assert len(results) == 3 and set(statuses) <= {200, 503}, statuses
    assert statuses.count(200) >= 1
    assert all(retry is not None for status, retry, _ in results if status == 503)
    assert peak < TREE_LIMIT_MIB, peak


def test_a_sweep_over_a_long_curve_leaves_the_probe_alone(service):
    """A sweep over a long spring curve is heavy work, so it runs off the event loop:
    /healthz keeps answering within the margin while it computes. The sweep (1 000
    ratios, a 3 000-point curve) is large enough that the probe polls /healthz several
    times while it runs, which a smaller one would not guarantee."""
    url, process = service
    body = with_curve(SWEEP, 3000)
    body["axes"] = [{"parameter": "longitudinal.force_ratio", "start": 0.5, "stop": 2.0,
                     "num": 1000}]
    baseline = baseline_latency(url)
    with Probe(url) as probe:
        response = httpx.post(url + "/v1/sweeps", json=body, timeout=300)
    assert response.status_code == 200, response.text[:300]
    assert response.json()["size"] == 1000
    assert probe.count >= 3 and probe.worst < baseline + MARGIN, (probe.worst, baseline)
    assert tree_memory(process)["peak"] / 1024 < TREE_LIMIT_MIB


def test_a_sweep_whose_client_left_stops_computing(service):
    """Work whose client has left stops at its next chunk: the worker's CPU returns to
    idle within a second, the request is counted as 499 and its memory released."""
    url, process = service
    body = with_curve(SWEEP, 21)
    port = int(url.rsplit(":", 1)[1])
    data = orjson.dumps(body)
    idle_start = worker_cpu(process)
    time.sleep(1.0)
    idle = worker_cpu(process) - idle_start            # CPU of an idle second
    sock = socket.create_connection(("127.0.0.1", port))
    sock.sendall(b"POST /v1/sweeps HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                 b"Content-Length: %d\r\n\r\n" % len(data) + data)
    busy_start = worker_cpu(process)
    while worker_cpu(process) - busy_start < 0.5:       # the work is under way
        time.sleep(0.05)
    sock.close()
    time.sleep(1.0)                                     # within 1 s of the client leaving
    after = worker_cpu(process)
    time.sleep(1.0)
    assert worker_cpu(process) - after < idle + 0.2, (idle, worker_cpu(process) - after)
    metrics = httpx.get(url + "/metrics").text
    assert 'route="/v1/sweeps",status="499"' in metrics
    assert "admission_bytes_in_flight 0.0" in metrics


def test_eight_concurrent_plots_all_answer(service):
    """Concurrent plots are drawn one at a time, because matplotlib's mathtext parser is
    not thread-safe: eight at once all answer 200 with their figure."""
    url, _ = service
    car = preset_request("paper-conventional")
    body = {"vehicle": car["vehicle"], "suspension": car["suspension"],
            "road": {"speed": 20.0, "class": "C"},
            "frequencies": {"start": 0.5, "stop": 50.0, "num": 100}}
    statuses = []

    def one(i):
        accept = "image/png" if i % 2 else "image/svg+xml"
        with httpx.Client(timeout=600) as client:
            try:
                response = client.post(url + "/v1/ride", json=body,
                                       headers={"Accept": accept})
            except httpx.HTTPError as exc:
                statuses.append((repr(exc), accept))
                return
            statuses.append((response.status_code, response.headers["content-type"]))

    threads = [threading.Thread(target=one, args=(i,)) for i in range(8)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(timeout=600)
    assert sorted(statuses) == sorted([(200, "image/png")] * 4
                                      + [(200, "image/svg+xml")] * 4), statuses


def test_clients_that_never_read_are_cut_off_by_the_write_timeout(service):
    """A client that never reads its answer is cut off at the write timeout and its
    memory released, so three of them with 1 M-point answers cannot pin the worker's
    memory for as long as they stay connected."""
    url, process = service
    port = int(url.rsplit(":", 1)[1])
    body = orjson.dumps(SWEEP)
    request = (b"POST /v1/sweeps HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
               b"Content-Length: %d\r\n\r\n" % len(body)) + body
    sockets = []
    for _ in range(3):
        sock = socket.create_connection(("127.0.0.1", port))
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 65536)
        sock.sendall(request)
        sockets.append(sock)
    try:
        before = _count(httpx.get(url + "/metrics").text)
        closed = time.monotonic() + 120
        while time.monotonic() < closed:           # the answers start, then stall
            metrics = httpx.get(url + "/metrics").text
            if _count(metrics) >= before + 3:
                break
            time.sleep(0.5)
        assert _count(metrics) >= before + 3
        # the memory held for them is released: nothing left in flight
        assert "admission_bytes_in_flight 0.0" in metrics
        assert tree_memory(process)["peak"] / 1024 < TREE_LIMIT_MIB
    finally:
        for sock in sockets:
            sock.close()


def _count(metrics: str) -> float:
    """Sweeps answered 499 so far."""
    for line in metrics.splitlines():
        if line.startswith('http_requests_total{method="POST",route="/v1/sweeps",'
                           'status="499"}'):
            return float(line.rsplit(" ", 1)[1])
    return 0.0


def test_a_million_row_column_request_does_not_block_the_probe(service):
    """A column request of many rows is computed off the event loop, so /healthz keeps
    answering within the margin while it runs. Here 500 000 rows."""
    url, _ = service
    body = preset_request("paper-conventional")
    body["longitudinal"]["force_ratio"] = [1.5] * (POINTS // 2)
    baseline = baseline_latency(url)
    with Probe(url) as probe:
        response = httpx.post(url + "/v1/steady-state/columns", content=orjson.dumps(body),
                              headers={"Content-Type": "application/json"}, timeout=300)
    assert response.status_code == 200
    assert response.json()["size"] == POINTS // 2
    assert probe.worst < baseline + MARGIN, (probe.worst, baseline)
