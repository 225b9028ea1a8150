"""The steady state of one request, of a batch of items and of a column request.

A batch's items of one form (the same fields given, the same strings and tables) are
evaluated together as one column request; a column request's rows are evaluated
chunk by chunk (:func:`columns_chunk`), on every row by the route and on a slice of
them by a job.
"""

from __future__ import annotations

from typing import Any, TypeAlias, TypedDict

from pydantic import BaseModel

from schemas import SteadyStateRequest
from schemas.fields import array_leaves, get_in, rule_at, with_values
from service.lazy import numpy as np
from service.model import work
from service.model.attitude import steady_state
from service.model.errors import ModelInputError
from service.model.quantities import TRACTION_OUTPUTS, WHOLE_CAR_OUTPUTS

from .adapters import steady_state_params
from .columns import evaluate_columns, table_elements
from .errors import ProblemError, invalid
from .results import output_columns, response_values, responses_json, steady_state_json
from .tables import Columns
from .warnings import (
    field_warnings,
    flagged_rows,
    slips_blamed,
    steady_values,
    steady_warnings,
    with_warnings,
)

__all__ = ["ColumnsSpec", "ColumnsPiece", "single_json", "batch_json", "column_rows",
           "column_breakpoints", "columns_spec", "columns_cut", "columns_chunk", "columns_table",
           "batch_columns", "batch_warnings"]

#: Items of one form: the first of them (a template), their indices in the batch, and
#: their numbers by dotted path.
Group: TypeAlias = "tuple[dict[str, Any], list[int], dict[str, list[float]]]"


class ColumnsSpec(TypedDict):
    """A checked column request as plain data (what a job stores): its data and the
    dotted paths of its row columns."""

    data: dict[str, Any]
    paths: list[str]


class ColumnsPiece(ColumnsSpec):
    """Rows of a column request: ``size`` of them from row ``offset``."""

    offset: int
    size: int


def single_json(data: dict[str, Any]) -> bytes:
    """The answer of one validated steady-state request (plain data, ``None`` left
    out), with its warnings."""
    with slips_blamed(data, SteadyStateRequest):
        vehicle, load = steady_state_params(data)
        result = steady_state(vehicle, load)
    values = response_values(vehicle, load, result)      # read once for both
    warnings = (field_warnings(data, SteadyStateRequest)
                + steady_warnings(steady_values(vehicle, load, result, values), data))
    answer: bytes = with_warnings(steady_state_json(vehicle, load, result, values), warnings)
    return answer


def _leaves(node: dict[str, Any], prefix: str, numbers: dict[str, float],
            form: list[tuple[str, Any]]) -> None:
    """The numbers of a request's data by dotted path, and everything else (strings,
    tables) as its form."""
    for key, value in node.items():
        path = prefix + key
        if isinstance(value, dict):
            _leaves(value, path + ".", numbers, form)
        elif type(value) is float or type(value) is int:
            numbers[path] = value
        else:
            form.append((path, _frozen(value)))


def _frozen(value: Any) -> Any:
    """A value of a request's form as a key: its lists (rows of a matrix among them)
    as tuples."""
    return tuple(_frozen(item) for item in value) if isinstance(value, list) else value


def batch_columns(items: list[dict[str, Any]],
                   groups_out: list[Group] | None = None) -> Columns:
    """Every output of every item, in order, as columns.

    Items of the same form (the same fields given, the same strings and tables: a
    suspension type, a spring curve) are evaluated together as one column request;
    each form once. A model error names the first item it concerns.
    """
    groups: dict[tuple[Any, ...], Group] = {}
    for index, item in enumerate(items):
        numbers: dict[str, float] = {}
        form: list[tuple[str, Any]] = []
        _leaves(item, "", numbers, form)
        key = (tuple(numbers), tuple(form))
        group = groups.get(key)
        if group is None:
            group = groups[key] = (item, [], {path: [] for path in numbers})
        group[1].append(index)
        for path, value in numbers.items():
            group[2][path].append(value)
    size = len(items)
    columns: Columns = {}
    failures = []
    for template, indices, values in groups.values():
        arrays = {path: np.asarray(column, dtype=float) for path, column in values.items()}
        try:
            vehicle, load = steady_state_params(with_values(template, arrays))
            outputs = output_columns(vehicle, load, steady_state(vehicle, load),
                                     size=len(indices))
            for optional in (TRACTION_OUTPUTS, WHOLE_CAR_OUTPUTS):
                if optional[0] in outputs:        # the items without them: NaN
                    for path in optional:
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
        with slips_blamed(items[first], SteadyStateRequest, ("items", first)):
            raise error
    if groups_out is not None:
        groups_out.extend(groups.values())
    return columns


