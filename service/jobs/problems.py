"""The problem+json (RFC 9457) a failed job carries, and the failures that end a job
with one: a chunk's refusal, a results store that cannot be written."""

from __future__ import annotations

import errno
import os
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, NotRequired, TypedDict, TypeVar, TypeVarTuple

from schemas.problem_types import Kind, type_of

__all__ = ["JobProblem", "ProblemBody", "JobFailed", "storage_problem", "storing"]


class ProblemBody(TypedDict):
    """A failed job's problem+json (RFC 9457), as the synchronous request answers it."""

    type: str
    title: str
    status: int
    detail: str
    instance: NotRequired[str]
    errors: NotRequired[list[dict[str, Any]]]
    error_count: NotRequired[int]


@dataclass
class JobProblem:
    """The problem+json a failed job carries."""

    status: int
    detail: str
    errors: list[dict[str, Any]] | None = None
    #: The kind of problem (schemas/problem_types.py); None: the status's own.
    kind: Kind | None = None

    def body(self, instance: str | None) -> ProblemBody:
        from http import HTTPStatus

        body: ProblemBody = {"type": type_of(self.status, self.kind),
                             "title": HTTPStatus(self.status).phrase,
                      "status": self.status, "detail": self.detail}
        if instance is not None:
            body["instance"] = instance
        if self.errors is not None:
            body["errors"] = self.errors
            body["error_count"] = len(self.errors)
        return body


def _errno(error: BaseException | None) -> int | None:
    """The OS error number behind ``error`` (pyarrow and fsspec wrap OSErrors)."""
    seen: set[int] = set()
    while error is not None and id(error) not in seen:
        seen.add(id(error))
        if isinstance(error, OSError) and error.errno:
            return error.errno
        error = error.__cause__ or error.__context__
    return None


def storage_problem(error: BaseException) -> JobProblem:
    """The problem of a job whose results could not be written: 507 for a full
    file system or quota, else 503; the OS's words for the cause."""
    code = _errno(error)
    reason = os.strerror(code) if code else (str(error).strip() or type(error).__name__)
    full = code in (errno.ENOSPC, errno.EDQUOT)
    return JobProblem(507 if full else 503, f"the results store could not be written: {reason}",
                      kind="storage-full" if full else "store-unavailable")


class JobFailed(Exception):
    """A job ends failed with ``problem``."""

    def __init__(self, problem: JobProblem) -> None:
        super().__init__(problem.detail)
        self.problem = problem


_A = TypeVarTuple("_A")
_T = TypeVar("_T")


def storing(write: Callable[[*_A], _T], *args: *_A) -> _T:
    """``write(*args)``, a write to the results store: its failure fails the job with
    a problem that says the results store could not be written."""
    try:
        return write(*args)
    except Exception as error:
        raise JobFailed(storage_problem(error)) from error
