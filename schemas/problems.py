"""RFC 9457 problem details, the body of every error response."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field

__all__ = ["ErrorItem", "Problem"]


class ErrorItem(BaseModel):
    """One validation error."""

    model_config = ConfigDict(defer_build=True)

    loc: list[str | int] = Field(description="Path of the offending input, from 'body'")
    msg: str = Field(description="What is wrong")
    type: str = Field(description="Machine-readable error type")


class Problem(BaseModel):
    """Problem details (RFC 9457), served as application/problem+json."""

    model_config = ConfigDict(defer_build=True)

    type: str = Field("about:blank", description="URI reference of the problem type")
    title: str = Field(description="Short summary of the problem type")
    status: int = Field(description="HTTP status code")
    detail: str = Field(description="Explanation of this occurrence")
    instance: str | None = Field(None, description="Request path")
    errors: list[ErrorItem] | None = Field(
        None, description="Validation errors, for 422 responses: the first 100 at most")
    error_count: int | None = Field(
        None, description="How many validation errors were found (a lower bound when the "
                          "detail says 'at least')")
