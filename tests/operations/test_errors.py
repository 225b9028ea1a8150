"""Every class of bad input gets a problem+json 4xx that says what is wrong and where."""

from __future__ import annotations

import json
import pathlib

import pytest

from service.api.presets import preset_request
from tests.conftest import problem

JSON = {"content-type": "application/json"}
#: The committed document (tests/contract/test_openapi.py checks that it is the app's).
OPENAPI = pathlib.Path(__file__).resolve().parents[2] / "openapi" / "openapi.json"


def mutate(preset, path, value, delete=False):
    body = preset_request(preset)
    *parents, last = path
    node = body
    for key in parents:
        node = node[key]
    if delete:
        del node[last]
    else:
        node[last] = value
    return body


DELETE = object()

# (preset, path, new value, expected loc, words expected in the message)
INVALID = [
    ("paper-conventional", ("vehicle", "a"), 0.0, ["vehicle", "a"], "greater than 0"),
    ("paper-conventional", ("vehicle", "b"), -1.4, ["vehicle", "b"], "greater than 0"),
    ("paper-conventional", ("vehicle", "cg_height"), 0, ["vehicle", "cg_height"], "greater"),
    ("paper-conventional", ("vehicle", "weight"), -1.0, ["vehicle", "weight"], "greater"),
    ("paper-conventional", ("vehicle", "pitch_inertia"), 0.0, ["vehicle", "pitch_inertia"],
     "greater"),
    ("paper-conventional", ("vehicle", "wheelbase"), 2.7, ["vehicle", "wheelbase"], "a + b"),
    ("paper-conventional", ("vehicle", "mass"), 1500.0, ["vehicle"], "not both"),
    ("paper-conventional", ("vehicle", "a"), True, ["vehicle", "a"], "valid number"),
    ("paper-conventional", ("vehicle", "a"), "1.2", ["vehicle", "a"], "valid number"),
    ("paper-conventional", ("vehicle", "a"), None, ["vehicle", "a"], "valid number"),
    ("paper-conventional", ("vehicle", "a"), DELETE, ["vehicle", "a"], "required"),
    ("paper-conventional", ("vehicle", "colour"), "red", ["vehicle", "colour"], "Extra"),
    ("paper-conventional", ("suspension", "front", "stiffness"), 0.0,
     ["suspension", "front", "stiffness"], "greater"),
    ("paper-conventional", ("suspension", "rear", "damping"), -1.0,
     ["suspension", "rear", "damping"], "greater than or equal"),
    ("paper-conventional", ("suspension", "rear", "derivative"), DELETE,
     ["suspension", "rear"], "derivative or instant_centre"),
    ("paper-conventional", ("suspension", "type"), "hydragas", ["suspension", "type"],
     "conventional"),
    ("paper-conventional", ("suspension", "coupling_stiffness"), 1000.0,
     ["suspension", "coupling_stiffness"], "not permitted"),
    ("paper-coupled", ("suspension", "coupling_stiffness"), DELETE,
     ["suspension", "coupling_stiffness"], "required"),
    ("paper-coupled", ("suspension", "coupling_stiffness"), 40000.0,
     ["suspension", "coupling_stiffness"], "positive definite"),
    # v1.1: a negative coupling is valid while [[K1, Kc], [Kc, K2]] stays positive definite
    ("paper-coupled", ("suspension", "coupling_stiffness"), -40000.0,
     ["suspension", "coupling_stiffness"], "positive definite"),
    ("paper-conventional", ("longitudinal", "force"), -9000.0, ["longitudinal"],
     "exactly one of 'force', 'acceleration_g'"),
    ("paper-conventional", ("longitudinal", "acceleration_g"), DELETE, ["longitudinal"],
     "exactly one"),
    ("paper-conventional", ("longitudinal", "front_fraction"), 0.5, ["longitudinal"],
     "exactly one of 'force_ratio', 'front_fraction'"),
    ("paper-conventional", ("longitudinal", "front_force"), -10.0, ["longitudinal"],
     "together"),
    ("paper-conventional", ("longitudinal", "force_ratio"), -1.0,
     ["longitudinal", "force_ratio"], "greater than or equal"),
    ("paper-conventional", ("vehicle", "weight"), DELETE, [], "needs vehicle.weight"),
    ("paper-conventional", ("longitudinal",), {"force": -1.0, "front_fraction": 1.5},
     ["longitudinal", "front_fraction"], "less than or equal to 1"),
]


@pytest.mark.parametrize("preset,path,value,loc,words", INVALID,
                         ids=[".".join(case[1]) + f"={case[2]!r}"[:20] for case in INVALID])
async def test_invalid_fields_are_422_naming_the_field(client, preset, path, value, loc, words):
    body = mutate(preset, path, None, delete=True) if value is DELETE else mutate(preset, path,
                                                                                  value)
    result = problem(await client.post("/v1/steady-state", json=body), 422)
    assert result["errors"], result
    assert any(e["loc"] == ["body", *loc] for e in result["errors"]), result["errors"]
    assert words in json.dumps(result), result
    assert ".".join(loc) in result["detail"] or not loc


