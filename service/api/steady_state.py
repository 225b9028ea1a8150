"""``POST /v1/steady-state``, its batch form and its column form."""

from __future__ import annotations

from anyio import to_thread
from fastapi import APIRouter, Request
from pydantic import BaseModel
from starlette.responses import Response

from schemas import BatchRequest, BatchResponse, SteadyStateRequest, SteadyStateResponse
from schemas.columns import ColumnsRequest, ColumnsResponse
from schemas.fields import array_leaves, get_in, rule_at, with_values
from service.lazy import numpy as np
from service.model import work
from service.model.attitude import steady_state
from service.model.errors import ModelInputError

from .adapters import steady_state_params
from .admission import PER_LIST_NUMBER, batch_cost, column_cost, compute, table_elements
from .body import JsonRoute, off_loop_if_large
from .columns import evaluate_columns
from .jobs import respond_async
from .media import COLUMN_MEDIA, CSV, NPZ, column_media_type, columns_response, json_response
from .openapi import examples, operation_id, problems, returns
from .presets import PRESETS
from .problems import ProblemError, invalid, model_error
from .results import (
    OUTPUTS,
    TRACTION_OUTPUTS,
    output_columns,
    responses_json,
    steady_state_json,
)
from .warnings import field_warnings, flagged_rows, steady_values, steady_warnings, with_warnings

router = APIRouter(prefix="/v1", tags=["steady state"], route_class=JsonRoute,
                   generate_unique_id_function=operation_id)

#: Models the answers refer to (see openapi.py).
DOCUMENTED = (SteadyStateResponse, BatchResponse, ColumnsResponse)

_EXAMPLES = {preset_id: preset["request"] for preset_id, preset in PRESETS.items()}
_ERRORS = problems(400, 413, 415, 422)


@router.post(
    "/steady-state",
    summary="Steady-state bounce and pitch under a longitudinal force",
    openapi_extra=examples(_EXAMPLES),
    responses={**returns(SteadyStateResponse), **_ERRORS},
)
async def steady_state_single(body: SteadyStateRequest) -> Response:
    """Bounce, pitch, its breakdown into load transfer and geometry, and per-axle results;
    ``warnings`` when a number looks like another unit, an axle has more than 100 %
    anti or a wheel is near lift-off."""
    data = body.model_dump(exclude_none=True)
    vehicle, load = steady_state_params(data)
    result = steady_state(vehicle, load)
    warnings = (field_warnings(data, SteadyStateRequest)
                + steady_warnings(steady_values(vehicle, load, result), data))
    return Response(with_warnings(steady_state_json(vehicle, load, result), warnings),
                    media_type="application/json")


def _leaves(node: dict, prefix: str, numbers: dict, form: list) -> None:
    """The numbers of a request's data by dotted path, and everything else (strings,
    tables) as its form."""
    for key, value in node.items():
        path = prefix + key
        if isinstance(value, dict):
            _leaves(value, path + ".", numbers, form)
        elif type(value) is float or type(value) is int:
            numbers[path] = value
        else:
            form.append((path, tuple(value) if isinstance(value, list) else value))


def _batch_columns(items: list[dict], groups_out: list | None = None) -> dict[str, np.ndarray]:
    """Every output of every item, in order, as columns.

    Items of the same form (the same fields given, the same strings and tables: a
    suspension type, a spring curve) are evaluated together as one column request;
    each form once. A model error names the first item it concerns.
    """
    groups: dict[tuple, tuple[dict, list[int], dict[str, list]]] = {}
    for index, item in enumerate(items):
        numbers: dict = {}
        form: list = []
        _leaves(item, "", numbers, form)
        key = (tuple(numbers), tuple(form))
        group = groups.get(key)
        if group is None:
            group = groups[key] = (item, [], {path: [] for path in numbers})
        group[1].append(index)
        for path, value in numbers.items():
            group[2][path].append(value)
    size = len(items)
    columns: dict[str, np.ndarray] = {}
    failures = []
    for template, indices, values in groups.values():
        arrays = {path: np.asarray(column, dtype=float) for path, column in values.items()}
        try:
            vehicle, load = steady_state_params(with_values(template, arrays))
            outputs = output_columns(vehicle, load, steady_state(vehicle, load),
                                     size=len(indices))
            if TRACTION_OUTPUTS[0] in outputs:    # the items without traction: NaN
                for path in TRACTION_OUTPUTS:
                    columns.setdefault(path, np.full(size, np.nan))
        except ModelInputError as exc:
            failures.append((indices[exc.index or 0], exc))
            continue
        where = np.asarray(indices)
        for path, column in outputs.items():
            columns.setdefault(path, np.empty(size))[where] = column
        work.check(len(indices))
    if failures:
        first, error = min(failures, key=lambda failure: failure[0])
        raise model_error(error, prefix=("items", first))
    if groups_out is not None:
        groups_out.extend(groups.values())
    return columns


