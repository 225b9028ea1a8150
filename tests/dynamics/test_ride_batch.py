"""The ride of many designs at once against :func:`service.model.ride.ride` of each."""

from __future__ import annotations

import hypothesis
import numpy as np
import pytest
from hypothesis import strategies as st

from service.model import ride_batch
from service.model.errors import ModelInputError
from service.model.ride import ride
from service.model.ride_batch import ride_many
from service.model.systems import ride_system
from tests.designs import design_arrays


def _designs(four_dof: bool, count: int, seed: int):
    """Sampled designs about a mid-size car, each parameter drawn independently, as one
    system per design, and each design's road, band and seats."""
    given = design_arrays(four_dof, count, seed)
    systems = [ride_system(**{name: float(values[i]) for name, values in given.items()})
               for i in range(count)]
    rng = np.random.default_rng(seed + 1)
    inputs = [{"speed": rng.uniform(5, 40), "roughness": rng.uniform(1e-6, 3e-4),
               "waviness": rng.uniform(1.8, 2.5),
               "band": (rng.uniform(0.3, 1.0), rng.uniform(40, 120)),
               "seats": {"driver": rng.uniform(-0.5, 0.8), "rear": rng.uniform(-1.2, 0.0)}}
              for _ in range(count)]
    return systems, inputs


def _flat(answer: dict, index: int | None = None) -> dict:
    """Every number of a ride answer's rms and comfort (one design's, at ``index``)."""
    out = {}
    for name, value in answer["rms"].items():
        out[f"rms.{name}"] = value
    comfort = answer["comfort"]
    for name in ("vertical", "pitch", "total"):
        out[f"comfort.{name}"] = comfort[name]
    for seat, fields in comfort["seats"].items():
        for name in ("vertical", "total"):
            out[f"seat.{seat}.{name}"] = fields[name]
    if index is not None:
        out = {k: None if v is None else float(v[index]) for k, v in out.items()}
    return out


def _assert_each_its_own_ride(systems, inputs, rel):
    """Every number of each design's ride alone equals its row of the batch, to ``rel``."""
    batch = ride_many(list(systems), list(inputs))
    for i, (system, given) in enumerate(zip(systems, inputs)):
        single = _flat(ride(system, **given))
        assert set(single) == set(_flat(batch))
        for name, want in single.items():
            got = _flat(batch, i)[name]
            if want is None:
                assert got is None, name
            else:
                assert got == pytest.approx(want, rel=rel, abs=0), (name, i)


@pytest.mark.parametrize("four_dof", [False, True])
def test_each_design_is_its_own_ride(four_dof):
    systems, inputs = _designs(four_dof, 12, seed=3 + four_dof)
    _assert_each_its_own_ride(systems, inputs, rel=1e-9)


def test_chunks_are_the_whole(monkeypatch):
    systems, inputs = _designs(True, 7, seed=11)
    whole = _flat(ride_many(systems, inputs))
    monkeypatch.setattr(ride_batch, "MAX_CHUNK_POINTS", 1)     # one design per chunk
    parts = _flat(ride_many(systems, inputs))
    for name, values in whole.items():
        np.testing.assert_allclose(parts[name], values, rtol=1e-12, atol=0)


def test_the_first_refused_design_is_located():
    systems, inputs = _designs(False, 5, seed=5)
    bad = ride_system(mass=1500.0, pitch_inertia=2500.0, a=1.2, b=1.4, front_stiffness=3e4,
                      rear_stiffness=3e4, front_damping=2000.0, rear_damping=0.0)
    systems[3] = bad
    with pytest.raises(ModelInputError) as raised:
        ride_many(systems, inputs)
    assert raised.value.index == 3 and raised.value.parameter == "rear.damping"
    systems, inputs = _designs(False, 5, seed=5)
    inputs[2] = {**inputs[2], "speed": -1.0}
    with pytest.raises(ModelInputError) as raised:
        ride_many(systems, inputs)
    assert raised.value.index == 2 and raised.value.parameter == "road.speed"


def test_one_model_per_batch():
    two, inputs = _designs(False, 1, seed=1)
    four, _ = _designs(True, 1, seed=1)
    with pytest.raises(ModelInputError):
        ride_many([two[0], four[0]], inputs * 2)


@pytest.mark.parametrize("four_dof", [False, True])
def test_a_stack_of_arrays_is_each_design(four_dof):
    given = design_arrays(four_dof, 6, seed=21)
    stacked = ride_system(**given)
    assert stacked.designs == 6
    for i in range(6):
        one = ride_system(**{name: float(values[i]) for name, values in given.items()})
        for name in ("mass", "stiffness", "damping", "input_stiffness", "input_damping"):
            np.testing.assert_array_equal(getattr(stacked, name)[i], getattr(one, name))
        np.testing.assert_allclose(stacked.state_matrix()[i], one.state_matrix(),
                                   rtol=1e-15, atol=0)


