"""``POST /v1/sweeps`` and ``POST /v1/sweeps/plot``: parameter grids."""

from __future__ import annotations

import math
from dataclasses import dataclass

from fastapi import APIRouter, Request
from starlette.responses import Response

from schemas.columns import ColumnsResponse
from schemas.sweeps import SweepPlotRequest, SweepRequest
from service.lazy import numpy as np
from service.model.quantities import analysis_of
from service.model.sweep import axis_values, grid

from .admission import base_elements, column_cost, compute, plot_cost, table_elements
from .analyses import evaluate_outputs, plan_outputs
from .body import JsonRoute, off_loop_if_large
from .columns import evaluate_columns
from .jobs import respond_async
from .media import (
    COLUMN_MEDIA,
    CSV,
    NPZ,
    PNG,
    SVG,
    column_media_type,
    columns_response,
    negotiate,
)
from .openapi import IMAGES, examples, operation_id, problems, returns
from .parameters import numeric_field, out_of_range
from .presets import PRESETS
from .problems import invalid
from .results import OUTPUTS

router = APIRouter(prefix="/v1/sweeps", tags=["sweeps"], route_class=JsonRoute,
                   generate_unique_id_function=operation_id)

#: The most points one plot draws (more is unreadable, and slow to draw).
PLOT_MAX_POINTS = 20_000
#: The most curves one plot draws (drawing time grows with their square; more is a
#: legend taller than the plot).
PLOT_MAX_SERIES = 20

_EXAMPLE = {
    "paper-grid": {
        "base": PRESETS["paper-conventional"]["request"],
        "axes": [
            {"parameter": "longitudinal.force_ratio", "values": [1.0, 1.2, 1.4, 1.5, 1.7]},
            {"parameter": "suspension.rear.derivative", "start": -0.5, "stop": 0.5, "num": 3},
        ],
    }
}


def _axis(base: dict, index: int, axis) -> np.ndarray:
    path = axis.parameter
    field = numeric_field(base, path, ["axes", index, "parameter"], "sweep it")
    explicit = axis.values is not None
    values = axis_values(axis.values, axis.start, axis.stop, axis.num)
    # the field's bounds are an interval: a linspace is inside when its ends are
    checked = axis.values if explicit else [axis.start, axis.stop]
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
    parameters: dict[str, np.ndarray]
    outputs: dict[str, np.ndarray]

    def columns(self) -> dict[str, np.ndarray]:
        return {**self.parameters, **self.outputs}


def _axis_length(axis) -> int:
    return len(axis.values) if axis.values is not None else axis.num


def _grid_size(request: SweepRequest) -> int:
    return math.prod(_axis_length(axis) for axis in request.axes)


def sweep_spec(request: SweepRequest, max_points: int) -> tuple[dict, int]:
    """The grid of a validated sweep request, checked (422s naming the axis), as plain
    data: ``({"base", "parameters", "axes", "outputs"}, points)``; the grid itself is
    expanded chunk by chunk (:func:`sweep_chunk`)."""
    base = request.base.model_dump()
    size = _grid_size(request)
    if size > max_points:
        raise invalid(["axes"], f"the grid has {size} points, over the limit of {max_points} "
                                 "points per sweep")
    axes = [_axis(base, i, axis).tolist() for i, axis in enumerate(request.axes)]
    if request.outputs is not None:     # each output's analysis has its inputs: 422s now
        plan_outputs(base, request.outputs, lambda i: ["outputs", i])
    return {"base": base, "parameters": [a.parameter for a in request.axes], "axes": axes,
            "outputs": request.outputs}, size


def sweep_cut(spec: dict, start: int, stop: int) -> dict:
    """The grid points ``[start, stop)`` of a sweep (flat index, first axis slowest)."""
    return {**spec, "start": start, "stop": stop}


def sweep_chunk(piece: dict) -> dict[str, np.ndarray]:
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
    columns = dict(zip(piece["parameters"], flat))
    names = piece["outputs"]
    if names is not None and any(analysis_of(name) is not None for name in names):
        plan = plan_outputs(piece["base"], names, lambda i: ["outputs", i])
        return {**columns, **evaluate_outputs(piece["base"], columns, plan, stop - start,
                                              ("base",), "grid point", offset=start)}
    outputs = evaluate_columns(piece["base"], columns, ("base",), "grid point", stop - start,
                               names=piece["outputs"], offset=start,
                               breakpoints=table_elements(piece["base"]))
    return {**columns, **outputs}


def _compute(request: SweepRequest, max_points: int) -> Sweep:
    spec, size = sweep_spec(request, max_points)
    columns = sweep_chunk(sweep_cut(spec, 0, size))
    swept = spec["parameters"]
    return Sweep(size, {name: columns[name] for name in swept},
                 {name: values for name, values in columns.items() if name not in swept})


