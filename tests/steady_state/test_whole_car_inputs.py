"""The whole car's inputs (API.md "v1.3 additions: the whole car"): fields, the model
parameters they become, refusals at the field, and the answer's layout.

The numbers here are the contract's own definitions (the modal patterns, the axle split
of Fy, the weight times g), written out by hand, not the code's output.
"""

from __future__ import annotations

import copy
import itertools
import math

import numpy as np
import orjson
import pytest
from numpy.testing import assert_allclose

from schemas import ModesRequest, SteadyStateRequest, SteadyStateResponse
from service.api.presets import preset_request
from service.evaluate.adapters import interconnection_matrix, load_params, steady_state_params
from service.evaluate.results import responses_json, steady_state_json, steady_state_response
from service.model.params import STANDARD_GRAVITY
from service.model.quantities import ALL_OUTPUTS, CORNERS, WHOLE_CAR_OUTPUTS

#: The deflection patterns of API.md, FL FR RL RR.
PATTERNS = {"heave": [1, 1, 1, 1], "pitch": [1, 1, -1, -1], "roll": [-1, 1, -1, 1],
            "warp": [1, -1, -1, 1]}


def whole_car(**lateral):
    """API.md's example car: paper-conventional, tracks 1.5 m, bars 8 000 and 2 000
    N m/rad, roll centres 0.05 and 0.10 m, no longitudinal force."""
    body = preset_request("paper-conventional")
    body["vehicle"]["track"] = {"front": 1.5, "rear": 1.5}
    body["suspension"]["front"].update(anti_roll_bar=8000.0, roll_centre_height=0.05)
    body["suspension"]["rear"].update(anti_roll_bar=2000.0, roll_centre_height=0.10)
    body["longitudinal"] = {"force": 0.0, "force_ratio": 1.5}
    body["lateral"] = lateral or {"force": 7500.0}
    return body


def dumped(body):
    return SteadyStateRequest.model_validate(body).model_dump()


# --- the model parameters -------------------------------------------------------------

@pytest.mark.parametrize("mode", PATTERNS)
def test_a_modal_rate_is_the_rate_of_its_own_pattern_only(mode):
    """The patterns are orthogonal with |psi|^2 = 4, so (1/4) k psi psi^T has psi as an
    eigenvector of eigenvalue k and every other pattern in its null space."""
    matrix = interconnection_matrix({"modal": {mode: 12000.0}})
    assert matrix.shape == (4, 4)
    assert_allclose(matrix, matrix.T)
    for other, psi in PATTERNS.items():
        expected = 12000.0 * np.asarray(psi) if other == mode else np.zeros(4)
        assert_allclose(matrix @ np.asarray(psi, dtype=float), expected, atol=1e-9)


def test_the_roll_pattern_written_out():
    k = 20000.0
    expected = k / 4 * np.array([[1, -1, 1, -1], [-1, 1, -1, 1], [1, -1, 1, -1],
                                 [-1, 1, -1, 1]])
    assert_allclose(interconnection_matrix({"modal": {"roll": k}}), expected)


def test_modal_rates_as_arrays_give_one_matrix_per_point():
    warp = np.array([-8000.0, 0.0, 5000.0])
    matrices = interconnection_matrix({"modal": {"roll": 20000.0, "warp": warp}})
    assert matrices.shape == (3, 4, 4)
    for point, value in enumerate(warp):
        one = interconnection_matrix({"modal": {"roll": 20000.0, "warp": float(value)}})
        assert_allclose(matrices[point], one)


def test_a_corner_matrix_is_passed_as_given():
    given = [[5.0e4, 1.0e3, -2.0e3, 0.0], [1.0e3, 5.0e4, 0.0, -2.0e3],
             [-2.0e3, 0.0, 4.0e4, 3.0e3], [0.0, -2.0e3, 3.0e3, 4.0e4]]
    body = whole_car()
    body["suspension"]["interconnection"] = {"corner_stiffness": given}
    vehicle, _ = steady_state_params(dumped(body))
    assert_allclose(vehicle.interconnection, given)


