"""RFC 9457 problem details, the body of every error response."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field

from .problem_types import BLANK, KINDS, PROBLEMS_PATH

__all__ = ["ErrorItem", "Problem", "ProblemType", "ProblemTypes"]

_TYPE = (f"URI reference of the problem type: {PROBLEMS_PATH}/<kind>, relative to the "
         "answering server, whose page says when the problem happens and what to do "
         f"(the registry: GET {PROBLEMS_PATH}). The kinds: "
         + ", ".join(f"{kind} ({entry.status})" for kind, entry in KINDS.items())
         + f". A status with no kind of its own would be '{BLANK}' (RFC 9457)")


class ErrorItem(BaseModel):
    """One validation error."""

    model_config = ConfigDict(defer_build=True)

    loc: list[str | int] = Field(description="Path of the offending input, from 'body'")
    msg: str = Field(description="What is wrong")
    type: str = Field(description="Machine-readable error type")


class Problem(BaseModel):
    """Problem details (RFC 9457), served as application/problem+json."""

    model_config = ConfigDict(defer_build=True)

    # RFC 9457: a problem without a type is about:blank; the service always sends one
    type: str = Field(BLANK, description=_TYPE)
    title: str = Field(description="Short summary of the problem type")
    status: int = Field(description="HTTP status code")
    detail: str = Field(description="Explanation of this occurrence")
    instance: str | None = Field(None, description="Request path")
    errors: list[ErrorItem] | None = Field(
        None, description="Validation errors, for 422 responses: the first 100 at most")
    error_count: int | None = Field(
        None, description="How many validation errors were found (a lower bound when the "
                          "detail says 'at least')")


class ProblemType(BaseModel):
    """One kind of problem the service answers (RFC 9457 problem type)."""

    model_config = ConfigDict(defer_build=True)

    type: str = Field(description="The problem type URI, a problem's `type`")
    kind: str = Field(description="The kind's name, the last segment of `type`")
    title: str = Field(description="Short summary of the problem type")
    status: int = Field(description="The HTTP status the problem is answered with [-]")
    when: str = Field(description="When the problem happens")
    action: str = Field(description="What to do about it")


class ProblemTypes(BaseModel):
    """Every kind of problem the service answers."""

    model_config = ConfigDict(defer_build=True)

    problems: list[ProblemType] = Field(description="The problem types, one per kind")
