"""Heavy traffic against a live `python -m service`: admission control, streamed
answers and the write timeout, measured from /proc (loopback, bounded in count)."""

from __future__ import annotations

import socket
import threading
import time

import httpx
import orjson
import pytest

from service.api.presets import preset_request
from service.api.results import OUTPUTS

from .conftest import serving
from .test_hostile import Probe, worker_memory

BUDGET = 2_000_000
WRITE_TIMEOUT = 2.0

#: A 1 000 x 1 000 grid: 1 M points, a 386 MB JSON answer.
SWEEP = {"base": preset_request("paper-coupled"), "axes": [
    {"parameter": "longitudinal.force_ratio", "start": 0.5, "stop": 2.0, "num": 1000},
    {"parameter": "suspension.rear.derivative", "start": -0.5, "stop": 0.5, "num": 1000}]}
POINTS = 1_000_000


@pytest.fixture(scope="module")
def service():
    with serving(points_in_flight=BUDGET, admission_wait_seconds=5,
                 write_timeout_seconds=WRITE_TIMEOUT) as live:
        yield live


def in_flight_bound_mb(points: int) -> float:
    """Peak memory of ``points`` in flight [MB]: every answer column (the outputs and
    the two swept parameters) as float64, half as much again for the model's
    temporaries, and 64 MB for bodies, blocks being written and the allocator."""
    return points * (len(OUTPUTS) + 2) * 8 * 1.5 / 1e6 + 64


def test_four_concurrent_million_point_sweeps_under_a_two_million_budget(service):
    """Before: x1/2/3/4 peaked at 620/1 053/1 487/1 920 MB, nothing bounded them."""
    url, process = service
    idle = worker_memory(process)["VmRSS"] / 1024
    results = []

    def one():
        with httpx.Client(timeout=120) as client:
            response = client.post(url + "/v1/sweeps", json=SWEEP)
            results.append((response.status_code, response.headers.get("retry-after"),
                            response.content))

    threads = [threading.Thread(target=one) for _ in range(4)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(timeout=180)
    peak = worker_memory(process)["VmHWM"] / 1024
    statuses = [status for status, _, _ in results]
    assert len(results) == 4 and set(statuses) <= {200, 503}, statuses
    assert statuses.count(200) >= 2
    assert all(retry is not None for status, retry, _ in results if status == 503)
    assert peak - idle < in_flight_bound_mb(BUDGET), (peak, idle)
    answer = orjson.loads(next(content for status, _, content in results if status == 200))
    assert answer["size"] == POINTS and len(answer["columns"]["pitch"]) == POINTS
    assert in_flight_bound_mb(BUDGET) + idle < 1500   # the Deployment's 1 536 MiB holds


def test_clients_that_never_read_are_cut_off_by_the_write_timeout(service):
    """Before: three clients that never read a 1 M-point answer pinned 1.4 GB for as
    long as they stayed connected."""
    url, process = service
    port = int(url.rsplit(":", 1)[1])
    body = orjson.dumps(SWEEP)
    request = (b"POST /v1/sweeps HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
               b"Content-Length: %d\r\n\r\n" % len(body)) + body
    before = worker_memory(process)["VmRSS"] / 1024
    sockets = []
    for _ in range(3):
        sock = socket.create_connection(("127.0.0.1", port))
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 65536)
        sock.sendall(request)
        sockets.append(sock)
    try:
        closed = time.monotonic() + 60
        with Probe(url) as probe:
            while time.monotonic() < closed:           # the answers start, then stall
                metrics = httpx.get(url + "/metrics").text
                if 'route="/v1/sweeps",status="499"} 3.0' in metrics:
                    break
                time.sleep(0.5)
        assert 'route="/v1/sweeps",status="499"} 3.0' in metrics
        assert probe.worst < 1.0
        # the memory held for them is released: all three sweeps no longer in flight,
        # less than one sweep's worth left over (three were pinned before)
        assert "admission_points_in_flight 0.0" in metrics
        rss = worker_memory(process)["VmRSS"] / 1024
        assert rss - before < in_flight_bound_mb(POINTS), (rss, before)
    finally:
        for sock in sockets:
            sock.close()


def test_a_million_row_column_request_does_not_block_the_probe(service):
    """Before: /v1/steady-state/columns with 1 M rows ran on the event loop (/healthz
    waited 1.5 s)."""
    url, _ = service
    body = preset_request("paper-conventional")
    body["longitudinal"]["force_ratio"] = [1.5] * POINTS
    with Probe(url) as probe:
        response = httpx.post(url + "/v1/steady-state/columns", content=orjson.dumps(body),
                              headers={"Content-Type": "application/json"}, timeout=120)
    assert response.status_code == 200
    assert response.json()["size"] == POINTS
    assert probe.worst < 0.5, probe.worst