def test_tracks_bars_and_roll_centres_reach_the_axles():
    vehicle, _ = steady_state_params(dumped(whole_car()))
    assert vehicle.whole_car
    assert (vehicle.front.track, vehicle.rear.track) == (1.5, 1.5)
    assert (vehicle.front.anti_roll_bar, vehicle.rear.anti_roll_bar) == (8000.0, 2000.0)
    assert (vehicle.front.roll_centre_height, vehicle.rear.roll_centre_height) == (0.05, 0.10)
    assert vehicle.interconnection is None


def test_without_a_track_the_car_is_the_pitch_plane_one():
    body = whole_car()
    del body["vehicle"]["track"], body["lateral"]
    vehicle, load = steady_state_params(dumped(body))
    assert not vehicle.whole_car
    assert vehicle.front.anti_roll_bar == 0.0 and vehicle.front.roll_centre_height == 0.0
    assert load.front_lateral_force == 0.0 and load.rear_lateral_force == 0.0


def test_the_lateral_force_splits_as_b_over_l_by_default():
    load = load_params(dumped(whole_car(force=7500.0)))
    assert_allclose(load.front_lateral_force, 7500.0 * 1.4 / 2.6)
    assert_allclose(load.rear_lateral_force, 7500.0 * 1.2 / 2.6)
    assert_allclose(load.lateral_force, 7500.0)


def test_the_lateral_force_splits_by_the_front_fraction_given():
    load = load_params(dumped(whole_car(force=-6000.0, front_fraction=0.54)))
    assert_allclose(load.front_lateral_force, -6000.0 * 0.54)
    assert_allclose(load.rear_lateral_force, -6000.0 * 0.46)


@pytest.mark.parametrize("vehicle", [{"weight": 15000.0}, {"mass": 1400.0}])
def test_a_lateral_acceleration_is_the_weight_times_g(vehicle):
    body = whole_car(acceleration_g=0.8)
    body["vehicle"].pop("weight")
    body["vehicle"].update(vehicle)
    weight = vehicle.get("weight") or vehicle["mass"] * STANDARD_GRAVITY
    load = load_params(dumped(body))
    assert_allclose(load.lateral_force, 0.8 * weight)
    assert_allclose(load.front_lateral_force, 0.8 * weight * 1.4 / 2.6)


def test_a_road_load_keeps_its_class_with_a_lateral_force():
    body = whole_car(force=3000.0)
    body["road"] = {"grade_percent": 5.0}
    load = load_params(dumped(body))
    assert type(load).__name__ == "RoadLoad"
    assert load.grade != 0.0
    assert_allclose(load.lateral_force, 3000.0)



@pytest.mark.parametrize("longitudinal", [
    {"acceleration_g": -0.5, "force_ratio": 1.5},
    {"force": -4000.0, "front_fraction": 0.7},
    {"front_force": -2500.0, "rear_force": -1500.0}])
def test_the_longitudinal_forces_are_kept_beside_the_lateral(longitudinal):
    """Each form of the longitudinal force gives the same axle forces with a lateral
    force as without one: Fx1 = lambda/(1 + lambda) Fx, front_fraction Fx, or as given."""
    body = whole_car(force=7500.0)
    body["longitudinal"] = longitudinal
    fx = longitudinal.get("force", -0.5 * 15000.0)
    front = {"force_ratio": 1.5 / 2.5 * fx, "front_fraction": 0.7 * fx}
    expected = ((longitudinal["front_force"], longitudinal["rear_force"])
                if "front_force" in longitudinal else
                next((value, fx - value) for key, value in front.items() if key in longitudinal))
    load = load_params(dumped(body))
    assert type(load).__name__ == "Load"
    assert_allclose((load.front_force, load.rear_force), expected)
    assert_allclose((load.front_lateral_force, load.rear_lateral_force),
                    (7500.0 * 1.4 / 2.6, 7500.0 * 1.2 / 2.6))
    without = dumped({**body, "vehicle": {k: v for k, v in body["vehicle"].items()
                                          if k != "track"}, "lateral": None})
    plain = load_params(without)
    assert (plain.front_force, plain.rear_force) == (load.front_force, load.rear_force)
    assert plain.front_lateral_force == 0.0 and plain.rear_lateral_force == 0.0

