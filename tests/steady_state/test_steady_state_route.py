"""POST /v1/steady-state and /v1/steady-state/batch, status first, then the body."""

from __future__ import annotations

import copy
import math

from numpy.testing import assert_allclose

from schemas import BatchResponse, SteadyStateResponse
from service.api.presets import preset_request

# The README's example: the paper-conventional preset with force_ratio 1.5
CONTRACT_EXAMPLE = {
    "bounce": 0.031420, "pitch": -0.068597, "pitch_deg": -3.9303,
    "pitch_components": {"load_transfer": -0.032333, "front_geometry": -0.024725,
                         "rear_geometry": -0.011538},
    "effectiveness": {"front_percent": 76.47, "rear_percent": 35.69},
    "front": {"longitudinal_force": -5400, "deflection": 0.113736, "anti_percent": -130.0},
    "rear": {"longitudinal_force": -3600, "deflection": -0.064615, "anti_percent": -86.67},
}


def assert_matches(actual, expected, path=""):
    for key, value in expected.items():
        if isinstance(value, dict):
            assert_matches(actual[key], value, f"{path}{key}.")
        else:
            decimals = len(repr(float(value)).split(".")[1])
            assert_allclose(actual[key], value, atol=0.51 * 10**-decimals,
                            err_msg=path + key)


async def test_preset_as_posted_returns_the_contract_numbers(client):
    preset = (await client.get("/v1/presets/paper-conventional")).json()
    response = await client.post("/v1/steady-state", json=preset["request"])
    assert response.status_code == 200
    assert response.headers["content-type"] == "application/json"
    body = response.json()
    SteadyStateResponse.model_validate(body)
    assert_matches(body, CONTRACT_EXAMPLE)
    assert body["front"]["derivative"] == -0.5 and body["rear"]["derivative"] == 0.5


async def test_driving_force_squats_the_rear(client):
    body = preset_request("paper-conventional")
    body["suspension"]["front"]["derivative"] = 0.0
    body["suspension"]["rear"]["derivative"] = 0.0
    body["longitudinal"] = {"force": 4000.0, "front_fraction": 0.0}
    result = (await client.post("/v1/steady-state", json=body)).json()
    assert result["pitch"] > 0                       # nose up
    assert result["rear"]["deflection"] > 0          # rear compresses
    assert result["front"]["deflection"] < 0
    assert result["front"]["anti_percent"] == 0


async def test_zero_force_gives_null_ratios_not_nan(client):
    body = preset_request("paper-coupled")
    body["longitudinal"] = {"force": 0.0, "force_ratio": 1.0}
    response = await client.post("/v1/steady-state", json=body)
    assert response.status_code == 200
    result = response.json()
    assert result["effectiveness"] == {"front_percent": None, "rear_percent": None}
    assert result["front"]["anti_percent"] is None
    assert result["bounce"] == 0 and result["pitch"] == 0


async def test_batch_matches_single_requests_in_order(client):
    items = []
    for preset in ("paper-conventional", "paper-coupled"):
        for ratio in (1.0, 1.7):
            body = preset_request(preset)
            body["longitudinal"]["force_ratio"] = ratio
            items.append(body)
    mixed = preset_request("paper-conventional")
    mixed["longitudinal"] = {"front_force": -100.0, "rear_force": 50.0}
    items.append(mixed)
    response = await client.post("/v1/steady-state/batch", json={"items": items})
    assert response.status_code == 200
    results = response.json()["results"]
    BatchResponse.model_validate({"results": results})
    assert len(results) == len(items)
    assert [index for index, result in enumerate(results) if "warnings" in result] == [4]
    for index, (item, result) in enumerate(zip(items, results)):
        single = (await client.post("/v1/steady-state", json=item)).json()
        for warning in single.get("warnings", ()):     # located in the batch
            head, *rest = warning["loc"]
            where = ("items", index) if head == "body" else ("results", index)
            warning["loc"] = [head, *where, *rest]
        assert _close(result, single)