@router.post(
    "/steady-state/batch",
    summary="Many steady states in one call",
    openapi_extra=examples({"both-presets": {"items": list(_EXAMPLES.values())}}),
    responses={**returns(BatchResponse), **_ERRORS},
)
async def steady_state_batch(body: BatchRequest, request: Request) -> Response:
    """The steady state of each item, in order. The item limit is a setting."""
    limit = request.app.state.settings.batch_max_items
    if len(body.items) > limit:
        raise ProblemError(413, f"a batch holds at most {limit} items; got {len(body.items)}")
    if not body.items:
        return json_response({"results": []})
    # thousands of items take tens of milliseconds to dump: off the event loop
    items, breakpoints = await to_thread.run_sync(_batch_plan, body)
    return await compute(request, batch_cost(len(items), len(OUTPUTS), breakpoints),
                         _batch_answer, items)


def _batch_plan(body: BatchRequest) -> tuple[list[dict], int]:
    """The items as plain data, and the most table elements one of them has."""
    items = body.model_dump(exclude_none=True)["items"]
    return items, max(table_elements(item) for item in items)


def _batch_answer(items: list[dict]) -> Response:
    groups: list = []
    columns = _batch_columns(items, groups)
    return Response(responses_json(columns, _batch_warnings(items, columns, groups)),
                    media_type="application/json")


def _batch_warnings(items: list[dict], columns: dict, groups: list) -> dict[int, list[dict]]:
    """Each item's warnings, as its single request has them but located in the batch
    (``["body", "items", index, ...]``), by item index. The numbers of each group of
    items of one form are checked as arrays; an item with a number outside its unit's
    range (rare) is then checked whole, as a single request is."""
    suspects: set[int] = set()
    for template, indices, values in groups:
        if field_warnings(template, SteadyStateRequest):       # its tables, or its numbers
            suspects.update(indices)
            continue
        for path, numbers in values.items():
            covered = rule_at(SteadyStateRequest, tuple(path.split(".")))
            if covered is not None:
                bad = covered[1].breaks_each(np.asarray(numbers, dtype=float))
                suspects.update(np.asarray(indices)[bad].tolist())
    warnings = {index: found for index in sorted(suspects)
                if (found := field_warnings(items[index], SteadyStateRequest,
                                            ("body", "items", index)))}
    for index in flagged_rows(columns).tolist():
        warnings.setdefault(index, []).extend(steady_warnings(
            {path: values[index] for path, values in columns.items()}, items[index],
            ("body", "items", index), ("response", "results", index)))
    return warnings


def _rows(columns: dict[str, list], limit: int) -> int:
    sizes = {path: len(values) for path, values in columns.items()}
    size = max(sizes.values(), default=1)
    for path, length in sizes.items():
        if length != size:
            raise invalid(path.split("."), f"expected {size} values",
                          detail=f"{path}: {length} values, but other columns have {size}; "
                                 "every array must have one value per row")
    if size > limit:
        raise ProblemError(413, f"a column request holds at most {limit} rows; got {size}")
    return size


def _columns_plan(body: BaseModel, limit: int) -> tuple[dict, dict, int]:
    data = body.model_dump()
    columns = array_leaves(data, type(body))
    return data, columns, _rows(columns, limit)


def _columns_cost(data: dict, columns: dict, size: int, media_type: str) -> int:
    return (column_cost(size, len(OUTPUTS), _breakpoints(data, columns), media_type)
            + size * len(columns) * PER_LIST_NUMBER)


def _breakpoints(data: dict, columns: dict) -> int:
    """Table elements of a column request other than its row columns: those of its
    data with the columns (flat lists of numbers) left out, so that the rows are not
    walked number by number (a tenth of a 10 000-row request, twice)."""
    return table_elements(with_values(data, dict.fromkeys(columns, ())))


