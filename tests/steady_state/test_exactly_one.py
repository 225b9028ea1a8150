"""The rule of a choice of fields (schemas/strict.py ``exactly_one``): refused unless
exactly one of the fields is given, for two fields (its quick test) and for more."""

from __future__ import annotations

import itertools
from types import SimpleNamespace

import pytest

from schemas.strict import exactly_one


@pytest.mark.parametrize("given", list(itertools.product([False, True], repeat=2)))
def test_of_two_fields_exactly_one_must_be_given(given):
    model = SimpleNamespace(force=1.0 if given[0] else None,
                            acceleration_g=0.3 if given[1] else None)
    names = ("force", "acceleration_g")
    if sum(given) == 1:
        assert exactly_one(model, names, "the force") is None
        return
    with pytest.raises(ValueError) as raised:
        exactly_one(model, names, "the force")
    message = str(raised.value)
    assert message.startswith("give exactly one of 'force', 'acceleration_g' for the force")
    assert message.endswith("; got force, acceleration_g") if all(given) else "got" not in message


def test_a_zero_is_given():
    """Given means not None: a 0 counts as given (no truthiness)."""
    model = SimpleNamespace(force=0.0, acceleration_g=0.0)
    with pytest.raises(ValueError, match="got force, acceleration_g"):
        exactly_one(model, ("force", "acceleration_g"), "the force")
    exactly_one(SimpleNamespace(force=0.0, acceleration_g=None), ("force", "acceleration_g"),
                "the force")


@pytest.mark.parametrize("given", list(itertools.product([False, True], repeat=3)))
def test_of_three_fields_exactly_one_must_be_given(given):
    names = ("x", "y", "z")
    model = SimpleNamespace(**{name: 1.0 if on else None for name, on in zip(names, given)})
    if sum(given) == 1:
        exactly_one(model, names, "the choice")
    else:
        with pytest.raises(ValueError, match="give exactly one of 'x', 'y', 'z'"):
            exactly_one(model, names, "the choice")
