"""The column form of a request: any number may be an array, one value per row.

:func:`columnar` derives it from a request model, so the two forms share every
field, description, bound and rule: a float field ``x`` becomes ``x: float |
list[float]`` with the same bounds on each element.
"""

from __future__ import annotations

import functools
import operator
from functools import cache
from typing import Annotated, Any

from pydantic import BaseModel, ConfigDict, Discriminator, Field, Tag, create_model
from pydantic.fields import FieldInfo

from .fields import is_number_field, is_optional, nested_models, split_unit
from .requests import SteadyStateRequest

__all__ = ["columnar", "ColumnsRequest", "ColumnsResponse", "UNION_TAGS"]

#: Tags of the unions (number or array; the suspension's type): they are not fields, so
#: error locations omit them.
UNION_TAGS = frozenset({"<number>", "<array>", "conventional", "coupled"})


def _kind(value: object) -> str:
    return "<array>" if isinstance(value, list) else "<number>"


def _column_field(field: FieldInfo) -> tuple[Any, FieldInfo]:
    # Annotations built at run time from a field's bounds: not static types.
    element: Any = Annotated[(float, *field.metadata)] if field.metadata else float
    column: Any = Annotated[list[element], Field(min_length=1)]
    choice = Annotated[element, Tag("<number>")] | Annotated[column, Tag("<array>")]
    annotation: Any = Annotated[choice, Discriminator(_kind)]
    if is_optional(field):
        annotation = annotation | None
    head, unit = split_unit(field.description)
    tail = f" [{unit}]" if unit else ""
    description = f"{head}; or an array of such values, one per row{tail}"
    default = ... if field.is_required() else field.default
    return annotation, Field(default, description=description)


@cache
def columnar(model: type[BaseModel]) -> type[BaseModel]:
    """The column form of ``model`` (cached: one class per model); ``model`` itself when
    it has no number to make a column of (a table such as a spring curve)."""
    # Values Any: create_model checks a ** mapping against its own keywords (__base__,
    # __doc__, ...) as well, which no field spec matches.
    fields: dict[str, Any] = {}
    for name, field in model.model_fields.items():
        nested = nested_models(field)
        if nested:
            inner: Any = functools.reduce(operator.or_, (columnar(model) for model in nested))
            annotation = inner | None if is_optional(field) else inner
            default = ... if field.is_required() else field.default
            fields[name] = (annotation, Field(default, description=field.description,
                                              discriminator=field.discriminator))
        elif is_number_field(field):
            fields[name] = _column_field(field)
    if not fields:   # nothing to make a column of (a table): the model itself
        return model
    return create_model(f"Columns{model.__name__}", __base__=model, __doc__=(
        f"{model.__doc__ or model.__name__} Column form: numbers may be arrays."),
        **fields)


ColumnsRequest = columnar(SteadyStateRequest)


class ColumnsResponse(BaseModel):
    """The column answer of a column request or a sweep: one array per column, one value
    per row (a grid point of a sweep, the first axis varying slowest)."""

    model_config = ConfigDict(defer_build=True)

    size: int = Field(description="Number of rows (grid points of a sweep) [-]")
    columns: dict[str, list[float | None]] = Field(
        description="One array per output, by its dotted response path, and for a sweep "
                    "per swept parameter, by its path; null where an output is undefined")