def columns_spec(body: BaseModel, limit: int) -> tuple[dict, int]:
    """A validated column request, its rows counted and checked:
    ``({"data", "paths"}, rows)``, ``paths`` its columns."""
    data, columns, size = _columns_plan(body, limit)
    return {"data": data, "paths": list(columns)}, size


def columns_cut(spec: dict, start: int, stop: int) -> dict:
    """Rows ``[start, stop)`` of a column request: each column cut, the rest kept."""
    data = spec["data"]
    rows = {path: get_in(data, path)[start:stop] for path in spec["paths"]}
    return {"data": with_values(data, rows), "paths": spec["paths"], "offset": start,
            "size": stop - start}


def columns_chunk(piece: dict) -> dict[str, np.ndarray]:
    """The output columns of rows of a column request: the one evaluation of the
    route, run on every row by it and chunk by chunk by a job."""
    data = piece["data"]
    arrays = {path: np.asarray(get_in(data, path), dtype=float) for path in piece["paths"]}
    return evaluate_columns(data, arrays, (), "row", piece["size"], offset=piece["offset"],
                            breakpoints=_breakpoints(data, arrays))


def _columns_answer(data: dict, columns: dict, size: int, media_type: str) -> Response:
    outputs = columns_chunk(columns_cut({"data": data, "paths": list(columns)}, 0, size))
    return columns_response(size, outputs, media_type)


_COLUMNS_EXAMPLE = {"two-force-ratios": {
    **PRESETS["paper-conventional"]["request"],
    "longitudinal": {**PRESETS["paper-conventional"]["request"]["longitudinal"],
                     "force_ratio": [1.0, 1.5, 2.0]}}}


@router.post(
    "/steady-state/columns",
    summary="Many steady states in column form",
    openapi_extra=examples(_COLUMNS_EXAMPLE),
    responses={**returns(ColumnsResponse), **_ERRORS},
)
async def steady_state_columns(body: ColumnsRequest,  # type: ignore[valid-type]
                               request: Request) -> Response:
    """A steady-state request whose numbers may be arrays, one value per row.

    Scalars apply to every row. The answer holds one array per output, named by its
    dotted response path, as for sweeps; ``POST /v1/steady-state/columns/csv`` and
    ``/npz`` answer the same table as CSV and as numpy's ``.npz``. For many rows this
    is far cheaper to parse, compute and write than a batch of objects (``Prefer:
    respond-async`` runs it as a job, ``/v1/jobs``); use a batch
    when rows differ in structure (suspension type, derivative or instant centre,
    distribution form).
    """
    return await _columns(body, request, column_media_type(request))


@router.post(
    "/steady-state/columns/csv",
    summary="Many steady states in column form, as CSV",
    openapi_extra=examples(_COLUMNS_EXAMPLE),
    response_class=Response,
    responses={**returns(None, media_types={CSV: COLUMN_MEDIA[CSV]}), **_ERRORS},
)
async def steady_state_columns_csv(body: ColumnsRequest,  # type: ignore[valid-type]
                                   request: Request) -> Response:
    """The column form's table as CSV: a header row of the dotted output paths, one
    row per input row, empty where an output is undefined."""
    return await _columns(body, request, CSV)


@router.post(
    "/steady-state/columns/npz",
    summary="Many steady states in column form, as numpy's .npz",
    openapi_extra=examples(_COLUMNS_EXAMPLE),
    response_class=Response,
    responses={**returns(None, media_types={NPZ: COLUMN_MEDIA[NPZ]}), **_ERRORS},
)
async def steady_state_columns_npz(body: ColumnsRequest,  # type: ignore[valid-type]
                                   request: Request) -> Response:
    """The column form's table as an uncompressed ``.npz``, one float64 array per
    output (NaN where undefined)."""
    return await _columns(body, request, NPZ)


async def _columns(body: BaseModel, request: Request, media_type: str) -> Response:
    if (job := await respond_async(request, "columns", body)) is not None:
        return job
    limit = request.app.state.settings.sweep_max_points
    data, columns, size = await to_thread.run_sync(_columns_plan, body, limit)
    cost = await off_loop_if_large(request, _columns_cost, data, columns, size, media_type)
    return await compute(request, cost, _columns_answer, data, columns, size, media_type)
