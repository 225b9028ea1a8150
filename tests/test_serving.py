"""`python -m service` as a live process: configuration, drain and graceful shutdown."""

from __future__ import annotations

import json
import signal
import threading
import time

import httpx

from service.api.presets import preset_request
from service.server import config
from service.settings import Settings

from .conftest import free_port, start_service, wait_until_up


def test_uvicorn_configuration():
    cfg = config(Settings(workers=3, port=9123))
    assert (cfg.loop, cfg.http, cfg.workers, cfg.port) == ("uvloop", "httptools", 3, 9123)
    assert cfg.timeout_keep_alive == 75 and cfg.timeout_graceful_shutdown == 20
    assert cfg.access_log is False          # the service writes its own JSON access log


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
