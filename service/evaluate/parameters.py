"""Free parameters of a base request, by dotted path: sweep axes and design fields.

One home for the checks that a path names a numeric field of the steady-state
request that the base sets, and that values lie within that field's own Pydantic
bounds; each failure is a 422 whose ``loc`` the caller gives; and for how a study's
values are set in its base (:func:`study_point`: a wheelbase moves the axles with it).
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from typing import Annotated, Any

from pydantic import TypeAdapter, ValidationError
from pydantic.fields import FieldInfo

from schemas.fields import field_at, get_in, is_number_field, with_values
from schemas.points import DesignPoint

from .errors import invalid

__all__ = ["numeric_field", "out_of_range", "study_point", "WHEELBASE"]


_ADAPTERS: dict[int, tuple[FieldInfo, TypeAdapter[Any]]] = {}


def _values_adapter(field: FieldInfo) -> TypeAdapter[Any]:
    """Pydantic's own validator of a list of values of a request field (built once per
    field: building one costs far more than a small request's physics)."""
    known = _ADAPTERS.get(id(field))
    if known is None or known[0] is not field:
        adapter = TypeAdapter(list[Annotated[(float, *field.metadata)]] if field.metadata
                              else list[float])
        known = _ADAPTERS[id(field)] = (field, adapter)
    return known[1]


@functools.lru_cache(maxsize=256)
def _point_field(path: str) -> tuple[FieldInfo | None, bool]:
    """The design point's field at ``path`` (None if there is none) and whether it
    holds a number: looked up once per path (the walk through the schema's unions
    costs more than a linear design's solve)."""
    try:
        field = field_at(DesignPoint, path)
    except KeyError:
        return None, False
    return field, is_number_field(field)


def numeric_field(base: dict[str, Any], path: str, loc: Sequence[Any], verb: str) -> FieldInfo:
    """The field at ``path`` of the design point (the steady-state request and the other
    analyses' inputs), a number that ``base`` sets.

    Raises a 422 at ``loc`` otherwise; ``verb`` ("sweep it", "free it") ends the
    message for a field the base leaves out.
    """
    field, number = _point_field(path)
    if field is None:
        raise invalid(loc, f"'{path}' is not a field of the steady-state request or of "
                           "the design point's analyses")
    if not number:
        raise invalid(loc, f"'{path}' is not a numeric field")
    if get_in(base, path) is None:
        raise invalid(loc, f"'{path}' is not set in the base request; set it there to {verb}")
    return field


def out_of_range(field: FieldInfo, values: Sequence[float]) -> tuple[int, str] | None:
    """The first of ``values`` outside the field's bounds, as ``(position, reason)``;
    None when all are inside."""
    try:
        _values_adapter(field).validate_python(list(values))
    except ValidationError as exc:
        error = exc.errors(include_url=False)[0]
        msg = error["msg"]
        return int(error["loc"][0]), f"{msg[0].lower()}{msg[1:]}"
    return None


#: The study parameter that sets other fields with it (see :func:`study_point`).
WHEELBASE = "vehicle.wheelbase"


def study_point(base: dict[str, Any], values: dict[str, Any]) -> dict[str, Any]:
    """The design point ``base`` with each dotted path of ``values`` set (numbers or
    arrays): the one way a sweep, a sample, a sensitivity study or a design sets its
    parameters.

    A wheelbase ``L'`` is a length of the car, not a field to set alone (the request
    requires ``a + b = L``): the c.g.'s distances move with it, ``a' = a L'/L`` and
    ``b' = L' - a'``, so the c.g. keeps its place as a fraction of the wheelbase
    (``a/L`` held) and the wheelbase check holds to rounding. Where the study also sets
    one of ``a`` and ``b``, the other is ``L'`` less it; where it sets both, they are as
    set and the model checks their sum. Other fields (the pitch inertia, the seats'
    ``x``) are as the base gives them.
    """
    if WHEELBASE not in values:
        return with_values(base, values)
    vehicle = base["vehicle"]
    wheelbase = values[WHEELBASE]
    moved: dict[str, Any] = {}
    if "vehicle.a" in values and "vehicle.b" not in values:
        moved["vehicle.b"] = wheelbase - values["vehicle.a"]
    elif "vehicle.b" in values and "vehicle.a" not in values:
        moved["vehicle.a"] = wheelbase - values["vehicle.b"]
    elif "vehicle.a" not in values:
        given = vehicle.get("wheelbase")
        front = vehicle["a"] * wheelbase / (vehicle["a"] + vehicle["b"] if given is None
                                            else given)
        moved = {"vehicle.a": front, "vehicle.b": wheelbase - front}
    return with_values(base, {**values, **moved})
