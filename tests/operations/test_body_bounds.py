"""Bounded validation of a JSON body (service/api/body.py), checked against pydantic's
own full validation of the same body: same first errors, found with a fraction of
the work."""

from __future__ import annotations

import orjson
import pytest
from fastapi.exceptions import RequestValidationError
from pydantic import ValidationError

from schemas import BatchRequest, ModesRequest, SteadyStateRequest, TimeResponseRequest
from schemas.columns import UNION_TAGS, ColumnsRequest
from schemas.sweeps import SweepPlotRequest, SweepRequest
from service.api.body import KEEP, MAX_KEYS, SMALL_BODY, validate_json
from service.api.presets import preset_request
from service.api.problems import MAX_ERRORS
from service.evaluate.errors import ProblemError

MODELS = (BatchRequest, SteadyStateRequest, ColumnsRequest, SweepRequest, SweepPlotRequest,
          ModesRequest, TimeResponseRequest)


def full_errors(model, raw: bytes) -> list[tuple]:
    """(loc, type) of every error pydantic reports on the whole body."""
    try:
        model.model_validate_json(raw)
    except ValidationError as exc:
        return [(("body", *(p for p in e["loc"] if p not in UNION_TAGS)), e["type"])
                for e in exc.errors()]
    return []


def bounded(model, raw: bytes) -> RequestValidationError:
    with pytest.raises(RequestValidationError) as info:
        validate_json(raw, model)
    return info.value


def located(exc: RequestValidationError) -> list[tuple]:
    return [(tuple(e["loc"]), e["type"]) for e in exc.errors()]


@pytest.mark.parametrize("model", MODELS)
def test_no_request_object_comes_near_the_key_cap(model):
    schema = model.model_json_schema()
    objects = [schema, *schema.get("$defs", {}).values()]
    assert max(len(o.get("properties", {})) for o in objects) * 4 <= MAX_KEYS


def test_many_bad_items_report_the_first_hundred_as_pydantic_does():
    raw = orjson.dumps({"items": [0] * 20_000})        # 40 kB: past SMALL_BODY
    assert len(raw) > SMALL_BODY
    exc = bounded(BatchRequest, raw)
    expected = full_errors(BatchRequest, raw)
    assert len(expected) == 20_000
    assert located(exc) == expected[:MAX_ERRORS]
    assert exc.error_count == KEEP and not exc.complete     # a lower bound: it stopped


def test_errors_only_past_the_pruned_prefix_are_found_and_located():
    rows = [1.0] * 30_000
    rows[12_345] = -1.0                    # a force ratio must be positive
    rows[20_000] = "x"
    body = preset_request("paper-conventional")
    body["longitudinal"]["force_ratio"] = rows
    raw = orjson.dumps(body)
    exc = bounded(ColumnsRequest, raw)
    expected = full_errors(ColumnsRequest, raw)
    assert [loc for loc, _ in expected] == [
        ("body", "longitudinal", "force_ratio", 12_345),
        ("body", "longitudinal", "force_ratio", 20_000)]
    # windows [100, 200), [200, 400) ... [6 400, 12 800) hold 12 345: the search stops there
    assert located(exc) == expected[:1]
    assert exc.error_count == 1 and not exc.complete


def test_a_valid_large_body_validates_to_the_same_model():
    body = preset_request("paper-conventional")
    body["longitudinal"]["force_ratio"] = [1.0 + i / 10_000 for i in range(50_000)]
    raw = orjson.dumps(body)
    assert validate_json(raw, ColumnsRequest) == ColumnsRequest.model_validate_json(raw)


def test_an_object_with_too_many_keys_is_refused_before_validation():
    items = [preset_request("paper-conventional") for _ in range(60)]
    items[7]["vehicle"].update({f"extra{i}": 0 for i in range(MAX_KEYS)})
    raw = orjson.dumps({"items": items})
    assert len(raw) > SMALL_BODY
    with pytest.raises(ProblemError) as info:
        validate_json(raw, BatchRequest)
    assert info.value.status == 422
    assert info.value.errors[0]["loc"] == ["body", "items", 7, "vehicle"]
    assert info.value.errors[0]["type"] == "too_many_keys"


