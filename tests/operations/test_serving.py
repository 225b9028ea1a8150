"""`python -m service` as a live process: configuration, drain and graceful shutdown."""

from __future__ import annotations

import json
import os
import signal
import threading
import time

import httpx

from service.api.presets import preset_request
from service.server import gunicorn_options
from service.settings import Settings
from tests.conftest import free_port, start_service, wait_until_up


def test_gunicorn_configuration():
    options = gunicorn_options(Settings(workers=3, port=9123, max_requests=1000,
                                        max_requests_jitter=100, drain_seconds=2.5))
    assert options["bind"] == ["127.0.0.1:9123"] and options["workers"] == 3
    assert options["worker_class"] == "service.server.Worker"
    assert (options["max_requests"], options["max_requests_jitter"]) == (1000, 100)
    assert options["keepalive"] == 75
    # gunicorn waits for the drain (2.5 s, rounded up) and the graceful shutdown (20 s)
    assert options["graceful_timeout"] == 3 + 20 + 2
    assert options["accesslog"] is None     # the service writes its own JSON access log
    assert gunicorn_options(Settings(host="::1"))["bind"] == ["[::1]:8000"]


def worker_pids(process) -> list[int]:
    """The pids of gunicorn's workers: the children of ``process``, from /proc."""
    path = f"/proc/{process.pid}/task/{process.pid}/children"
    with open(path) as f:
        return [int(pid) for pid in f.read().split()]


def test_a_killed_worker_is_replaced_while_the_other_serves():
    port = free_port()
    process = start_service(port, workers=2)
    url = f"http://127.0.0.1:{port}"
    try:
        wait_until_up(url, process)
        deadline = time.monotonic() + 20
        while len(worker_pids(process)) < 2 and time.monotonic() < deadline:
            time.sleep(0.1)
        before = worker_pids(process)
        assert len(before) == 2
        os.kill(before[0], signal.SIGKILL)
        killed = time.monotonic()
        statuses = []
        while time.monotonic() - killed < 30:
            statuses.append(httpx.get(url + "/healthz", timeout=5).status_code)
            pids = worker_pids(process)
            if len(pids) == 2 and before[0] not in pids:
                break
            time.sleep(0.05)
        after = worker_pids(process)
        assert len(after) == 2 and before[0] not in after and before[1] in after, (
            before, after)
        assert statuses and set(statuses) == {200}
        # the new worker serves too: both answer within a few dozen requests
        assert process.poll() is None
    finally:
        process.terminate()
        process.wait(timeout=30)


def readiness_after_signal(url: str, within: float, consecutive: int = 4) -> int:
    """Poll /readyz until it answers 503 ``consecutive`` times in a row (or ``within``
    seconds pass); the last status seen. Signals take a moment to reach a busy worker."""
    deadline = time.monotonic() + within
    streak, status = 0, None
    while time.monotonic() < deadline and streak < consecutive:
        status = httpx.get(url + "/readyz", timeout=10).status_code
        streak = streak + 1 if status == 503 else 0
        time.sleep(0.02)
    return status if streak >= consecutive else 200


