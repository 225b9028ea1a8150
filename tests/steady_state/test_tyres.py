"""Tyres in series with the suspension (docs/NONLINEAR.md), against an independent
symbolic derivation and hand-worked numbers.

The derivation here takes the body bounce Z, pitch theta and the two tyre
deflections t1, t2 as unknowns: the suspension deflects by s_i = z_i - t_i (z1 =
Z - a theta, z2 = Z + b theta), the springs and tyres store energy, and the virtual
work of the longitudinal forces is that of the paper (eqs. (4)-(6)) with the geometry
acting on the suspension travel s_i. Stationarity of energy minus work gives the
equilibrium, which the code (closed form plus tyres) must equal identically.
"""

from __future__ import annotations

import math

import pytest
import sympy as sp

from service.model.attitude import add_tyres, closed_form, linear_parameters, steady_state
from service.model.errors import ModelInputError
from service.model.geometry import Constant
from service.model.params import STANDARD_GRAVITY, Axle, Body, Load, Vehicle
from service.model.springs import Linear

a, b, h, K1, K2, Kc, Kt1, Kt2 = sp.symbols("a b h K1 K2 Kc Kt1 Kt2", positive=True)
Fx1, Fx2, X1, X2 = sp.symbols("Fx1 Fx2 X1 X2", real=True)
Z, th, t1, t2 = sp.symbols("Z theta t1 t2", real=True)
dZ, dth, dt1, dt2 = sp.symbols("dZ dtheta dt1 dt2")


def derived(kc, x1=X1, x2=X2):
    """(Z, theta, t1, t2) from energy and virtual work, tyres as unknowns."""
    s1 = Z - a * th - t1
    s2 = Z + b * th - t2
    energy = (K1 * s1**2 + 2 * kc * s1 * s2 + K2 * s2**2 + Kt1 * t1**2 + Kt2 * t2**2) / 2
    ds1 = dZ - a * dth - dt1
    ds2 = dZ + b * dth - dt2
    work = Fx1 * x1 * ds1 + Fx2 * x2 * ds2 + (Fx1 + Fx2) * h * dth
    unknowns = [Z, th, t1, t2]
    virtual = [dZ, dth, dt1, dt2]
    equations = [sp.diff(energy, q) - sp.diff(work, dq) for q, dq in zip(unknowns, virtual)]
    solution = sp.solve(equations, unknowns, dict=True)[0]
    return [solution[q] for q in unknowns]


def code(kc, x1=X1, x2=X2):
    vehicle = Vehicle(Body(a, b, h), Axle(Linear(K1), Constant(x1), tyre_stiffness=Kt1),
                      Axle(Linear(K2), Constant(x2), tyre_stiffness=Kt2), kc)
    load = Load(Fx1, Fx2)
    result = closed_form(**linear_parameters(vehicle, load))
    add_tyres(result, vehicle, load)
    return result


def same(x, y):
    return sp.simplify(sp.together(x - y)) == 0


@pytest.mark.slow  # symbolic derivation
@pytest.mark.parametrize("kc", [sp.Integer(0), Kc], ids=["conventional", "coupled"])
def test_tyres_in_series_equal_the_derived_equilibrium(kc):
    z, theta, tyre1, tyre2 = derived(kc)
    result = code(kc)
    assert same(result["bounce"], z)
    assert same(result["pitch"], theta)
    assert same(result["front_tyre_deflection"], tyre1)
    assert same(result["rear_tyre_deflection"], tyre2)
    # the suspension deflections s_i = z_i - t_i are those of the rigid-tyre car
    assert same(result["front_deflection"], z - a * theta - tyre1)
    assert same(result["rear_deflection"], z + b * theta - tyre2)


@pytest.mark.slow  # symbolic derivation
@pytest.mark.parametrize("kc", [sp.Integer(0), Kc], ids=["conventional", "coupled"])
def test_components_are_the_symmetric_split_of_the_derived_pitch(kc):
    def pitch(front_on, rear_on):
        return derived(kc, X1 * front_on, X2 * rear_on)[1]

    theta0 = pitch(0, 0)
    theta1 = (pitch(1, 0) - pitch(0, 0) + pitch(1, 1) - pitch(0, 1)) / 2
    theta2 = (pitch(0, 1) - pitch(0, 0) + pitch(1, 1) - pitch(1, 0)) / 2
    result = code(kc)
    assert same(result["theta0"], theta0)
    assert same(result["theta1"], theta1)
    assert same(result["theta2"], theta2)
    assert same(result["theta0"] + result["theta1"] + result["theta2"], result["pitch"])


