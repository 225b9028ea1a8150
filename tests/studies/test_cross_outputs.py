"""Every analysis' outputs in sweeps and design, each equal to its own endpoint's answer."""

from __future__ import annotations

import itertools

import pytest

from service.api.presets import preset_request
from service.model.quantities import ANALYSIS_OUTPUTS, OUTPUTS
from tests.conftest import problem

_WHEELS = {"front": {"unsprung_mass": 80.0, "tyre_stiffness": 220000.0, "tyre_damping": 150.0},
           "rear": {"unsprung_mass": 70.0, "tyre_stiffness": 220000.0, "tyre_damping": 150.0}}
_RIDE = {"road": {"speed": 25.0, "class": "C"},
         "seats": [{"name": "driver", "x": 0.3}, {"name": "rear", "x": -0.6}]}
_BRAKING = {"adhesion": 0.8, "category": "M1"}


def design_point(four_dof: bool = True) -> dict:
    base = preset_request("paper-conventional")
    base.pop("vehicle").pop("wheelbase")
    base["vehicle"] = {"weight": 15000.0, "pitch_inertia": 2590.1, "a": 1.2, "b": 1.4,
                       "cg_height": 0.6}
    if four_dof:
        for side in ("front", "rear"):
            base["suspension"][side].update(_WHEELS[side])
    return {**base, "ride": _RIDE, "braking": _BRAKING}


def _set(tree: dict, path: str, value: float) -> None:
    *parents, last = path.split(".")
    for key in parents:
        tree = tree[key]
    tree[last] = value


def _dig(tree, path: str):
    for key in path.split("."):
        tree = tree[key]
    return tree


AXES = [("suspension.front.damping", [5000.0, 11000.0]), ("vehicle.cg_height", [0.5, 0.65]),
        ("ride.road.speed", [15.0, 30.0])]
SEATS = ["ride.comfort.seats.driver.total", "ride.comfort.seats.rear.vertical"]


@pytest.mark.parametrize("four_dof", [pytest.param(True, marks=pytest.mark.slow), False])
async def test_each_cross_analysis_output_is_its_endpoint_answer(client, four_dof):
    names = [q.path for q in ANALYSIS_OUTPUTS] + SEATS + ["pitch_deg"]
    base = design_point(four_dof)
    response = await client.post("/v1/sweeps", json={
        "base": base, "axes": [{"parameter": p, "values": v} for p, v in AXES],
        "outputs": names})
    assert response.status_code == 200, response.text
    columns = response.json()["columns"]
    for index, values in enumerate(itertools.product(*(v for _, v in AXES))):
        point = design_point(four_dof)
        for (path, _), value in zip(AXES, values):
            _set(point, path, value)
        steady = {k: point[k] for k in ("vehicle", "suspension", "longitudinal")}
        modes = (await client.post("/v1/modes", json={
            "vehicle": point["vehicle"], "suspension": point["suspension"]})).json()
        by_name = {m["name"]: m for m in modes["modes"]}
        ride = (await client.post("/v1/ride", json={
            "vehicle": point["vehicle"], "suspension": point["suspension"],
            **point["ride"]})).json()
        fraction = 1.5 / 2.5
        braking = (await client.post("/v1/braking", json={
            "vehicle": point["vehicle"], "distribution": {"front_fraction": fraction},
            "decelerations": {"start": 0.6, "stop": 0.6, "num": 1},
            "adhesion": [0.8], "category": "M1"})).json()
        one = (await client.post("/v1/steady-state", json=steady)).json()
        expected = {"pitch_deg": one["pitch_deg"]}
        for q in ANALYSIS_OUTPUTS:
            if q.analysis == "modes":
                mode, _, field = q.key.partition(".")
                source = modes["ride"] if mode == "ride" else by_name.get(mode, {})
                expected[q.path] = source.get(field)
            elif q.analysis == "ride":
                expected[q.path] = _dig(ride, q.key)
            elif q.key == "max_deceleration":
                expected[q.path] = braking["max_deceleration"][0]["deceleration"]
            elif q.key == "regulation.passes":
                expected[q.path] = 1.0 if braking["regulation"]["passes"] else 0.0
            elif q.key == "critical_deceleration":
                expected[q.path] = braking["critical_deceleration"]
            else:
                value = _dig(braking, q.key)
                expected[q.path] = value[0] if isinstance(value, list) else value
        expected[SEATS[0]] = ride["comfort"]["seats"]["driver"]["total"]
        expected[SEATS[1]] = ride["comfort"]["seats"]["rear"]["vertical"]
        for name in names:
            want, got = expected[name], columns[name][index]
            if want is None:
                assert got is None, (name, index)
            else:
                assert got == pytest.approx(want, rel=1e-9, abs=1e-12), (name, index)


