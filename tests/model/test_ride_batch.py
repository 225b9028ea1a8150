"""The ride of many designs at once against :func:`service.model.ride.ride` of each."""

from __future__ import annotations

import numpy as np
import pytest

from service.model import ride_batch
from service.model.errors import ModelInputError
from service.model.ride import ride
from service.model.ride_batch import ride_many
from service.model.systems import ride_system


def _designs(four_dof: bool, count: int, seed: int):
    """Sampled designs about a mid-size car: each parameter drawn independently."""
    rng = np.random.default_rng(seed)
    systems, inputs = [], []
    for _ in range(count):
        wheels = {}
        if four_dof:
            wheels = {"front_unsprung_mass": rng.uniform(40, 90),
                      "rear_unsprung_mass": rng.uniform(40, 90),
                      "front_tyre_stiffness": rng.uniform(1.5e5, 3e5),
                      "rear_tyre_stiffness": rng.uniform(1.5e5, 3e5),
                      "front_tyre_damping": rng.uniform(0, 300),
                      "rear_tyre_damping": rng.uniform(0, 300)}
        systems.append(ride_system(
            mass=rng.uniform(1000, 2000), pitch_inertia=rng.uniform(1500, 3500),
            a=rng.uniform(1.0, 1.5), b=rng.uniform(1.2, 1.7),
            front_stiffness=rng.uniform(2e4, 5e4), rear_stiffness=rng.uniform(2e4, 5e4),
            coupling_stiffness=rng.uniform(-3e3, 3e3), front_damping=rng.uniform(1e3, 6e3),
            rear_damping=rng.uniform(1e3, 6e3), **wheels))
        inputs.append({"speed": rng.uniform(5, 40), "roughness": rng.uniform(1e-6, 3e-4),
                       "waviness": rng.uniform(1.8, 2.5),
                       "band": (rng.uniform(0.3, 1.0), rng.uniform(40, 120)),
                       "seats": {"driver": rng.uniform(-0.5, 0.8),
                                 "rear": rng.uniform(-1.2, 0.0)}})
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


@pytest.mark.parametrize("four_dof", [False, True])
def test_each_design_is_its_own_ride(four_dof):
    systems, inputs = _designs(four_dof, 12, seed=3 + four_dof)
    batch = ride_many(systems, inputs)
    for i, (system, given) in enumerate(zip(systems, inputs)):
        single = _flat(ride(system, **given))
        assert set(single) == set(_flat(batch))
        for name, want in single.items():
            got = _flat(batch, i)[name]
            if want is None:
                assert got is None, name
            else:
                assert got == pytest.approx(want, rel=1e-9, abs=0), (name, i)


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
