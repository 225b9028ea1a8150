"""The OpenAPI document: request and response schemas straight from the Pydantic models.

Routes read their bodies as raw bytes and validate them with Pydantic (no JSON
round trip through Python objects), so FastAPI does not see the models. Each
route states its body and responses with :func:`json_body` and :func:`returns`;
:func:`build_openapi` then adds every model so named to the components. All are
described in pydantic's validation mode, so that a model used both in a request and
in a response (a preset's request) is one component, not an -Input/-Output pair,
and a field that may be absent from an answer (a problem's ``errors``) is optional.
"""

from __future__ import annotations

import json
from typing import Any

from fastapi import FastAPI
from fastapi.openapi.utils import get_openapi
from pydantic import BaseModel
from pydantic.json_schema import models_json_schema

from schemas import Problem

__all__ = ["json_body", "returns", "problems", "build_openapi", "operation_id", "path_parameter",
           "PROBLEM_MEDIA_TYPE"]

PROBLEM_MEDIA_TYPE = "application/problem+json"
_REF = "#/components/schemas/{model}"
_MODELS: dict[type[BaseModel], None] = {}


def operation_id(route) -> str:
    """A route's stable operation id: its function's name."""
    return route.name


def path_parameter(name: str, schema: dict, description: str) -> dict:
    """``openapi_extra`` documenting a path parameter the route reads itself.

    Routes take path parameters from ``request.path_params`` rather than as typed
    function arguments: FastAPI's analysis of a typed argument imports its
    pydantic v1 compatibility layer, about 15 ms of start-up.
    """
    return {"parameters": [{"name": name, "in": "path", "required": True,
                            "schema": schema, "description": description}]}


def _ref(model: type[BaseModel]) -> dict:
    _MODELS[model] = None
    return {"$ref": f"#/x-models/{model.__name__}"}


def json_body(model: type[BaseModel], examples: dict[str, Any] | None = None) -> dict:
    """``openapi_extra`` of a route whose JSON body is ``model``."""
    content: dict[str, Any] = {"schema": _ref(model)}
    if examples:
        content["examples"] = {
            name: {"summary": name, "value": value} for name, value in examples.items()
        }
    return {"requestBody": {"required": True, "content": {"application/json": content}}}


def returns(model: type[BaseModel] | None = None, description: str = "Success",
            media_types: dict[str, dict] | None = None) -> dict:
    """The 200 entry of a route's ``responses``: JSON of ``model`` and/or other media."""
    content = dict(media_types or {})
    if model is not None:
        content["application/json"] = {"schema": _ref(model)}
    return {200: {"description": description, "content": content}}


def problems(*statuses: int) -> dict:
    """``responses`` entries of the problem+json errors a route can return."""
    titles = {400: "Malformed JSON", 401: "Unauthorized", 404: "Not found",
              413: "Request too large", 415: "Unsupported media type",
              422: "Invalid input"}
    schema = _ref(Problem)
    return {status: {"description": titles[status],
                     "content": {PROBLEM_MEDIA_TYPE: {"schema": schema}}}
            for status in statuses}


def _resolve(node: Any, names: dict[str, str]) -> Any:
    if isinstance(node, dict):
        ref = node.get("$ref")
        if isinstance(ref, str) and ref.startswith("#/x-models/"):
            return {"$ref": names[ref]}
        return {key: _resolve(value, names) for key, value in node.items()}
    if isinstance(node, list):
        return [_resolve(value, names) for value in node]
    return node


def _problems_for_validation(doc: dict, problem_422: dict) -> None:
    """Document FastAPI's automatic 422 as the problem+json the service really sends."""
    for operations in doc.get("paths", {}).values():
        for operation in operations.values():
            if "422" in operation.get("responses", {}):
                operation["responses"]["422"] = problem_422
    for name in ("HTTPValidationError", "ValidationError"):
        doc.get("components", {}).get("schemas", {}).pop(name, None)


def build_openapi(app: FastAPI) -> dict:
    """The app's OpenAPI document with all the named models as components, sorted."""
    doc = get_openapi(title=app.title, version=app.version, description=app.description,
                      routes=app.routes, tags=app.openapi_tags)
    problem_422 = problems(422)[422]
    keys = [(model, "validation") for model in _MODELS]
    refs, defs = models_json_schema(keys, ref_template=_REF)
    names = {f"#/x-models/{model.__name__}": refs[(model, mode)]["$ref"]
             for model, mode in keys}
    _problems_for_validation(doc, problem_422)
    doc = _resolve(doc, names)
    doc.setdefault("components", {}).setdefault("schemas", {}).update(defs.get("$defs", {}))
    return json.loads(json.dumps(doc, sort_keys=True))