# --- refusals at the field --------------------------------------------------------------

def _problem(response, loc):
    assert response.status_code == 422, response.text
    assert response.headers["content-type"] == "application/problem+json"
    problem = response.json()
    found = [error for error in problem["errors"] if error["loc"] == loc]
    assert found, problem["errors"]
    return found[0]["msg"]


async def test_lateral_without_a_track_is_refused_at_lateral(client):
    body = whole_car()
    del body["vehicle"]["track"]
    msg = _problem(await client.post("/v1/steady-state", json=body), ["body", "lateral"])
    assert "vehicle.track" in msg


async def test_an_interconnection_without_a_track_is_refused_at_it(client):
    body = whole_car()
    del body["vehicle"]["track"], body["lateral"]
    body["suspension"]["interconnection"] = {"modal": {"roll": 20000.0}}
    msg = _problem(await client.post("/v1/steady-state", json=body),
                   ["body", "suspension", "interconnection"])
    assert "vehicle.track" in msg


@pytest.mark.parametrize("value", [0.0, -1.5])
async def test_a_track_must_be_positive(client, value):
    body = whole_car()
    body["vehicle"]["track"]["rear"] = value
    msg = _problem(await client.post("/v1/steady-state", json=body),
                   ["body", "vehicle", "track", "rear"])
    assert "greater than 0" in msg


async def test_a_negative_bar_is_refused(client):
    body = whole_car()
    body["suspension"]["rear"]["anti_roll_bar"] = -100.0
    _problem(await client.post("/v1/steady-state", json=body),
             ["body", "suspension", "rear", "anti_roll_bar"])


async def test_an_asymmetric_corner_matrix_is_refused_at_it(client):
    body = whole_car()
    matrix = (np.eye(4) * 4.0e4).tolist()
    matrix[1][3] = 2.0e3                       # and [3][1] left 0
    body["suspension"]["interconnection"] = {"corner_stiffness": matrix}
    msg = _problem(await client.post("/v1/steady-state", json=body),
                   ["body", "suspension", "interconnection", "corner_stiffness"])
    assert "symmetric" in msg and "row 1, column 3" in msg


async def test_a_corner_matrix_must_be_four_by_four(client):
    body = whole_car()
    body["suspension"]["interconnection"] = {"corner_stiffness": [[1.0, 0.0], [0.0, 1.0]]}
    response = await client.post("/v1/steady-state", json=body)
    assert response.status_code == 422


async def test_one_form_of_interconnection(client):
    body = whole_car()
    body["suspension"]["interconnection"] = {"modal": {"roll": 1.0e4},
                                             "corner_stiffness": np.eye(4).tolist()}
    msg = _problem(await client.post("/v1/steady-state", json=body),
                   ["body", "suspension", "interconnection"])
    assert "exactly one" in msg


async def test_one_form_of_lateral_force(client):
    body = whole_car(force=1000.0, acceleration_g=0.1)
    msg = _problem(await client.post("/v1/steady-state", json=body), ["body", "lateral"])
    assert "exactly one" in msg


async def test_a_track_needs_the_weight_or_the_mass(client):
    body = whole_car()
    del body["vehicle"]["weight"]
    msg = _problem(await client.post("/v1/steady-state", json=body),
                   ["body", "vehicle", "track"])
    assert "weight" in msg and "mass" in msg