async def test_only_the_asked_analyses_need_inputs(client):
    base = design_point()
    del base["ride"], base["braking"]
    response = await client.post("/v1/sweeps", json={
        "base": base, "axes": [{"parameter": "vehicle.cg_height", "values": [0.55, 0.6]}],
        "outputs": ["modes.pitch.natural_frequency", "pitch"]})
    assert response.status_code == 200, response.text
    found = problem(await client.post("/v1/sweeps", json={
        "base": base, "axes": [{"parameter": "vehicle.cg_height", "values": [0.55, 0.6]}],
        "outputs": ["pitch", "ride.comfort.total"]}), 422)
    assert found["errors"][0]["loc"] == ["body", "outputs", 1]
    assert "base.ride.road" in found["detail"]
    found = problem(await client.post("/v1/sweeps", json={
        "base": base, "axes": [{"parameter": "vehicle.cg_height", "values": [0.55]}],
        "outputs": ["braking.efficiency"]}), 422)
    assert found["errors"][0]["loc"] == ["body", "outputs", 0]


@pytest.mark.parametrize("output,words", [
    ("ride.comfort.seats.nobody.total", "no seat named"),
    ("ride.comfort.wobble", "not an output"),
    ("modes.pitch.colour", "not an output"),
])
async def test_unknown_outputs_are_422_at_the_output(client, output, words):
    found = problem(await client.post("/v1/sweeps", json={
        "base": design_point(), "axes": [{"parameter": "vehicle.cg_height", "values": [0.6]}],
        "outputs": ["pitch", output]}), 422)
    assert found["errors"][0]["loc"] == ["body", "outputs", 1]
    assert words in found["detail"]


async def test_a_point_that_does_not_brake_is_located_for_braking_outputs(client):
    base = design_point()
    found = problem(await client.post("/v1/sweeps", json={
        "base": base, "axes": [{"parameter": "longitudinal.acceleration_g",
                                "values": [-0.5, 0.3]}],
        "outputs": ["braking.efficiency"]}), 422)
    assert found["errors"][0]["loc"] == ["body", "base", "longitudinal"]
    assert "grid point 1" in found["detail"]


async def test_an_undamped_point_is_located_for_ride_outputs(client):
    base = design_point()
    found = problem(await client.post("/v1/sweeps", json={
        "base": base, "axes": [{"parameter": "suspension.rear.damping",
                                "values": [9000.0, 0.0]}],
        "outputs": ["ride.comfort.total"]}), 422)
    assert found["errors"][0]["loc"] == ["body", "base", "suspension", "rear", "damping"]
    assert "grid point 1" in found["detail"]


async def test_steady_state_sweeps_answer_as_before(client):
    base = design_point()
    response = await client.post("/v1/sweeps", json={
        "base": base, "axes": [{"parameter": "vehicle.cg_height", "values": [0.6]}]})
    assert list(response.json()["columns"]) == ["vehicle.cg_height", *OUTPUTS]


@pytest.mark.slow  # a figure
async def test_sweep_plot_of_a_ride_output(client):
    response = await client.post("/v1/sweeps/plot", json={
        "base": design_point(), "axes": [{"parameter": "suspension.front.damping",
                                          "values": [5000.0, 8000.0, 11000.0]}],
        "x": "suspension.front.damping", "y": "ride.comfort.total"})
    assert response.status_code == 200, response.text
    assert b"ride.comfort.total [m/s^2]" in response.content


async def test_design_on_a_ride_output_against_a_grid_of_ride_answers(client):
    # least comfort total over the front damping: the design's answer is no worse than the
    # best of a fine grid of /v1/ride answers (and lies between its neighbours)
    base = design_point()
    grid = [3000.0 + 500.0 * i for i in range(25)]
    totals = []
    for damping in grid:
        point = design_point()
        point["suspension"]["front"]["damping"] = damping
        answer = (await client.post("/v1/ride", json={
            "vehicle": point["vehicle"], "suspension": point["suspension"],
            **point["ride"]})).json()
        totals.append(answer["comfort"]["total"])
    best = min(range(len(grid)), key=totals.__getitem__)
    assert 0 < best < len(grid) - 1          # an interior optimum, else the test is moot
    response = await client.post("/v1/design", json={
        "base": base, "free": [{"parameter": "suspension.front.damping",
                                "min": grid[0], "max": grid[-1]}],
        "targets": [{"output": "pitch_deg", "max": 10.0}],
        "objective": {"minimize": "ride.comfort.total"}})
    assert response.status_code == 200, response.text
    found = response.json()
    damping = found["values"]["suspension.front.damping"]
    assert grid[best - 1] <= damping <= grid[best + 1]
    point = design_point()
    point["suspension"]["front"]["damping"] = damping
    at = (await client.post("/v1/ride", json={
        "vehicle": point["vehicle"], "suspension": point["suspension"],
        **point["ride"]})).json()["comfort"]["total"]
    assert at <= totals[best] * (1 + 1e-9)


async def test_design_target_on_a_braking_output_needs_its_inputs(client):
    base = design_point()
    del base["braking"]
    found = problem(await client.post("/v1/design", json={
        "base": base, "free": [{"parameter": "vehicle.cg_height", "min": 0.4, "max": 0.8}],
        "targets": [{"output": "braking.efficiency", "min": 0.9}]}), 422)
    assert found["errors"][0]["loc"] == ["body", "targets", 0, "output"]
