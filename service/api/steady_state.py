"""``POST /v1/steady-state``, its batch form and its column form."""

from __future__ import annotations

from anyio import to_thread
from fastapi import APIRouter, Request
from starlette.responses import Response

from schemas import BatchRequest, BatchResponse, SteadyStateRequest, SteadyStateResponse
from schemas.columns import ColumnsRequest
from schemas.sweeps import SweepResponse
from service.lazy import numpy as np
from service.model import ModelInputError, steady_state, steady_state_inputs
from service.model.paper import PRESETS

from .admission import ITEM_POINTS, admit
from .body import read_json
from .columns import array_leaves, evaluate_located
from .media import COLUMN_MEDIA, column_media_type, columns_response, json_response
from .openapi import json_body, operation_id, problems, returns
from .problems import ProblemError, invalid, model_error
from .results import output_columns, steady_state_response, steady_state_responses_json

router = APIRouter(prefix="/v1", tags=["steady state"],
                   generate_unique_id_function=operation_id)

_EXAMPLES = {preset_id: preset["request"] for preset_id, preset in PRESETS.items()}
_ERRORS = problems(400, 413, 415, 422)


@router.post(
    "/steady-state",
    summary="Steady-state bounce and pitch under a longitudinal force",
    openapi_extra=json_body(SteadyStateRequest, _EXAMPLES),
    responses={**returns(SteadyStateResponse), **_ERRORS},
)
async def steady_state_single(request: Request) -> Response:
    """Bounce, pitch, its breakdown into load transfer and geometry, and per-axle results."""
    body = await read_json(request, SteadyStateRequest)
    inputs = steady_state_inputs(body.model_dump(exclude_none=True))
    return json_response(steady_state_response(inputs, steady_state(**inputs)))


def _batch_inputs(items: list[dict]) -> dict[str, np.ndarray]:
    """The model's parameters of every item, as columns (errors name the item)."""
    rows = []
    for index, item in enumerate(items):
        try:
            rows.append(steady_state_inputs(item))
        except ModelInputError as exc:
            raise model_error(exc, prefix=("items", index)) from None
    return {key: np.array([row[key] for row in rows], dtype=float) for key in rows[0]}


@router.post(
    "/steady-state/batch",
    summary="Many steady states in one call",
    openapi_extra=json_body(BatchRequest),
    responses={**returns(BatchResponse), **_ERRORS},
)
async def steady_state_batch(request: Request) -> Response:
    """The steady state of each item, in order. The item limit is a setting."""
    body = await read_json(request, BatchRequest)
    limit = request.app.state.settings.batch_max_items
    if len(body.items) > limit:
        raise ProblemError(413, f"a batch holds at most {limit} items; got {len(body.items)}")
    if not body.items:
        return json_response({"results": []})
    async with admit(request, len(body.items) * ITEM_POINTS):
        inputs = _batch_inputs(body.model_dump(exclude_none=True)["items"])
        try:
            result = steady_state(**inputs)
        except ModelInputError as exc:
            raise model_error(exc, prefix=("items", exc.index or 0)) from None
        return Response(steady_state_responses_json(inputs, result, len(body.items)),
                        media_type="application/json")


def _rows(columns: dict[str, np.ndarray], limit: int) -> int:
    sizes = {path: values.size for path, values in columns.items()}
    size = max(sizes.values(), default=1)
    for path, length in sizes.items():
        if length != size:
            raise invalid(path.split("."), f"expected {size} values",
                          detail=f"{path}: {length} values, but other columns have {size}; "
                                 "every array must have one value per row")
    if size > limit:
        raise ProblemError(413, f"a column request holds at most {limit} rows; got {size}")
    return size


def _columns_plan(body: ColumnsRequest, limit: int) -> tuple[dict, dict, int]:
    data = body.model_dump()
    columns = array_leaves(data)
    return data, columns, _rows(columns, limit)


def _columns_answer(data: dict, columns: dict, size: int, media_type: str) -> Response:
    inputs, result = evaluate_located(data, columns, (), "row")
    return columns_response(size, output_columns(inputs, result, size=size), media_type)


@router.post(
    "/steady-state/columns",
    summary="Many steady states in column form",
    openapi_extra=json_body(ColumnsRequest),
    responses={**returns(SweepResponse, media_types=COLUMN_MEDIA), **_ERRORS},
)
async def steady_state_columns(request: Request) -> Response:
    """A steady-state request whose numbers may be arrays, one value per row.

    Scalars apply to every row. The answer holds one array per output, named by its
    dotted response path, as for sweeps (``Accept: text/csv`` or
    ``application/x-npz`` too). For many rows this is far cheaper to parse, compute
    and write than a batch of objects; use a batch when rows differ in structure
    (suspension type, derivative or instant centre, distribution form).
    """
    body = await read_json(request, ColumnsRequest)
    limit = request.app.state.settings.sweep_max_points
    data, columns, size = await to_thread.run_sync(_columns_plan, body, limit)
    async with admit(request, size):
        return await to_thread.run_sync(_columns_answer, data, columns, size,
                                        column_media_type(request))
