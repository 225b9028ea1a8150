"""The OpenAPI document: FastAPI's own, plus what the raw-body routes declare.

Routes with typed bodies and ``response_model`` are documented by FastAPI. The two
fast paths that read their bodies as bytes (batch and columns, see
``steady_state.py``) and the problem+json errors refer to their schemas with
:func:`ref`; each route module lists the models it so refers to in its
``DOCUMENTED`` tuple, and :func:`build_openapi` adds them to the components. All
schemas are in pydantic's validation mode, so that a model used both in a request
and in a response (a preset's request) is one component, not an -Input/-Output
pair, and a field that may be absent from an answer is optional.
"""

from __future__ import annotations

import copy
import json
from collections.abc import Iterable
from typing import TYPE_CHECKING, Any, TypeAlias

from fastapi import FastAPI
from fastapi.openapi.utils import get_openapi
from fastapi.utils import deep_dict_update
from pydantic import BaseModel
from pydantic.json_schema import models_json_schema

from schemas import Problem

from .media import PNG, SVG

if TYPE_CHECKING:
    from fastapi.routing import APIRoute

__all__ = ["ref", "json_body", "examples", "described_examples", "returns", "model_returns",
           "problems", "build_openapi", "operation_id", "path_parameter", "status_returns",
           "binary", "IMAGES", "PROBLEM_MEDIA_TYPE", "SECURITY_SCHEME"]

PROBLEM_MEDIA_TYPE = "application/problem+json"
_REF = "#/components/schemas/{model}"

#: A route's ``responses``, by status, as FastAPI takes them.
Responses: TypeAlias = dict[int | str, dict[str, Any]]
#: A JSON value, as a schema's parts are.
Json: TypeAlias = "dict[str, Json] | list[Json] | str | int | float | bool | None"


def binary(media_type: str) -> dict[str, Any]:
    """The content of a ``media_type`` answer read as bytes: ``format: binary``, which
    every generator maps to a Blob or a file, with the OpenAPI 3.1 ``contentMediaType``."""
    return {"schema": {"type": "string", "format": "binary", "contentMediaType": media_type}}


#: The images a figure or plot may be, as bytes: SVG or PNG.
IMAGES = {SVG: binary(SVG), PNG: binary(PNG)}

#: The name of the optional bearer key's security scheme.
SECURITY_SCHEME = "apiKey"
_SECURITY_SCHEMES = {SECURITY_SCHEME: {
    "type": "http", "scheme": "bearer",
    "description": "Optional: only when the server is configured with an API key "
                   "(ATTITUDE_API_KEY) do /v1/* operations need 'Authorization: Bearer "
                   "<key>'; without one they are open. Probes, metrics and docs are always "
                   "open."}}

#: The path prefix the API key guards (see auth.py).
_GUARDED = "/v1/"


def operation_id(route: APIRoute) -> str:
    """A route's stable operation id: its function's name."""
    return route.name


def ref(model: type[BaseModel]) -> dict[str, Any]:
    """A reference to ``model``'s component (list the model in ``DOCUMENTED``)."""
    return {"$ref": _REF.format(model=model.__name__)}


def path_parameter(name: str, schema: dict[str, Any], description: str) -> dict[str, Any]:
    """``openapi_extra`` documenting a path parameter the route reads itself.

    Routes take path parameters from ``request.path_params`` rather than as typed
    function arguments: FastAPI's analysis of a typed argument imports its
    pydantic v1 compatibility layer, a cost at every start-up.
    """
    return {"parameters": [{"name": name, "in": "path", "required": True,
                            "schema": schema, "description": description}]}


def _examples(values: dict[str, Any]) -> dict[str, Any]:
    return {name: {"summary": name, "value": value} for name, value in values.items()}


def examples(values: dict[str, Any]) -> dict[str, Any]:
    """``openapi_extra`` adding named examples to a typed JSON body."""
    return described_examples(_examples(values))


