"""``POST /v1/sensitivity``: Sobol' indices of outputs over parameter ranges."""

from __future__ import annotations

from fastapi import APIRouter, Request
from starlette.responses import Response

from schemas.studies import SensitivityRequest, SensitivityResponse
from service.lazy import numpy as np
from service.studies.sensitivity import evaluations, sobol_sensitivity

from .admission import base_elements, column_cost, compute
from .analyses import Plan, evaluate_outputs, plan_outputs
from .body import JsonRoute, off_loop_if_large
from .jobs import respond_async
from .media import json_response
from .openapi import examples, operation_id, problems
from .parameters import numeric_field, out_of_range
from .presets import PRESETS
from .problems import invalid

__all__ = ["sensitivity_answer", "sensitivity_spec", "sensitivity_cut", "sensitivity_chunk"]

router = APIRouter(prefix="/v1", tags=["studies"], route_class=JsonRoute,
                   generate_unique_id_function=operation_id)

_EXAMPLE = {
    "derivatives": {
        "base": PRESETS["paper-conventional"]["request"],
        "parameters": [{"parameter": "suspension.front.derivative", "min": -0.5, "max": 0.5},
                       {"parameter": "suspension.rear.derivative", "min": -0.5, "max": 0.5},
                       {"parameter": "vehicle.cg_height", "min": 0.55, "max": 0.65}],
        "outputs": ["pitch_deg", "bounce"], "samples": 1024, "seed": 1},
}


def _ranges(base: dict, request: SensitivityRequest) -> None:
    for index, parameter in enumerate(request.parameters):
        field = numeric_field(base, parameter.parameter, ["parameters", index, "parameter"],
                              "vary it")
        bad = out_of_range(field, [parameter.min, parameter.max])
        if bad is not None:
            name = ("min", "max")[bad[0]]
            raise invalid(["parameters", index, name],
                          f"{name} {getattr(parameter, name):g} is out of range for "
                          f"'{parameter.parameter}': {bad[1]}")


def _check(request: SensitivityRequest, max_evaluations: int, base: dict) -> Plan:
    """The request's own 422s (samples, size, ranges, outputs) before any evaluation;
    the plan of its outputs."""
    samples, dimensions = request.samples, len(request.parameters)
    if samples & (samples - 1):
        raise invalid(["samples"], "samples must be a power of 2 (the balance of Sobol' "
                                   "points)")
    count = evaluations(samples, dimensions)
    if count > max_evaluations:
        raise invalid(["samples"], f"{samples} samples of {dimensions} parameters is "
                                   f"{count} evaluations, over the limit of {max_evaluations}")
    _ranges(base, request)
    return plan_outputs(base, list(request.outputs), lambda i: ["outputs", i])


def sensitivity_spec(request: SensitivityRequest, max_evaluations: int) -> tuple[dict, int]:
    """A job of a sensitivity request, checked as the route checks it: one piece of its
    N (D + 2) evaluations."""
    _check(request, max_evaluations, request.base.model_dump())
    return {"request": request.model_dump(mode="json", by_alias=True, exclude_unset=True),
            "limit": max_evaluations}, evaluations(request.samples, len(request.parameters))


def sensitivity_cut(spec: dict, start: int, stop: int) -> dict:
    """A sensitivity study is one piece."""
    return spec


def sensitivity_chunk(piece: dict) -> dict:
    """The answer of a sensitivity job: the route's own."""
    return sensitivity_answer(SensitivityRequest.model_validate(piece["request"]),
                              piece["limit"])


def sensitivity_answer(request: SensitivityRequest, max_evaluations: int) -> dict:
    """The response of a validated sensitivity request."""
    base = request.base.model_dump()
    plan = _check(request, max_evaluations, base)
    names = list(plan.names)
    paths = [p.parameter for p in request.parameters]

    evaluated = 0       # points before this call's: a refused point is named by its index
                        # in the whole (A, B, then each A_B^(i))

    def function(x):
        nonlocal evaluated
        columns = {path: np.ascontiguousarray(x[j]) for j, path in enumerate(paths)}
        values = evaluate_outputs(base, columns, plan, x.shape[1], ("base",), "point",
                                  evaluated)
        evaluated += x.shape[1]
        table = np.vstack([values[name] for name in names])
        undefined = np.flatnonzero(~np.all(np.isfinite(table), axis=1))
        if undefined.size:
            name = names[int(undefined[0])]
            raise invalid(["outputs", int(undefined[0])],
                          f"'{name}' is undefined (null) at some points of the ranges: "
                          "its indices are not defined")
        return table

    indices = sobol_sensitivity(function, [p.min for p in request.parameters],
                                [p.max for p in request.parameters], request.samples,
                                request.seed)

    def by_parameter(row) -> dict:
        return {path: float(value) for path, value in zip(paths, row)}

    return {"outputs": {name: {"first_order": by_parameter(indices.first_order[k]),
                               "total": by_parameter(indices.total[k]),
                               "first_order_confidence":
                                   by_parameter(indices.first_order_confidence[k]),
                               "total_confidence": by_parameter(indices.total_confidence[k])}
                        for k, name in enumerate(names)},
            "evaluations": indices.evaluations, "method": "saltelli"}


def _answer(request: SensitivityRequest, max_evaluations: int) -> Response:
    return json_response(sensitivity_answer(request, max_evaluations))


@router.post(
    "/sensitivity",
    summary="Sobol' global sensitivity indices (Saltelli's scheme) of outputs",
    response_model=SensitivityResponse,
    openapi_extra=examples(_EXAMPLE),
    responses={**problems(400, 413, 415, 422)},
)
async def sensitivity(request: Request, body: SensitivityRequest) -> Response:
    """First-order and total Sobol' indices of each output over independent uniform
    parameters, with asymptotic 95 % confidence half-widths: N (D + 2) evaluations.
    ``Prefer: respond-async`` runs it as a job (``/v1/jobs``)."""
    if (job := await respond_async(request, "sensitivity", body)) is not None:
        return job
    limit = request.app.state.settings.sensitivity_max_evaluations
    size = min(evaluations(body.samples, len(body.parameters)), limit)
    # the evaluations' parameter and output columns are held as arrays (npz's cost)
    cost = column_cost(size, len(body.parameters) + len(body.outputs),
                       await off_loop_if_large(request, base_elements, body),
                       "application/x-npz")
    return await compute(request, cost, _answer, body, limit)
