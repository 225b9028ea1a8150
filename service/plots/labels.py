"""Axis labels with units, taken from the contract's field descriptions."""

from __future__ import annotations

import re

from schemas import SteadyStateRequest, SteadyStateResponse
from schemas.fields import field_at

_UNIT = re.compile(r"\[([^\]]+)\]\s*$")


def unit(path: str) -> str:
    """The unit of a request field or response output at dotted ``path``."""
    for model in (SteadyStateResponse, SteadyStateRequest):
        try:
            description = field_at(model, path).description or ""
        except KeyError:
            continue
        match = _UNIT.search(description)
        if match:
            return match.group(1)
    return "-"


def label(path: str) -> str:
    """``path [unit]``."""
    return f"{path} [{unit(path)}]"
