"""Dotted paths into the request models and into their data: one home for both.

A path names a field of a request by its keys, ``"suspension.front.stiffness"``.
:func:`field_at` finds its :class:`~pydantic.fields.FieldInfo` in a model (looking
into every model of a union, so that a choice of forms, a discriminated suspension
or a choice of springs, is searched whole); :func:`get_in` and :func:`with_values`
read and replace values at paths in the request's data (nested dicts, as
``model_dump`` gives); :func:`array_leaves` finds the arrays of a column request.
Sweeps, column requests and the design endpoint all use these.
"""

from __future__ import annotations

import re
import types
import typing
from typing import Any

from pydantic import BaseModel
from pydantic.fields import FieldInfo

__all__ = ["annotation_args", "is_optional", "nested_models", "is_number_field", "field_at",
           "split_unit",
           "get_in", "with_values", "array_leaves"]


def annotation_args(annotation) -> tuple:
    """The members of a union annotation, through ``Annotated`` and nested unions
    (``X | None`` -> ``(X, None)``), else ``(X,)``."""
    origin = typing.get_origin(annotation)
    if origin is typing.Annotated:
        return annotation_args(typing.get_args(annotation)[0])
    if origin in (typing.Union, types.UnionType):
        return tuple(m for arg in typing.get_args(annotation) for m in annotation_args(arg))
    return (annotation,)


def is_optional(field: FieldInfo) -> bool:
    """Whether the field's type admits None."""
    return type(None) in annotation_args(field.annotation)


def nested_models(field: FieldInfo) -> list[type[BaseModel]]:
    """The models a field may hold (every member of a union), empty for a plain value."""
    return [a for a in annotation_args(field.annotation)
            if isinstance(a, type) and issubclass(a, BaseModel)]


def is_number_field(field: FieldInfo) -> bool:
    """Whether the field holds a float (possibly optional)."""
    return float in annotation_args(field.annotation)


def field_at(model: type[BaseModel], path: str) -> FieldInfo:
    """The field of ``model`` at dotted ``path`` (KeyError if there is none).

    Where a field holds a union of models, the path may continue into any of them;
    the first that has it answers (one that takes more than null, if any does).
    """
    name, _, rest = path.partition(".")
    field = model.model_fields.get(name)
    if field is None:
        raise KeyError(path)
    if not rest:
        return field
    found = None
    for inner in nested_models(field):
        try:
            candidate = field_at(inner, rest)
        except KeyError:
            continue
        if candidate.annotation is not type(None):
            return candidate
        found = found or candidate   # a field that only takes null (a member's "absent")
    if found is None:
        raise KeyError(path)
    return found


def get_in(data: dict, path: str) -> Any:
    """The value at dotted ``path`` of nested dicts, None where any key is missing."""
    node: Any = data
    for key in path.split("."):
        if not isinstance(node, dict) or node.get(key) is None:
            return None
        node = node[key]
    return node


def with_values(data: dict, values: dict[str, Any]) -> dict:
    """A copy of nested dicts ``data`` with each dotted path of ``values`` set.

    Only the dicts are copied; leaves (arrays, lists) are shared.
    """
    def copy(tree):
        return {k: copy(v) if isinstance(v, dict) else v for k, v in tree.items()}

    result = copy(data)
    for path, value in values.items():
        *parents, last = path.split(".")
        node = result
        for key in parents:
            node = node[key]
        node[last] = value
    return result


def array_leaves(data: dict, model: type[BaseModel], prefix: str = "") -> dict[str, list]:
    """Every column (a list of numbers given for a number field of ``model``) in
    nested ``data``, by dotted path. Tables (a spring curve's points, fields that are
    lists in ``model`` itself) are never columns."""
    leaves: dict[str, list] = {}
    for key, value in data.items():
        field = model.model_fields.get(key)
        if field is None:
            continue
        if isinstance(value, dict):
            inner = _member_for(field, value)
            if inner is not None:
                leaves.update(array_leaves(value, inner, f"{prefix}{key}."))
        elif isinstance(value, list) and is_number_field(field):
            leaves[prefix + key] = value
    return leaves


def _member_for(field: FieldInfo, value: dict) -> type[BaseModel] | None:
    """The model of a union field that ``value`` (validated data) is an instance of: the
    one its discriminator names, else the only one."""
    members = nested_models(field)
    discriminator = field.discriminator
    if isinstance(discriminator, str) and len(members) > 1:
        for member in members:
            tag = member.model_fields[discriminator].annotation
            if value.get(discriminator) in typing.get_args(tag):
                return member
        return None
    return members[0] if members else None


_UNIT = re.compile(r"\s*\[([^\]]+)\]\s*$")


def split_unit(description: str | None) -> tuple[str, str | None]:
    """A field description and its unit: ``"Mass [kg]"`` -> ``("Mass", "kg")``.

    Every number of the contract has a description that ends with its unit in
    brackets; this is the one place that reads it back.
    """
    text = description or ""
    match = _UNIT.search(text)
    return (text[:match.start()], match.group(1)) if match else (text, None)
