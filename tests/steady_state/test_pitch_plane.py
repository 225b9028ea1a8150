"""Grade, aerodynamics and traction (MODEL_NOTES.md section 6), checked independently.

The load changes against the car's force and moment balance solved here as a linear
system, and (slow) against a sympy derivation; the steady state against the axle
equilibria written again; the traction limits against the textbook results; the
graded brake balance against the z* of the contract and its defining invariant.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from numpy.testing import assert_allclose

from service.model.attitude import closed_form, steady_state
from service.model.braking import brake_balance
from service.model.geometry import Constant
from service.model.params import STANDARD_GRAVITY, Axle, Body, Load, Vehicle
from service.model.pitchplane import (
    RoadLoad,
    aero_forces,
    grade_angle,
    graded_braking,
    load_changes,
    traction_limit,
)
from service.model.springs import Curve, Linear, Stop, WithStops

W, A, B, H = 15000.0, 1.2, 1.4, 0.6          # the paper's Table 1 car
L = A + B


def balance_loads(*, weight, a, b, h, grade, along, drag, drag_height, lift1, lift2):
    """Axle normal loads (N1, N2) from the force and moment balance of the whole car,
    solved as a 2 x 2 linear system (x forward along the road, y normal to it, moments
    about the c.g.; no pitch acceleration in a steady state):

    - normal: ``N1 + N2 + L_1 + L_2 = W cos(alpha)``;
    - moment: ``a N1 - b N2 + h Fx + D (hd - h) + a L_1 - b L_2 = 0`` with the tyre
      force ``Fx = X + D`` acting at the ground, h below the c.g., and the drag at hd
      above the ground.
    """
    fx = along + drag
    matrix = np.array([[1.0, 1.0], [a, -b]])
    rhs = np.array([weight * math.cos(grade) - lift1 - lift2,
                    -(h * fx + drag * (drag_height - h) + a * lift1 - b * lift2)])
    return np.linalg.solve(matrix, rhs)


CASES = [
    # grade [%], X [N], D [N], hd [m], L1 [N], L2 [N]
    (0.0, -9000.0, 0.0, 0.0, 0.0, 0.0),
    (-8.0, -9000.0 - W * math.sin(math.atan(0.08)), 0.0, 0.0, 0.0, 0.0),
    (12.0, 3000.0, 800.0, 0.45, 150.0, -300.0),
    (0.0, 0.0, 1800.0, 0.55, 400.0, 650.0),
    (-100.0, 2000.0, 50.0, 1.2, -80.0, 90.0),
]


@pytest.mark.parametrize("grade_percent,along,drag,hd,lift1,lift2", CASES)
def test_load_changes_are_the_whole_car_balance(grade_percent, along, drag, hd, lift1, lift2):
    alpha = math.atan(grade_percent / 100.0)
    n1, n2 = balance_loads(weight=W, a=A, b=B, h=H, grade=alpha, along=along, drag=drag,
                           drag_height=hd, lift1=lift1, lift2=lift2)
    dw1, dw2 = load_changes(a=A, b=B, cg_height=H, along_force=along, weight=W, grade=alpha,
                            drag_force=drag, drag_height=hd, front_lift=lift1,
                            rear_lift=lift2)
    assert_allclose([dw1, dw2], [n1 - W * B / L, n2 - W * A / L], rtol=1e-12, atol=1e-9)


def test_load_changes_reduce_to_the_load_transfer():
    fx = -9000.0
    dw1, dw2 = load_changes(a=A, b=B, cg_height=H, along_force=fx, weight=W)
    assert dw1 == -fx * H / L and dw2 == fx * H / L


def test_aero_forces_are_the_dynamic_pressure_times_the_areas():
    v, rho = 200 / 3.6, 1.2
    q = rho * v ** 2 / 2
    assert_allclose(aero_forces(v, rho, 0.7, 0.1, -0.2), (0.7 * q, 0.1 * q, -0.2 * q),
                    rtol=1e-15)
    assert grade_angle(100.0) == pytest.approx(math.pi / 4, rel=1e-15)


def _car(coupling=0.0, tyres=None, front_spring=None):
    return Vehicle(Body(A, B, H, W / STANDARD_GRAVITY),
                   Axle(front_spring or Linear(42000.0), Constant(-0.5),
                        tyre_stiffness=tyres),
                   Axle(Linear(60000.0), Constant(0.5), tyre_stiffness=tyres),
                   coupling_stiffness=coupling)


def _road_load(fx1, fx2, *, grade_percent, drag, hd, lift1, lift2):
    alpha = math.atan(grade_percent / 100.0)
    along = fx1 + fx2 - drag
    dw1, dw2 = load_changes(a=A, b=B, cg_height=H, along_force=along, weight=W, grade=alpha,
                            drag_force=drag, drag_height=hd, front_lift=lift1,
                            rear_lift=lift2)
    return RoadLoad(fx1, fx2, front_load_change=dw1, rear_load_change=dw2, grade=alpha,
                    along_force=along, drag_force=drag, drag_height=hd,
                    front_aero_load=lift1, rear_aero_load=lift2)


@pytest.mark.parametrize("coupling", [0.0, 16000.0, -12000.0])
def test_linear_steady_state_solves_the_axle_equilibria(coupling):
    load = _road_load(-4600.0, -3100.0, grade_percent=-8.0, drag=1300.0, hd=0.5,
                      lift1=190.0, lift2=280.0)
    result = steady_state(_car(coupling), load)
    # MODEL_NOTES section 1 with section 6's dW: Ks d = (Fx1 D1 + dW1, Fx2 D2 + dW2)
    ks = np.array([[42000.0, coupling], [coupling, 60000.0]])
    d1, d2 = np.linalg.solve(ks, [-4600.0 * -0.5 + load.front_load_change,
                                  -3100.0 * 0.5 + load.rear_load_change])
    assert_allclose([result["front_deflection"], result["rear_deflection"]], [d1, d2],
                    rtol=1e-12)
    assert_allclose(result["pitch"], (d2 - d1) / L, rtol=1e-12)
    assert_allclose(result["bounce"], (B * d1 + A * d2) / L, rtol=1e-12)
    # theta0 is the pitch with no geometry: solve again with both derivatives 0
    e1, e2 = np.linalg.solve(ks, [load.front_load_change, load.rear_load_change])
    assert_allclose(result["theta0"], (e2 - e1) / L, rtol=1e-12)
    assert_allclose(result["theta0"] + result["theta1"] + result["theta2"], result["pitch"],
                    rtol=1e-12)
    assert_allclose(result["front_wheel_load"], W * B / L + load.front_load_change, rtol=1e-12)
    assert_allclose(result["rear_wheel_load"], W * A / L + load.rear_load_change, rtol=1e-12)


def test_lift_alone_raises_the_axle_by_lift_over_rate():
    """MODEL_NOTES section 6: a lift L_1 alone raises the front by L_1/K1 (rigid tyres)."""
    load = _road_load(0.0, 0.0, grade_percent=0.0, drag=0.0, hd=0.0, lift1=420.0, lift2=0.0)
    result = steady_state(_car(), load)
    assert_allclose(result["front_deflection"], -420.0 / 42000.0, rtol=1e-12)
    assert result["rear_deflection"] == 0.0


def test_nonlinear_steady_state_takes_the_load_changes_unchanged():
    """A spring curve with a bump stop and tyres: each axle's S_i(d) = Fx_i D_i + dW_i
    at the answer, and the tyre deflects by dW_i/Kt."""
    spring = WithStops(Curve([-0.1, 0.0, 0.05, 0.2], [-3000.0, 0.0, 2500.0, 12000.0]),
                       Stop(0.06, 250000.0), None)
    car = _car(tyres=220000.0, front_spring=spring)
    load = _road_load(-5300.0, -3500.0, grade_percent=-8.0, drag=900.0, hd=0.5,
                      lift1=-150.0, lift2=200.0)
    result = steady_state(car, load)
    d1 = result["front_deflection"]
    spring_force = float(np.interp(d1, [-0.1, 0.0, 0.05, 0.2], [-3000.0, 0.0, 2500.0, 12000.0]))
    stop = 250000.0 * max(d1 - 0.06, 0.0)
    assert_allclose(spring_force + stop, -5300.0 * -0.5 + load.front_load_change, rtol=1e-9)
    assert_allclose(60000.0 * result["rear_deflection"],
                    -3500.0 * 0.5 + load.rear_load_change, rtol=1e-9)
    assert_allclose(result["front_tyre_deflection"], load.front_load_change / 220000.0,
                    rtol=1e-12)
    z1 = d1 + load.front_load_change / 220000.0
    z2 = result["rear_deflection"] + load.rear_load_change / 220000.0
    assert_allclose(result["pitch"], (z2 - z1) / L, rtol=1e-12)


def test_level_still_air_road_load_is_todays_steady_state():
    plain = Load(-5400.0, -3600.0)
    road = _road_load(-5400.0, -3600.0, grade_percent=0.0, drag=0.0, hd=0.0, lift1=0.0,
                      lift2=0.0)
    for car in (_car(), _car(16000.0), _car(tyres=200000.0)):
        today, level = steady_state(car, plain), steady_state(car, road)
        for key, value in today.items():
            assert_allclose(level[key], value, rtol=1e-13, atol=1e-15, err_msg=key)


def test_closed_form_without_load_changes_is_unchanged():
    kwargs = dict(a=A, b=B, cg_height=H, front_stiffness=42000.0, rear_stiffness=60000.0,
                  front_force=-5400.0, rear_force=-3600.0, front_derivative=-0.5,
                  rear_derivative=0.5)
    t = -9000.0 * H / L
    assert closed_form(**kwargs) == closed_form(**kwargs)
    with_changes = closed_form(**kwargs, front_load_change=-t, rear_load_change=t)
    for key, value in closed_form(**kwargs).items():
        assert_allclose(with_changes[key], value, rtol=1e-13, err_msg=key)


# --- traction -------------------------------------------------------------------------

@pytest.mark.parametrize("mu", [0.3, 0.8, 1.1])
def test_level_traction_limits_are_the_textbook_ones(mu):
    """Rear drive: the rear static load is W a/L, so mu a/(L - mu h); front drive
    mu b/(L + mu h) (e.g. Gillespie, Fundamentals of Vehicle Dynamics, ch. 2)."""
    rear, rear_code = traction_limit(a=A, b=B, cg_height=H, weight=W, adhesion=mu,
                                     front_share=0.0)
    front, front_code = traction_limit(a=A, b=B, cg_height=H, weight=W, adhesion=mu,
                                       front_share=1.0)
    assert_allclose(rear, mu * A / (L - mu * H), rtol=1e-13)
    assert_allclose(front, mu * B / (L + mu * H), rtol=1e-13)
    assert rear_code == 1.0 and front_code == 0.0


def test_all_wheel_drive_at_the_ideal_share_reaches_mu():
    mu = 0.9
    phi = (B - mu * H) / L       # the front share of the normal load at ax = mu g
    limit, code = traction_limit(a=A, b=B, cg_height=H, weight=W, adhesion=mu,
                                 front_share=phi)
    assert_allclose(limit, mu, rtol=1e-12)
    assert code == 2.0


def test_rear_drive_limit_with_grade_and_aero_makes_the_rear_use_mu():
    """At X_max the rear tyre force equals mu N2, N2 from the balance solved here."""
    mu, alpha = 0.7, math.atan(0.06)
    drag, lift1, lift2, hd = 1500.0, 300.0, 450.0, 0.5
    limit, _ = traction_limit(a=A, b=B, cg_height=H, weight=W, adhesion=mu, front_share=0.0,
                              grade=alpha, drag_force=drag, drag_height=hd, front_lift=lift1,
                              rear_lift=lift2)
    along = W * (limit + math.sin(alpha))
    _, n2 = balance_loads(weight=W, a=A, b=B, h=H, grade=alpha, along=along, drag=drag,
                          drag_height=hd, lift1=lift1, lift2=lift2)
    assert_allclose(along + drag, mu * n2, rtol=1e-12)


def test_rear_drive_that_cannot_spin_is_limited_by_the_front_lifting():
    """mu h > L: the rear load grows faster than the force; the front lifts first."""
    mu, h = 1.9, 1.5
    limit, code = traction_limit(a=A, b=B, cg_height=h, weight=W, adhesion=mu,
                                 front_share=0.0)
    n1, _ = balance_loads(weight=W, a=A, b=B, h=h, grade=0.0, along=W * limit, drag=0.0,
                          drag_height=0.0, lift1=0.0, lift2=0.0)
    assert code == 0.0 and abs(n1) < 1e-9 * W


# --- braking on a grade ------------------------------------------------------------------

@pytest.mark.parametrize("grade_percent", [-8.0, -20.0, 5.0])
def test_graded_critical_deceleration_and_its_invariant(grade_percent):
    alpha, phi = math.atan(grade_percent / 100.0), 0.72
    z = np.linspace(0.1, 1.0, 10)
    result = graded_braking(a=A, b=B, cg_height=H, front_fraction=phi, decelerations=z,
                            adhesion=[0.8], grade=alpha, weight=W)
    critical = math.cos(alpha) * (phi * L - B) / H + math.sin(alpha)
    assert_allclose(result["critical_deceleration"], critical, rtol=1e-13)
    at = graded_braking(a=A, b=B, cg_height=H, front_fraction=phi, decelerations=[critical],
                        adhesion=[0.8], grade=alpha)["adhesion_utilisation"]
    assert_allclose(at["front"], at["rear"], rtol=1e-12)
    # the loads of the whole car's balance, the brake force B = W (z - sin(alpha))
    along = -W * (z - math.sin(alpha))
    n = np.array([balance_loads(weight=W, a=A, b=B, h=H, grade=alpha, along=x, drag=0.0,
                                drag_height=0.0, lift1=0.0, lift2=0.0) for x in along])
    assert_allclose(result["axle_load"]["front"], n[:, 0], rtol=1e-12)
    assert_allclose(result["adhesion_utilisation"]["rear"], (1 - phi) * -along / n[:, 1],
                    rtol=1e-12)


def test_graded_limit_locks_an_axle_at_mu():
    alpha, phi, mu = math.atan(-0.08), 0.7, 0.8
    limit, rear, front = graded_braking(a=A, b=B, cg_height=H, front_fraction=phi,
                                        decelerations=[0.5], adhesion=[mu],
                                        grade=alpha)["max_deceleration"]
    f = graded_braking(a=A, b=B, cg_height=H, front_fraction=phi, decelerations=limit,
                       adhesion=[mu], grade=alpha)["adhesion_utilisation"]
    assert_allclose(max(f["front"][0], f["rear"][0]), mu, rtol=1e-12)


def test_brake_balance_without_grade_is_the_level_one():
    kwargs = dict(a=A, b=B, cg_height=H, front_fraction=0.7,
                  decelerations=np.linspace(0.05, 1.0, 20), adhesion=[0.3, 0.8], weight=W)
    level = brake_balance(**kwargs)
    tiny = brake_balance(**kwargs, grade=1e-300)      # the graded formulas at alpha -> 0
    assert tiny["regulation"] == level["regulation"]
    assert tiny["locks_first"] == level["locks_first"]
    assert_allclose(tiny["critical_deceleration"], level["critical_deceleration"], rtol=1e-13)
    for key in ("efficiency", "ideal_front_fraction"):
        assert_allclose(tiny[key], level[key], rtol=1e-13)
    for axle in ("front", "rear"):
        assert_allclose(tiny["adhesion_utilisation"][axle],
                        level["adhesion_utilisation"][axle], rtol=1e-13)
        assert_allclose(tiny["axle_load"][axle], level["axle_load"][axle], rtol=1e-13)
    assert_allclose([m["deceleration"] for m in tiny["max_deceleration"]],
                    [m["deceleration"] for m in level["max_deceleration"]], rtol=1e-13)


# --- symbolic ------------------------------------------------------------------------------

@pytest.mark.slow
def test_sympy_moment_balance_gives_the_notes_load_changes_and_limits():
    sp = pytest.importorskip("sympy")
    w, a, b, h, hd, alpha, x, d, l1, l2, mu, phi = sp.symbols(
        "W a b h h_d alpha X D L_1 L_2 mu phi", real=True)
    n1, n2 = sp.symbols("N_1 N_2")
    fx = x + d                                   # tyre force: X plus the drag
    normal = sp.Eq(n1 + n2 + l1 + l2, w * sp.cos(alpha))
    # moments about the c.g. (x forward, y up): tyres at y = -h, drag at y = hd - h
    moment = sp.Eq(a * n1 - b * n2 + h * fx + d * (hd - h) + a * l1 - b * l2, 0)
    loads = sp.solve([normal, moment], [n1, n2], dict=True)[0]
    wheelbase = a + b
    dw1 = w * b * (sp.cos(alpha) - 1) / wheelbase - (x * h + d * hd) / wheelbase - l1
    dw2 = w * a * (sp.cos(alpha) - 1) / wheelbase + (x * h + d * hd) / wheelbase - l2
    assert sp.simplify(loads[n1] - w * b / wheelbase - dw1) == 0
    assert sp.simplify(loads[n2] - w * a / wheelbase - dw2) == 0
    # the traction limits: phi Fx = mu N1 and (1 - phi) Fx = mu N2, solved for X
    x1 = sp.solve(sp.Eq(phi * fx, mu * loads[n1]), x)[0]
    x2 = sp.solve(sp.Eq((1 - phi) * fx, mu * loads[n2]), x)[0]
    rear_notes = ((mu * (w * a * sp.cos(alpha) + d * hd) / wheelbase - mu * l2 - d)
                  / (1 - mu * h / wheelbase))
    front_notes = ((mu * (w * b * sp.cos(alpha) - d * hd) / wheelbase - mu * l1 - d)
                   / (1 + mu * h / wheelbase))
    assert sp.simplify(x2.subs(phi, 0) - rear_notes) == 0
    assert sp.simplify(x1.subs(phi, 1) - front_notes) == 0
    values = {w: 15000.0, a: 1.2, b: 1.4, h: 0.6, hd: 0.5, alpha: math.atan(0.05), d: 900.0,
              l1: 120.0, l2: -200.0, mu: 0.85, phi: 0.4}
    limit, _ = traction_limit(a=1.2, b=1.4, cg_height=0.6, weight=15000.0, adhesion=0.85,
                              front_share=0.4, grade=math.atan(0.05), drag_force=900.0,
                              drag_height=0.5, front_lift=120.0, rear_lift=-200.0)
    expected = (min(float(x1.subs(values)), float(x2.subs(values)))
                - 15000.0 * math.sin(math.atan(0.05))) / 15000.0
    assert_allclose(limit, expected, rtol=1e-12)
    # braking on a grade: both axles at the same utilisation at z*
    z = sp.symbols("z", real=True)
    braking = {x: -w * (z - sp.sin(alpha)), d: 0, l1: 0, l2: 0}
    f1 = phi * w * (z - sp.sin(alpha)) / loads[n1].subs(braking)
    f2 = (1 - phi) * w * (z - sp.sin(alpha)) / loads[n2].subs(braking)
    critical = [s for s in sp.solve(sp.Eq(f1, f2), z) if sp.simplify(s - sp.sin(alpha)) != 0]
    assert len(critical) == 1
    assert sp.simplify(critical[0] - (sp.cos(alpha) * (phi * (a + b) - b) / h
                                      + sp.sin(alpha))) == 0


def test_road_load_is_a_load():
    load = _road_load(1.0, 2.0, grade_percent=0.0, drag=0.0, hd=0.0, lift1=0.0, lift2=0.0)
    assert isinstance(load, Load) and load.force == 3.0
    assert replace(load, front_force=2.0).force == 4.0
