"""The nonlinear whole car's compiled states against the batched path.

:mod:`service.model.whole_car_states` answers a point only where the batched path of
:mod:`service.model.whole_car_nonlinear` would decide it the same way with room to
spare. Over random cars (stops, spring and derivative curves, tyres, bars, an
interconnection) in turns through the lift: where the compiled loop answers, its
every row equals the batched path's to the solver's tolerance, and every point the
batched path refuses is left to it. The batched path itself is checked against
scipy's root finder in test_whole_car_nonlinear_states.py.
"""

from __future__ import annotations

import os
import time

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from service.model import compiled
from service.model import whole_car as wc
from service.model import whole_car_nonlinear as wn
from service.model.errors import ModelInputError
from service.model.springs import Linear, Stop, WithStops
from service.model.whole_car_outputs import keys
from service.model.whole_car_point import newton_rows
from tests.steady_state.test_whole_car_nonlinear import (
    FRONT_GEOMETRY,
    PAPER_GEOMETRY,
    REAR_CURVE,
    W,
    turn,
    whole,
)

ROLL = np.array([-1.0, 1.0, -1.0, 1.0]) / 2.0
#: The words of the keys that are forces [N].
FORCES = ("load", "force", "transfer")


def span(low, high):
    return st.floats(low, high, allow_nan=False, allow_infinity=False)


CARS = st.fixed_dictionaries({
    "k1": span(25000.0, 70000.0), "bump": span(0.0, 0.05), "rebound": span(0.0, 0.05),
    "stop_rate": span(5e4, 4e5), "bar_f": span(0.0, 30000.0), "hr_f": span(0.0, 0.15),
    "kt": st.one_of(st.none(), span(150000.0, 350000.0)), "curve": st.booleans(),
    "geometry": st.booleans(), "roll": st.one_of(st.just(0.0), span(0.0, 40000.0)),
    "ax": span(-0.9, 0.3), "reach": span(0.3, 1.3),
})


def chunk_of(c, linear=False):
    """A turn through the lift of a random car (``linear``: its springs linear, its
    derivatives constant): the chunk's parameters, corners and interconnection, as
    :func:`service.model.whole_car.whole_car` hands them on."""
    front = WithStops(Linear(c["k1"]), bump=Stop(c["bump"], c["stop_rate"]),
                      rebound=Stop(c["rebound"], c["stop_rate"]))
    rear = REAR_CURVE if c["curve"] else WithStops(Linear(52000.0), bump=Stop(
        c["bump"], c["stop_rate"]))
    geometry = (FRONT_GEOMETRY, PAPER_GEOMETRY[1]) if c["geometry"] else PAPER_GEOMETRY
    if linear:
        front, rear, geometry = Linear(c["k1"]), Linear(52000.0), PAPER_GEOMETRY
    vehicle = whole(front, rear, geometry=geometry, tyres=(c["kt"], c["kt"]),
                    bars=(c["bar_f"], 2000.0), centres=(c["hr_f"], 0.1),
                    tracks=(1.55, 1.45))
    ay = np.linspace(-c["reach"], c["reach"], 13)
    values = wc._parameters(vehicle, turn(c["ax"] * W, ay * W))
    chunk = {name: np.ascontiguousarray(np.broadcast_to(np.asarray(value, dtype=float),
                                                        ay.shape))
             for name, value in zip(wc._NAMES, values)}
    parts = wn.corner_parts(vehicle, ay.shape, 0, ay.size)
    return chunk, parts, c["roll"] * np.outer(ROLL, ROLL)


def compare(chunk, parts, ic, split, linear=False):
    """The compiled loop's rows against the batched path's (``linear``: its closed
    form): the points it answered and the chunk's size."""
    rows = len(keys(split))
    out = np.empty((rows, chunk["w"].size))
    rest = newton_rows(chunk, ic, parts, split, None, out)
    try:
        batched = wc._chunk(chunk, ic[None], split, 0, None if linear else parts)
    except ModelInputError as error:      # refused: the compiled loop left it alone
        assert error.index in rest, error
        return None
    plain = np.setdiff1d(np.arange(out.shape[1]), rest)
    for key, got, expected in zip(keys(split), out[:, plain], batched[:, plain]):
        assert np.array_equal(np.isnan(got), np.isnan(expected)), key
        finite = ~np.isnan(expected)
        # an overflowed ratio (a force of 1e-300 W) is compared, not a scale
        size = np.max(np.abs(expected[np.isfinite(expected)]), initial=0.0)
        # forces are differences of loads of the weight's size: exact to its rounding
        floor = 1e-10 * W if any(word in key for word in FORCES) else 1e-12
        np.testing.assert_allclose(got[finite], expected[finite], rtol=1e-8,
                                   atol=1e-9 * size + floor, err_msg=key)
    return plain.size, out.shape[1]


@pytest.mark.slow  # hypothesis
@settings(derandomize=True, max_examples=60, deadline=None,
          suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow])
@given(CARS, st.booleans())
def test_a_compiled_answer_is_the_batched_one_through_the_lift(c, split):
    chunk, parts, ic = chunk_of(c)
    try:
        wn._check_unique(wc._Car(chunk, ic[None]), parts, wn.corner_matrix(
            0.0, 0.0, chunk["tf"], chunk["tr"], chunk["bar_f"], chunk["bar_r"], chunk["kc"],
            ic[None]), 0, True)
    except ModelInputError:
        assume(False)
    compare(chunk, parts, ic, split)


