"""The 4-DOF half car against independent solves written here: modes by an eigen-solve,
transmissibilities by a direct complex solve, the ride integrals by adaptive quadrature,
time responses by solve_ivp; and the steady state with tyres."""

from __future__ import annotations

import functools
import math
import subprocess
import sys

import numpy as np
import pytest
from scipy.integrate import quad_vec, solve_ivp
from scipy.linalg import eig, eigh

from service.model.attitude import closed_form
from service.model.errors import ModelInputError
from service.model.geometry import Constant
from service.model.modes import modes, ride_rates
from service.model.params import Axle, Body, Load, Vehicle
from service.model.response import ramp_response, road_displacements, time_response
from service.model.ride import frequency_response, ride, rms_grid
from service.model.road import cosine_bump, tabulated_profile
from service.model.springs import Linear
from service.model.systems import body_system, ride_system

TWO_PI = 2 * math.pi

#: A mid-size car: 1500 kg in all, 80 and 75 kg unsprung, 200 kN/m tyres.
CAR = dict(mass=1500.0, pitch_inertia=2400.0, a=1.2, b=1.5, front_stiffness=30000.0,
           rear_stiffness=32000.0, front_damping=2500.0, rear_damping=2600.0,
           front_tyre_stiffness=200000.0, rear_tyre_stiffness=210000.0,
           front_tyre_damping=100.0, rear_tyre_damping=120.0,
           front_unsprung_mass=80.0, rear_unsprung_mass=75.0)
L = CAR["a"] + CAR["b"]


def by_hand(p, coupling=0.0):
    """M, C, K of q = (Z, theta, z1, z2), entry by entry from the equations of motion.

    Ms Z'' = -(P1 + P2), Iy theta'' = a P1 - b P2, m_i z_i'' = P_i - Kt_i t_i - Ct_i t_i',
    P1 = K1 s1 + Kc s2 + C1 s1', P2 = K2 s2 + Kc s1 + C2 s2', s1 = Z - a theta - z1,
    s2 = Z + b theta - z2, t_i = z_i - r_i.
    """
    a, b = p["a"], p["b"]
    ms = p["mass"] - p["front_unsprung_mass"] - p["rear_unsprung_mass"]
    mass = np.diag([ms, p["pitch_inertia"], p["front_unsprung_mass"], p["rear_unsprung_mass"]])

    def spring(k1, k2, kc, kt1, kt2):
        # rows: the force on each coordinate, -(dP/dq) collected term by term
        ds1 = np.array([1.0, -a, -1.0, 0.0])
        ds2 = np.array([1.0, b, 0.0, -1.0])
        p1 = k1 * ds1 + kc * ds2
        p2 = k2 * ds2 + kc * ds1
        rows = [p1 + p2, -a * p1 + b * p2, -p1 + np.array([0, 0, kt1, 0]),
                -p2 + np.array([0, 0, 0, kt2])]
        return np.array(rows)

    k = spring(p["front_stiffness"], p["rear_stiffness"], coupling,
               p["front_tyre_stiffness"], p["rear_tyre_stiffness"])
    c = spring(p["front_damping"], p["rear_damping"], 0.0,
               p["front_tyre_damping"], p["rear_tyre_damping"])
    return mass, c, k


def test_matrices_equal_the_equations_of_motion():
    for coupling in (0.0, 4000.0, -3000.0):
        system = ride_system(**CAR, coupling_stiffness=coupling)
        m, c, k = by_hand(CAR, coupling)
        np.testing.assert_allclose(system.mass, m)
        np.testing.assert_allclose(system.stiffness, k, rtol=1e-12)
        np.testing.assert_allclose(system.damping, c, rtol=1e-12)


