"""Work capped before it is done: a plot's curves."""

from __future__ import annotations

import pytest

from service.api.presets import preset_request
from service.api.sweeps import PLOT_MAX_SERIES


async def test_a_plot_of_thousands_of_curves_is_refused_before_any_drawing(client,
                                                                           monkeypatch):
    """Refused before a point is computed (so before any drawing): counted, not timed."""
    import service.evaluate.sweeps

    computed = []
    compute = service.evaluate.sweeps.sweep_grid
    monkeypatch.setattr(service.evaluate.sweeps, "sweep_grid",
                        lambda *args: computed.append(args) or compute(*args))
    body = {"base": preset_request("paper-conventional"), "x": "longitudinal.force_ratio",
            "y": "pitch", "series": "suspension.rear.derivative", "axes": [
                {"parameter": "longitudinal.force_ratio", "start": 0.5, "stop": 2.0, "num": 2},
                {"parameter": "suspension.rear.derivative", "start": -0.5, "stop": 0.5,
                 "num": 5000}]}
    response = await client.post("/v1/sweeps/plot", json=body)
    assert computed == []
    assert response.status_code == 422
    assert response.json()["errors"][0]["loc"] == ["body", "series"]
    assert f"at most {PLOT_MAX_SERIES} curves" in response.json()["detail"]


@pytest.mark.slow  # a figure of 20 curves
@pytest.mark.filterwarnings("error")          # the legend fits: no tight-layout warning
async def test_a_plot_at_the_curve_cap_is_drawn(client):
    body = {"base": preset_request("paper-conventional"), "x": "longitudinal.force_ratio",
            "y": "pitch", "series": "suspension.rear.derivative", "axes": [
                {"parameter": "longitudinal.force_ratio", "start": 0.5, "stop": 2.0, "num": 2},
                {"parameter": "suspension.rear.derivative", "start": -0.5, "stop": 0.5,
                 "num": PLOT_MAX_SERIES}]}
    response = await client.post("/v1/sweeps/plot", json=body)
    assert response.status_code == 200 and response.headers["content-type"] == "image/svg+xml"
