"""The modes of a stack of designs against :func:`service.model.modes.modes` of each."""

from __future__ import annotations

import pytest

from service.model.errors import ModelInputError
from service.model.modes import modes, modes_many
from service.model.systems import ride_system
from tests.model.designs import design_arrays


def _designs(four_dof: bool, count: int, seed: int) -> dict:
    given = design_arrays(four_dof, count, seed, least_damping=0.0)
    for name in ("front_damping", "rear_damping", "front_tyre_damping", "rear_tyre_damping"):
        if name in given:
            given[name][1] = 0.0                                 # one undamped design
    given["front_damping"][2] = 4e4                              # an overdamped one
    return given


@pytest.mark.parametrize("four_dof", [False, True])
def test_each_design_has_its_own_modes(four_dof):
    given = _designs(four_dof, 10, seed=4 + four_dof)
    batch = modes_many(ride_system(**given))
    assert len(batch) == 10
    for i, got in enumerate(batch):
        want = modes(ride_system(**{name: float(v[i]) for name, v in given.items()}))
        assert [m.name for m in got] == [m.name for m in want]
        for g, w in zip(got, want):
            for field in ("natural_frequency", "damping_ratio", "damped_frequency"):
                assert getattr(g, field) == pytest.approx(getattr(w, field), rel=1e-9,
                                                          abs=1e-12), (i, g.name, field)
            assert set(g.shape) == set(w.shape)
            for coordinate, value in w.shape.items():
                assert g.shape[coordinate] == pytest.approx(value, rel=1e-9, abs=1e-12)
            assert (g.node is None) == (w.node is None)
            if w.node is not None:
                assert g.node == pytest.approx(w.node, rel=1e-9, abs=1e-12)


def test_one_system_is_one_design():
    given = {name: float(v[0]) for name, v in _designs(False, 3, seed=1).items()}
    system = ride_system(**given)
    (only,) = modes_many(system)
    assert [m.natural_frequency for m in only] == [m.natural_frequency for m in modes(system)]


def test_a_refused_design_is_located():
    given = _designs(False, 4, seed=3)
    given["mass"][2] = 1e-300                 # its frequencies overflow
    given["pitch_inertia"][2] = 1e-300
    with pytest.raises(ModelInputError) as raised:
        modes_many(ride_system(**given))
    assert raised.value.index == 2