def test_modes_against_an_eigen_solve():
    m, c, k = by_hand(CAR)
    omega2, shapes = eigh(k, m)
    frequencies = np.sqrt(omega2) / TWO_PI
    state = np.block([[np.zeros((4, 4)), np.eye(4)],
                      [-np.linalg.solve(m, k), -np.linalg.solve(m, c)]])
    poles = eig(state, right=False)
    upper = sorted(poles[poles.imag > 0], key=abs)   # all four modes underdamped here
    result = modes(ride_system(**CAR))
    assert [mode.name for mode in result] == ["bounce", "pitch", "front_wheel_hop",
                                              "rear_wheel_hop"]
    for mode, f, s, phi in zip(result, frequencies, upper, shapes.T):
        assert mode.natural_frequency == pytest.approx(f, rel=1e-10)
        assert mode.damping_ratio == pytest.approx(-s.real / abs(s), rel=1e-8)
        assert mode.damped_frequency == pytest.approx(s.imag / TWO_PI, rel=1e-8)
        full = np.array([mode.shape[k] for k in ("bounce", "pitch", "front_wheel", "rear_wheel")])
        np.testing.assert_allclose(full, phi / (phi[0] if mode.name in ("bounce", "pitch")
                                                else phi[2 if "front" in mode.name else 3]),
                                   rtol=1e-7, atol=1e-12)
    bounce, pitch, front, rear = result
    assert abs(bounce.node) > abs(pitch.node)
    assert bounce.natural_frequency < 2 and pitch.natural_frequency < 2
    assert 7 < front.natural_frequency < 15 and 7 < rear.natural_frequency < 15
    assert abs(front.shape["rear_wheel"]) < 0.01 and abs(rear.shape["front_wheel"]) < 0.01
    assert bounce.body_energy > 0.99 and front.body_energy < 0.01


def quarter_car(ms, mu, ks, kt):
    """Textbook two-mass frequencies [Hz]: ms mu w^4 - (ms (ks + kt) + mu ks) w^2 + ks kt = 0."""
    p, q, r = ms * mu, -(ms * (ks + kt) + mu * ks), ks * kt
    disc = math.sqrt(q * q - 4 * p * r)
    return [math.sqrt((-q + sign * disc) / (2 * p)) / TWO_PI for sign in (-1, 1)]


def test_dynamic_index_one_gives_two_quarter_cars():
    """I_y = Ms a b decouples the body into Ms b/L over the front and Ms a/L over the rear."""
    p = dict(CAR)
    ms = p["mass"] - p["front_unsprung_mass"] - p["rear_unsprung_mass"]
    p["pitch_inertia"] = ms * p["a"] * p["b"]
    L = p["a"] + p["b"]
    front = quarter_car(ms * p["b"] / L, p["front_unsprung_mass"], p["front_stiffness"],
                        p["front_tyre_stiffness"])
    rear = quarter_car(ms * p["a"] / L, p["rear_unsprung_mass"], p["rear_stiffness"],
                       p["rear_tyre_stiffness"])
    result = modes(ride_system(**p))
    expected = sorted(front[:1] + rear[:1]) + [front[1], rear[1]]
    assert [m.natural_frequency for m in result] == pytest.approx(expected, rel=1e-10)
    # worked: Ms = 1500 - 80 - 75 = 1345 kg, front share 1345*1.5/2.7 = 747.22 kg
    assert ms * p["b"] / L == pytest.approx(747.22, abs=0.01)


def test_ride_rates_and_hop_frequencies_by_hand():
    rates = ride_rates(ride_system(**CAR))
    # 30000*200000/230000 = 26086.96 N/m; 32000*210000/242000 = 27768.60 N/m
    assert rates["front_ride_rate"] == pytest.approx(26086.96, abs=0.01)
    assert rates["rear_ride_rate"] == pytest.approx(27768.60, abs=0.01)
    # sqrt(230000/80)/(2 pi) = 8.5337 Hz; sqrt(242000/75)/(2 pi) = 9.0405 Hz
    assert rates["front_hop_frequency"] == pytest.approx(8.5337, abs=1e-4)
    assert rates["rear_hop_frequency"] == pytest.approx(9.0405, abs=1e-4)
    # ride frequency on the ride rate and the sprung share 1345*1.5/2.7 = 747.22 kg
    assert rates["front_frequency"] == pytest.approx(
        math.sqrt(26086.96 / 747.222) / TWO_PI, rel=1e-6)


