"""The base of every request model, and the rule of a choice of fields."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict

__all__ = ["StrictModel", "given_fields", "exactly_one"]


class StrictModel(BaseModel):
    """Base of every request model: strict, finite numbers; unknown fields rejected.

    Validators are built on first use (``defer_build``), which keeps start-up short.
    """

    model_config = ConfigDict(extra="forbid", strict=True, allow_inf_nan=False,
                              defer_build=True)


def given_fields(model: BaseModel, *names: str) -> list[str]:
    """The fields of ``names`` that ``model`` gives (not None)."""
    return [name for name in names if getattr(model, name) is not None]


def exactly_one(model: BaseModel, names: tuple[str, ...], what: str) -> None:
    """Raise ValueError unless exactly one of the fields ``names`` of ``model`` is given."""
    if len(names) == 2:      # of two fields exactly one is given when one is None, not both
        first, second = names
        if (getattr(model, first) is None) is not (getattr(model, second) is None):
            return
    given = [name for name in names if getattr(model, name) is not None]
    if len(given) != 1:
        listed = ", ".join(f"'{n}'" for n in names)
        found = f"; got {', '.join(given)}" if given else ""
        raise ValueError(f"give exactly one of {listed} for {what}{found}")