def _cost(request: SweepRequest, max_points: int, media_type: str) -> int:
    """The memory a sweep holds (see :func:`service.api.admission.column_cost`): its
    parameter and output columns, its curves' breakpoints."""
    size = min(_grid_size(request), max_points)
    columns = len(request.axes) + (len(request.outputs) if request.outputs is not None
                                   else len(OUTPUTS))
    return column_cost(size, columns, table_elements(request.base.model_dump()), media_type)


def _sweep_response(request: SweepRequest, max_points: int, media_type: str) -> Response:
    sweep = _compute(request, max_points)
    return columns_response(sweep.size, sweep.columns(), media_type)


@router.post(
    "",
    summary="Steady states over a Cartesian grid of parameters",
    response_model=ColumnsResponse,
    openapi_extra=examples(_EXAMPLE),
    responses={**problems(400, 413, 415, 422)},
)
async def sweep(request: Request, body: SweepRequest) -> Response:
    """Every output as a column over the grid.

    ``POST /v1/sweeps/csv`` answers the same grid as CSV, ``POST /v1/sweeps/npz`` as
    numpy's uncompressed ``.npz`` (one float64 array per column: the fastest for big
    grids). ``Prefer: respond-async`` runs it as a job (``/v1/jobs``).
    """
    return await _sweep(request, body, column_media_type(request))


@router.post("/csv", summary="Steady states over a grid of parameters, as CSV",
             response_class=Response, openapi_extra=examples(_EXAMPLE),
             responses={**returns(None, media_types={CSV: COLUMN_MEDIA[CSV]}),
                        **problems(400, 413, 415, 422)})
async def sweep_csv(request: Request, body: SweepRequest) -> Response:
    """The grid as CSV: a header row of the column names, one row per grid point,
    empty where an output is undefined."""
    return await _sweep(request, body, CSV)


@router.post("/npz", summary="Steady states over a grid of parameters, as numpy's .npz",
             response_class=Response, openapi_extra=examples(_EXAMPLE),
             responses={**returns(None, media_types={NPZ: COLUMN_MEDIA[NPZ]}),
                        **problems(400, 413, 415, 422)})
async def sweep_npz(request: Request, body: SweepRequest) -> Response:
    """The grid as an uncompressed ``.npz``, one float64 array per column (NaN where
    an output is undefined)."""
    return await _sweep(request, body, NPZ)


async def _sweep(request: Request, body: SweepRequest, media_type: str) -> Response:
    if (job := await respond_async(request, "sweeps", body)) is not None:
        return job
    limit = request.app.state.settings.sweep_max_points
    cost = await off_loop_if_large(request, _cost, body, limit, media_type)
    return await compute(request, cost, _sweep_response, body,
                         limit, media_type)


def _plot(request: SweepPlotRequest, max_points: int, png: bool) -> Response:
    parameters = [axis.parameter for axis in request.axes]
    if request.x not in parameters:
        raise invalid(["x"], f"'{request.x}' is not one of the axes: {', '.join(parameters)}")
    if request.series is not None and (request.series not in parameters
                                       or request.series == request.x):
        raise invalid(["series"], f"'{request.series}' must be another of the axes")
    series = [_axis_length(a) for a in request.axes if a.parameter == request.series]
    if series and series[0] > PLOT_MAX_SERIES:
        raise invalid(["series"], f"a plot draws at most {PLOT_MAX_SERIES} curves; this one "
                                   f"has {series[0]}")
    if _grid_size(request) > PLOT_MAX_POINTS:
        raise invalid(["axes"], f"a plot draws at most {PLOT_MAX_POINTS} points; this one has "
                                 f"{_grid_size(request)}")
    for index, axis in enumerate(request.axes):
        if axis.parameter not in (request.x, request.series) and _axis_length(axis) != 1:
            raise invalid(["axes", index], f"'{axis.parameter}' is neither x nor series, so "
                                            "it must hold a single value")
    from service.plots.sweep import plot_sweep  # matplotlib: loaded once the plot is known

    sweep = _compute(request.model_copy(update={"outputs": [request.y]}), max_points)
    image = plot_sweep(sweep.parameters, sweep.outputs[request.y], x=request.x, y=request.y,
                       series=request.series, base=request.base.model_dump(),
                       fmt="png" if png else "svg")
    return Response(image, media_type=PNG if png else SVG)


@router.post(
    "/plot",
    summary="A sweep drawn as curves",
    response_class=Response,
    openapi_extra=examples({"pitch-against-force-ratio": {
        **_EXAMPLE["paper-grid"], "x": "longitudinal.force_ratio", "y": "pitch",
        "series": "suspension.rear.derivative"}}),
    responses={**returns(None, media_types=IMAGES), **problems(400, 413, 415, 422)},
)
async def sweep_plot(request: Request, body: SweepPlotRequest) -> Response:
    """Output ``y`` against axis ``x``, one curve per ``series`` value; SVG or PNG."""
    limit = request.app.state.settings.sweep_max_points
    cost = plot_cost(min(_grid_size(body), PLOT_MAX_POINTS),
                     await off_loop_if_large(request, base_elements, body))
    return await compute(request, cost, _plot, body, limit,
                         negotiate(request, (SVG, PNG)) == PNG)