def direct(p, f, speed, x_seat, two_dof=False):
    """Complex responses at one frequency by a direct solve of the equations, by hand."""
    w = TWO_PI * f
    L = p["a"] + p["b"]
    r = -np.array([1.0, np.exp(-1j * w * L / speed)])        # down-positive road per height
    if two_dof:
        a, b, k1, k2 = p["a"], p["b"], p["front_stiffness"], p["rear_stiffness"]
        c1, c2 = p["front_damping"], p["rear_damping"]
        p1 = np.array([k1 + 1j * w * c1, -a * (k1 + 1j * w * c1)])   # P1 = z1s (s1 - r1)
        p2 = np.array([k2 + 1j * w * c2, b * (k2 + 1j * w * c2)])
        dyn = np.array([p1 + p2, -a * p1 + b * p2]) - w * w * np.diag(
            [p["mass"], p["pitch_inertia"]])
        rhs = np.array([p1[0] * r[0] + p2[0] * r[1],
                        -a * p1[0] * r[0] + b * p2[0] * r[1]])
        q = np.linalg.solve(dyn, rhs)
        travel = [q[0] - a * q[1] - r[0], q[0] + b * q[1] - r[1]]
        tyre = [None, None]
    else:
        m, c, k = by_hand(p)
        dyn = k - w * w * m + 1j * w * c
        rhs = np.array([0, 0, (p["front_tyre_stiffness"] + 1j * w * p["front_tyre_damping"])
                        * r[0], (p["rear_tyre_stiffness"] + 1j * w * p["rear_tyre_damping"])
                        * r[1]])
        q = np.linalg.solve(dyn, rhs)
        travel = [q[0] - p["a"] * q[1] - q[2], q[0] + p["b"] * q[1] - q[3]]
        tyre = [(p["front_tyre_stiffness"] + 1j * w * p["front_tyre_damping"]) * (q[2] - r[0]),
                (p["rear_tyre_stiffness"] + 1j * w * p["rear_tyre_damping"]) * (q[3] - r[1])]
    return {"bounce_acceleration": -w * w * q[0], "pitch_acceleration": -w * w * q[1],
            "front_suspension_travel": travel[0], "rear_suspension_travel": travel[1],
            "front_tyre_load": tyre[0], "rear_tyre_load": tyre[1],
            "seat": -w * w * (q[0] - x_seat * q[1])}


@pytest.mark.parametrize("two_dof", [False, True])
def test_transmissibilities_against_a_direct_complex_solve(two_dof):
    p = dict(CAR)
    if two_dof:
        for key in ("front_tyre_stiffness", "rear_tyre_stiffness", "front_unsprung_mass",
                    "rear_unsprung_mass"):
            p.pop(key)
    frequency = np.array([0.7, 1.1, 3.0, 8.6, 12.0, 40.0])
    got = frequency_response(ride_system(**p), frequency=frequency, speed=17.0,
                             seats={"driver": 0.35})
    for i, f in enumerate(frequency):
        want = direct(CAR, f, 17.0, 0.35, two_dof)
        for name, value in want.items():
            series = got["seats"]["driver"] if name == "seat" else got[name]
            if value is None:
                assert series is None
            else:
                assert series[i] == pytest.approx(value, rel=1e-9, abs=1e-12)


def test_the_body_follows_a_slow_road():
    """Far below the modes the car rides the road: Z -> -height, no travel."""
    got = frequency_response(ride_system(**CAR), frequency=np.array([1e-4]), speed=20.0)
    w = TWO_PI * 1e-4
    assert got["bounce_acceleration"][0] / (-w * w) == pytest.approx(-1.0, abs=1e-4)
    assert abs(got["front_suspension_travel"][0]) < 1e-4


