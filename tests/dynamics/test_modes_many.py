"""The modes of a stack of designs against :func:`service.model.modes.modes` of each."""

from __future__ import annotations

import numpy as np
import pytest

from service.model.errors import ModelInputError
from service.model.modes import Mode, mode_columns, modes, modes_many, ride_indices, ride_rates
from service.model.systems import LinearSystem, ride_system
from tests.designs import design_arrays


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


def _alone(given: dict, i: int) -> LinearSystem:
    return ride_system(**{name: float(np.asarray(v)[i]) for name, v in given.items()})


def _assert_columns_are_each_designs_own(given: dict, count: int) -> list[list[Mode]]:
    """:func:`mode_columns` and :func:`modes_many` of the stack against :func:`modes` and
    the ride indices of each design alone; each design's modes."""
    stack = ride_system(**given)
    columns = mode_columns(stack)
    batch = modes_many(stack)
    singles = []
    for i in range(count):
        system = _alone(given, i)
        want = modes(system)
        singles.append(want)
        assert [m.name for m in batch[i]] == [m.name for m in want], i
        for mode in want:
            for field in ("natural_frequency", "damping_ratio", "damped_frequency"):
                assert columns[f"{mode.name}.{field}"][i] == pytest.approx(
                    getattr(mode, field), rel=1e-9, abs=1e-12), (i, mode.name, field)
            node = columns[f"{mode.name}.node"][i]
            assert np.isnan(node) == (mode.node is None), (i, mode.name)
            if mode.node is not None:
                assert node == pytest.approx(mode.node, rel=1e-9, abs=1e-12)
        ride = (ride_indices if system.model == "2-dof" else ride_rates)(system, want)
        for key, value in ride.items():
            assert columns[f"ride.{key}"][i] == pytest.approx(value, rel=1e-9), (i, key)
    return singles


@pytest.mark.parametrize("four_dof", [False, True])
def test_the_names_follow_each_design_where_bounce_and_pitch_cross(four_dof):
    # bounce sqrt((K1 + K2)/M) ~ 1.07 Hz; pitch sqrt((K1 a^2 + K2 b^2)/I) from 1.9 Hz
    # (I = 700) to 0.77 Hz (I = 4 200): the lower mode is pitch, then bounce
    count = 12
    inertia = np.linspace(700.0, 4200.0, count)
    given = {"mass": np.full(count, 1200.0), "pitch_inertia": inertia,
             "a": np.full(count, 1.1), "b": np.full(count, 1.5),
             "front_stiffness": np.full(count, 2.6e4), "rear_stiffness": np.full(count, 2.8e4),
             "front_damping": np.full(count, 1500.0), "rear_damping": np.full(count, 1800.0)}
    if four_dof:
        given.update({name: np.full(count, value) for name, value in (
            ("front_unsprung_mass", 45.0), ("rear_unsprung_mass", 50.0),
            ("front_tyre_stiffness", 2.2e5), ("rear_tyre_stiffness", 2.4e5))})
    singles = _assert_columns_are_each_designs_own(given, count)
    lowest = {modal[0].name for modal in singles}
    assert lowest == {"bounce", "pitch"}            # the stack holds both orders


@pytest.mark.parametrize("four_dof", [False, True])
def test_undamped_overdamped_and_damped_designs_in_one_stack(four_dof):
    count = 6
    given = design_arrays(four_dof, count, seed=11)
    # design 0 undamped; 1 and 2 symmetric (a = b, K1 = K2, C1 = C2: bounce and pitch
    # uncoupled), 1 overdamped, 2 underdamped; 3 overdamped and coupled
    for name in ("front_damping", "rear_damping", "front_tyre_damping", "rear_tyre_damping"):
        if name in given:
            given[name][0] = 0.0
    for i, damping in ((1, 4e4), (2, 2e3)):
        given["b"][i] = given["a"][i]
        given["rear_stiffness"][i] = given["front_stiffness"][i]
        given["coupling_stiffness"][i] = 0.0
        given["front_damping"][i] = given["rear_damping"][i] = damping
    given["front_damping"][3] = given["rear_damping"][3] = 5e4
    singles = _assert_columns_are_each_designs_own(given, count)
    assert all(m.damping_ratio == 0.0 and m.damped_frequency == m.natural_frequency
               for m in singles[0])
    if not four_dof:
        for i in (1, 2):       # uncoupled: M s^2 + (C1 + C2) s + (K1 + K2) = 0, and in pitch
            m, inertia, a = given["mass"][i], given["pitch_inertia"][i], given["a"][i]
            k, c = 2 * given["front_stiffness"][i], 2 * given["front_damping"][i]
            by_name = {mode.name: mode for mode in singles[i]}
            assert by_name["bounce"].damping_ratio == pytest.approx(
                c / (2 * np.sqrt(k * m)), rel=1e-9)
            assert by_name["pitch"].damping_ratio == pytest.approx(
                c * a**2 / (2 * np.sqrt(k * a**2 * inertia)), rel=1e-9)
        assert all(m.damping_ratio > 1 and m.damped_frequency == 0.0 for m in singles[1])
        assert all(0 < m.damping_ratio < 1 and m.damped_frequency > 0 for m in singles[2])
    assert any(m.damping_ratio > 1 and m.damped_frequency == 0.0 for m in singles[3])


def test_a_refused_design_is_located_in_the_columns():
    given = _designs(True, 5, seed=6)
    given["mass"][3] = 1e-300
    given["pitch_inertia"][3] = 1e-300
    with pytest.raises(ModelInputError) as raised:
        mode_columns(ride_system(**given))
    assert raised.value.index == 3
