"""Modes and time responses against independent derivations."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from service.model.attitude import steady_state
from service.model.errors import ModelInputError
from service.model.geometry import Constant
from service.model.modes import modes, ride_indices
from service.model.paper import PITCH_INERTIA, TABLE1, WEIGHT
from service.model.params import Axle, Body, Load, Vehicle
from service.model.response import ramp_response, response_summary
from service.model.springs import Linear
from service.model.systems import body_system

G = 9.80665


def car(m, i, a, b, k1, k2, kc=0.0, c1=0.0, c2=0.0, h=0.6, x1=0.0, x2=0.0):
    return Vehicle(Body(a, b, h, m, i), Axle(Linear(k1), Constant(x1), c1),
                   Axle(Linear(k2), Constant(x2), c2), kc)


def body_matrices(p):
    """M, C, K of q = (Z, theta) written out by hand (eq. (9); coupled, erratum 6)."""
    a, b = p["a"], p["b"]
    k1, k2, kc = p["front_stiffness"], p["rear_stiffness"], p["coupling_stiffness"]
    c1, c2 = p["front_damping"], p["rear_damping"]
    m = np.diag([p["mass"], p["pitch_inertia"]])
    c = np.array([[c1 + c2, -a * c1 + b * c2], [-a * c1 + b * c2, a * a * c1 + b * b * c2]])
    k = np.array([[k1 + k2 + 2 * kc, -a * k1 + b * k2 + (b - a) * kc],
                  [-a * k1 + b * k2 + (b - a) * kc, a * a * k1 + b * b * k2 - 2 * a * b * kc]])
    return m, c, k


def characteristic_roots(m, i, a, b, k1, k2):
    """Undamped frequencies [Hz] and nodes [m] from det(K - w^2 M) = 0, by hand.

    K = [[k1 + k2, b k2 - a k1], [b k2 - a k1, a^2 k1 + b^2 k2]]; the determinant is
    m i w^4 - (m Ktt + i Kzz) w^2 + (Kzz Ktt - Kzt^2) = 0, and the first row gives the
    shape Z/theta = -Kzt/(Kzz - m w^2): the node, forward of the c.g.
    """
    kzz, kzt, ktt = k1 + k2, b * k2 - a * k1, a * a * k1 + b * b * k2
    p, q, r = m * i, -(m * ktt + i * kzz), kzz * ktt - kzt * kzt
    roots = sorted(((-q - s * math.sqrt(q * q - 4 * p * r)) / (2 * p)) for s in (1, -1))
    return [(math.sqrt(w2) / (2 * math.pi), -kzt / (kzz - m * w2)) for w2 in roots]


def test_worked_two_axle_example():
    """M = 1600 kg, k = 0.95 m, a = 1.3 m, b = 1.6 m, 38 and 34 kN/m, undamped."""
    m, i, a, b, k1, k2 = 1600.0, 1600.0 * 0.95**2, 1.3, 1.6, 38000.0, 34000.0
    (f1, node1), (f2, node2) = characteristic_roots(m, i, a, b, k1, k2)
    assert f1 == pytest.approx(1.0655, abs=5e-5) and node1 == pytest.approx(-17.31, abs=5e-3)
    assert f2 == pytest.approx(1.6303, abs=5e-5) and node2 == pytest.approx(0.052, abs=5e-4)
    bounce, pitch = modes(body_system(car(m, i, a, b, k1, k2)))
    assert (bounce.name, pitch.name) == ("bounce", "pitch")
    assert bounce.natural_frequency == pytest.approx(f1, rel=1e-12)
    assert pitch.natural_frequency == pytest.approx(f2, rel=1e-12)
    assert bounce.node == pytest.approx(node1, rel=1e-9)
    assert pitch.node == pytest.approx(node2, rel=1e-9)
    assert bounce.damping_ratio == 0 and pitch.damping_ratio == 0
    assert bounce.damped_frequency == bounce.natural_frequency
    assert bounce.shape["bounce"] == 1.0 and bounce.shape["pitch"] == pytest.approx(1 / node1)


@pytest.mark.parametrize("c1,c2", [(0.0, 0.0), (1500.0, 900.0), (30000.0, 2000.0)])
def test_dynamic_index_one_decouples_the_axles(c1, c2):
    """I_y = M a b: each axle is a single-degree-of-freedom system of its static mass."""
    m, a, b, k1, k2 = 1400.0, 1.1, 1.5, 30000.0, 36000.0
    L = a + b
    vehicle = car(m, m * a * b, a, b, k1, k2, 0.0, c1, c2)
    result = modes(body_system(vehicle))
    ride = ride_indices(body_system(vehicle), result)
    assert ride["dynamic_index"] == pytest.approx(1.0)
    m1, m2 = m * b / L, m * a / L
    expected = sorted([(math.sqrt(k1 / m1) / (2 * math.pi), -b, c1 / (2 * math.sqrt(k1 * m1))),
                       (math.sqrt(k2 / m2) / (2 * math.pi), a, c2 / (2 * math.sqrt(k2 * m2)))])
    for mode, (frequency, node, zeta) in zip(result, expected):
        assert mode.natural_frequency == pytest.approx(frequency, rel=1e-10)
        assert mode.node == pytest.approx(node, rel=1e-9)        # at the other axle
        assert mode.damping_ratio == pytest.approx(zeta, rel=1e-9)
        wd = frequency * math.sqrt(max(0.0, 1 - zeta * zeta))
        assert mode.damped_frequency == pytest.approx(wd, rel=1e-7, abs=1e-12)
    assert ride["front_frequency"] == pytest.approx(expected[[e[1] for e in expected].index(-b)][0])


def test_coupled_modes_against_an_eigen_solve_written_here():
    """Table 1's coupled car: frequencies of det(K - w^2 M) = 0 with K by hand."""
    p = paper_parameters("coupled")
    m, _, k = body_matrices(p)
    w2 = np.sort(np.linalg.eigvals(np.linalg.solve(m, k)).real)
    result = modes(body_system(vehicle_of(p)))
    assert_allclose([mode.natural_frequency for mode in result], np.sqrt(w2) / (2 * math.pi),
                    rtol=1e-10)


