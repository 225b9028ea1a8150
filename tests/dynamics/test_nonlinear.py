"""The nonlinear integration is bounded: it counts its work, stops at its caller's cap or
cancellation, uses one event per axle, and an implicit method where the curves make it
stiff. Counters and exceptions only: no wall-clock assertion."""

from __future__ import annotations

import threading

import numpy as np
import pytest
import scipy.integrate

from service.model import work
from service.model.geometry import Constant
from service.model.geometry import Curve as DerivativeCurve
from service.model.nonlinear import nonlinear_time_response
from service.model.params import Axle, Body, Vehicle
from service.model.response import system_response
from service.model.springs import Curve, Linear, Stop, WithStops
from service.model.systems import ride_system_of

BODY = Body(1.2, 1.4, 0.6, 1500.0, 2000.0)
FORCES = {"front_force": -5000.0, "rear_force": -3000.0}


def car(front_spring=None, front_geometry=None) -> Vehicle:
    return Vehicle(BODY, Axle(front_spring or Linear(30000.0), front_geometry or Constant(0.1),
                              2000.0),
                   Axle(Linear(32000.0), Constant(-0.1), 2200.0))


def stopped() -> Vehicle:
    return car(WithStops(Linear(30000.0), Stop(0.01, 3e5)))


def stiff() -> Vehicle:
    """Issue 19's pathological curve: 1e9 N/m below static, 1e24 N/m above."""
    return car(Curve([-1e-12, 0.0, 1e-12], [-1e-3, 0.0, 1e12]))


RAMP, STEP = ([0.0, 0.2], [0.0, 1.0]), ([0.0], [1.0])


def run(vehicle: Vehicle, duration: float = 1.0, time_step: float = 0.01,
        profile: tuple = RAMP) -> dict:
    return nonlinear_time_response(vehicle, duration=duration, time_step=time_step,
                                   force_profile=profile, **FORCES)


@pytest.fixture
def solver_calls(monkeypatch):
    """Each call of solve_ivp: its method and its number of events."""
    calls = []
    real = scipy.integrate.solve_ivp

    def recording(fun, span, y0, **options):
        calls.append((options.get("method"), len(options.get("events") or ())))
        return real(fun, span, y0, **options)

    monkeypatch.setattr(scipy.integrate, "solve_ivp", recording)
    return calls


def test_a_straight_curve_follows_the_exact_linear_response():
    """A three-point curve on a straight line is the linear spring: the numerical run
    equals the exact integration of the same equations (an independent method)."""
    linear = car()
    curved = car(Curve([-0.1, 0.0, 0.2], [-3000.0, 0.0, 6000.0]))
    from service.model.params import Load
    exact = system_response(ride_system_of(linear, Load(**FORCES)), duration=1.0,
                            time_step=0.01, force_profile=([0.0, 0.2], [0.0, 1.0]))
    got = run(curved)
    for key in ("bounce", "pitch"):
        scale = np.abs(exact[key]).max()
        np.testing.assert_allclose(got[key], exact[key], rtol=0, atol=1e-7 * scale)


def test_the_work_is_counted_and_capped():
    with work.bounded() as counted:
        run(stopped())
    used = counted.evaluations
    assert used > 100
    cap = used // 2
    with pytest.raises(work.WorkLimitExceeded) as error, work.bounded(max_evaluations=cap) as w:
        run(stopped())
    assert error.value.limit == "evaluations" and error.value.value == cap
    assert cap < w.evaluations <= cap + 20         # stopped at the first evaluation past it


@pytest.mark.slow  # long integrations up to the cap
def test_one_event_per_axle_whatever_the_curve_length(solver_calls):
    d = np.linspace(-0.1, 0.1, 401)
    curve = Curve(d, 30000.0 * d * (1.0 + np.abs(d)))
    run(car(curve, DerivativeCurve([-0.1, 0.1], [0.05, 0.15])), duration=0.5)
    assert solver_calls and max(events for _, events in solver_calls) <= 2
    assert {method for method, _ in solver_calls} == {"DOP853"}


STIFF_DERIVATIVE = DerivativeCurve([-1e-9, 1e-9], [-1e6, 1e6])


@pytest.mark.slow  # long integrations up to the cap
@pytest.mark.parametrize("vehicle", [stiff(), car(front_geometry=STIFF_DERIVATIVE)],
                         ids=["spring", "derivative"])
def test_a_stiff_curve_under_a_step_is_refused_by_the_cap(vehicle, solver_calls):
    """A step load rings the all-but-rigid axle at GHz: past the cap, refused."""
    with pytest.raises(work.WorkLimitExceeded), work.bounded(max_evaluations=5000):
        run(vehicle, duration=0.005, time_step=0.005, profile=STEP)
    assert {method for method, _ in solver_calls} == {"Radau"}


def test_cancelling_from_another_thread_stops_the_integration():
    cancel = threading.Event()
    outcome: dict = {}
    started = threading.Event()

    def integrate():
        with work.bounded(cancelled=cancel) as w:
            outcome["work"] = w
            started.set()
            try:
                run(stiff(), duration=0.005, time_step=0.005, profile=STEP)  # until stopped
            except work.WorkCancelled:
                outcome["cancelled"] = w.evaluations

    worker = threading.Thread(target=integrate, daemon=True)
    worker.start()
    assert started.wait(60)
    while outcome["work"].evaluations < 200 and worker.is_alive():
        worker.join(0.01)
    cancel.set()
    worker.join(120)                        # a guard against a hang, not a timing
    assert not worker.is_alive()
    assert outcome["cancelled"] >= 200
