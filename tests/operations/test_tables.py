"""Tables in request bodies (spring and derivative curves, road profiles): paired
arrays validated whole however long, capped by the schema with a located 422, and
never taken for columns of rows."""

from __future__ import annotations

import copy

import orjson
import pytest
from fastapi.exceptions import RequestValidationError
from numpy.testing import assert_allclose

from schemas import ModesRequest, SteadyStateRequest, TimeResponseRequest
from schemas.requests import MAX_CURVE_POINTS
from schemas.roads import MAX_PROFILE_POINTS
from service.api.body import DIRECT_ELEMENTS, KEEP, SMALL_BODY, validate_json
from service.api.presets import preset_request
from tests.conftest import problem


def straight_curve(stiffness: float, points: int) -> dict:
    """A spring curve that is exactly the line F = K x, through (0, 0) in its middle
    (far past the first KEEP points)."""
    deflection = [(i - points // 2) * 1e-5 for i in range(points)]
    return {"deflection": deflection, "force": [stiffness * x for x in deflection]}


def with_front_curve(body: dict, points: int) -> dict:
    body = copy.deepcopy(body)
    front = body["suspension"]["front"]
    front["spring_curve"] = straight_curve(front.pop("stiffness"), points)
    return body


def modes_body(suspension: dict) -> dict:
    vehicle = {**preset_request("paper-conventional")["vehicle"], "pitch_inertia": 2000.0}
    return {"vehicle": vehicle, "suspension": suspension}


def test_a_long_curve_exercises_the_windows():
    # the case the windows handle: more elements cut from the pruned copy than are
    # validated at once, so a curve's arrays are windowed apart from each other
    assert 2 * (MAX_CURVE_POINTS - KEEP) > DIRECT_ELEMENTS


@pytest.mark.parametrize("points", [MAX_CURVE_POINTS // 2 + KEEP, MAX_CURVE_POINTS])
def test_a_valid_long_curve_validates_as_pydantic_validates_it_whole(points):
    body = with_front_curve(preset_request("paper-conventional"), points)
    raw = orjson.dumps(body)
    assert len(raw) > SMALL_BODY
    assert validate_json(raw, SteadyStateRequest) == SteadyStateRequest.model_validate_json(raw)


def test_a_valid_long_derivative_curve_is_accepted():
    body = copy.deepcopy(preset_request("paper-conventional"))
    rear = body["suspension"]["rear"]
    deflection = [(i - 5_000) * 1e-5 for i in range(MAX_CURVE_POINTS)]
    rear["derivative_curve"] = {"deflection": deflection,
                                "derivative": [rear.pop("derivative")] * MAX_CURVE_POINTS}
    model = validate_json(orjson.dumps(body), SteadyStateRequest)
    assert len(model.suspension.rear.derivative_curve.deflection) == MAX_CURVE_POINTS


def test_a_curve_over_the_cap_is_a_located_error():
    body = with_front_curve(preset_request("paper-conventional"), MAX_CURVE_POINTS + 1)
    with pytest.raises(RequestValidationError) as info:
        validate_json(orjson.dumps(body), SteadyStateRequest)
    errors = info.value.errors()
    assert {(tuple(e["loc"]), e["type"]) for e in errors} == {
        (("body", "suspension", "front", "spring_curve", name), "too_long")
        for name in ("deflection", "force")}


def test_a_long_curve_with_a_bad_point_far_in_is_located_there():
    body = with_front_curve(preset_request("paper-conventional"), MAX_CURVE_POINTS)
    body["suspension"]["front"]["spring_curve"]["force"][7_777] = "x"
    with pytest.raises(RequestValidationError) as info:
        validate_json(orjson.dumps(body), SteadyStateRequest)
    assert [tuple(e["loc"]) for e in info.value.errors()] == [
        ("body", "suspension", "front", "spring_curve", "force", 7_777)]


def test_a_long_curve_whose_arrays_differ_in_length_is_refused_as_such():
    body = with_front_curve(preset_request("paper-conventional"), MAX_CURVE_POINTS)
    body["suspension"]["front"]["spring_curve"]["force"].pop()
    with pytest.raises(RequestValidationError) as info:
        validate_json(orjson.dumps(body), SteadyStateRequest)
    (error,) = info.value.errors()
    assert error["loc"] == ("body", "suspension", "front", "spring_curve")
    assert "same length" in error["msg"]


def profile_body(points: int) -> dict:
    body = copy.deepcopy(preset_request("paper-conventional"))
    body["vehicle"]["pitch_inertia"] = 2000.0
    distance = [0.01 * i for i in range(points)]
    body["road"] = {"speed": 10.0, "profile": {"distance": distance,
                                               "height": [0.0] * points}}
    body["simulation"] = {"duration": 1.0, "time_step": 0.01}
    return body


def test_a_valid_long_road_profile_is_accepted():
    raw = orjson.dumps(profile_body(50_000))
    model = validate_json(raw, TimeResponseRequest)
    assert len(model.road.profile.height) == 50_000


def test_a_road_profile_over_the_cap_is_a_located_error():
    with pytest.raises(RequestValidationError) as info:
        validate_json(orjson.dumps(profile_body(MAX_PROFILE_POINTS + 1)), TimeResponseRequest)
    assert {(tuple(e["loc"]), e["type"]) for e in info.value.errors()} == {
        (("body", "road", "profile", name), "too_long") for name in ("distance", "height")}


def test_a_long_road_profile_short_of_heights_is_refused_as_such():
    body = profile_body(50_000)
    body["road"]["profile"]["height"].pop()
    with pytest.raises(RequestValidationError) as info:
        validate_json(orjson.dumps(body), TimeResponseRequest)
    (error,) = info.value.errors()
    assert error["loc"] == ("body", "road", "profile")
    assert "one height per distance" in error["msg"]


def test_the_caps_are_in_the_schema():
    defs = SteadyStateRequest.model_json_schema()["$defs"]
    for name, field in (("SpringCurve", "force"), ("DerivativeCurve", "deflection")):
        assert defs[name]["properties"][field]["maxItems"] == MAX_CURVE_POINTS
    road = TimeResponseRequest.model_json_schema()["$defs"]["ProfileTable"]
    assert road["properties"]["distance"]["maxItems"] == MAX_PROFILE_POINTS
    assert f"{MAX_PROFILE_POINTS}" in road["properties"]["distance"]["description"]


async def test_a_straight_line_curve_of_the_cap_gives_the_linear_modes(client):
    # a curve F = K x has the rate K everywhere: the modes of stiffness K
    linear = modes_body(preset_request("paper-conventional")["suspension"])
    curved = modes_body(with_front_curve(linear, MAX_CURVE_POINTS)["suspension"])
    expected = (await client.post("/v1/modes", json=linear)).json()
    response = await client.post("/v1/modes", json=curved)
    assert response.status_code == 200, response.text
    for got, want in zip(response.json()["modes"], expected["modes"], strict=True):
        assert got["name"] == want["name"]
        assert_allclose(got["natural_frequency"], want["natural_frequency"], rtol=1e-9)


@pytest.mark.slow    # the one-point equilibrium of a 10 000-point curve takes seconds
async def test_a_straight_line_curve_of_the_cap_gives_the_linear_steady_state(client):
    linear = preset_request("paper-conventional")
    response = await client.post("/v1/steady-state",
                                 json=with_front_curve(linear, MAX_CURVE_POINTS))
    assert response.status_code == 200, response.text
    expected = (await client.post("/v1/steady-state", json=linear)).json()
    for key in ("bounce", "pitch"):
        assert_allclose(response.json()[key], expected[key], rtol=1e-9)


async def test_a_long_curve_over_the_cap_is_a_422_by_name(client):
    body = with_front_curve(preset_request("paper-conventional"), MAX_CURVE_POINTS + 1)
    result = problem(await client.post("/v1/steady-state", json=body), 422)
    assert ["body", "suspension", "front", "spring_curve", "deflection"] in [
        e["loc"] for e in result["errors"]]
    assert f"at most {MAX_CURVE_POINTS}" in result["detail"]


async def test_a_one_row_column_request_with_a_curve_is_one_row(client):
    single = with_front_curve(preset_request("paper-conventional"), 3)
    columns = copy.deepcopy(single)
    columns["longitudinal"]["force_ratio"] = [single["longitudinal"]["force_ratio"]]
    response = await client.post("/v1/steady-state/columns", json=columns)
    assert response.status_code == 200, response.text
    answer = response.json()
    assert answer["size"] == 1
    expected = (await client.post("/v1/steady-state", json=single)).json()
    assert answer["columns"]["pitch"] == [expected["pitch"]]
    assert answer["columns"]["front.deflection"] == [expected["front"]["deflection"]]


async def test_a_column_request_of_scalars_and_a_curve_is_one_row(client):
    body = with_front_curve(preset_request("paper-conventional"), 5)
    response = await client.post("/v1/steady-state/columns", json=body)
    assert response.status_code == 200, response.text
    assert response.json()["size"] == 1


@pytest.mark.parametrize("path", ["/v1/steady-state", "/v1/modes"])
async def test_a_null_coupling_stiffness_on_a_conventional_suspension_is_absent(client, path):
    body = preset_request("paper-conventional")
    if path == "/v1/modes":
        body = modes_body(body["suspension"])
    with_null = copy.deepcopy(body)
    with_null["suspension"]["coupling_stiffness"] = None
    response = await client.post(path, json=with_null)
    assert response.status_code == 200, response.text
    assert response.json() == (await client.post(path, json=body)).json()


async def test_a_coupling_stiffness_on_a_conventional_suspension_is_still_refused(client):
    body = preset_request("paper-conventional")
    body["suspension"]["coupling_stiffness"] = 0.0
    result = problem(await client.post("/v1/steady-state", json=body), 422)
    assert [e["loc"] for e in result["errors"]] == [
        ["body", "suspension", "coupling_stiffness"]]


async def test_the_modes_take_an_axle_without_geometry_the_steady_state_does_not(client):
    suspension = preset_request("paper-conventional")["suspension"]
    for axle in ("front", "rear"):
        del suspension[axle]["derivative"]
    response = await client.post("/v1/modes", json=modes_body(suspension))
    assert response.status_code == 200, response.text
    body = {**preset_request("paper-conventional"), "suspension": suspension}
    result = problem(await client.post("/v1/steady-state", json=body), 422)
    assert result["errors"][0]["loc"] == ["body", "suspension", "front"]
    assert "derivative or instant_centre" in result["errors"][0]["msg"]


def test_the_modes_and_the_steady_state_share_one_axle_schema():
    modes = ModesRequest.model_json_schema()["$defs"]
    steady = SteadyStateRequest.model_json_schema()["$defs"]
    assert "Axle" in modes and modes["Axle"] == steady["Axle"]
    assert not [name for name in modes if "Modal" in name]
