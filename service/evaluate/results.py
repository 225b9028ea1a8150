"""Model results to the response layout of the contract, from the quantity registry.

The layout is :data:`service.model.quantities.STEADY_STATE`: each output's dotted
path and getter. The getters are plain arithmetic, so one response is built from
floats and a whole sweep's columns from arrays alike.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from operator import itemgetter
from typing import Any, TypeAlias

import orjson

from service.lazy import numpy as np
from service.model.params import Load, Vehicle
from service.model.pitchplane import LIMITED_BY
from service.model.quantities import (
    OUTPUTS,
    STEADY_STATE,
    TRACTION,
    TRACTION_OUTPUTS,
    WHOLE_CAR,
    WHOLE_CAR_STEADY_STATE,
    Getter,
    Quantity,
    by_path,
    result_key,
)
from service.model.results import SteadyState
from service.model.ride_tracks import nested

__all__ = ["State", "OUTPUTS", "output_count", "output_columns", "steady_state_json",
           "response_paths", "response_values",
           "steady_state_response", "responses_json", "Reader", "reader"]


#: A steady state with the model's parameters it is of.
State: TypeAlias = "tuple[Vehicle, Load, SteadyState]"


def _template(quantities: tuple[Quantity, ...]) -> bytes:
    """The JSON of one response with a ``%b`` in place of each number, in the order of
    ``quantities``."""
    marker = "\u0000"
    paths = [q.path for q in quantities]
    return orjson.dumps(nested(dict.fromkeys(paths, marker))).replace(orjson.dumps(marker),
                                                                     b"%b")


_TEMPLATE = _template(STEADY_STATE)
#: The whole car's response (with ``vehicle.track``): its own template, the pitch-plane
#: car's left as it was.
_WHOLE_TEMPLATE = _template(WHOLE_CAR_STEADY_STATE)
#: The whole car's outputs in its response order, and the positions of its yes-or-no
#: outputs there (written true or false).
_WHOLE_OUTPUTS = tuple(q.path for q in WHOLE_CAR_STEADY_STATE)
_BOOLEANS = tuple(i for i, q in enumerate(WHOLE_CAR_STEADY_STATE) if q.boolean)


def _whole_car(result: Any) -> bool:
    """Whether a result (or columns) is of the whole car."""
    return "roll" in result


def _booleans(tokens: list[bytes], values: list[Any] | None = None) -> list[bytes]:
    """A whole car's number tokens with its yes-or-no outputs as JSON booleans;
    ``values``: the floats the tokens were written of, when at hand (orjson writes a
    finite float's shortest repr, which reads back as the same float)."""
    for index in _BOOLEANS:
        token = tokens[index]
        if token != b"null":
            number = float(token) if values is None else values[index]
            tokens[index] = b"true" if number > 0.5 else b"false"
    return tokens


def output_count(whole_car: bool) -> int:
    """Output columns of a steady state's answer: the pitch-plane car's, with the whole
    car's when ``whole_car`` (a track)."""
    return len(OUTPUTS) + (len(WHOLE_CAR) if whole_car else 0)


def _column(value: Any, size: int) -> np.ndarray:
    """``value`` as a contiguous float array of ``size`` (a scalar is repeated)."""
    array = np.asarray(value, dtype=float)
    if array.shape == (size,):
        return np.ascontiguousarray(array)
    return np.full(size, array)


def output_columns(vehicle: Vehicle, load: Load, result: SteadyState,
                   names: Sequence[str] | None = None,
                   size: int = 1) -> dict[str, Any]:
    """The outputs ``names`` (default all, with the traction outputs where the request
    asks for traction) as float arrays of ``size`` (NaN: undefined)."""
    if names is None:
        quantities = (*STEADY_STATE, *(TRACTION if _has_traction(result) else ()),
                      *(WHOLE_CAR if _whole_car(result) else ()))
    else:
        quantities = tuple(by_path(name) for name in names)
    return {q.path: _column(q.get(vehicle, load, result), size) for q in quantities}


def _has_traction(result: SteadyState) -> bool:
    return "traction_max_acceleration_g" in result


def _traction_object(values: dict[str, Any]) -> dict[str, Any]:
    """The response's ``traction`` object from its numbers by path (one point)."""
    def number(path: str) -> float | None:
        value = float(values[path])
        return None if math.isnan(value) else value

    return {"max_acceleration_g": number("traction.max_acceleration_g"),
            "limited_by": LIMITED_BY[int(values["traction.limited_by"])],
            "utilisation": {"front": number("traction.utilisation.front"),
                            "rear": number("traction.utilisation.rear")},
            "wheelspin": bool(values["traction.wheelspin"])}


def _with_traction(response: bytes, values: dict[str, Any]) -> bytes:
    """A response's JSON with its ``traction`` object last."""
    return response[:-1] + b',"traction":' + orjson.dumps(_traction_object(values)) + b"}"


#: The values of many quantities of one point, in their order: ``read(vehicle, load,
#: result)``.
Reader: TypeAlias = "Callable[[Vehicle, Load, SteadyState], list[Any]]"


def _items(keys: Sequence[Any]) -> Callable[[Any], tuple[Any, ...]]:
    """``itemgetter`` of ``keys`` that always answers a tuple (one key too)."""
    if len(keys) == 1:
        only = keys[0]
        return lambda mapping: (mapping[only],)
    return itemgetter(*keys)


def reader(quantities: Sequence[Quantity]) -> Reader:
    """The values of ``quantities`` of one point, in their order: the ones that are the
    model's result keys (:func:`~service.model.quantities.result_key`) read at once,
    the other getters called; what each getter gives, as it gives it."""
    keys = [key for q in quantities if (key := result_key(q)) is not None]
    others = [q.get for q in quantities if result_key(q) is None]
    if not others:
        by_key = _items(keys)
        return lambda vehicle, load, result: list(by_key(result))
    if not keys:
        return lambda vehicle, load, result: [get(vehicle, load, result) for get in others]
    # each quantity's place among the keys' values followed by the others'
    places, key_count, other_count = [], 0, len(keys)
    for q in quantities:
        if result_key(q) is not None:
            places.append(key_count)
            key_count += 1
        else:
            places.append(other_count)
            other_count += 1
    by_key, in_order = _items(keys), _items(places)

    def read(vehicle: Vehicle, load: Load, result: SteadyState) -> list[Any]:
        values = [*by_key(result), *[get(vehicle, load, result) for get in others]]
        return list(in_order(values))

    return read


def _placed(quantity: Quantity) -> tuple[tuple[str, ...], str, Getter, bool, bool]:
    *groups, key = quantity.path.split(".")
    return tuple(groups), key, quantity.get, quantity.nullable, quantity.boolean


#: Each output as (its groups, its key, getter, nullable, boolean), in response order:
#: the pitch-plane car's and the whole car's.
_LAYOUT = tuple(_placed(q) for q in STEADY_STATE)
_WHOLE_LAYOUT = tuple(_placed(q) for q in WHOLE_CAR_STEADY_STATE)
#: The values of each response's outputs, in its order.
_READ = reader(STEADY_STATE)
_WHOLE_READ = reader(WHOLE_CAR_STEADY_STATE)


def response_paths(whole_car: bool) -> tuple[str, ...]:
    """The dotted paths of a one-point response's outputs, in the order of
    :func:`response_values`: the whole car's or the pitch-plane car's."""
    return _WHOLE_OUTPUTS if whole_car else _PATHS


def response_values(vehicle: Vehicle, load: Load, result: SteadyState) -> list[Any]:
    """The values of a one-point response's outputs in its order (the paths of
    :func:`response_paths`), as each getter gives them: read once for the answer and
    its warnings."""
    return (_WHOLE_READ if _whole_car(result) else _READ)(vehicle, load, result)


_PATHS = tuple(q.path for q in STEADY_STATE)


def steady_state_json(vehicle: Vehicle, load: Load, result: SteadyState,
                      values: list[Any] | None = None) -> bytes:
    """The ``/v1/steady-state`` response of one point (floats) as JSON bytes, undefined
    outputs null: the numbers written at once by orjson and spliced into the
    one-response template, as for a batch. ``values``: :func:`response_values` of the
    point, when already read."""
    whole = _whole_car(result)
    if values is None:
        values = (_WHOLE_READ if whole else _READ)(vehicle, load, result)
    try:
        numbers = orjson.dumps(values)
    except TypeError:          # numpy scalars or one-element arrays of a nonlinear solve
        values = [float(np.ravel(value)[0]) for value in values]
        numbers = orjson.dumps(values)
    tokens = numbers[1:-1].split(b",")
    response = (_WHOLE_TEMPLATE % tuple(_booleans(tokens, values)) if whole
                else _TEMPLATE % tuple(tokens))
    if _has_traction(result):
        response = _with_traction(response, {q.path: np.ravel(q.get(vehicle, load, result))[0]
                                             for q in TRACTION})
    return response


def steady_state_response(vehicle: Vehicle, load: Load,
                          result: SteadyState) -> dict[str, Any]:
    """The ``/v1/steady-state`` response of one point (floats), undefined ratios null."""
    body: dict[str, Any] = {}
    for groups, key, get, nullable, boolean in (_WHOLE_LAYOUT if _whole_car(result)
                                                else _LAYOUT):
        number = float(np.ravel(get(vehicle, load, result))[0])
        value: float | bool | None = None if nullable and math.isnan(number) else number
        if boolean:
            value = number > 0.5
        node = body
        for group in groups:
            node = node.setdefault(group, {})
        node[key] = value
    if _has_traction(result):
        body["traction"] = _traction_object({q.path: np.ravel(q.get(vehicle, load, result))[0]
                                             for q in TRACTION})
    return body


def _tokens(columns: list[Any]) -> list[list[bytes]]:
    """The JSON tokens of each row of ``columns`` (arrays of one length > 0), NaN as
    null: all written at once by orjson as a 2-D array."""
    table = np.ascontiguousarray(np.column_stack(columns))
    tokens = orjson.dumps(table, option=orjson.OPT_SERIALIZE_NUMPY)[2:-2].replace(
        b"],[", b",").split(b",")
    width = len(columns)
    return [tokens[i:i + width] for i in range(0, len(tokens), width)]


def responses_json(columns: dict[str, Any], warnings: dict[int, list[Any]] | None = None) -> bytes:
    """``{"results": [...]}`` of the output ``columns`` (every output, in OUTPUTS order,
    of one length > 0), as JSON bytes; ``warnings`` by item index, for the items that
    have any.

    The numbers of all points are written at once by orjson (as a 2-D array, NaN as
    null) and spliced into the one-response template: no dicts per point.
    """
    traction = {path: columns[path] for path in TRACTION_OUTPUTS if path in columns}
    items = [_TEMPLATE % tuple(row) for row in _tokens([columns[path] for path in OUTPUTS])]
    if _whole_car(columns):    # NaN roll: an item of the pitch-plane car (a mixed batch)
        rows = np.flatnonzero(~np.isnan(np.asarray(columns["roll"], dtype=float)))
        if rows.size:
            whole = _tokens([np.asarray(columns[path])[rows] for path in _WHOLE_OUTPUTS])
            for index, row in zip(rows.tolist(), whole):
                items[index] = _WHOLE_TEMPLATE % tuple(_booleans(row))
    if traction:               # NaN limit: an item without traction (a batch of several)
        for index, limit in enumerate(traction["traction.max_acceleration_g"]):
            if not math.isnan(limit):
                items[index] = _with_traction(items[index], {path: values[index] for path,
                                                             values in traction.items()})
    for index, found in (warnings or {}).items():
        items[index] = items[index][:-1] + b',"warnings":' + orjson.dumps(found) + b"}"
    return b'{"results":[' + b",".join(items) + b"]}"