def test_wheelbase_filter_cancels_bounce_in_antiphase():
    """A symmetric car: bounce and pitch uncoupled. At V = 2 L f_b the rear wheel meets
    the road half a bounce period late: the two inputs cancel in bounce (and add in
    pitch); at V = L f_b they are in phase."""
    p = dict(CAR, a=1.35, b=1.35, rear_stiffness=30000.0, rear_damping=2500.0,
             rear_tyre_stiffness=200000.0, rear_tyre_damping=100.0, rear_unsprung_mass=80.0)
    bounce = modes(ride_system(**p))[0]
    assert bounce.name == "bounce" and bounce.node is None
    fb, L = bounce.natural_frequency, 2.7
    antiphase = frequency_response(ride_system(**p), frequency=np.array([fb]), speed=2 * L * fb)
    in_phase = frequency_response(ride_system(**p), frequency=np.array([fb]), speed=L * fb)
    assert abs(antiphase["bounce_acceleration"][0]) < 1e-9 * abs(in_phase["bounce_acceleration"][0])
    assert abs(in_phase["pitch_acceleration"][0]) < 1e-9 * abs(antiphase["pitch_acceleration"][0])
    # the unsymmetric car at the same kind of speed: against the car without delay (V
    # huge), the bounce at the c.g. dips deeply near its bounce frequency (where exactly
    # depends on the coupling with pitch)
    fb = modes(ride_system(**CAR))[0].natural_frequency
    f = np.geomspace(0.5 * fb, 2 * fb, 201)
    dip = frequency_response(ride_system(**CAR), frequency=f,
                             speed=2 * 2.7 * fb)["bounce_acceleration"]
    flat = frequency_response(ride_system(**CAR), frequency=f, speed=1e9)["bounce_acceleration"]
    ratio = np.abs(dip / flat)
    assert ratio[100] < 0.35 and ratio.min() < 0.05
    assert 0.8 * fb < f[np.argmin(ratio)] < 1.25 * fb


def quadrature_rms(p, speed, gd0, band, seat):
    """rms by scipy's adaptive quadrature of the direct solve above, piecewise between
    half periods of the wheelbase filter, with the damped peaks as break points.

    Returns the rms of bounce and pitch acceleration, front travel, rear tyre load, the
    Wk-weighted bounce acceleration, the We-weighted pitch acceleration and the
    Wk-weighted seat acceleration.
    """
    m, c, k = by_hand(p)
    state = np.block([[np.zeros((4, 4)), np.eye(4)],
                      [-np.linalg.solve(m, k), -np.linalg.solve(m, c)]])
    peaks = [s.imag / TWO_PI for s in eig(state, right=False) if s.imag > 0]
    half_period = 0.5 * speed / (p["a"] + p["b"])
    edges = np.unique(np.clip(np.concatenate([np.arange(band[0], band[1], half_period),
                                              [band[1]], peaks]), *band))

    kt1, kt2 = p["front_tyre_stiffness"], p["rear_tyre_stiffness"]
    ct1, ct2 = p["front_tyre_damping"], p["rear_tyre_damping"]
    delay = (p["a"] + p["b"]) / speed

    def power(f):
        w = TWO_PI * f
        r = -np.array([1.0, np.exp(-1j * w * delay)])
        q = np.linalg.solve(k - w * w * m + 1j * w * c,
                            [0, 0, (kt1 + 1j * w * ct1) * r[0], (kt2 + 1j * w * ct2) * r[1]])
        bounce, pitch = -w * w * q[0], -w * w * q[1]
        travel = q[0] - p["a"] * q[1] - q[2]
        tyre = (kt2 + 1j * w * ct2) * (q[3] - r[1])
        wk, we = abs(annex_a(f, *WK)) ** 2, abs(annex_a(f, *WE)) ** 2
        values = np.array([abs(bounce) ** 2, abs(pitch) ** 2, abs(travel) ** 2, abs(tyre) ** 2,
                           wk * abs(bounce) ** 2, we * abs(pitch) ** 2,
                           wk * abs(bounce - seat * pitch) ** 2])
        return values * gd0 * (f / speed / 0.1) ** -2 / speed     # ISO 8608, w = 2

    total, _ = quad_vec(power, band[0], band[1], points=edges[1:-1], epsrel=1e-9,
                        norm="max", limit=20000)
    return np.sqrt(total)


#: ISO 2631-1 Annex A parameters (f1, f2, f3, f4, Q4[, f5, Q5, f6, Q6]) of Wk and We.
WK = (0.4, 100.0, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91)
WE = (0.4, 100.0, 1.0, 1.0, 0.63)


