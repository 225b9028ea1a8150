"""The problems an evaluation raises: :class:`ProblemError` (a status, a detail, the
validation errors located in the request, headers) and the helpers that make the
common ones. Plain exceptions: the routes' handlers (:mod:`service.api.problems`)
answer them as problem+json, a job records them as its chunk's failure.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

from service.model.errors import ModelInputError

from .adapters import loc_of

__all__ = ["ProblemError", "invalid", "model_error", "loc_of", "too_large", "located",
           "summary"]


def too_large(limit: int | None) -> str:
    """Detail of a 413 for a body over ``limit`` bytes."""
    return f"the request body is larger than the service accepts ({limit} bytes)"


class ProblemError(Exception):
    """An error response to send: status, detail and optional validation errors."""

    def __init__(self, status: int, detail: str, errors: list[dict[str, Any]] | None = None,
                 headers: dict[str, str] | None = None) -> None:
        super().__init__(detail)
        self.status = status
        self.detail = detail
        self.errors = errors
        self.headers = headers


def located(loc: Iterable[Any]) -> list[int | str]:
    """A ``loc`` as JSON has it: indices as ints, every other part as a string."""
    return [part if isinstance(part, int) else str(part) for part in loc]


def summary(errors: list[dict[str, Any]], count: int | None = None, complete: bool = True) -> str:
    """The detail of a 422: the first error, located, and how many more there are."""
    first = errors[0]
    where = ".".join(str(p) for p in first["loc"][1:]) or first["loc"][0]
    count = len(errors) if count is None else count
    more = "" if count <= 1 else (f" (and {count - 1} more)" if complete
                                  else f" (and at least {count - 1} more)")
    return f"{where}: {first['msg']}{more}"


def invalid(loc: Iterable[Any], msg: str, type: str = "value_error", where: str = "body",
            detail: str | None = None) -> ProblemError:
    """A 422 for one invalid input at ``loc`` within ``where`` ("body", "path")."""
    errors = [{"loc": located((where, *loc)), "msg": msg, "type": type}]
    return ProblemError(422, detail or summary(errors), errors)


def model_error(exc: ModelInputError, prefix: tuple[Any, ...] = ()) -> ProblemError:
    """The 422 of a physics-domain error, located in the request body."""
    return invalid((*prefix, *loc_of(exc.parameter, exc.index)), str(exc))