def test_few_errors_in_a_large_body_are_all_reported_with_their_exact_count():
    items = [preset_request("paper-conventional") for _ in range(60)]
    items[7]["vehicle"]["a"] = -1.0
    items[42]["vehicle"]["mass"] = "heavy"
    raw = orjson.dumps({"items": items})
    assert len(raw) > SMALL_BODY
    exc = bounded(BatchRequest, raw)
    assert located(exc) == full_errors(BatchRequest, raw)
    assert exc.error_count == 2 and exc.complete


@pytest.mark.parametrize("raw", [b"{" * 10 + b"]", b'{"items": [' + b"0," * 10_000])
def test_malformed_large_or_small_json_is_still_a_400_problem(raw):
    exc = bounded(BatchRequest, raw)
    assert exc.errors()[0]["type"] == "json_invalid"


async def test_the_problem_reports_a_hundred_errors_and_says_there_are_more(client):
    raw = orjson.dumps({"items": [0] * 50_000})
    response = await client.post("/v1/steady-state/batch", content=raw,
                                 headers={"Content-Type": "application/json"})
    problem = response.json()
    assert response.status_code == 422
    assert response.headers["content-type"] == "application/problem+json"
    assert len(problem["errors"]) == MAX_ERRORS and problem["error_count"] == KEEP
    assert problem["errors"][99]["loc"] == ["body", "items", 99]
    assert problem["detail"] == "items.0: Input should be an object (and at least 99 more)"


async def test_a_single_error_problem_counts_one(client):
    body = preset_request("paper-conventional")
    body["vehicle"]["a"] = -1.0
    response = await client.post("/v1/steady-state", json=body)
    assert response.status_code == 422 and response.json()["error_count"] == 1


@pytest.mark.slow  # a body of a million keys
def test_a_flat_object_of_a_million_keys_is_refused_before_parsing():
    raw = b"{" + b",".join(b'"k%d":0' % i for i in range(10**6)) + b"}"
    with pytest.raises(ProblemError) as info:
        validate_json(raw, SteadyStateRequest)
    assert info.value.errors == [{"loc": ["body"], "type": "too_many_keys", "msg": (
        f"the body holds 1000000 keys in 1 objects; no object of this API has more "
        f"than {MAX_KEYS}")}]


def _curve_body(points: int) -> dict:
    body = preset_request("paper-conventional")
    front = body["suspension"]["front"]
    deflection = [(i - points // 2) * 1e-4 for i in range(points)]
    stiffness = front.pop("stiffness")
    front["spring_curve"] = {"deflection": deflection,
                             "force": [stiffness * x for x in deflection]}
    return body


@pytest.mark.parametrize("path", ["/v1/steady-state", "/v1/modes", "/v1/sweeps"])
async def test_a_large_body_is_validated_whole_once(client, monkeypatch, path):
    # Counted by the curve's rule, which reads each of its two arrays once per
    # validation of the curve: a validation of the whole body reads them at full length
    # (the bounded validation's pruned copy reads them cut to KEEP).
    import schemas.requests

    points, seen = 1_000, []
    rule = schemas.requests._strictly_increasing

    def counted(values):
        seen.append(len(values))
        return rule(values)

    monkeypatch.setattr(schemas.requests, "_strictly_increasing", counted)
    body = _curve_body(points)
    if path == "/v1/modes":
        body = {"vehicle": {**body["vehicle"], "pitch_inertia": 2000.0},
                "suspension": body["suspension"]}
    elif path == "/v1/sweeps":
        body = {"base": body, "axes": [{"parameter": "vehicle.a", "values": [1.2]}],
                "outputs": ["pitch"]}
    raw = orjson.dumps(body)
    assert len(raw) > SMALL_BODY
    response = await client.post(path, content=raw,
                                 headers={"content-type": "application/json"})
    assert response.status_code == 200, response.text
    assert seen.count(points) == 2      # deflection and force, in one whole validation
