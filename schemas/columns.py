"""The column form of a request: any number may be an array, one value per row.

:func:`columnar` derives it from a request model, so the two forms share every
field, description, bound and rule: a float field ``x`` becomes ``x: float |
list[float]`` with the same bounds on each element.
"""

from __future__ import annotations

import re
from functools import lru_cache
from typing import Annotated, Optional, Union

from pydantic import BaseModel, Discriminator, Field, Tag, create_model
from pydantic.fields import FieldInfo

from .fields import is_number_field, is_optional, nested_model
from .requests import SteadyStateRequest

__all__ = ["columnar", "ColumnsRequest", "UNION_TAGS"]

#: Tags of the number-or-array union; they are not fields, so error locations omit them.
UNION_TAGS = frozenset({"<number>", "<array>"})
_UNIT = re.compile(r"\s*(\[[^\]]+\])\s*$")


def _kind(value) -> str:
    return "<array>" if isinstance(value, list) else "<number>"


def _column_field(field: FieldInfo):
    element = Annotated[(float, *field.metadata)] if field.metadata else float
    column = Annotated[list[element], Field(min_length=1)]
    annotation = Annotated[Union[Annotated[element, Tag("<number>")],
                                 Annotated[column, Tag("<array>")]], Discriminator(_kind)]
    if is_optional(field):
        annotation = Optional[annotation]
    text = field.description or ""
    unit = _UNIT.search(text)
    head, tail = (text[:unit.start()], " " + unit.group(1)) if unit else (text, "")
    description = f"{head}; or an array of such values, one per row{tail}"
    default = ... if field.is_required() else field.default
    return annotation, Field(default, description=description)


@lru_cache(maxsize=None)
def columnar(model: type[BaseModel]) -> type[BaseModel]:
    """The column form of ``model`` (cached: one class per model)."""
    fields = {}
    for name, field in model.model_fields.items():
        nested = nested_model(field)
        if nested is not None:
            inner = columnar(nested)
            annotation = inner | None if is_optional(field) else inner
            default = ... if field.is_required() else field.default
            fields[name] = (annotation, Field(default, description=field.description))
        elif is_number_field(field):
            fields[name] = _column_field(field)
    return create_model(f"Columns{model.__name__}", __base__=model, __doc__=(
        f"{model.__doc__ or model.__name__} Column form: numbers may be arrays."), **fields)


ColumnsRequest = columnar(SteadyStateRequest)
