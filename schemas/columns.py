"""The column form of a request: any number may be an array, one value per row.

:func:`columnar` derives it from a request model, so the two forms share every
field, description, bound and rule: a float field ``x`` becomes ``x: float |
list[float]`` with the same bounds on each element.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Annotated, Optional, Union

from pydantic import BaseModel, ConfigDict, Discriminator, Field, Tag, create_model
from pydantic.fields import FieldInfo

from .fields import is_number_field, is_optional, nested_models, split_unit
from .requests import SteadyStateRequest

__all__ = ["columnar", "ColumnsRequest", "ColumnsResponse", "UNION_TAGS"]

#: Tags of the number-or-array union; they are not fields, so error locations omit them.
UNION_TAGS = frozenset({"<number>", "<array>"})


def _kind(value) -> str:
    return "<array>" if isinstance(value, list) else "<number>"


def _column_field(field: FieldInfo):
    element = Annotated[(float, *field.metadata)] if field.metadata else float
    column = Annotated[list[element], Field(min_length=1)]
    annotation = Annotated[Union[Annotated[element, Tag("<number>")],
                                 Annotated[column, Tag("<array>")]], Discriminator(_kind)]
    if is_optional(field):
        annotation = Optional[annotation]
    head, unit = split_unit(field.description)
    tail = f" [{unit}]" if unit else ""
    description = f"{head}; or an array of such values, one per row{tail}"
    default = ... if field.is_required() else field.default
    return annotation, Field(default, description=description)


@lru_cache(maxsize=None)
def columnar(model: type[BaseModel]) -> type[BaseModel]:
    """The column form of ``model`` (cached: one class per model)."""
    fields = {}
    for name, field in model.model_fields.items():
        nested = nested_models(field)
        if nested:
            inner = Union[tuple(columnar(model) for model in nested)]
            annotation = Optional[inner] if is_optional(field) else inner
            default = ... if field.is_required() else field.default
            fields[name] = (annotation, Field(default, description=field.description,
                                              discriminator=field.discriminator))
        elif is_number_field(field):
            fields[name] = _column_field(field)
    return create_model(f"Columns{model.__name__}", __base__=model, __doc__=(
        f"{model.__doc__ or model.__name__} Column form: numbers may be arrays."), **fields)


ColumnsRequest = columnar(SteadyStateRequest)


class ColumnsResponse(BaseModel):
    """The column answer: one array per output, one value per row."""

    model_config = ConfigDict(defer_build=True)

    size: int = Field(description="Number of rows [-]")
    columns: dict[str, list[float | None]] = Field(
        description="One array per output, by its dotted response path; null where an "
                    "output is undefined")