def paper_parameters(system, **extra):
    t = TABLE1[system]
    return dict(mass=WEIGHT / G, pitch_inertia=PITCH_INERTIA, a=t["a"], b=t["b"],
                front_stiffness=t["front_stiffness"], rear_stiffness=t["rear_stiffness"],
                coupling_stiffness=t["coupling_stiffness"], front_damping=t["front_damping"],
                rear_damping=t["rear_damping"], **extra)


FORCES = dict(cg_height=0.6, front_force=-5400.0, rear_force=-3600.0, front_derivative=-0.5,
              rear_derivative=0.5)


def vehicle_of(p):
    return car(p["mass"], p["pitch_inertia"], p["a"], p["b"], p["front_stiffness"],
               p["rear_stiffness"], p["coupling_stiffness"], p["front_damping"],
               p["rear_damping"], p.get("cg_height", 0.6), p.get("front_derivative", 0.0),
               p.get("rear_derivative", 0.0))


def load_of(p):
    return Load(p["front_force"], p["rear_force"])


def steady(system):
    p = paper_parameters(system, **FORCES)
    return steady_state(vehicle_of(p), load_of(p))


def reference_integration(p, t_eval, rise_time):
    """scipy's solve_ivp at tight tolerance, on the second-order equations directly."""
    from scipy.integrate import solve_ivp

    m, c, k = body_matrices(p)
    g1, g2 = p["front_force"] * p["front_derivative"], p["rear_force"] * p["rear_derivative"]
    q = np.array([g1 + g2, -p["a"] * g1 + p["b"] * g2
                  + (p["front_force"] + p["rear_force"]) * p["cg_height"]])   # eqs. (7), (8)
    m_inv = np.linalg.inv(m)

    def rhs(t, x):
        r = min(t / rise_time, 1.0) if rise_time > 0 else 1.0
        return np.concatenate([x[2:], m_inv @ (q * r - c @ x[2:] - k @ x[:2])])

    sol = solve_ivp(rhs, (0, t_eval[-1]), np.zeros(4), t_eval=t_eval, rtol=1e-11, atol=1e-14,
                    method="DOP853", max_step=rise_time / 4 if rise_time else np.inf)
    return sol.y[0], sol.y[1]


