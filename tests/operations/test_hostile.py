"""Hostile traffic against a live `python -m service` on loopback: slow and oversized
request heads, slow bodies, too many connections (see service/connections.py).

Each test bounds its own count of sockets and its time: the deadlines are set short
(head 2 s, body 3 s) so that the whole file sleeps for seconds, not minutes. Latencies
are judged against a baseline measured in the same test (the machine is shared), never
against an absolute time.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import socket
import threading
import time

import httpx
import pytest

from tests.conftest import serving

HEAD_TIMEOUT, BODY_TIMEOUT = 2.0, 3.0
MAX_CONNECTIONS = 40


#: Bodies up to 12 MiB here, so that 1 M distinct keys fit in one.
MAX_BODY = 12 * 2**20


@pytest.fixture(scope="module")
def service():
    """(base URL, gunicorn's process) of a live service with short deadlines."""
    with serving(head_timeout_seconds=HEAD_TIMEOUT, body_timeout_seconds=BODY_TIMEOUT,
                 max_connections=MAX_CONNECTIONS, max_body_bytes=MAX_BODY) as live:
        yield live


@pytest.fixture(scope="module")
def server(service):
    return service[0]


def _worker_pid(process) -> int:
    with open(f"/proc/{process.pid}/task/{process.pid}/children") as f:
        (pid,) = f.read().split()
    return int(pid)


def _status(pid: int) -> dict[str, int]:
    with open(f"/proc/{pid}/status") as f:
        return {k: int(v.split()[0]) for k, v in (line.split(":", 1) for line in f)
                if k in ("VmRSS", "VmHWM")}


def worker_memory(process) -> dict[str, int]:
    """VmRSS and VmHWM (peak) of the one worker of gunicorn's ``process`` [kB]."""
    return _status(_worker_pid(process))


def tree_memory(process) -> dict[str, int]:
    """The process tree's memory [kB]: ``rss`` now and ``peak`` (the worker's peak plus
    gunicorn's resident size: the master does not grow while serving)."""
    master, worker = _status(process.pid), worker_memory(process)
    return {"rss": master["VmRSS"] + worker["VmRSS"],
            "peak": master["VmRSS"] + worker["VmHWM"]}


def worker_cpu(process) -> float:
    """CPU time (user + system) the worker has used [s], from /proc."""
    with open(f"/proc/{_worker_pid(process)}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def baseline_latency(url: str, count: int = 20) -> float:
    """The worst of ``count`` /healthz round trips of an idle service [s]: what a probe
    under load is compared with."""
    worst = 0.0
    with httpx.Client(timeout=30) as client:
        for _ in range(count):
            start = time.perf_counter()
            client.get(url + "/healthz")
            worst = max(worst, time.perf_counter() - start)
            time.sleep(0.01)
    return worst


#: How much worse /healthz may answer under attack than idle [s].
MARGIN = 0.25


def _port(url: str) -> int:
    return int(url.rsplit(":", 1)[1])


def _connect(url: str) -> socket.socket:
    sock = socket.create_connection(("127.0.0.1", _port(url)), timeout=30)
    return sock


def _read_all(sock: socket.socket) -> bytes:
    chunks = []
    while True:
        try:
            chunk = sock.recv(65536)
        except (ConnectionResetError, TimeoutError):
            break
        if not chunk:
            break
        chunks.append(chunk)
    return b"".join(chunks)


def _status_and_body(raw: bytes) -> tuple[int, dict, bytes]:
    head, _, body = raw.partition(b"\r\n\r\n")
    lines = head.decode().split("\r\n")
    headers = dict(line.lower().split(": ", 1) for line in lines[1:])
    return int(lines[0].split()[1]), headers, body


def healthz_seconds(url: str, tries: int = 3) -> float:
    """The best of ``tries`` /healthz round trips [s]: a stalled loop makes every one
    slow, a busy machine only some."""
    best = math.inf
    for _ in range(tries):
        start = time.perf_counter()
        assert httpx.get(url + "/healthz", timeout=10).status_code == 200
        best = min(best, time.perf_counter() - start)
    return best


@pytest.mark.parametrize("size,status", [(60 * 1024, 200), (100 * 1000, 431),
                                         (200 * 1000, 431)])
def test_the_head_cap_is_64_kib_even_when_the_head_arrives_at_once(server, size, status):
    """The cap holds for a head that arrives in one write: httptools parses a whole
    write before the cap can be checked, so the check must count what that write
    brought, not only what earlier reads did."""
    head = b"GET /healthz HTTP/1.1\r\nHost: x\r\nX-Big: " + b"a" * size + b"\r\n\r\n"
    sock = _connect(server)
    with contextlib.suppress(BrokenPipeError, ConnectionResetError):
        sock.sendall(head)
    # the server may have answered and closed already (ENOTCONN): its answer is still read
    with contextlib.suppress(OSError):
        sock.shutdown(socket.SHUT_WR)
    answer = _read_all(sock)
    sock.close()
    assert answer.startswith(b"HTTP/1.1 %d " % status), answer[:200]


def test_an_oversized_head_gets_a_431_after_reading_little_of_it(server):
    """A 100 MB header is refused once past the cap: the server stops reading it,
    answers 431 and keeps answering the probe, rather than reading (and holding) it all."""
    baseline = baseline_latency(server)
    sock = _connect(server)
    sent, block = 0, b"a" * 65536
    sock.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\nX-Big: ")
    try:
        while sent < 100 * 2**20:
            sock.sendall(block)
            sent += len(block)
    except (BrokenPipeError, ConnectionResetError):
        pass
    raw = _read_all(sock)
    sock.close()
    # the server stops after the cap (64 KiB) plus what the socket buffers hold
    assert sent < 16 * 2**20, sent
    status, headers, body = _status_and_body(raw)
    assert status == 431 and headers["content-type"] == "application/problem+json"
    assert json.loads(body)["status"] == 431
    assert healthz_seconds(server) < baseline + MARGIN


def test_three_oversized_heads_at_once_do_not_stall_the_probe(server):
    """Three 100 MB headers at once leave /healthz within the margin of its baseline:
    each is cut off at the cap, so the event loop is not kept busy reading them."""
    def flood():
        sock = _connect(server)
        sock.sendall(b"GET / HTTP/1.1\r\nX: ")
        try:
            for _ in range(1600):         # 100 MB, if the server kept reading
                sock.sendall(b"a" * 65536)
        except (BrokenPipeError, ConnectionResetError):
            pass
        sock.close()

    baseline = baseline_latency(server)
    threads = [threading.Thread(target=flood) for _ in range(3)]
    for thread in threads:
        thread.start()
    worst = max(healthz_seconds(server) for _ in range(10))
    for thread in threads:
        thread.join(timeout=30)
    assert not any(thread.is_alive() for thread in threads)
    assert worst < baseline + MARGIN, (worst, baseline)


def _trickle(url: str, first: bytes, byte: bytes, period: float, limit: float):
    """Send ``first``, then ``byte`` every ``period`` s; (seconds until the server
    closed the connection, what it answered)."""
    sock = _connect(url)
    sock.settimeout(period)
    start = time.monotonic()
    sock.sendall(first)
    answer = b""
    while time.monotonic() - start < limit:
        try:
            chunk = sock.recv(65536)
            if not chunk:
                break
            answer += chunk
        except TimeoutError:
            try:
                sock.sendall(byte)
            except (BrokenPipeError, ConnectionResetError):
                break
        except ConnectionResetError:
            break
    sock.close()
    return time.monotonic() - start, answer


def test_heads_sent_a_byte_at_a_time_are_closed_at_the_deadline(server):
    """Slow-loris heads: a head that trickles in is closed with a 408 at the head
    deadline however often its bytes come, so such sockets cannot pile up. Here 20 of
    them, a byte every 0.5 s, against a 2 s deadline."""
    results = [None] * 20

    def one(i):
        results[i] = _trickle(server, b"GET /healthz HTTP/1.1\r\n", b"X", 0.5, limit=20)

    baseline = baseline_latency(server)
    threads = [threading.Thread(target=one, args=(i,)) for i in range(20)]
    for thread in threads:
        thread.start()
    assert healthz_seconds(server) < baseline + MARGIN   # the probe is answered meanwhile
    for thread in threads:
        thread.join(timeout=30)
    for seconds, answer in results:
        # closed by the server's deadline, not before it, and not by the client's limit
        assert seconds > HEAD_TIMEOUT - 0.1, seconds
        assert answer.startswith(b"HTTP/1.1 408 "), answer[:100]


def test_a_connection_that_never_sends_is_closed_at_the_head_deadline(server):
    seconds, answer = _trickle(server, b"", b"", 30, limit=20)
    assert seconds > HEAD_TIMEOUT - 0.1
    assert answer.startswith(b"HTTP/1.1 408 ")


def test_bodies_sent_at_ten_bytes_a_second_are_closed_at_the_deadline(server):
    """Bodies that trickle in at 10 B/s are closed at the body deadline, so a slow
    upload cannot hold a connection (and its worker's memory) indefinitely."""
    results = [None] * 10
    head = (b"POST /v1/steady-state HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
            b"Content-Length: 5000\r\n\r\n{")

    def one(i):
        results[i] = _trickle(server, head, b" ", 0.1, limit=20)

    threads = [threading.Thread(target=one, args=(i,)) for i in range(10)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(timeout=30)
    for seconds, answer in results:
        assert seconds > BODY_TIMEOUT - 0.1, seconds
        assert answer.startswith(b"HTTP/1.1 408 "), answer[:100]
    metrics = httpx.get(server + "/metrics").text
    # the application saw a client disconnect, not an error of its own
    assert 'status="500"' not in metrics
    assert 'route="/v1/steady-state",status="499"} 10.0' in metrics
    assert 'http_connections_closed_total{reason="body_timeout"} 10.0' in metrics
    assert 'http_connections_closed_total{reason="head_timeout"}' in metrics


def test_over_the_connection_cap_a_request_gets_a_clear_503(server):
    idle = [_connect(server) for _ in range(MAX_CONNECTIONS)]
    try:
        time.sleep(0.2)
        response = httpx.get(server + "/healthz", timeout=10)
        assert response.status_code == 503
        assert response.headers["content-type"] == "application/problem+json"
        assert response.headers["retry-after"] == "1"
        assert response.headers["connection"] == "close"
        assert "connections" in response.json()["detail"]
    finally:
        for sock in idle:
            sock.close()
    time.sleep(0.2)
    assert httpx.get(server + "/healthz", timeout=10).status_code == 200


def test_aborted_uploads_are_counted_as_client_closed_not_500(server):
    """Uploads the client aborts are counted as 499 (client closed), not as server
    errors: the client went away; the server did not fail."""
    head = (b"POST /v1/sweeps HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
            b"Content-Length: 100000\r\n\r\n" + b"{" + b" " * 5000)
    for _ in range(50):
        sock = _connect(server)
        sock.sendall(head)
        sock.close()
    time.sleep(0.5)
    metrics = httpx.get(server + "/metrics").text
    assert 'route="/v1/sweeps",status="499"} 50.0' in metrics
    assert 'status="500"' not in metrics


class Probe:
    """/healthz polled every 20 ms in a thread while something else runs; the worst
    latency seen [s]. Entering waits for the first answer, so the probe is polling before
    the load starts."""

    def __init__(self, url: str) -> None:
        self.url, self.worst, self.stop = url, 0.0, threading.Event()
        self.count = 0
        self.started = threading.Event()
        self.thread = threading.Thread(target=self.run)

    def run(self) -> None:
        with httpx.Client(timeout=30) as client:
            while not self.stop.is_set():
                start = time.perf_counter()
                client.get(self.url + "/healthz")
                self.worst = max(self.worst, time.perf_counter() - start)
                self.count += 1
                self.started.set()
                time.sleep(0.02)

    def __enter__(self):
        self.thread.start()
        self.started.wait(timeout=30)
        return self

    def __exit__(self, *exc) -> None:
        self.stop.set()
        self.thread.join(timeout=30)


def _numbers(count: int) -> bytes:
    return b",".join([b"0"] * count)


#: (route, body) of issue 16's three bodies, each with millions of errors: validated whole,
#: each would take seconds and gigabytes, so each must get a bounded 422 (at most 100
#: errors, a few copies of the body in memory) with the probe answered meanwhile.
BAD_BODIES = {
    "4 M zeros as items (8 MB)": ("/v1/steady-state/batch",
                                  b'{"items":[' + _numbers(4 * 2**20 - 8) + b"]}"),
    "1 M unknown keys": ("/v1/steady-state",
                         b"{" + b",".join(b'"k%d":0' % i for i in range(10**6)) + b"}"),
    "[0] * 1 M (2 MB)": ("/v1/steady-state/batch", b"[" + _numbers(10**6) + b"]"),
}


@pytest.mark.parametrize("name", BAD_BODIES)
def test_a_body_with_millions_of_errors_is_a_quick_bounded_422(service, name):
    url, process = service
    route, body = BAD_BODIES[name]
    assert len(body) <= MAX_BODY
    before = worker_memory(process)
    baseline = baseline_latency(url)
    with Probe(url) as probe:
        response = httpx.post(url + route, content=body,
                              headers={"Content-Type": "application/json"}, timeout=60)
    after = worker_memory(process)
    problem = response.json()
    assert response.status_code == 422, problem
    assert 1 <= len(problem["errors"]) <= 100 and problem["error_count"] >= len(problem["errors"])
    assert probe.worst < baseline + 1.0, (probe.worst, baseline)
    # the peak grows by at most a few copies of the body: its bytes, their parse into
    # Python objects (8 B per list slot, ~100 B per key) and the problem; never GBs
    growth_mb = (after["VmHWM"] - before["VmRSS"]) / 1024
    assert growth_mb < 400, (growth_mb, before, after)
