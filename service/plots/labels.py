"""Axis labels with units: outputs from the quantity registry, inputs from the schema."""

from __future__ import annotations

from schemas import SteadyStateRequest
from schemas.fields import field_at, split_unit
from service.model import quantities


def unit(path: str) -> str:
    """The unit of a response output or a request field at dotted ``path``."""
    try:
        return quantities.unit_of(path)
    except KeyError:
        pass
    try:
        return split_unit(field_at(SteadyStateRequest, path).description)[1] or "-"
    except KeyError:
        return "-"


def label(path: str) -> str:
    """``path [unit]``."""
    return f"{path} [{unit(path)}]"