@pytest.mark.slow  # hypothesis
@settings(derandomize=True, max_examples=40, deadline=None,
          suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow])
@given(CARS.filter(lambda c: c["kt"] is not None), st.booleans())
def test_a_linear_car_on_tyres_is_answered_as_in_closed_form(c, split):
    # a linear car on tyres goes through the same loop: its answers are the batched
    # path's closed form (five linear solves and the choice among the states)
    chunk, parts, ic = chunk_of(c, linear=True)
    found = compare(chunk, parts, ic, split, linear=True)
    assume(found is not None)


def test_the_usual_turns_are_answered_by_the_compiled_loop():
    # the bench's car in turns from 0 to 0.6 g and a stop, through the lift: every
    # point answered by the compiled loop, equal to the batched path
    c = {"k1": 30000.0, "bump": 0.04, "rebound": 0.03, "stop_rate": 250000.0,
         "bar_f": 8000.0, "hr_f": 0.05, "kt": 220000.0, "curve": False, "geometry": False,
         "roll": 0.0, "ax": -0.8, "reach": 0.6}
    for ax in (-0.8, -0.3, 0.0, 0.3):
        plain, size = compare(*chunk_of({**c, "ax": ax}), split=True)
        assert plain == size, ax
        plain, size = compare(*chunk_of({**c, "ax": ax}, linear=True), split=True,
                              linear=True)
        assert plain == size, ax


def test_stale_cached_loops_are_dropped(tmp_path):
    cache = tmp_path / "__pycache__"
    cache.mkdir()
    for name in ("whole_car_kernel", "whole_car_newton", "whole_car_stability",
                 "whole_car_states"):
        (tmp_path / f"{name}.py").write_text("")
        os.utime(tmp_path / f"{name}.py", (time.time() - 200, time.time() - 200))
    old = [cache / "whole_car_states._kernel-1.py311.nbi",
           cache / "whole_car_stability._stable-1.py311.nbc"]
    kept = cache / "whole_car_newton._newton-1.py311.nbi"
    for path in (*old, kept):
        path.write_text("")
        os.utime(path, (time.time() - 100, time.time() - 100))
    assert compiled.drop_stale(tmp_path) == []          # no source newer than its cache
    os.utime(tmp_path / "whole_car_newton.py", None)     # the called module changes
    assert sorted(compiled.drop_stale(tmp_path)) == sorted(old)
    assert kept.exists() and not any(path.exists() for path in old)


SYSTEMS = st.fixed_dictionaries({
    "a": span(0.8, 2.0), "b": span(0.8, 2.0), "tf": span(1.2, 1.8), "tr": span(1.2, 1.8),
    "kref": span(1e3, 1e5), "shift": span(-5e3, 5e3), "lifted": st.integers(-1, 3),
    "ct": st.lists(span(0.0, 1e-5), min_size=4, max_size=4),
    "seed": st.integers(0, 2**32 - 1),
})


@settings(max_examples=60, deadline=None)
@given(SYSTEMS)
def test_the_reduced_solve_equals_the_whole_system(s):
    """The Newton steps' and the start's systems, reduced by the body's rigid motion
    at three corners on the ground (whole_car_newton._factor and _apply), solve the
    7 x 7 system of the form the module's comment states, assembled here by rows and
    solved by LAPACK."""
    from service.model.whole_car_newton import _apply, _factor

    rng = np.random.default_rng(s["seed"])
    x = (s["a"], s["a"], -s["b"], -s["b"])
    y = (-s["tf"] / 2.0, s["tf"] / 2.0, -s["tr"] / 2.0, s["tr"] / 2.0)
    cn = tuple((x[k], y[k], 0.0, 0.0, 0.0, s["ct"][k], 0.0) for k in range(4))
    g = (s["kref"], s["shift"], 0.0, 0.0, 0.0, 0.0)
    lifted = np.int64(s["lifted"])
    rates = rng.uniform(1e4, 1e5, (4, 4)) * np.where(np.eye(4) > 0, 1.0, 0.2)
    dl = np.where((np.arange(4) == s["lifted"])[:, None], 0.0, rates)
    top = tuple(rng.uniform(1e4, 1e5, 4))
    rb, rc = tuple(rng.normal(size=3) * 1e3), tuple(rng.normal(size=4) * 1e3)

    jac = np.column_stack([np.ones(4), -np.array(x), np.array(y)])
    a = np.zeros((7, 7))
    a[:3, 3:] = jac.T @ dl
    a[2, 2] = -s["shift"]
    for k in range(4):
        if k == s["lifted"]:
            a[3 + k, 3:] = top
        else:
            a[3 + k, :3] = s["kref"] * jac[k]
            a[3 + k, 3:] = -s["kref"] * (np.eye(4)[k] + s["ct"][k] * dl[k])
    assume(np.linalg.cond(a) < 1e10)
    expected = np.linalg.solve(a, np.concatenate([rb, rc]))

    regular, factors = _factor(tuple(map(tuple, dl)), lifted, top, cn, g)
    assert regular
    got = np.array(_apply(factors, lifted, g, rb, rc))
    np.testing.assert_allclose(got, expected, rtol=1e-8,
                               atol=1e-10 * np.abs(expected).max())