def annex_a(f, f1, f2, f3, f4, q4, f5=None, q5=None, f6=None, q6=None):
    """Hh Hl Ht Hs of ISO 2631-1 Annex A, written out."""
    s = 2j * math.pi * f
    w1, w2, w3, w4 = (TWO_PI * x for x in (f1, f2, f3, f4))
    h = (1 / (1 + math.sqrt(2) * w1 / s + (w1 / s) ** 2)
         / (1 + math.sqrt(2) * s / w2 + (s / w2) ** 2)
         * (1 + s / w3) / (1 + s / (q4 * w4) + (s / w4) ** 2))
    if f5 is not None:
        w5, w6 = TWO_PI * f5, TWO_PI * f6
        h *= (w5 / w6) ** 2 * (1 + s / (q5 * w5) + (s / w5) ** 2) / (1 + s / (q6 * w6)
                                                                    + (s / w6) ** 2)
    return h


LIGHT = dict(CAR, front_damping=600.0, rear_damping=700.0, front_tyre_damping=0.0,
             rear_tyre_damping=0.0)


@pytest.mark.slow  # adaptive quadrature reference
@pytest.mark.parametrize("car,speed,band", [
    (CAR, 25.0, (0.5, 80.0)),
    (CAR, 4.0, (0.5, 80.0)),
    (LIGHT, 30.0, (0.5, 80.0)),
    (LIGHT, 12.0, (1.0, 200.0)),
])
def test_rms_against_adaptive_quadrature(car, speed, band):
    gd0 = 256e-6
    result = ride(ride_system(**car), speed=speed, roughness=gd0, band=band, seats={"s": -0.8})
    rms, comfort = result["rms"], result["comfort"]
    got = [rms["bounce_acceleration"], rms["pitch_acceleration"],
           rms["front_suspension_travel"], rms["rear_tyre_load"], comfort["vertical"],
           comfort["pitch"], comfort["seats"]["s"]["vertical"]]
    np.testing.assert_allclose(got, quadrature_rms(car, speed, gd0, band, -0.8), rtol=5e-3)
    # the load ratio divides by the static axle load M g a/L (rear)
    assert rms["rear_load_ratio"] == pytest.approx(
        rms["rear_tyre_load"] / (car["mass"] * 9.80665 * car["a"] / 2.7))


def test_rms_grid_resolves_the_peaks():
    system = ride_system(**LIGHT)
    grid = rms_grid(system, 30.0, (0.5, 80.0))
    assert np.all(np.diff(grid) > 0) and grid[0] == 0.5 and grid[-1] == 80.0
    for mode in modes(ride_system(**LIGHT)):
        width = mode.damping_ratio * mode.natural_frequency        # half-power half-width
        near = np.abs(grid - mode.damped_frequency) < width
        assert np.count_nonzero(near) >= 10


def test_two_dof_ride_has_no_tyre_outputs():
    p = {k: v for k, v in CAR.items() if "tyre" not in k and "unsprung" not in k}
    result = ride(ride_system(**p), speed=20.0, roughness=64e-6,
                  frequency=np.geomspace(0.5, 50, 20))
    assert result["model"] == "2-dof"
    assert result["rms"]["front_tyre_load"] is None and result["rms"]["rear_load_ratio"] is None
    assert result["transmissibility"]["front_tyre_load"] is None
    assert result["rms"]["bounce_acceleration"] > 0