# Hand-worked example: W = 15000 N, a = 1.2 m, b = 1.4 m (L = 2.6 m), h = 0.6 m,
# K1 = K2 = 40000 N/m, Kt1 = Kt2 = 200000 N/m, no geometry, Fx = -7500 N (0.5 g), 70 %
# front. T = Fx h/L = -7500*0.6/2.6 = -1730.769 N. Suspensions: d1 = -T/K1 = 0.0432692 m,
# d2 = T/K2 = -0.0432692 m. Tyres: t1 = -T/Kt1 = 0.00865385 m, t2 = -0.00865385 m.
# z1 = 0.0519231 m, z2 = -0.0519231 m: theta = (z2 - z1)/L = -0.0399408 rad,
# Z = (b z1 + a z2)/L = (1.4 - 1.2)*0.0519231/2.6 = 0.00399408 m.
# Wheel loads: W b/L - T = 8076.923 + 1730.769 = 9807.692 N, W a/L + T = 6923.077 -
# 1730.769 = 5192.308 N. Gradients: pitch/(Fx/W) = -0.0399408/-0.5 = 0.0798817 rad/g.
def hand_vehicle(**rear):
    mass = 15000.0 / STANDARD_GRAVITY
    return Vehicle(Body(1.2, 1.4, 0.6, mass), Axle(Linear(40000.0), tyre_stiffness=200000.0),
                   Axle(Linear(40000.0), **({"tyre_stiffness": 200000.0} | rear)))


def test_hand_worked_example():
    result = steady_state(hand_vehicle(), Load(-5250.0, -2250.0))
    assert result["front_deflection"] == pytest.approx(0.0432692, abs=1e-7)
    assert result["rear_deflection"] == pytest.approx(-0.0432692, abs=1e-7)
    assert result["front_tyre_deflection"] == pytest.approx(0.00865385, abs=1e-8)
    assert result["rear_tyre_deflection"] == pytest.approx(-0.00865385, abs=1e-8)
    assert result["pitch"] == pytest.approx(-0.0399408, abs=1e-7)
    assert result["bounce"] == pytest.approx(0.00399408, abs=1e-8)
    assert result["front_load_change"] == pytest.approx(1730.769, abs=1e-3)
    assert result["rear_load_change"] == pytest.approx(-1730.769, abs=1e-3)
    assert result["front_wheel_load"] == pytest.approx(9807.692, abs=1e-3)
    assert result["rear_wheel_load"] == pytest.approx(5192.308, abs=1e-3)
    assert result["pitch_gradient"] == pytest.approx(0.0798817, abs=1e-7)
    assert result["bounce_gradient"] == pytest.approx(-0.00798817, abs=1e-8)


def test_full_anti_still_pitches_by_the_tyres():
    # docs/NONLINEAR.md: at 100 % anti on both axles the body pitches by (T/Kt2 + T/Kt1)/L.
    # 100 % anti: Fx1 X1 = T and Fx2 X2 = -T, with T = -1730.769 N from the example above.
    transfer = -7500.0 * 0.6 / 2.6
    vehicle = Vehicle(Body(1.2, 1.4, 0.6),
                      Axle(Linear(40000.0), Constant(transfer / -5250.0), tyre_stiffness=2e5),
                      Axle(Linear(30000.0), Constant(-transfer / -2250.0), tyre_stiffness=1.5e5))
    result = steady_state(vehicle, Load(-5250.0, -2250.0))
    assert result["front_deflection"] == pytest.approx(0.0, abs=1e-15)
    assert result["rear_deflection"] == pytest.approx(0.0, abs=1e-15)
    assert result["pitch"] == pytest.approx((transfer / 1.5e5 + transfer / 2e5) / 2.6,
                                            rel=1e-12)


def test_rigid_tyres_leave_the_closed_form_untouched():
    vehicle = Vehicle(Body(1.2, 1.4, 0.6), Axle(Linear(40000.0), Constant(0.2)),
                      Axle(Linear(30000.0), Constant(-0.1)), 5000.0)
    load = Load(-5250.0, -2250.0)
    expected = closed_form(**linear_parameters(vehicle, load))
    result = steady_state(vehicle, load)
    assert {k: result[k] for k in expected} == expected
    assert result["front_tyre_deflection"] == 0 and result["rear_tyre_deflection"] == 0
    assert math.isnan(result["front_wheel_load"]) and math.isnan(result["pitch_gradient"])


def test_a_lifting_wheel_names_its_axle():
    # Rear static load W a/L = 6923 N; braking at 1.2 g transfers 1.2*15000*0.6/2.6 =
    # 4154 N; at 3 g, 10385 N > 6923 N: the rear wheels lift off.
    with pytest.raises(ModelInputError) as error:
        steady_state(hand_vehicle(), Load(-45000.0 * 0.7, -45000.0 * 0.3))
    assert error.value.parameter == "rear"
    steady_state(hand_vehicle(), Load(-18000.0 * 0.7, -18000.0 * 0.3))   # 1.2 g holds
