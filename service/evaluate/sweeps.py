"""Sweeps: the steady state (or any outputs) over a Cartesian grid of parameters.

The grid is checked and made plain data once (:func:`sweep_spec`), then expanded and
evaluated slice by slice (:func:`sweep_chunk`): on the whole grid by the route, chunk
by chunk by a job.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, TypedDict

from schemas.sweeps import Axis, SweepRequest
from service.lazy import numpy as np
from service.model.quantities import analysis_of
from service.model.sweep import axis_values, grid

from .analyses import evaluate_outputs, plan_outputs
from .columns import evaluate_columns, table_elements
from .errors import invalid
from .parameters import numeric_field, out_of_range
from .tables import Columns

__all__ = ["Sweep", "SweepSpec", "SweepPiece", "axis_length", "grid_size", "sweep_spec",
           "sweep_cut", "sweep_chunk", "sweep_grid"]


class SweepSpec(TypedDict):
    """A checked sweep as plain data (what a job stores)."""

    base: dict[str, Any]
    parameters: list[str]
    axes: list[list[float]]
    outputs: list[str] | None


class SweepPiece(SweepSpec):
    """The grid points ``[start, stop)`` of a sweep."""

    start: int
    stop: int


def _axis(base: dict[str, Any], index: int, axis: Axis) -> np.ndarray:
    path = axis.parameter
    field = numeric_field(base, path, ["axes", index, "parameter"], "sweep it")
    explicit = axis.values is not None
    values: np.ndarray = axis_values(axis.values, axis.start, axis.stop, axis.num)
    # the field's bounds are an interval: a linspace is inside when its ends are
    if axis.values is not None:
        checked = axis.values
    else:
        assert axis.start is not None and axis.stop is not None     # the model's rule
        checked = [axis.start, axis.stop]
    bad = out_of_range(field, checked)
    if bad is not None:
        position, reason = bad
        shown = checked[position]
        where = f"at position {position}" if explicit else ("start" if position == 0
                                                            else "stop")
        raise invalid(["axes", index, "values" if explicit else "start"],
                      f"value {shown:g} {where} is out of range for '{path}': {reason}")
    return values


@dataclass
class Sweep:
    """A computed grid: the swept columns and the output columns."""

    size: int
    parameters: Columns
    outputs: Columns

    def columns(self) -> Columns:
        return {**self.parameters, **self.outputs}


def axis_length(axis: Axis) -> int:
    """Values of one axis of the grid."""
    if axis.values is not None:
        return len(axis.values)
    assert axis.num is not None                                      # the model's rule
    return axis.num


def grid_size(request: SweepRequest) -> int:
    """Points of a sweep's grid."""
    return math.prod(axis_length(axis) for axis in request.axes)


def sweep_spec(request: SweepRequest, max_points: int) -> tuple[SweepSpec, int]:
    """The grid of a validated sweep request, checked (422s naming the axis), as plain
    data: ``({"base", "parameters", "axes", "outputs"}, points)``; the grid itself is
    expanded chunk by chunk (:func:`sweep_chunk`)."""
    base = request.base.model_dump()
    size = grid_size(request)
    if size > max_points:
        raise invalid(["axes"], f"the grid has {size} points, over the limit of {max_points} "
                                 "points per sweep")
    axes = [_axis(base, i, axis).tolist() for i, axis in enumerate(request.axes)]
    if request.outputs is not None:     # each output's analysis has its inputs: 422s now
        plan_outputs(base, request.outputs, lambda i: ["outputs", i])
    return SweepSpec(base=base, parameters=[a.parameter for a in request.axes], axes=axes,
                     outputs=request.outputs), size


def sweep_cut(spec: SweepSpec, start: int, stop: int) -> SweepPiece:
    """The grid points ``[start, stop)`` of a sweep (flat index, first axis slowest)."""
    return SweepPiece(base=spec["base"], parameters=spec["parameters"], axes=spec["axes"],
                      outputs=spec["outputs"], start=start, stop=stop)


def sweep_chunk(piece: SweepPiece) -> Columns:
    """The swept columns and the output columns of a slice of the grid: the one
    evaluation of a sweep, run on the whole grid by the route and chunk by chunk by a
    job."""
    axes = [np.asarray(values, dtype=float) for values in piece["axes"]]
    start, stop = piece["start"], piece["stop"]
    shape = tuple(len(axis) for axis in axes)
    if start == 0 and stop == math.prod(shape):
        flat = grid(axes)
    else:
        index = np.unravel_index(np.arange(start, stop), shape)
        flat = [axis[i] for axis, i in zip(axes, index)]
    columns: Columns = dict(zip(piece["parameters"], flat))
    names = piece["outputs"]
    if names is not None and any(analysis_of(name) is not None for name in names):
        plan = plan_outputs(piece["base"], names, lambda i: ["outputs", i])
        return {**columns, **evaluate_outputs(piece["base"], columns, plan, stop - start,
                                              ("base",), "grid point", offset=start)}
    outputs = evaluate_columns(piece["base"], columns, ("base",), "grid point", stop - start,
                               names=piece["outputs"], offset=start,
                               breakpoints=table_elements(piece["base"]), study=True)
    return {**columns, **outputs}


def sweep_grid(request: SweepRequest, max_points: int) -> Sweep:
    """The whole grid of a validated sweep request, evaluated."""
    spec, size = sweep_spec(request, max_points)
    columns = sweep_chunk(sweep_cut(spec, 0, size))
    swept = spec["parameters"]
    return Sweep(size, {name: columns[name] for name in swept},
                 {name: values for name, values in columns.items() if name not in swept})