@pytest.mark.parametrize("change,kwargs,loc", [
    ({}, {"speed": 0.0}, "road.speed"),
    ({}, {"speed": -3.0}, "road.speed"),
    ({}, {"speed": math.inf}, "road.speed"),
    ({}, {"band": (0.0, 80.0)}, "band.low"),
    ({}, {"band": (1.0, 250.0)}, "band.high"),
    ({}, {"band": (10.0, 5.0)}, "band.high"),
    ({}, {"roughness": -1e-6}, "road.roughness"),
    ({"front_damping": 0.0, "rear_damping": 0.0, "front_tyre_damping": 0.0,
      "rear_tyre_damping": 0.0}, {}, "front.damping"),
    ({"rear_damping": 0.0}, {}, "rear.damping"),
    ({"rear_tyre_damping": -5.0}, {}, "rear.tyre_damping"),
    ({"mass": 0.0}, {}, "vehicle.mass"),
    ({"pitch_inertia": math.nan}, {}, "vehicle.pitch_inertia"),
    ({"coupling_stiffness": 40000.0}, {}, "coupling_stiffness"),
    ({"rear_unsprung_mass": None}, {}, "rear.unsprung_mass"),
    ({"front_unsprung_mass": 1000.0, "rear_unsprung_mass": 600.0}, {},
     "front.unsprung_mass"),
    ({"front_tyre_stiffness": 0.0}, {}, "front.tyre_stiffness"),
])
def test_bad_input_names_the_field(change, kwargs, loc):
    p = {**CAR, **change}
    arguments = {"speed": 20.0, "roughness": 256e-6, **kwargs}
    with pytest.raises(ModelInputError) as error:
        ride(ride_system(**p), **arguments)
    assert error.value.parameter == loc


def test_tyre_stiffness_without_unsprung_masses_is_refused():
    p = {k: v for k, v in CAR.items() if "unsprung" not in k}
    with pytest.raises(ModelInputError) as error:
        ride_system(**p)
    assert error.value.parameter == "front.tyre_stiffness"


@pytest.mark.slow  # a fresh interpreter
def test_ride_physics_imports_no_web_layer():
    code = ("import sys, service.model.road, service.model.comfort, service.model.ride, "
            "service.model.response, service.model.nonlinear; "
            "bad = sorted(m for m in ('fastapi', 'pydantic', 'starlette') if m in sys.modules); "
            "print(bad); raise SystemExit(1 if bad else 0)")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr




def reference(p, t_end, knots, road, road_rate, force=None, rtol=1e-11):
    """solve_ivp (DOP853) of M q'' + C q' + K q = (0, 0, Kt1 r1 + Ct1 r1', Kt2 r2 + Ct2 r2')
    + Q, piecewise between ``knots`` where the road's slope changes."""
    m, c, k = by_hand(p)
    kt = np.array([p["front_tyre_stiffness"], p["rear_tyre_stiffness"]])
    ct = np.array([p["front_tyre_damping"], p["rear_tyre_damping"]])
    q_force = np.zeros(4) if force is None else force
    m_inv = np.linalg.inv(m)

    def rhs(t, y):
        q, dq = y[:4], y[4:]
        load = np.zeros(4)
        load[2:] = kt * road(t) + ct * road_rate(t)
        return np.concatenate([dq, m_inv @ (load + q_force - c @ dq - k @ q)])

    edges = np.unique(np.concatenate([[0.0], np.clip(knots, 0, t_end), [t_end]]))
    pieces = []
    y = np.zeros(8)
    for lo, hi in zip(edges[:-1], edges[1:]):
        piece = solve_ivp(rhs, (lo, hi), y, method="DOP853", rtol=rtol, atol=1e-14,
                          dense_output=True)
        y = piece.y[:, -1]
        pieces.append(piece)

    def state(t):
        """(q, q') at t from the piece that holds it."""
        i = min(max(np.searchsorted(edges, t, side="right") - 1, 0), len(pieces) - 1)
        return pieces[i].sol(t)

    return state


