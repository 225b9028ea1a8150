"""Looking into the models' fields: optional types unwrapped, nested models, paths."""

from __future__ import annotations

from pydantic import BaseModel
from pydantic.fields import FieldInfo

__all__ = ["annotation_args", "is_optional", "nested_model", "is_number_field", "field_at"]


def annotation_args(annotation) -> tuple:
    """The members of a union annotation (``X | None`` -> ``(X, None)``), else ``(X,)``."""
    return getattr(annotation, "__args__", None) or (annotation,)


def is_optional(field: FieldInfo) -> bool:
    """Whether the field's type admits None."""
    return type(None) in annotation_args(field.annotation)


def nested_model(field: FieldInfo) -> type[BaseModel] | None:
    """The model a field holds (possibly optional), or None for a plain value."""
    models = [a for a in annotation_args(field.annotation)
              if isinstance(a, type) and issubclass(a, BaseModel)]
    return models[0] if models else None


def is_number_field(field: FieldInfo) -> bool:
    """Whether the field holds a float (possibly optional)."""
    return float in annotation_args(field.annotation)


def field_at(model: type[BaseModel], path: str) -> FieldInfo:
    """The field of ``model`` at dotted ``path`` (KeyError if there is none)."""
    *parents, last = path.split(".")
    for name in parents:
        model = nested_model(model.model_fields[name])
        if model is None:
            raise KeyError(path)
    return model.model_fields[last]