def _dynamics_bodies():
    car = whole_car()
    car["vehicle"]["roll_inertia"] = 540.0
    ride = {**copy.deepcopy(car), "road": {"speed": 20.0, "class": "C"}}
    ride.pop("longitudinal")
    response = {key: copy.deepcopy(car[key]) for key in ("vehicle", "suspension",
                                                         "longitudinal", "lateral")}
    response["simulation"] = {"duration": 1.0, "time_step": 0.01}
    braking = {"vehicle": copy.deepcopy(car["vehicle"]), "suspension": car["suspension"],
               "distribution": {"front_fraction": 0.7}, "lateral": car["lateral"]}
    return {"/v1/modes": car, "/v1/ride": ride, "/v1/response": response,
            "/v1/braking": braking}


@pytest.mark.parametrize("path", ["/v1/braking"])
async def test_the_pitch_plane_analyses_refuse_lateral(client, path):
    body = _dynamics_bodies()[path]
    msg = _problem(await client.post(path, json=body), ["body", "lateral"])
    assert "not modelled here yet" in msg


@pytest.mark.parametrize("path", ["/v1/response", "/v1/braking"])
async def test_the_pitch_plane_analyses_answer_a_track_with_a_warning(client, path):
    """With a track (and no lateral force) the answer is the pitch-plane car's, the same
    numbers as without the track, and a pitch_plane_only warning at the track (modes
    and ride answer the whole car: tests/dynamics/test_full_car*.py)."""
    body = _dynamics_bodies()[path]
    body.pop("lateral")
    response = await client.post(path, json=body)
    assert response.status_code == 200, response.text
    answer = response.json()
    warnings = [w for w in answer.pop("warnings") if w["code"] == "pitch_plane_only"]
    assert [w["loc"] for w in warnings] == [["body", "vehicle", "track"]]
    assert "roll" in warnings[0]["message"] and "corners" in warnings[0]["message"]
    plain = copy.deepcopy(body)
    plain["vehicle"].pop("track")
    plain["vehicle"].pop("roll_inertia")
    for axle in ("front", "rear"):
        plain["suspension"][axle].pop("anti_roll_bar")
        plain["suspension"][axle].pop("roll_centre_height")
    expected = (await client.post(path, json=plain)).json()
    expected.pop("warnings", None)
    assert answer == expected


def test_the_modes_request_accepts_the_roll_inertia():
    body = whole_car()
    body.pop("lateral")
    body["vehicle"]["roll_inertia"] = 540.0
    assert ModesRequest.model_validate(body).vehicle.roll_inertia == 540.0


# --- every input is a study field, every output a column --------------------------------

@pytest.mark.parametrize("path", [
    "vehicle.track.front", "vehicle.track.rear", "vehicle.roll_inertia",
    "suspension.front.anti_roll_bar", "suspension.rear.roll_centre_height",
    "suspension.interconnection.modal.warp", "suspension.interconnection.modal.heave",
    "lateral.force", "lateral.acceleration_g", "lateral.front_fraction"])
def test_each_new_input_is_a_numeric_study_field(path):
    from service.evaluate.parameters import numeric_field

    base = (whole_car(force=4000.0, front_fraction=0.5) if path == "lateral.force"
            else whole_car(acceleration_g=0.5, front_fraction=0.5))
    base["vehicle"]["roll_inertia"] = 540.0
    base["suspension"]["interconnection"] = {"modal": {"warp": -8000.0}}
    data = SteadyStateRequest.model_validate(base).model_dump()
    field = numeric_field(data, path, ["axes", 0, "parameter"], "sweep it")
    assert field.description.rstrip().endswith("]")          # its unit


def test_every_whole_car_output_is_a_named_output():
    expected = {"roll", "roll_deg", "lltd_front_percent", "gradients.roll_deg_per_g",
                "lateral_load_transfer.front.elastic", "corners.rear_right.wheel_load",
                "corners.front_left.lifted", "roll_stiffness.distribution_front_percent",
                "roll_axis.height"}
    assert expected <= set(WHOLE_CAR_OUTPUTS) <= set(ALL_OUTPUTS)
    corner_fields = {"deflection", "tyre_deflection", "stop_force", "load_change",
                     "wheel_load", "lifted"}
    assert {f"corners.{c}.{f}" for c, f in itertools.product(CORNERS, corner_fields)} <= set(
        WHOLE_CAR_OUTPUTS)


