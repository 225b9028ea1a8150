"""Model results to the response layout of the contract.

:func:`response_tree` is the one home of the response layout: plain arithmetic on
the model's inputs and results, so it builds a single response from floats and a
whole sweep's columns from arrays alike. Outputs are named by their dotted paths
in that tree (:data:`OUTPUTS`).
"""

from __future__ import annotations

import math

import orjson

from service.lazy import numpy as np

__all__ = ["OUTPUTS", "NULLABLE", "response_tree", "output_columns", "steady_state_response",
           "steady_state_responses_json"]

_DEG = 180.0 / math.pi


def response_tree(inputs: dict, result: dict) -> dict:
    """The steady-state response, leaves as floats or arrays (NaN where undefined)."""
    pitch = result["pitch"]
    return {
        "bounce": result["bounce"],
        "pitch": pitch,
        "pitch_deg": pitch * _DEG,
        "longitudinal_force": inputs["front_force"] + inputs["rear_force"],
        "pitch_components": {
            "load_transfer": result["theta0"],
            "front_geometry": result["theta1"],
            "rear_geometry": result["theta2"],
        },
        "effectiveness": {
            "front_percent": result["front_effectiveness"],
            "rear_percent": result["rear_effectiveness"],
        },
        "front": {
            "longitudinal_force": inputs["front_force"],
            "derivative": inputs["front_derivative"],
            "vertical_force": result["front_vertical_force"],
            "deflection": result["front_deflection"],
            "anti_percent": result["front_anti_percent"],
        },
        "rear": {
            "longitudinal_force": inputs["rear_force"],
            "derivative": inputs["rear_derivative"],
            "vertical_force": result["rear_vertical_force"],
            "deflection": result["rear_deflection"],
            "anti_percent": result["rear_anti_percent"],
        },
    }


def _flatten(tree: dict, prefix: str = "") -> dict:
    flat = {}
    for key, value in tree.items():
        if isinstance(value, dict):
            flat.update(_flatten(value, f"{prefix}{key}."))
        else:
            flat[prefix + key] = value
    return flat


_KEYS = ("front_force", "rear_force", "front_derivative", "rear_derivative", "pitch",
         "bounce", "theta0", "theta1", "theta2", "front_effectiveness",
         "rear_effectiveness", "front_vertical_force", "rear_vertical_force",
         "front_deflection", "rear_deflection", "front_anti_percent", "rear_anti_percent")
_SAMPLE = dict.fromkeys(_KEYS, 1.0)

#: Every output quantity, by dotted response path, in response order.
OUTPUTS = tuple(_flatten(response_tree(_SAMPLE, _SAMPLE)))


def _template() -> bytes:
    """The JSON of one response with a ``%b`` in place of each number, in OUTPUTS order."""
    marker = "\u0000"
    tree = response_tree(_SAMPLE, _SAMPLE)

    def mark(node):
        return {k: mark(v) if isinstance(v, dict) else marker for k, v in node.items()}

    return orjson.dumps(mark(tree)).replace(orjson.dumps(marker), b"%b")


_TEMPLATE = _template()

#: Outputs that are null where undefined (theta0 = 0, or Fx = 0), as (group, key).
NULLABLE = (("effectiveness", "front_percent"), ("effectiveness", "rear_percent"),
            ("front", "anti_percent"), ("rear", "anti_percent"))


def _column(value, size: int) -> np.ndarray:
    """``value`` as a contiguous float array of ``size`` (a scalar is repeated)."""
    array = np.asarray(value, dtype=float)
    if array.shape == (size,):
        return np.ascontiguousarray(array)
    return np.full(size, array)


def output_columns(inputs: dict, result: dict, names=None, size: int = 1) -> dict:
    """The outputs ``names`` (default all) as float arrays of ``size``."""
    flat = _flatten(response_tree(inputs, result))
    return {name: _column(flat[name], size) for name in (OUTPUTS if names is None else names)}


def steady_state_response(inputs: dict, result: dict) -> dict:
    """The ``/v1/steady-state`` response of one point (floats), undefined ratios null."""
    body = response_tree(inputs, result)
    for group, key in NULLABLE:
        if math.isnan(body[group][key]):
            body[group][key] = None
    return body


def steady_state_responses_json(inputs: dict, result: dict, size: int) -> bytes:
    """``{"results": [...]}`` for column arrays of ``size`` (> 0) points, as JSON bytes.

    The numbers of all points are written at once by orjson (as a 2-D array, NaN as
    null) and spliced into the one-response template: no dicts per point.
    """
    columns = output_columns(inputs, result, size=size)
    table = np.ascontiguousarray(np.column_stack(list(columns.values())))
    tokens = orjson.dumps(table, option=orjson.OPT_SERIALIZE_NUMPY)[2:-2].replace(
        b"],[", b",").split(b",")
    width = len(columns)
    template = _TEMPLATE
    items = [template % tuple(tokens[i:i + width]) for i in range(0, len(tokens), width)]
    return b'{"results":[' + b",".join(items) + b"]}"
