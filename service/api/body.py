"""Reading a JSON request body straight from bytes into a Pydantic model."""

from __future__ import annotations

from typing import TypeVar

from fastapi import Request
from fastapi.exceptions import RequestValidationError
from pydantic import BaseModel, ValidationError

from schemas.columns import UNION_TAGS

from .problems import ProblemError

__all__ = ["read_json"]

M = TypeVar("M", bound=BaseModel)


def _is_json(headers: list[tuple[bytes, bytes]]) -> bool:
    """Whether the raw ASGI headers declare a JSON body (``application/json``, ``+json``)."""
    for name, value in headers:
        if name == b"content-type":
            media = value.split(b";", 1)[0].strip().lower()
            return media == b"application/json" or (media.startswith(b"application/")
                                                    and media.endswith(b"+json"))
    return False


async def read_json(request: Request, model: type[M]) -> M:
    """Validate the body of ``request`` as ``model``.

    Raises a 415 problem for a non-JSON content type and a
    :class:`RequestValidationError` (400 for malformed JSON, 422 otherwise).
    """
    if not _is_json(request.scope["headers"]):
        raise ProblemError(415, "the body must be JSON, sent as 'Content-Type: application/json'")
    raw = await request.body()
    try:
        return model.model_validate_json(raw)
    except ValidationError as exc:
        errors = exc.errors(include_url=False, include_input=False, include_context=False)
        for error in errors:
            error["loc"] = ("body", *(p for p in error["loc"] if p not in UNION_TAGS))
        raise RequestValidationError(errors) from None