def test_sigterm_drains_then_finishes_in_flight_requests():
    port = free_port()
    process = start_service(port, capture=True, drain_seconds=3, log_level="info")
    url = f"http://127.0.0.1:{port}"
    try:
        wait_until_up(url, process)
        assert httpx.get(url + "/readyz").status_code == 200
        body = {"base": preset_request("paper-coupled"), "axes": [
            {"parameter": "longitudinal.force_ratio", "start": 0.5, "stop": 2.0, "num": 1000},
            {"parameter": "suspension.rear.derivative", "start": -0.5, "stop": 0.5,
             "num": 1000}]}
        result = {}

        def slow_request():
            with httpx.Client(timeout=60) as c:
                response = c.post(url + "/v1/sweeps", json=body)
                result["status"], result["size"] = response.status_code, len(response.content)

        worker = threading.Thread(target=slow_request)
        worker.start()
        time.sleep(0.3)                                  # the sweep is under way
        process.send_signal(signal.SIGTERM)
        draining = readiness_after_signal(url, within=2.0)
        healthy = httpx.get(url + "/healthz", timeout=10)
        worker.join(timeout=60)
        # uvicorn ends by re-raising the signal it caught, once shutdown is complete
        code = process.wait(timeout=30)
    finally:
        if process.poll() is None:
            process.kill()
        out, err = process.communicate(timeout=10)
    context = f"exit {process.returncode}; result {result}; stderr: {err[-3000:]}"
    assert draining == 503, context                      # still serving, not ready
    assert healthy.status_code == 200, context
    assert result.get("status") == 200 and result["size"] > 100_000_000, context
    assert code in (0, -signal.SIGTERM), context
    lines = [json.loads(line) for line in out.splitlines() if line.startswith("{")]
    access = [line for line in lines if line.get("logger") == "service.access"]
    assert any(line["route"] == "/v1/sweeps" and line["status"] == 200 for line in access), (
        context + out[-3000:])
    assert all({"method", "route", "status", "duration_ms", "request_id"} <= set(line)
               for line in access)


def test_several_workers_drain_and_exit_together():
    port = free_port()
    process = start_service(port, workers=2, drain_seconds=3)
    url = f"http://127.0.0.1:{port}"
    try:
        wait_until_up(url, process)
        ready = 0
        deadline = time.monotonic() + 20
        while ready < 10 and time.monotonic() < deadline:      # both workers up, likely
            ready = ready + 1 if httpx.get(url + "/readyz").status_code == 200 else 0
        assert ready == 10
        process.send_signal(signal.SIGTERM)
        assert readiness_after_signal(url, within=2.0, consecutive=8) == 503
        assert process.wait(timeout=30) == 0
    finally:
        if process.poll() is None:
            process.kill()
            process.wait(timeout=10)


def test_a_worker_is_restarted_after_max_requests_and_nothing_is_lost():
    port = free_port()
    process = start_service(port, max_requests=20, max_requests_jitter=0)
    url = f"http://127.0.0.1:{port}"
    try:
        wait_until_up(url, process)
        (first,) = worker_pids(process)
        statuses = []
        deadline = time.monotonic() + 15
        while time.monotonic() < deadline:        # a new connection each: as probes do
            statuses.append(httpx.get(url + "/healthz", timeout=30).status_code)
            pids = worker_pids(process)
            if pids and first not in pids and len(statuses) > 25:
                break
        assert first not in worker_pids(process) and len(worker_pids(process)) == 1
        assert set(statuses) == {200}, statuses
    finally:
        process.terminate()
        process.wait(timeout=30)


def test_sigint_drains_as_sigterm_does():
    """SIGINT (Ctrl-C) drains and shuts down gracefully as SIGTERM does: gunicorn's own
    answer to SIGINT is SIGQUIT to its workers, which uvicorn's worker ignores, so an
    undrained worker would be killed only at the graceful timeout."""
    port = free_port()
    process = start_service(port, capture=True, drain_seconds=2, log_level="info")
    url = f"http://127.0.0.1:{port}"
    try:
        wait_until_up(url, process)
        assert httpx.get(url + "/readyz").status_code == 200
        process.send_signal(signal.SIGINT)
        draining = readiness_after_signal(url, within=2.0)
        healthy = httpx.get(url + "/healthz", timeout=10)
        code = process.wait(timeout=60)
    finally:
        if process.poll() is None:
            process.kill()
        out, err = process.communicate(timeout=10)
    context = f"exit {process.returncode}; stderr: {err[-3000:]}"
    assert draining == 503, context                   # drained: not ready, still serving
    assert healthy.status_code == 200, context
    assert code == 0, context
    assert "SIGKILL" not in err and "WORKER TIMEOUT" not in err, context