@pytest.mark.slow  # solve_ivp reference
def test_table_road_is_integrated_exactly():
    """A trapezoid ramp whose knots fall on samples: the first-order hold is the road
    itself, so the matrix exponential has no error left to make."""
    speed, h, duration = 20.0, 1e-3, 1.0
    distance, height = [5.0, 5.2, 5.6, 5.8], [0.0, 0.03, 0.03, 0.0]
    shape = functools.partial(tabulated_profile, table_distance=distance, table_height=height)
    count = int(round(duration / h)) + 1
    time = np.arange(count) * h
    got = time_response(duration=duration, time_step=h,
                        road=road_displacements(time, speed, L, shape), **CAR)
    slopes = np.diff(height) / np.diff(distance)

    def road(t):
        return -np.array([shape(speed * t), shape(speed * t - L)])

    def road_rate(t):
        out = []
        for x in (speed * t, speed * t - L):
            i = np.searchsorted(distance, x, side="right") - 1
            out.append(-speed * slopes[i] if 0 <= i < len(slopes) else 0.0)
        return np.array(out)

    knots = np.concatenate([np.array(distance) / speed, (np.array(distance) + L) / speed])
    solution = reference(CAR, duration, knots, road, road_rate)
    want = np.array([solution(t) for t in time])
    peak = np.abs(want[:, :4]).max(axis=0)
    for i, name in enumerate(("bounce", "pitch")):
        np.testing.assert_allclose(got[name], want[:, i], atol=1e-8 * peak[i])
    np.testing.assert_allclose(got["front"]["wheel"], want[:, 2], atol=1e-8 * peak[2])
    np.testing.assert_allclose(got["rear"]["wheel"], want[:, 3], atol=1e-8 * peak[3])
    # accelerations from the equations of motion at the samples (right-hand slopes)
    m, c, k = by_hand(CAR)
    kt = np.array([CAR["front_tyre_stiffness"], CAR["rear_tyre_stiffness"]])
    ct = np.array([CAR["front_tyre_damping"], CAR["rear_tyre_damping"]])
    for j in (260, 300, 400, 420):
        t = time[j]
        load = np.zeros(4)
        load[2:] = kt * road(t) + ct * road_rate(t + 1e-9)
        ddq = np.linalg.solve(m, load - c @ want[j, 4:] - k @ want[j, :4])
        assert got["bounce_acceleration"][j] == pytest.approx(ddq[0], rel=1e-6, abs=1e-9)
        assert got["pitch_acceleration"][j] == pytest.approx(ddq[1], rel=1e-6, abs=1e-9)
    # travel and tyre load from the states
    s1 = want[:, 0] - CAR["a"] * want[:, 1] - want[:, 2]
    np.testing.assert_allclose(got["front"]["suspension_deflection"], s1,
                               atol=1e-8 * np.abs(s1).max())
    assert np.abs(got["rear"]["tyre_load_change"]).max() > 1000       # the ramp is felt


@pytest.mark.slow  # solve_ivp reference
def test_cosine_bump_against_solve_ivp():
    """A 5 cm bump, 0.6 m long, at 20 m/s (30 ms): the road sampled at h and held
    linearly between samples, against solve_ivp on the exact cosine. The hold's error is
    of order h^2: at 1 ms the body is within 5e-4 of its peak, the wheel within 2e-3,
    and halving h divides the wheel's error by about 4."""
    speed, duration = 20.0, 1.0
    start, length, lift = 5.0, 0.6, 0.05
    shape = functools.partial(cosine_bump, start=start, length=length, height=lift)

    def road(t):
        return -np.array([shape(speed * t), shape(speed * t - L)], dtype=float)

    def road_rate(t):
        out = []
        for x in (speed * t, speed * t - L):
            u = x - start
            inside = 0 <= u <= length
            out.append(-0.5 * lift * 2 * math.pi / length * math.sin(2 * math.pi * u / length)
                       * speed if inside else 0.0)
        return np.array(out)

    knots = np.array([start, start + length, start + L, start + length + L]) / speed
    solution = reference(CAR, duration, knots, road, road_rate, rtol=1e-10)
    errors = []
    for h in (1e-3, 5e-4):
        time = np.arange(int(round(duration / h)) + 1) * h
        got = time_response(duration=duration, time_step=h,
                            road=road_displacements(time, speed, L, shape), **CAR)
        want = np.array([solution(t) for t in time])
        error = [np.abs(got[name] - want[:, i]).max() / np.abs(want[:, i]).max()
                 for i, name in enumerate(("bounce", "pitch"))]
        error.append(np.abs(got["front"]["wheel"] - want[:, 2]).max() / np.abs(want[:, 2]).max())
        errors.append(error)
        assert np.abs(want[:, 2]).max() > 0.01        # the wheel rides over most of the bump
    assert errors[0][0] < 5e-4 and errors[0][1] < 5e-4 and errors[0][2] < 2e-3
    assert 0.2 < errors[1][2] / errors[0][2] < 0.3