@pytest.mark.slow  # solve_ivp reference
@pytest.mark.parametrize("system", ["conventional", "coupled"])
@pytest.mark.parametrize("rise_time", [0.0, 0.2, 0.2137])
def test_response_agrees_with_an_independent_integration(system, rise_time):
    p = paper_parameters(system, **FORCES)
    run = ramp_response(body_system(vehicle_of(p), load_of(p)), duration=6.0, time_step=0.01,
                        rise_time=rise_time)
    z, theta = reference_integration(p, run["time"], rise_time)
    assert_allclose(run["bounce"], z, atol=1e-8 * abs(z).max())
    assert_allclose(run["pitch"], theta, atol=1e-8 * abs(theta).max())


@pytest.mark.parametrize("system", ["conventional", "coupled"])
def test_response_settles_to_the_steady_state(system):
    p = paper_parameters(system, **FORCES)
    run = ramp_response(body_system(vehicle_of(p), load_of(p)), duration=8.0, time_step=0.005,
                        rise_time=0.2)
    target = steady(system)
    after = run["time"] >= 6.0
    for key in ("bounce", "pitch"):
        assert np.all(np.abs(run[key][after] - target[key]) <= 0.005 * abs(target[key]))


def test_undamped_response_never_settles():
    p = paper_parameters("conventional", **FORCES)
    p.update(front_damping=0.0, rear_damping=0.0)
    run = ramp_response(body_system(vehicle_of(p), load_of(p)), duration=3.0, time_step=0.01)
    target = steady("conventional")
    summary = response_summary(run["time"], run["bounce"], target["bounce"], settles=False)
    assert summary["settling_time"] is None
    assert summary["overshoot_percent"] > 50      # a step on an undamped system overshoots


def test_response_summary_by_hand():
    time = np.arange(6.0)
    series = np.array([0.0, -1.5, -0.9, -1.01, -1.0, -1.0])
    summary = response_summary(time, series, -1.0, settles=True)
    assert summary["peak"] == -1.5
    assert summary["overshoot_percent"] == pytest.approx(50.0)
    assert summary["settling_time"] == 3.0


extreme = st.floats(min_value=5e-324, max_value=1e308, allow_nan=False, allow_infinity=False)


@pytest.mark.slow  # hypothesis, 300 examples
@settings(max_examples=300, deadline=None)
@given(m=extreme, i=extreme, a=extreme, b=extreme, k1=extreme, k2=extreme,
       c1=st.one_of(st.just(0.0), extreme), c2=st.one_of(st.just(0.0), extreme))
def test_modes_are_finite_or_an_input_error_for_any_positive_inputs(m, i, a, b, k1, k2, c1, c2):
    """What the schema lets through (positive finite numbers) never crashes the modes."""
    vehicle = car(m, i, a, b, k1, k2, 0.0, c1, c2)
    try:
        result = modes(body_system(vehicle))
        ride = ride_indices(body_system(vehicle), result)
    except ModelInputError:
        return
    for mode in result:
        assert math.isfinite(mode.natural_frequency) and math.isfinite(mode.damping_ratio)
        assert all(math.isfinite(v) for v in mode.shape.values())
    assert all(math.isfinite(v) for v in ride.values())