# --- the answer's layout, from a result of the model's keys ------------------------------

def _result_of_the_model_keys(lifted="rear_right"):
    """A pitch-plane result with every whole-car key of the model's SteadyState set to a
    distinct number, so that each output can be traced to its key."""
    from service.model.attitude import steady_state

    body = whole_car()
    vehicle, load = steady_state_params(dumped(body))
    import dataclasses

    straight = dataclasses.replace(load, front_lateral_force=0.0, rear_lateral_force=0.0)
    result = dict(steady_state(dataclass_pitch_plane(vehicle), straight))
    keys = [f"{c}_{f}" for c in CORNERS for f in ("deflection", "tyre_deflection",
                                                   "stop_force", "load_change",
                                                   "wheel_load")]
    keys += [f"{a}_lateral_transfer{s}" for a in ("front", "rear")
             for s in ("", "_geometric", "_elastic")]
    keys += ["roll", "lltd_front_percent", "front_roll_stiffness", "rear_roll_stiffness",
             "roll_stiffness", "roll_stiffness_front_percent", "roll_axis_height",
             "roll_axis_geometric_percent", "roll_gradient"]
    for number, key in enumerate(keys, start=1):
        result[key] = float(number) + 0.25
    for corner in CORNERS:
        result[f"{corner}_lifted"] = 1.0 if corner == lifted else 0.0
    return vehicle, load, result


def dataclass_pitch_plane(vehicle):
    import dataclasses

    return dataclasses.replace(vehicle, front=dataclasses.replace(vehicle.front, track=None),
                               rear=dataclasses.replace(vehicle.rear, track=None))


def test_the_whole_car_answer_places_each_model_key():
    vehicle, load, result = _result_of_the_model_keys()
    answer = orjson.loads(steady_state_json(vehicle, load, result))
    SteadyStateResponse.model_validate(answer)
    assert answer["roll"] == result["roll"]
    assert_allclose(answer["roll_deg"], math.degrees(result["roll"]))
    assert_allclose(answer["gradients"]["roll_deg_per_g"], math.degrees(result["roll_gradient"]))
    for corner in CORNERS:
        for name in ("deflection", "tyre_deflection", "stop_force", "load_change",
                     "wheel_load"):
            assert answer["corners"][corner][name] == result[f"{corner}_{name}"]
        assert answer["corners"][corner]["lifted"] is (corner == "rear_right")
    for axle in ("front", "rear"):
        transfer = answer["lateral_load_transfer"][axle]
        assert transfer["total"] == result[f"{axle}_lateral_transfer"]
        assert transfer["geometric"] == result[f"{axle}_lateral_transfer_geometric"]
        assert transfer["elastic"] == result[f"{axle}_lateral_transfer_elastic"]
        assert answer["roll_stiffness"][axle] == result[f"{axle}_roll_stiffness"]
    assert answer["roll_stiffness"]["total"] == result["roll_stiffness"]
    assert answer["roll_stiffness"]["distribution_front_percent"] == result[
        "roll_stiffness_front_percent"]
    assert answer["roll_axis"] == {"height": result["roll_axis_height"],
                                   "geometric_roll_percent":
                                       result["roll_axis_geometric_percent"]}
    assert answer["lltd_front_percent"] == result["lltd_front_percent"]
    assert answer["front"]["wheel_load"] == result["front_wheel_load"]     # axle blocks kept
    assert answer == steady_state_response(vehicle, load, result)


def test_an_undefined_lltd_is_null():
    vehicle, load, result = _result_of_the_model_keys()
    result["lltd_front_percent"] = math.nan
    answer = orjson.loads(steady_state_json(vehicle, load, result))
    assert answer["lltd_front_percent"] is None