def _close(a, b):
    if isinstance(a, dict):
        assert a.keys() == b.keys()
        for k in a:
            _close(a[k], b[k])
    elif isinstance(a, list | str):
        assert type(a) is type(b) and len(a) == len(b)
        if isinstance(a, str):
            assert a == b
        for x, y in zip(a, b) if isinstance(a, list) else ():
            _close(x, y)
    elif a is None or b is None:
        assert a is b
    else:
        assert math.isclose(a, b, rel_tol=1e-12, abs_tol=1e-15)
    return True


async def test_empty_batch(client):
    response = await client.post("/v1/steady-state/batch", json={"items": []})
    assert response.status_code == 200
    assert response.json() == {"results": []}


async def test_batch_limit_is_a_setting(client_with):
    async with client_with(batch_max_items=2) as c:
        items = [preset_request("paper-coupled")] * 3
        response = await c.post("/v1/steady-state/batch", json={"items": items})
    assert response.status_code == 413
    assert "at most 2 items" in response.json()["detail"]


async def test_batch_names_the_bad_item(client):
    bad = preset_request("paper-coupled")
    bad["suspension"]["coupling_stiffness"] = 50000.0
    items = [preset_request("paper-coupled"), copy.deepcopy(bad)]
    response = await client.post("/v1/steady-state/batch", json={"items": items})
    assert response.status_code == 422
    problem = response.json()
    assert problem["errors"][0]["loc"] == ["body", "items", 1, "suspension",
                                           "coupling_stiffness"]


async def test_single_answer_is_the_json_of_the_response_tree(client):
    """The single answer is spliced from a template: it must be exactly the JSON of the
    nested response, null where an output is undefined (zero force: no ratios)."""
    from service.evaluate.adapters import steady_state_params
    from service.evaluate.results import steady_state_response
    from service.model.attitude import steady_state

    for longitudinal in ({"force": -9000.0, "force_ratio": 1.5},
                         {"force": 0.0, "front_fraction": 0.5}):
        body = {**preset_request("paper-coupled"), "longitudinal": longitudinal}
        vehicle, load = steady_state_params(body)
        tree = steady_state_response(vehicle, load, steady_state(vehicle, load))
        response = await client.post("/v1/steady-state", json=body)
        assert response.json() == tree


async def test_a_batch_of_mixed_forms_equals_the_single_requests(client):
    """Items of different forms (spring with or without stops, curve or stiffness,
    derivative or instant centre, coupled or not, distribution forms) in one batch."""
    plain = preset_request("paper-conventional")
    stopped = copy.deepcopy(plain)
    stopped["suspension"]["front"]["bump_stop"] = {"clearance": 0.02, "stiffness": 2.5e5}
    curved = copy.deepcopy(plain)
    curved["suspension"]["rear"].pop("stiffness")
    curved["suspension"]["rear"]["spring_curve"] = {"deflection": [-0.1, 0.0, 0.1],
                                                   "force": [-5000.0, 0.0, 7000.0]}
    centred = copy.deepcopy(plain)
    centred["suspension"]["front"].pop("derivative")
    centred["suspension"]["front"]["instant_centre"] = {"distance": 2.0, "height": 0.3}
    split = {**copy.deepcopy(plain), "longitudinal": {"force": -8000.0, "front_fraction": 0.7}}
    items = [plain, stopped, preset_request("paper-coupled"), curved, centred, split,
             stopped, plain]
    batch = await client.post("/v1/steady-state/batch", json={"items": items})
    assert batch.status_code == 200, batch.text
    for item, result in zip(items, batch.json()["results"], strict=True):
        assert result == (await client.post("/v1/steady-state", json=item)).json()


async def test_a_batch_names_its_first_bad_item_whatever_its_form(client):
    bad = preset_request("paper-coupled")
    bad["suspension"]["coupling_stiffness"] = 4e5              # not positive definite
    stopped = preset_request("paper-conventional")
    stopped["suspension"]["front"]["bump_stop"] = {"clearance": 0.0, "stiffness": 1e5}
    worse = copy.deepcopy(stopped)
    worse["vehicle"]["wheelbase"] = 3.0
    items = [preset_request("paper-conventional"), worse, bad, stopped]
    response = await client.post("/v1/steady-state/batch", json={"items": items})
    assert response.status_code == 422
    assert response.json()["errors"][0]["loc"] == ["body", "items", 1, "vehicle", "wheelbase"]
