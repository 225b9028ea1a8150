"""Model results to the response layout of the contract.

:data:`OUTPUTS` is the one table of output quantities, named by their dotted
response paths: a single response nests them, a batch nests them per item, a sweep
returns them as columns. Each entry is plain arithmetic on the model's inputs and
results, so it takes floats or arrays alike.
"""

from __future__ import annotations

import math
from typing import Callable

import numpy as np

__all__ = ["OUTPUTS", "NULLABLE", "output_columns", "steady_state_response",
           "steady_state_responses"]

_DEG = 180.0 / math.pi

Output = Callable[[dict, dict], object]

#: Every output quantity, by dotted response path: ``f(inputs, result)``.
OUTPUTS: dict[str, Output] = {
    "bounce": lambda i, r: r["bounce"],
    "pitch": lambda i, r: r["pitch"],
    "pitch_deg": lambda i, r: r["pitch"] * _DEG,
    "longitudinal_force": lambda i, r: i["front_force"] + i["rear_force"],
    "pitch_components.load_transfer": lambda i, r: r["theta0"],
    "pitch_components.front_geometry": lambda i, r: r["theta1"],
    "pitch_components.rear_geometry": lambda i, r: r["theta2"],
    "effectiveness.front_percent": lambda i, r: r["front_effectiveness"],
    "effectiveness.rear_percent": lambda i, r: r["rear_effectiveness"],
    "front.longitudinal_force": lambda i, r: i["front_force"],
    "front.derivative": lambda i, r: i["front_derivative"],
    "front.vertical_force": lambda i, r: r["front_vertical_force"],
    "front.deflection": lambda i, r: r["front_deflection"],
    "front.anti_percent": lambda i, r: r["front_anti_percent"],
    "rear.longitudinal_force": lambda i, r: i["rear_force"],
    "rear.derivative": lambda i, r: i["rear_derivative"],
    "rear.vertical_force": lambda i, r: r["rear_vertical_force"],
    "rear.deflection": lambda i, r: r["rear_deflection"],
    "rear.anti_percent": lambda i, r: r["rear_anti_percent"],
}

#: Outputs that are null where undefined (theta0 = 0, or Fx = 0).
NULLABLE = frozenset({"effectiveness.front_percent", "effectiveness.rear_percent",
                      "front.anti_percent", "rear.anti_percent"})

# (group, key, path) for nesting, in the order of OUTPUTS
_NESTING = [tuple(path.split(".", 1)) if "." in path else (None, path) for path in OUTPUTS]


def output_columns(inputs: dict, result: dict, names=None, size: int | None = None) -> dict:
    """The outputs ``names`` (default all) as values or, with ``size``, arrays of that size."""
    names = OUTPUTS if names is None else names
    columns = {name: OUTPUTS[name](inputs, result) for name in names}
    if size is not None:
        columns = {name: _column(value, size) for name, value in columns.items()}
    return columns


def _column(value, size: int) -> np.ndarray:
    """``value`` as a contiguous float array of ``size`` (a scalar is repeated)."""
    array = np.asarray(value, dtype=float)
    if array.shape == (size,):
        return np.ascontiguousarray(array)
    return np.full(size, array)


def _nest(values: list) -> dict:
    body: dict = {}
    for (group, key), path, value in zip(_NESTING, OUTPUTS, values):
        if path in NULLABLE and value != value:  # NaN: undefined
            value = None
        if group is None:
            body[key] = value
        else:
            body.setdefault(group, {})[key] = value
    return body


def steady_state_response(inputs: dict, result: dict) -> dict:
    """The ``/v1/steady-state`` response of one point (floats in ``inputs`` and ``result``)."""
    return _nest([output(inputs, result) for output in OUTPUTS.values()])


def steady_state_responses(inputs: dict, result: dict, size: int) -> list[dict]:
    """One response per point of column arrays ``inputs`` and ``result``."""
    columns = [column.tolist() for column in output_columns(inputs, result, size=size).values()]
    return [_nest(values) for values in zip(*columns)]