def test_a_mixed_batch_answers_each_car_in_its_own_layout():
    """Columns of a pitch-plane item (NaN in the whole car's columns) and a whole-car
    item: the first is the pitch-plane answer, the second the whole car's."""
    from service.evaluate.results import output_columns

    vehicle, load, result = _result_of_the_model_keys(lifted="front_left")
    whole = output_columns(vehicle, load, result)
    plain_result = {k: v for k, v in result.items() if k not in {
        key for key in result if key.startswith(tuple(CORNERS)) or "roll" in key
        or "lateral" in key or key == "lltd_front_percent"}}
    plain = output_columns(vehicle, load, plain_result)
    columns = {path: np.array([plain.get(path, [math.nan])[0], values[0]])
               for path, values in whole.items()}
    answer = orjson.loads(responses_json(columns))["results"]
    assert answer[0] == orjson.loads(steady_state_json(vehicle, load, plain_result))
    assert answer[1] == orjson.loads(steady_state_json(vehicle, load, result))
    assert "roll" not in answer[0] and answer[1]["corners"]["front_left"]["lifted"] is True


def test_a_lifted_corner_is_named_in_a_wheel_lift_warning():
    from service.evaluate.warnings import steady_values, steady_warnings

    vehicle, load, result = _result_of_the_model_keys(lifted="rear_right")
    warnings = steady_warnings(steady_values(vehicle, load, result), dumped(whole_car()))
    lift = [w for w in warnings if w["code"] == "wheel_lift"]
    assert len(lift) == 1
    assert "rear right" in lift[0]["message"]
    assert lift[0]["loc"] == ["response", "corners", "rear_right"]


async def test_bars_and_roll_centres_without_a_track_change_no_byte(client):
    """The pitch-plane car has no roll: without a track the bars and roll centres are
    not used, and the answer is the same bytes as without them."""
    plain = preset_request("paper-conventional")
    barred = copy.deepcopy(plain)
    barred["vehicle"]["roll_inertia"] = 540.0
    for axle, bar in (("front", 8000.0), ("rear", 2000.0)):
        barred["suspension"][axle].update(anti_roll_bar=bar, roll_centre_height=0.07)
    for path in ("/v1/steady-state", "/v1/modes"):
        expected = await client.post(path, json=plain)
        answer = await client.post(path, json=barred)
        assert answer.status_code == expected.status_code == 200
        assert answer.content == expected.content, path


@pytest.mark.parametrize("whole", [False, True])
def test_the_warnings_read_the_answers_own_values(whole):
    """The warnings' outputs picked from the answer's values (read once for both) are
    the model's result keys the answer places, for the pitch-plane car and the whole
    car's corners."""
    from service.evaluate.results import response_paths, response_values
    from service.evaluate.warnings import steady_values

    body = whole_car() if whole else preset_request("paper-conventional")
    vehicle, load = steady_state_params(dumped(body))
    from service.model.attitude import steady_state

    result = steady_state(vehicle, load)
    values = response_values(vehicle, load, result)
    assert len(values) == len(response_paths(whole))
    picked = steady_values(vehicle, load, result, values)
    assert picked == steady_values(vehicle, load, result)
    assert picked["bounce"] == result["bounce"]
    for axle in ("front", "rear"):
        assert picked[f"{axle}.wheel_load"] == result[f"{axle}_wheel_load"]
        assert picked[f"{axle}.load_change"] == result[f"{axle}_load_change"]
    for corner in CORNERS if whole else ():
        for name in ("deflection", "lifted", "wheel_load", "load_change"):
            assert picked[f"corners.{corner}.{name}"] == result[f"{corner}_{name}"]
    assert ("corners.front_left.lifted" in picked) is whole
    assert (steady_state_json(vehicle, load, result, values)
            == steady_state_json(vehicle, load, result))
