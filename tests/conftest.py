"""Shared fixtures: the app in-process (httpx over ASGI) and a live uvicorn server."""

from __future__ import annotations

import os
import socket
import subprocess
import sys
import time

import httpx
import pytest

from service.main import create_app
from service.settings import Settings


@pytest.fixture
def make_app():
    """Build an app with settings overridden by keyword."""
    return lambda **overrides: create_app(Settings(**overrides))


@pytest.fixture
async def client(make_app):
    app = make_app()
    async with httpx.AsyncClient(transport=httpx.ASGITransport(app=app),
                                 base_url="http://testserver") as c:
        yield c


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_until_up(url: str, process: subprocess.Popen, timeout: float = 30.0) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if process.poll() is not None:
            raise RuntimeError(f"server exited with {process.returncode}")
        try:
            if httpx.get(url + "/healthz", timeout=1.0).status_code == 200:
                return
        except httpx.HTTPError:
            time.sleep(0.1)
    raise RuntimeError("server did not answer /healthz in time")


@pytest.fixture(scope="session")
def live_server():
    """Base URL of `python -m service` serving on a free loopback port."""
    port = free_port()
    env = {**os.environ, "ATTITUDE_HOST": "127.0.0.1", "ATTITUDE_PORT": str(port),
           "ATTITUDE_LOG_LEVEL": "warning", "ATTITUDE_DRAIN_SECONDS": "0"}
    process = subprocess.Popen([sys.executable, "-m", "service"], env=env)
    url = f"http://127.0.0.1:{port}"
    try:
        wait_until_up(url, process)
        yield url
    finally:
        process.terminate()
        process.wait(timeout=30)
