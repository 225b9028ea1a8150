"""Braking uphill (issue 36): every rate of the grid is answered; those the grade alone
provides (z <= sin(alpha): no brake force) are nulls with a ``no_brake_force`` note, the
others the graded closed forms (MODEL_NOTES section 5 on a grade)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from schemas.braking import BrakingResponse
from service.model.pitchplane import graded_braking

# W = 15000 N, a = 1.2 m, b = 1.4 m, h = 0.6 m, phi = 0.7 on an 8 % uphill grade
W, A, B, H, PHI = 15000.0, 1.2, 1.4, 0.6, 0.7
L = A + B
ALPHA = math.atan(0.08)
C, S = math.cos(ALPHA), math.sin(ALPHA)               # sin(alpha) = 0.0797 g
VEHICLE = {"weight": W, "a": A, "b": B, "cg_height": H}
BODY = {"vehicle": VEHICLE, "distribution": {"front_fraction": PHI},
        "road": {"grade_percent": 8.0}}
PER_RATE = ("ideal_front_fraction", "efficiency", "locks_first")


def _closed_form(z: float) -> dict[str, float]:
    """The brake force B = W (z - s) and the axle loads N1 = (W b c + B h)/L,
    N2 = (W a c - B h)/L; f_i = Fx_i/N_i; efficiency z' / (c max f) with z' = z - s."""
    brake = W * (z - S)
    n1, n2 = (W * B * C + brake * H) / L, (W * A * C - brake * H) / L
    f1, f2 = PHI * brake / n1, (1 - PHI) * brake / n2
    return {"front_load": n1, "rear_load": n2, "f1": f1, "f2": f2,
            "ideal": n1 / (n1 + n2), "efficiency": (z - S) / (C * max(f1, f2))}


async def test_the_default_grid_on_an_8_percent_grade_is_answered(client):
    response = await client.post("/v1/braking", json=BODY)
    assert response.status_code == 200, response.text
    assert "NaN" not in response.text
    body = response.json()
    BrakingResponse.model_validate(body)
    z = body["deceleration"]
    assert z == pytest.approx(np.linspace(0.05, 1.0, 20).tolist())
    unbraked = [i for i, rate in enumerate(z) if rate <= S]
    assert unbraked == [0]                                   # only 0.05 g < 0.0797 g
    for i, rate in enumerate(z):
        numbers = (body["axle_load"]["front"][i], body["axle_load"]["rear"][i],
                   body["adhesion_utilisation"]["front"][i],
                   body["adhesion_utilisation"]["rear"][i],
                   *(body[name][i] for name in PER_RATE))
        if i in unbraked:
            assert numbers == (None,) * len(numbers)
            continue
        expected = _closed_form(rate)
        assert numbers[:4] == pytest.approx((expected["front_load"], expected["rear_load"],
                                             expected["f1"], expected["f2"]), rel=1e-12)
        assert body["ideal_front_fraction"][i] == pytest.approx(expected["ideal"], rel=1e-12)
        assert body["efficiency"][i] == pytest.approx(expected["efficiency"], rel=1e-12)
    notes = [w for w in body["warnings"] if w["code"] == "no_brake_force"]
    assert [w["loc"] for w in notes] == [["body", "decelerations"]]
    assert "z = 0.05 g" in notes[0]["message"] and "8 % grade" in notes[0]["message"]
    # the limits do not depend on the rates: z* = c (phi L - b)/h + s
    assert body["critical_deceleration"] == pytest.approx(C * (PHI * L - B) / H + S, rel=1e-12)


async def test_several_rates_below_the_grade_and_one_at_it(client):
    # 0.02, 0.04, 0.06, sin(alpha) itself (B = 0): four nulls; 0.5 and 0.9 braked
    rates = [0.02, 0.04, 0.06, S, 0.5, 0.9]
    answers = []
    for rate in rates:                   # one rate per request: the grid of num = 1
        response = await client.post("/v1/braking", json={
            **BODY, "decelerations": {"start": rate, "stop": rate, "num": 1}})
        assert response.status_code == 200, response.text
        answers.append(response.json())
    for rate, answer in zip(rates, answers):
        nulls = answer["efficiency"] == [None]
        assert nulls is (rate <= S), rate
        codes = [w["code"] for w in answer.get("warnings", ())]
        assert ("no_brake_force" in codes) is (rate <= S)
    grid = await client.post("/v1/braking", json={
        **BODY, "decelerations": {"start": 0.02, "stop": 0.12, "num": 6}})
    body = grid.json()
    assert body["efficiency"][:3] == [None] * 3 and None not in body["efficiency"][3:]
    assert "3 rates z = 0.02 to 0.06 g" in body["warnings"][0]["message"]


async def test_the_braked_rates_are_the_same_as_when_asked_alone(client):
    alone = await client.post("/v1/braking", json={
        **BODY, "decelerations": {"start": 0.1, "stop": 1.0, "num": 19}})
    full = (await client.post("/v1/braking", json=BODY)).json()
    alone = alone.json()
    assert "warnings" not in alone
    assert full["deceleration"][1:] == pytest.approx(alone["deceleration"], rel=1e-14)
    for name in ("efficiency", "ideal_front_fraction"):   # the grids differ in the last bit
        assert full[name][1:] == pytest.approx(alone[name], rel=1e-12)
    assert full["locks_first"][1:] == alone["locks_first"]
    assert full["max_deceleration"] == alone["max_deceleration"]
    assert full["regulation"] == alone["regulation"]


async def test_the_attitude_and_load_states_uphill(client):
    preset = (await client.get("/v1/presets/paper-conventional")).json()
    body = {**preset["bodies"]["braking"], "road": {"grade_percent": 8.0}}
    response = await client.post("/v1/braking", json=body)
    assert response.status_code == 200, response.text
    answer = response.json()
    unbraked = [i for i, rate in enumerate(answer["deceleration"]) if rate <= S]
    assert unbraked
    for name in ("bounce", "pitch_deg"):
        values = answer["attitude"][name]
        assert all((values[i] is None) is (i in unbraked) for i in range(len(values)))
    states = {"states": [{"name": "laden", "vehicle": VEHICLE},
                         {"name": "unladen", "vehicle": {**VEHICLE, "weight": 11000.0}}],
              "distribution": BODY["distribution"], "road": BODY["road"]}
    response = await client.post("/v1/braking", json=states)
    assert response.status_code == 200, response.text
    answer = response.json()
    assert [s["efficiency"][0] for s in answer["states"]] == [None, None]
    assert [w["code"] for w in answer["warnings"]].count("no_brake_force") == 1


async def test_downhill_and_level_have_no_nulls(client):
    for grade in (-8.0, 0.0):
        response = await client.post("/v1/braking", json={**BODY,
                                                           "road": {"grade_percent": grade}})
        answer = response.json()
        assert None not in answer["efficiency"]
        assert "warnings" not in answer


@pytest.mark.slow  # a figure
async def test_the_uphill_plot_is_drawn(client):
    response = await client.post("/v1/braking", json=BODY, headers={"accept": "image/svg+xml"})
    assert response.status_code == 200, response.text[:300]
    assert response.headers["content-type"].startswith("image/svg+xml")


def test_the_model_leaves_the_unbraked_rates_undefined():
    z = np.array([0.0, 0.05, S, 0.3])
    result = graded_braking(a=A, b=B, cg_height=H, front_fraction=PHI, decelerations=z,
                            adhesion=[0.8], grade=ALPHA, weight=W)
    assert result["braked"].tolist() == [False, False, False, True]
    assert np.isnan(result["efficiency"][:3]).all()
    assert np.isnan(result["axle_load"]["front"][:3]).all()
    assert result["efficiency"][3] == pytest.approx(_closed_form(0.3)["efficiency"], rel=1e-12)