def batch_json(items: list[dict[str, Any]]) -> bytes:
    """The answer of a validated batch (its items as plain data): each item's steady
    state and warnings, in order."""
    groups: list[Group] = []
    columns = batch_columns(items, groups)
    answer: bytes = responses_json(columns, batch_warnings(items, columns, groups))
    return answer


def batch_warnings(items: list[dict[str, Any]], columns: Columns,
                    groups: list[Group]) -> dict[int, list[dict[str, Any]]]:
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
                rule: Any = covered[1]          # a unit rule: numpy does its arithmetic
                bad = rule.breaks_each(np.asarray(numbers, dtype=float))
                suspects.update(np.asarray(indices)[bad].tolist())
    warnings = {index: found for index in sorted(suspects)
                if (found := field_warnings(items[index], SteadyStateRequest,
                                            ("body", "items", index)))}
    for index in flagged_rows(columns).tolist():
        warnings.setdefault(index, []).extend(steady_warnings(
            {path: values[index] for path, values in columns.items()}, items[index],
            ("body", "items", index), ("response", "results", index)))
    return warnings


def _rows(columns: dict[str, list[float]], limit: int) -> int:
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


def column_rows(body: BaseModel, limit: int) -> tuple[dict[str, Any], dict[str, Any], int]:
    """A validated column request as plain data, its row columns (the arrays, by
    dotted path) and its rows, counted and checked (at most ``limit``)."""
    data = body.model_dump()
    columns = array_leaves(data, type(body))
    return data, columns, _rows(columns, limit)


def column_breakpoints(data: dict[str, Any], columns: dict[str, Any]) -> int:
    """Table elements of a column request other than its row columns: those of its
    data with the columns (flat lists of numbers) left out, so that the rows are not
    walked number by number (twice: for the cost, and for the chunks' size)."""
    return table_elements(with_values(data, dict.fromkeys(columns, ())))


def columns_spec(body: BaseModel, limit: int) -> tuple[ColumnsSpec, int]:
    """A validated column request, its rows counted and checked:
    ``({"data", "paths"}, rows)``, ``paths`` its columns."""
    data, columns, size = column_rows(body, limit)
    return ColumnsSpec(data=data, paths=list(columns)), size


def columns_cut(spec: ColumnsSpec, start: int, stop: int) -> ColumnsPiece:
    """Rows ``[start, stop)`` of a column request: each column cut, the rest kept."""
    data = spec["data"]
    rows = {path: get_in(data, path)[start:stop] for path in spec["paths"]}
    return ColumnsPiece(data=with_values(data, rows), paths=spec["paths"], offset=start,
                        size=stop - start)


def columns_chunk(piece: ColumnsPiece) -> Columns:
    """The output columns of rows of a column request: the one evaluation of the
    route, run on every row by it and chunk by chunk by a job."""
    data = piece["data"]
    arrays = {path: np.asarray(get_in(data, path), dtype=float) for path in piece["paths"]}
    outputs: Columns = evaluate_columns(data, arrays, (), "row", piece["size"],
                                        offset=piece["offset"],
                                        breakpoints=column_breakpoints(data, arrays))
    return outputs


def columns_table(data: dict[str, Any], columns: dict[str, Any], size: int) -> Columns:
    """The output columns of every row of a column request (:func:`column_rows`)."""
    return columns_chunk(columns_cut(ColumnsSpec(data=data, paths=list(columns)), 0, size))
