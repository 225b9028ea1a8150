"""The nonlinear whole car's contact states against scipy's root finder.

The reference solves each of the five contact states of a point alone (none lifted,
then each corner lifted) with ``scipy.optimize.root`` from rest, on the equations of
:mod:`service.model.whole_car_nonlinear` (its residual, the equations' one statement),
and keeps the states whose conditions hold (every load at least zero, a lifted wheel
clear of the ground). A sweep through the lift must answer that state at every point,
whichever of its states the solver needed to solve.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from scipy.optimize import root

from service.model import whole_car as wc
from service.model import whole_car_nonlinear as wn
from service.model.attitude import steady_state
from service.model.errors import ModelInputError
from service.model.whole_car_matrix import corner_matrix
from tests.steady_state.test_whole_car_nonlinear import CARS, W, build, turn

CORNERS = ("front_left", "front_right", "rear_left", "rear_right")


def reference(vehicle, load):
    """The states ``x = (q, d)`` whose conditions hold, each with its lifted corner."""
    flat = {name: np.atleast_1d(np.asarray(value, dtype=float))
            for name, value in zip(wc._NAMES, wc._parameters(vehicle, load))}
    car = wc._Car(flat, None)
    parts = wn.corner_parts(vehicle, (), 0, 1)
    klin = corner_matrix(0.0, 0.0, flat["tf"], flat["tr"], flat["bar_f"], flat["bar_r"],
                         flat["kc"])
    held = []
    for state in range(5):
        lifted = np.zeros((1, 1, 4), dtype=bool)
        if state:
            lifted[0, 0, state - 1] = True

        def evaluate(x, lifted=lifted):
            return wn._evaluate(car, parts, klin, x.reshape(1, 1, 7), lifted, np.ones((1, 2)))

        scale = evaluate(np.zeros(7))["scale"][0, 0]
        found = root(lambda x, e=evaluate, s=scale: e(x)["residual"][0, 0] / s, np.zeros(7),
                     method="hybr", options={"xtol": 1e-14, "maxfev": 20000})
        at = evaluate(found.x)
        if not np.all(np.abs(at["residual"]) <= 1e-9 * at["scale"]):
            continue
        q, d = found.x[:3], found.x[3:]
        loads = car.n0[0] + at["change"][0, 0]
        ok = np.all(loads >= -1e-9 * W)
        if state:
            j = state - 1
            u = car.jac[0] @ q
            travel = np.max(np.abs(u) + np.abs(d) + car.n0[0] * car.ct[0])
            ok &= u[j] - d[j] <= -car.n0[0, j] * car.ct[0, j] + 1e-9 * travel
        if ok:
            held.append((state, found.x))
    return held


@pytest.mark.slow  # hypothesis
@settings(derandomize=True, max_examples=25, deadline=None,
          suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow])
@given(CARS, st.floats(0.4, 1.2))
def test_a_sweep_answers_the_state_that_scipy_finds_holding(c, reach):
    vehicle, _ = build(c)
    ay = np.linspace(0.0, reach, 5) * np.sign(c["ay"] or 1.0)
    try:
        vehicle.check()
    except ModelInputError:
        assume(False)
    try:
        sweep = steady_state(vehicle, turn(c["ax"] * W, ay * W), split=False)
    except ModelInputError as error:     # a refused point: none holds there, or two
        assume("unique" not in str(error))
        assert len(reference(vehicle, turn(c["ax"] * W, ay[error.index] * W))) != 1, error
        return
    for i, g in enumerate(ay):
        held = reference(vehicle, turn(c["ax"] * W, g * W))
        assume(len(held) == 1)
        state, x = held[0]
        lifted = [sweep[f"{k}_lifted"][i] for k in CORNERS]
        assert lifted == [1.0 if state == j + 1 else 0.0 for j in range(4)]
        got = [sweep["bounce"][i], sweep["pitch"][i], sweep["roll"][i],
               *(sweep[f"{k}_deflection"][i] for k in CORNERS)]
        size = np.max(np.abs(x))
        for value, expected in zip(got, x):
            assert value == pytest.approx(expected, rel=1e-8, abs=1e-8 * size)


def test_lift_states_solved_after_the_no_lift_state_fails_answer_the_same(monkeypatch):
    # every point's lift states first left unsolved: where no state then holds, they
    # are solved after all, and the lift answers as when solved at once
    from service.model.springs import Linear, Stop, WithStops
    from tests.steady_state.test_whole_car_nonlinear import whole

    vehicle = whole(Linear(42000.0),
                    WithStops(Linear(60000.0), bump=Stop(0.005, 2e5), rebound=Stop(0.01, 1e5)),
                    bars=(30000.0, 2000.0), tyres=(220000.0, 220000.0))
    load = turn(-0.3 * W, np.linspace(0.3, 1.0, 8) * W)
    expected = steady_state(vehicle, load)
    assert expected["rear_right_lifted"][-1] == 1.0
    monkeypatch.setattr(wn, "NEAR", -np.inf)
    late = steady_state(vehicle, load)
    for key, value in expected.items():
        np.testing.assert_allclose(late[key], value, rtol=1e-12, atol=1e-12, err_msg=key)