def test_a_stack_locates_its_first_refused_design():
    given = design_arrays(True, 5, seed=2)
    given["rear_damping"][3] = -1.0
    with pytest.raises(ModelInputError) as raised:
        ride_system(**given)
    assert raised.value.index == 3 and raised.value.parameter == "rear.damping"


@pytest.mark.parametrize("four_dof", [False, True])
def test_sums_over_the_poles_equal_the_solve(four_dof, monkeypatch):
    """The partial fractions against a complex solve at every frequency (the designs
    all sent to the solve by a nil bound on the eigenvectors' condition)."""
    system = ride_system(**design_arrays(four_dof, 9, seed=8))
    inputs = {"speed": 22.0, "roughness": 6.4e-5, "waviness": 2.0, "band": (0.5, 80.0),
              "seats": {"driver": 0.3}}
    modal = _flat(ride_many(system, inputs))
    monkeypatch.setattr(ride_batch, "MAX_MODAL_CONDITION", -1.0)
    solved = _flat(ride_many(system, inputs))
    for name, values in modal.items():
        if values is None:
            assert solved[name] is None
        else:
            np.testing.assert_allclose(values, solved[name], rtol=1e-10, atol=0,
                                       err_msg=name)


def test_a_critically_damped_mode_is_solved():
    """A body whose bounce is decoupled (a K1 = b K2, a C1 = b C2) and damped exactly
    critically, ``C1 + C2 = 2 sqrt((K1 + K2) M)``: a double pole, eigenvectors nearly
    parallel; its ride is that of :func:`ride`'s solve."""
    a, b, mass, k1 = 1.2, 1.5, 1400.0, 30000.0
    k2 = k1 * a / b
    total = 2.0 * np.sqrt((k1 + k2) * mass)
    c1 = total * b / (a + b)
    c2 = total - c1
    system = ride_system(mass=mass, pitch_inertia=2200.0, a=a, b=b, front_stiffness=k1,
                         rear_stiffness=k2, front_damping=c1, rear_damping=c2)
    _, vectors = np.linalg.eig(system.state_matrix())
    assert np.linalg.cond(vectors, 1) > ride_batch.MAX_MODAL_CONDITION
    given = {"speed": 20.0, "roughness": 6.4e-5, "waviness": 2.0, "band": (0.5, 80.0),
             "seats": {"driver": 0.3}}
    batch = _flat(ride_many([system, system], [given, given]), 1)
    for name, want in _flat(ride(system, **given)).items():
        if want is not None:
            assert batch[name] == pytest.approx(want, rel=1e-9, abs=0), name


# --- random designs: the batch (sums over the poles) against the single ride's solve ---

def _ranges(four_dof: bool) -> dict:
    """The ranges of :func:`tests.model.designs.design_arrays` (dampers from 1 kN s/m)."""
    ranges = {"mass": (1000, 2000), "pitch_inertia": (1500, 3500), "a": (1.0, 1.5),
              "b": (1.2, 1.7), "front_stiffness": (2e4, 5e4), "rear_stiffness": (2e4, 5e4),
              "coupling_stiffness": (-3e3, 3e3), "front_damping": (1e3, 6e3),
              "rear_damping": (1e3, 6e3)}
    if four_dof:
        ranges.update(front_unsprung_mass=(40, 90), rear_unsprung_mass=(40, 90),
                      front_tyre_stiffness=(1.5e5, 3e5), rear_tyre_stiffness=(1.5e5, 3e5),
                      front_tyre_damping=(0, 300), rear_tyre_damping=(0, 300))
    return ranges


@st.composite
def ride_designs(draw, four_dof: bool):
    design = {name: draw(st.floats(lo, hi)) for name, (lo, hi) in _ranges(four_dof).items()}
    road = {"speed": draw(st.floats(5, 40)), "roughness": draw(st.floats(1e-6, 3e-4)),
            "waviness": draw(st.floats(1.8, 2.5)),
            "band": (draw(st.floats(0.3, 1.0)), draw(st.floats(40, 120))),
            "seats": {"driver": draw(st.floats(-0.5, 0.8))}}
    return ride_system(**design), road


@pytest.mark.parametrize("four_dof", [False, True])
def test_random_designs_ride_the_same_alone_and_in_a_batch(four_dof):
    # two implementations kept for speed (the batch sums over each design's poles, the
    # single ride solves at each frequency): every number agrees to a relative 1e-12
    @hypothesis.settings(max_examples=15, deadline=None, derandomize=True)
    @hypothesis.given(st.lists(ride_designs(four_dof), min_size=1, max_size=3))
    def agree(designs):
        systems, inputs = zip(*designs)
        _assert_each_its_own_ride(systems, inputs, rel=1e-12)

    agree()
