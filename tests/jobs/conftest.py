"""Fixtures of the jobs tests: an in-process app with its own data directory."""

from __future__ import annotations

import asyncio
import threading
import time

import httpx
import pytest

from service.api.presets import preset_request
from service.main import create_app
from service.settings import Settings


@pytest.fixture
def jobs_app(tmp_path):
    """``make(**settings)``: apps whose jobs live in ``tmp_path``; managers stopped after."""
    apps = []

    def make(**overrides):
        app = create_app(Settings(**{"data_dir": str(tmp_path), **overrides}))
        apps.append(app)
        return app

    yield make
    for app in apps:
        if app.state.jobs is not None:
            app.state.jobs.stop()


@pytest.fixture
def jobs_client(jobs_app):
    """``make(**settings)``: an in-process httpx client of a fresh jobs app."""
    def make(**overrides):
        return httpx.AsyncClient(transport=httpx.ASGITransport(app=jobs_app(**overrides)),
                                 base_url="http://testserver")
    return make


def sweep_body(points_per_axis: int = 10, outputs=None) -> dict:
    body = {"base": preset_request("paper-conventional"),
            "axes": [{"parameter": "longitudinal.force_ratio", "start": 0.5, "stop": 2.0,
                      "num": points_per_axis},
                     {"parameter": "suspension.rear.derivative", "start": -0.5, "stop": 0.5,
                      "num": points_per_axis}]}
    if outputs is not None:
        body["outputs"] = outputs
    return body


ASYNC = {"Prefer": "respond-async"}


async def wait_final(client, location: str, timeout: float = 60.0, headers=None) -> dict:
    """The job's status once final (bounded in time)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        status = (await client.get(location, headers=headers)).json()
        if status["status"] in ("successful", "failed", "dismissed"):
            return status
        await asyncio.sleep(0.05)
    raise AssertionError(f"job {location} not finished in {timeout} s")


class Gate(threading.Event):
    """Set: job chunks run; ``entered`` is set once a chunk waits at the gate."""

    def __init__(self) -> None:
        super().__init__()
        self.entered = threading.Event()


@pytest.fixture
def gate(monkeypatch):
    """A :class:`Gate` that every job chunk waits at (at most 30 s): jobs stay active
    until it is set; set after the test, so that no executor thread stays blocked."""
    from service.jobs import manager as manager_module

    opened = Gate()
    run_chunk = manager_module.run_chunk

    def gated(process_id, piece):
        opened.entered.set()
        opened.wait(30)
        return run_chunk(process_id, piece)

    monkeypatch.setattr(manager_module, "run_chunk", gated)
    yield opened
    opened.set()