def described_examples(values: dict[str, dict[str, Any]]) -> dict[str, Any]:
    """``openapi_extra`` adding examples ``{name: {"summary", "value"}}`` to a typed JSON
    body (the way FastAPI's ``Body(openapi_examples=...)`` would, without the start-up
    cost of FastAPI's analysis of a ``Body`` parameter)."""
    return {"requestBody": {"content": {"application/json": {"examples": values}}}}


def json_body(model: type[BaseModel], values: dict[str, Any] | None = None) -> dict[str, Any]:
    """``openapi_extra`` of a route that reads its JSON body ``model`` itself."""
    content: dict[str, Any] = {"schema": ref(model)}
    if values:
        content["examples"] = _examples(values)
    return {"requestBody": {"required": True, "content": {"application/json": content}}}


def model_returns(models: tuple[type[BaseModel], ...], name: str,
                  also: dict[str, Any] | None = None) -> dict[str, Any]:
    """The 200 entry of a route's ``responses`` for a response model (``models``: the
    members of a union, or the one model) of the route called ``name``, as FastAPI
    documents a ``response_model``; ``also`` (the route's own 200 entry) merged in."""
    schema = (ref(models[0]) if len(models) == 1 else
              {"anyOf": [ref(model) for model in models],
               "title": f"Response_{name}".title().replace("_", " ")})
    response = {"description": "Successful Response",
                "content": {"application/json": {"schema": schema}}}
    deep_dict_update(response, copy.deepcopy(also or {}))
    return response


def returns(model: type[BaseModel] | None = None, description: str = "Success",
            media_types: dict[str, dict[str, Any]] | None = None) -> Responses:
    """The 200 entry of a route's ``responses``: JSON of ``model`` and/or other media."""
    content = dict(media_types or {})
    if model is not None:
        content["application/json"] = {"schema": ref(model)}
    return {200: {"description": description, "content": content}}


_TITLES = {400: "Malformed JSON",
           401: "Missing or wrong API key (only when the server has one)",
           404: "Not found",
           406: "Not acceptable: no such representation", 409: "Conflict: no results yet",
           408: "The request head did not arrive in time (the connection is closed)",
           413: "Request too large (a body, or a Content-Length, over the limit)",
           415: "Unsupported media type", 422: "Invalid input",
           431: "Request line and headers too large (the connection is closed)",
           500: "Internal error",
           503: "Busy: too much work in flight, or too many open connections (retry after "
                "Retry-After seconds); or the computation ran past its deadline (no "
                "Retry-After: the same request would take as long again)"}

_HEADERS = {
    401: {"WWW-Authenticate": {"description": "The scheme to authenticate with: Bearer",
                               "schema": {"type": "string", "enum": ["Bearer"]}}},
    503: {"Retry-After": {"description": "Seconds to wait before retrying (sent when the "
                                         "service is busy, not past a deadline)",
                          "schema": {"type": "integer", "minimum": 1}}},
}



def problems(*statuses: int) -> Responses:
    """``responses`` entries of the problem+json errors a route can return."""
    responses: Responses = {}
    for status in statuses:
        response: dict[str, Any] = {"description": _TITLES[status],
                    "content": {PROBLEM_MEDIA_TYPE: {"schema": ref(Problem)}}}
        if status in _HEADERS:
            response["headers"] = _HEADERS[status]
        responses[status] = response
    return responses


def status_returns(*values: str, description: str = "Status") -> dict[str, Any]:
    """The JSON ``{"status": ...}`` of a probe, one of ``values``."""
    schema = {"type": "object", "required": ["status"], "additionalProperties": False,
              "properties": {"status": {"type": "string", "enum": list(values)}}}
    return {"description": description, "content": {"application/json": {"schema": schema}}}


