"""The one home of error responses: every failure becomes RFC 9457 problem+json.

Routes raise; the handlers installed by :func:`install` answer. Validation errors
are reported as ``{loc, msg, type}`` without echoing the input (an echoed NaN
would not even encode as JSON).
"""

from __future__ import annotations

import logging
from http import HTTPStatus
from typing import Any

import orjson
from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.requests import ClientDisconnect
from starlette.responses import Response
from starlette.routing import Match

from schemas.columns import UNION_TAGS
from schemas.problem_types import Kind, type_of
from service.evaluate.errors import ProblemError, located, model_error, summary, too_large
from service.model.errors import ModelInputError
from service.model.work import WorkCancelled, WorkLimitExceeded

from .openapi import PROBLEM_MEDIA_TYPE

__all__ = ["CLIENT_CLOSED", "MAX_ERRORS", "problem_response", "install", "error_loc",
           "allowed_methods"]

log = logging.getLogger("service.errors")

#: Most validation errors one problem reports (``error_count`` tells how many there are).
MAX_ERRORS = 100


def problem_response(status: int, detail: str, *, instance: str | None = None,
                     errors: list[dict[str, Any]] | None = None, error_count: int | None = None,
                     headers: dict[str, str] | None = None,
                     kind: Kind | None = None) -> Response:
    """The problem+json of ``status``; its ``type`` the page of ``kind`` (by default the
    status's own kind: :mod:`schemas.problem_types`)."""
    body: dict[str, Any] = {"type": type_of(status, kind), "title": HTTPStatus(status).phrase,
                            "status": status, "detail": detail}
    if instance is not None:
        body["instance"] = instance
    if errors is not None:
        body["errors"] = errors
        body["error_count"] = len(errors) if error_count is None else error_count
    return Response(orjson.dumps(body), status_code=status, media_type=PROBLEM_MEDIA_TYPE,
                    headers=headers)


#: Errors of a discriminated union's tag: pydantic locates them at the union; they are
#: about its tag field.
_TAG_ERRORS = frozenset({"union_tag_invalid", "union_tag_not_found"})


def error_loc(error: dict[str, Any]) -> tuple[Any, ...]:
    """Where an error is: its ``loc`` without union tags, and for a bad or missing tag
    of a discriminated union the tag field itself (``suspension.type``)."""
    loc = tuple(p for p in error.get("loc", ()) if p not in UNION_TAGS)
    if error.get("type") in _TAG_ERRORS:
        loc = (*loc, str((error.get("ctx") or {}).get("discriminator", "type")).strip("'"))
    return loc


def _message(error: dict[str, Any]) -> str:
    """An error's message; a choice not among the allowed names what was given (a short
    string only: inputs are otherwise never echoed)."""
    msg = str(error.get("msg", ""))
    given = error.get("input")
    if error.get("type") == "literal_error" and isinstance(given, str) and len(given) <= 64:
        return f"{given!r} is not allowed. {msg}"
    return msg


async def _on_validation(request: Request, exc: RequestValidationError) -> Response:
    raw = exc.errors()
    malformed = [e for e in raw if e.get("type") == "json_invalid"]
    if malformed:
        reason = (malformed[0].get("ctx") or {}).get("error") or malformed[0]["msg"]
        return problem_response(400, f"the body is not valid JSON: {reason}",
                                instance=request.url.path)
    # FastAPI's own body validation hands over every error; render MAX_ERRORS of them
    count = getattr(exc, "error_count", len(raw))
    complete = getattr(exc, "complete", True)
    errors = [{"loc": located(error_loc(e)),
               "msg": _message(e),
               "type": str(e.get("type", ""))} for e in raw[:MAX_ERRORS]]
    return problem_response(422, summary(errors, count, complete) if errors else "invalid input",
                            instance=request.url.path, errors=errors, error_count=count)


async def _on_problem(request: Request, exc: ProblemError) -> Response:
    return problem_response(exc.status, exc.detail, instance=request.url.path,
                            errors=exc.errors, headers=exc.headers, kind=exc.kind)


async def _on_model_error(request: Request, exc: ModelInputError) -> Response:
    return await _on_problem(request, model_error(exc))


async def _on_http(request: Request, exc: StarletteHTTPException) -> Response:
    detail = exc.detail if isinstance(exc.detail, str) else HTTPStatus(exc.status_code).phrase
    if exc.status_code == 404 and detail == "Not Found":
        detail = f"no resource at {request.url.path}"
    headers = getattr(exc, "headers", None)
    if exc.status_code == 405:
        detail = f"{request.method} is not allowed on {request.url.path}"
        headers = {**(headers or {}), "Allow": ", ".join(allowed_methods(request))}
    elif exc.status_code == 413:
        detail = too_large(request.app.max_body_size)
    return problem_response(exc.status_code, detail, instance=request.url.path,
                            headers=headers)


def allowed_methods(request: Request) -> list[str]:
    """Every method some route serves at the request's path (Starlette's 405 names
    only the first route's: ``HEAD`` alone where GET and HEAD are two routes)."""
    methods: set[str] = set()
    for route in request.app.router.routes:
        if route.matches(request.scope)[0] != Match.NONE:
            methods |= getattr(route, "methods", None) or set()
    order = ("GET", "HEAD", "POST", "PUT", "PATCH", "DELETE", "OPTIONS")
    return sorted(methods, key=lambda m: (order.index(m) if m in order else len(order), m))


#: The status recorded (never sent) for a request whose client went away mid-request:
#: nginx's "client closed request", so that it is counted apart from the 5xx.
CLIENT_CLOSED = 499


async def _on_disconnect(request: Request, exc: ClientDisconnect) -> Response:
    log.info("client disconnected during %s %s", request.method, request.url.path)
    return Response(status_code=CLIENT_CLOSED)


async def _on_work_cancelled(request: Request, exc: WorkCancelled) -> Response:
    log.info("client left; work stopped on %s %s", request.method, request.url.path)
    return Response(status_code=CLIENT_CLOSED)


async def _on_work_limit(request: Request, exc: WorkLimitExceeded) -> Response:
    # a deadline depends on the load as well as on the request: 503, as for a busy
    # service (no Retry-After: the same request is likely to take as long again); an
    # evaluation cap is the request's own: 422
    if exc.limit == "deadline":
        return problem_response(
            503, f"{exc}: the service stopped it; ask for less work (a smaller grid, "
                 "fewer samples, shorter curves)", instance=request.url.path, kind="deadline")
    return problem_response(422, f"{exc}: the service stopped it; ask for less work",
                            instance=request.url.path, kind="work-limit")


async def _on_unexpected(request: Request, exc: Exception) -> Response:
    log.exception("unhandled error on %s %s", request.method, request.url.path)
    return problem_response(500, "internal error", instance=request.url.path)


#: Each exception class and its handler (Starlette types handlers by Exception alone).
_HANDLERS: dict[type[Exception], Any] = {
    RequestValidationError: _on_validation,
    ProblemError: _on_problem,
    ModelInputError: _on_model_error,
    StarletteHTTPException: _on_http,
    ClientDisconnect: _on_disconnect,
    WorkCancelled: _on_work_cancelled,
    WorkLimitExceeded: _on_work_limit,
    Exception: _on_unexpected,
}


def install(app: FastAPI) -> None:
    """Register the problem+json handlers on ``app``."""
    for exception, handler in _HANDLERS.items():
        app.add_exception_handler(exception, handler)