@pytest.mark.parametrize("literal", [b"NaN", b"Infinity", b"-Infinity", b"1e400"])
async def test_non_finite_numbers_are_422_without_echo(client, literal):
    text = json.dumps(preset_request("paper-conventional")).replace('"a": 1.2', '"a": %s')
    response = await client.post("/v1/steady-state", content=(text % literal.decode()).encode(),
                                 headers=JSON)
    body = problem(response, 422)
    assert body["errors"][0]["loc"] == ["body", "vehicle", "a"]
    assert "finite" in body["errors"][0]["msg"]
    assert "input" not in body["errors"][0]


@pytest.mark.parametrize("content", [b"", b"{", b"not json", b"[" * 100_000,
                                     b'{"a":' * 50_000, b"\xff\xfe"])
async def test_malformed_json_is_400(client, content):
    body = problem(await client.post("/v1/steady-state", content=content, headers=JSON), 400)
    assert "JSON" in body["detail"]


@pytest.mark.parametrize("content", [b"[]", b"1", b'"x"', b"null", b'{"items": 3}'])
async def test_wrong_json_shape_is_422(client, content):
    problem(await client.post("/v1/steady-state", content=content, headers=JSON), 422)
    problem(await client.post("/v1/steady-state/batch", content=content, headers=JSON), 422)


async def test_extreme_magnitudes_are_422_never_infinite(client):
    body = preset_request("paper-conventional")
    body["longitudinal"] = {"front_force": 1e308, "rear_force": 1e308}
    result = problem(await client.post("/v1/steady-state", json=body), 422)
    assert "non-finite" in result["detail"]


async def test_unsupported_media_type_is_415(client):
    body = json.dumps(preset_request("paper-conventional"))
    for headers in ({"content-type": "text/plain"},
                    {"content-type": "application/x-www-form-urlencoded"}, {}):
        response = await client.post("/v1/steady-state", content=body, headers=headers)
        assert "application/json" in problem(response, 415)["detail"]


async def test_json_with_charset_is_accepted(client):
    body = json.dumps(preset_request("paper-conventional"))
    response = await client.post("/v1/steady-state", content=body,
                                 headers={"content-type": "application/json; charset=utf-8"})
    assert response.status_code == 200


async def test_body_over_the_limit_is_413(client_with):
    async with client_with(max_body_bytes=1000) as c:
        declared = await c.post("/v1/steady-state", content=b" " * 2000, headers=JSON)
        assert "1000 bytes" in problem(declared, 413)["detail"]

        async def chunks():
            for _ in range(4):
                yield b" " * 500
        streamed = await c.post("/v1/steady-state", content=chunks(), headers=JSON)
        problem(streamed, 413)
        ok = await c.post("/v1/steady-state", json=preset_request("paper-conventional"))
        assert ok.status_code == 200


async def test_default_body_limit_is_8_mib(client):
    response = await client.post("/v1/steady-state/batch", content=b" " * (8 * 2**20 + 1),
                                 headers=JSON)
    problem(response, 413)


async def test_unknown_path_is_404_and_wrong_method_is_405(client):
    assert "/v1/nothing" in problem(await client.get("/v1/nothing"), 404)["detail"]
    assert "GET" in problem(await client.get("/v1/steady-state"), 405)["detail"]
    problem(await client.delete("/v1/presets"), 405)


async def test_batch_item_errors_are_located(client):
    bad = preset_request("paper-conventional")
    bad["vehicle"]["a"] = -1.0
    response = await client.post("/v1/steady-state/batch",
                                 json={"items": [preset_request("paper-coupled"), bad]})
    result = problem(response, 422)
    assert result["errors"][0]["loc"] == ["body", "items", 1, "vehicle", "a"]


def _document_has(doc: dict, schema_name: str, loc: tuple) -> bool:
    """Whether the OpenAPI document's request schema ``schema_name`` has a property at
    ``loc`` (through $refs, unions and nullable alternatives)."""
    schemas = doc["components"]["schemas"]

    def options(node: dict):
        if "$ref" in node:
            yield from options(schemas[node["$ref"].rsplit("/", 1)[1]])
        for key in ("anyOf", "oneOf", "allOf"):
            for member in node.get(key, []):
                yield from options(member)
        if "properties" in node:
            yield node

    def has(node: dict, rest: tuple) -> bool:
        if not rest:
            return True
        return any(rest[0] in option["properties"] and has(option["properties"][rest[0]],
                                                           rest[1:])
                   for option in options(node))

    return has(schemas[schema_name], loc)


@pytest.mark.parametrize("parameter,loc", [
    ("front.damping", ("suspension", "front", "damping")),
    ("rear.tyre_damping", ("suspension", "rear", "tyre_damping")),
    ("front.unsprung_mass", ("suspension", "front", "unsprung_mass")),
    ("body.wheelbase", ("vehicle", "wheelbase")),
    ("coupling_stiffness", ("suspension", "coupling_stiffness")),
    ("road.class", ("road", "class")),              # a field known by its alias
    ("road.profile.height", ("road", "profile", "height")),
    ("simulation.time_step", ("simulation", "time_step")),
    ("band.high", ("band", "high")),
    ("load", ("longitudinal",)),
    ("front.no_such_thing", ("suspension", "front")),   # the nearest enclosing field
    ("weighting", ()),
])
def test_model_parameters_map_to_request_fields_of_the_document(parameter, loc):
    from service.evaluate.adapters import loc_of

    assert loc_of(parameter) == loc
    doc = json.loads(OPENAPI.read_text())
    assert loc == () or any(_document_has(doc, name, loc) for name in (
        "SteadyStateRequest", "TimeResponseRequest", "RideRequest", "ModesRequest"))