def _problems_for_validation(doc: dict[str, Any]) -> None:
    """Document FastAPI's automatic 422 as the problem+json the service really sends."""
    problem_422 = problems(422)[422]
    for operations in doc.get("paths", {}).values():
        for operation in operations.values():
            if "422" in operation.get("responses", {}):
                operation["responses"]["422"] = problem_422
    for name in ("HTTPValidationError", "ValidationError"):
        doc.get("components", {}).get("schemas", {}).pop(name, None)


def _edge_responses(doc: dict[str, Any]) -> None:
    """Document what the service's edge adds to every operation, and who may call it.

    Any request may get a 408 or a 431 (the connection limits, see connections.py), a
    413 (its ``Content-Length`` over the limit, answered before routing), a 503 with
    ``Retry-After`` (a connection over the cap; on ``/v1/*`` also the admission
    budget) or a 500; a ``/v1/*`` one a 401 when the server has an API key, which is
    why its security is the bearer key *or* nothing. That is the document's own
    security, which the ``/v1/*`` operations inherit, and the others override with
    none: a generator that reads an operation's own security as "a key is required"
    (openapi-python-client) then takes a client with or without one.
    """
    doc.setdefault("components", {})["securitySchemes"] = _SECURITY_SCHEMES
    for path, operations in doc.get("paths", {}).items():
        guarded = path.startswith(_GUARDED)
        for operation in operations.values():
            responses = operation.setdefault("responses", {})
            edge = problems(*((401,) if guarded else ()), 408, 413, 431, 500, 503)
            for status, response in edge.items():
                responses.setdefault(str(status), response)
            if guarded:
                operation.pop("security", None)
            else:
                operation["security"] = []
    doc["security"] = [{SECURITY_SCHEME: []}, {}]


def _without_null_defaults(schema: Json) -> Json:
    """``schema`` with no ``"default": null``: generators read one as "required"."""
    if isinstance(schema, dict):
        return {key: _without_null_defaults(value) for key, value in schema.items()
                if not (key == "default" and value is None)}
    if isinstance(schema, list):
        return [_without_null_defaults(value) for value in schema]
    return schema


def _defaults_in_descriptions(components: dict[str, Any]) -> None:
    """Move each property's ``default`` into its description.

    Generators read a property with a default as one always present (openapi-typescript
    with its default options types it as required), which a request need not be: an
    omitted ``torque_reaction`` is ``'outboard'``. The description keeps the value,
    before the unit in brackets if there is one.
    """
    for schema in components.values():
        for spec in schema.get("properties", {}).values():
            if "default" not in spec:
                continue
            note = f"default {json.dumps(spec.pop('default'))}"
            text = spec.get("description", "").rstrip()
            cut = text.rfind(" [") if text.endswith("]") else -1
            spec["description"] = (f"{text[:cut]}; {note}{text[cut:]}" if cut >= 0
                                   else f"{text}; {note}" if text else note.capitalize())


def build_openapi(app: FastAPI, documented: Iterable[type[BaseModel]] = ()) -> dict[str, Any]:
    """The app's OpenAPI document with the ``documented`` models and each route's
    (a JsonRoute's body and response models) as components, sorted."""
    doc = get_openapi(title=app.title, version=app.version, description=app.description,
                      routes=app.routes, tags=app.openapi_tags, servers=app.servers,
                      contact=app.contact, license_info=app.license_info,
                      separate_input_output_schemas=False)
    _problems_for_validation(doc)
    _edge_responses(doc)
    routes = [model for route in app.routes for model in getattr(route, "documented", ())]
    models: list[type[BaseModel]] = list(dict.fromkeys([Problem, *documented, *routes]))
    _, defs = models_json_schema([(model, "validation") for model in models], ref_template=_REF)
    components = doc.setdefault("components", {}).setdefault("schemas", {})
    for name, schema in defs.get("$defs", {}).items():
        components.setdefault(name, _without_null_defaults(schema))
    _defaults_in_descriptions(components)
    document: dict[str, Any] = json.loads(json.dumps(doc, sort_keys=True))
    return document
