"""GET /v1/paper/study and /v1/paper/figures/{n}."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import pytest

from service.api.presets import preset_request


async def test_study_has_90_cases_equal_to_the_steady_state_endpoint(client):
    response = await client.get("/v1/paper/study")
    assert response.status_code == 200
    study = response.json()
    assert study["assumptions"]["longitudinal_force"] == -9000.0
    assert "Fx1/Fx2" in study["assumptions"]["force_ratio_definition"]
    cases = study["cases"]
    assert len(cases) == 90
    assert {(c["system"], c["force_ratio"], c["front_derivative"], c["rear_derivative"])
            for c in cases} == {(s, r, f, b) for s in ("conventional", "coupled")
                                for r in (1.0, 1.2, 1.4, 1.5, 1.7)
                                for f in (-0.5, 0.0, 0.5) for b in (-0.5, 0.0, 0.5)}
    items = []
    for case in cases:
        body = preset_request(f"paper-{case['system']}")
        body["longitudinal"]["force_ratio"] = case["force_ratio"]
        body["suspension"]["front"]["derivative"] = case["front_derivative"]
        body["suspension"]["rear"]["derivative"] = case["rear_derivative"]
        items.append(body)
    results = (await client.post("/v1/steady-state/batch", json={"items": items})).json()
    for case, result in zip(cases, results["results"]):
        assert math.isclose(case["bounce"], result["bounce"], rel_tol=1e-12, abs_tol=1e-18)
        assert math.isclose(case["pitch"], result["pitch"], rel_tol=1e-12)
        assert math.isclose(case["pitch_deg"], result["pitch_deg"], rel_tol=1e-12)
        assert math.isclose(case["effectiveness_front_percent"],
                            result["effectiveness"]["front_percent"], rel_tol=1e-12,
                            abs_tol=1e-12)
        assert math.isclose(case["effectiveness_rear_percent"],
                            result["effectiveness"]["rear_percent"], rel_tol=1e-12,
                            abs_tol=1e-12)


@pytest.mark.slow
@pytest.mark.parametrize("number", range(3, 17))
async def test_every_figure_renders_in_both_formats(client, number):
    svg = await client.get(f"/v1/paper/figures/{number}")
    assert svg.status_code == 200 and svg.headers["content-type"] == "image/svg+xml"
    assert ET.fromstring(svg.content).tag.endswith("svg")
    assert f"Fig. {number}" in svg.text
    assert "Fx1/Fx2 [-]" in svg.text and ("[mm]" in svg.text or "[deg]" in svg.text
                                          or "[%]" in svg.text)
    png = await client.get(f"/v1/paper/figures/{number}", headers={"accept": "image/png"})
    assert png.status_code == 200 and png.content[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("number", ["2", "17", "0", "-3"])
async def test_other_figures_are_404(client, number):
    response = await client.get(f"/v1/paper/figures/{number}")
    assert response.status_code == 404
    assert response.headers["content-type"] == "application/problem+json"


async def test_non_integer_figure_is_a_problem(client):
    response = await client.get("/v1/paper/figures/six")
    assert response.status_code == 422
    assert response.headers["content-type"] == "application/problem+json"
