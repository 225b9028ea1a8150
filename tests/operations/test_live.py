"""The real server: `python -m service` on loopback, driven with httpx."""

from __future__ import annotations

import httpx
import pytest

from service.api.presets import preset_request

pytestmark = pytest.mark.slow  # a live server


def test_live_server_answers_the_readme_example(live_server):
    with httpx.Client(base_url=live_server, timeout=10) as c:
        assert c.get("/healthz").json() == {"status": "ok"}
        preset = c.get("/v1/presets/paper-conventional").json()
        response = c.post("/v1/steady-state", json=preset["request"])
        assert response.status_code == 200
        assert abs(response.json()["pitch"] - -0.068597) < 5e-7
        bad = c.post("/v1/steady-state", content=b"{", headers={"content-type": "application/json"})
        assert bad.status_code == 400
        assert bad.headers["content-type"] == "application/problem+json"


def test_live_batch(live_server):
    items = [preset_request("paper-coupled")] * 50
    response = httpx.post(live_server + "/v1/steady-state/batch", json={"items": items}, timeout=10)
    assert response.status_code == 200
    assert len(response.json()["results"]) == 50