def test_long_braking_run_settles_on_the_steady_state_with_tyres():
    """docs/NONLINEAR.md: suspension deflections d = Ks^-1 f as for rigid tyres
    (the paper's closed form), tyre deflections t_i = dW_i/Kt_i with dW1 = -Fx h/L,
    dW2 = +Fx h/L, the body at the wheel z_i = d_i + t_i."""
    h, fx1, fx2, d1, d2 = 0.55, -6000.0, -2500.0, 0.2, -0.3
    got = time_response(duration=20.0, time_step=2e-3, cg_height=h, front_force=fx1,
                        rear_force=fx2, front_derivative=d1, rear_derivative=d2, **CAR)
    steady = closed_form(a=CAR["a"], b=CAR["b"], cg_height=h,
                         front_stiffness=CAR["front_stiffness"],
                         rear_stiffness=CAR["rear_stiffness"], front_force=fx1,
                         rear_force=fx2, front_derivative=d1, rear_derivative=d2)
    transfer = (fx1 + fx2) * h / L
    t1 = -transfer / CAR["front_tyre_stiffness"]
    t2 = transfer / CAR["rear_tyre_stiffness"]
    z1, z2 = steady["front_deflection"] + t1, steady["rear_deflection"] + t2
    assert got["pitch"][-1] == pytest.approx((z2 - z1) / L, rel=1e-6)
    assert got["bounce"][-1] == pytest.approx((CAR["b"] * z1 + CAR["a"] * z2) / L, rel=1e-6)
    assert got["front"]["suspension_deflection"][-1] == pytest.approx(
        steady["front_deflection"], rel=1e-6)
    assert got["front"]["wheel"][-1] == pytest.approx(t1, rel=1e-6)
    assert got["front"]["tyre_load_change"][-1] == pytest.approx(-transfer, rel=1e-6)
    assert got["rear"]["tyre_load_change"][-1] == pytest.approx(transfer, rel=1e-6)


def test_two_dof_force_ramp_equals_the_body_response():
    """Without unsprung masses the half car is the 2-DOF body of the vehicle's
    body_system, its ramp given as a profile instead of as samples."""
    p = {k: v for k, v in CAR.items() if "tyre" not in k and "unsprung" not in k}
    forces = dict(cg_height=0.5, front_force=-5000.0, rear_force=-2000.0,
                  front_derivative=0.15, rear_derivative=-0.1)
    h, rise = 2e-3, 0.1
    time = np.arange(1501) * h
    got = time_response(duration=3.0, time_step=h, force_scale=np.minimum(time / rise, 1.0),
                        **forces, **p)
    vehicle = Vehicle(
        Body(p["a"], p["b"], forces["cg_height"], p["mass"], p["pitch_inertia"]),
        Axle(Linear(p["front_stiffness"]), Constant(forces["front_derivative"]),
             p["front_damping"]),
        Axle(Linear(p["rear_stiffness"]), Constant(forces["rear_derivative"]), p["rear_damping"]),
        p.get("coupling_stiffness", 0.0))
    want = ramp_response(body_system(vehicle, Load(forces["front_force"], forces["rear_force"])),
                         duration=3.0, time_step=h, rise_time=rise)
    assert got["model"] == "2-dof" and got["front"]["wheel"] is None
    np.testing.assert_allclose(got["bounce"], want["bounce"], rtol=0,
                               atol=1e-10 * np.abs(want["bounce"]).max())
    np.testing.assert_allclose(got["pitch"], want["pitch"], rtol=0,
                               atol=1e-10 * np.abs(want["pitch"]).max())


@pytest.mark.parametrize("kwargs,loc", [
    ({"time_step": 0.0}, "simulation.time_step"),
    ({"time_step": -1e-3}, "simulation.time_step"),
    ({"duration": math.nan}, "simulation.duration"),
    ({"road": np.zeros((5, 2))}, "road"),
    ({"force_scale": np.ones(3)}, "simulation.force_profile"),
])
def test_bad_time_response_input(kwargs, loc):
    arguments = {"duration": 1.0, "time_step": 0.01, **kwargs}
    with pytest.raises(ModelInputError) as error:
        time_response(**arguments, **CAR)
    assert error.value.parameter == loc
