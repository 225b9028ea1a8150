"""The closed forms in the code equal the solution of the equations of [1], symbolically.

The steady state is derived here from first principles, independently of the
code: the spring energy of eq. (1) and (16), the generalized forces of the virtual
work of eqs. (4)-(6), and the equilibrium dV/dq = Q. The code's closed form,
called with sympy symbols, must equal that solution identically.
"""

from __future__ import annotations

import pytest
import sympy as sp

from service.model.attitude import closed_form

pytestmark = pytest.mark.slow  # symbolic derivations

a, b, h, K1, K2, Kc = sp.symbols("a b h K1 K2 Kc", positive=True)
Fx1, Fx2, X1, X2, Z, th = sp.symbols("Fx1 Fx2 X1 X2 Z theta", real=True)
dZ, dth = sp.symbols("dZ dtheta")


def derived_steady_state(kc):
    """(Z, theta) from energy and virtual work; kc = 0 for the conventional system."""
    d1, d2 = Z - a * th, Z + b * th                              # eq. (1)
    # Eq. (16): F1 = 1K1 d1 + 1K2 d2, F2 = 2K2 d2 + 2K1 d1, 1K2 = 2K1 = Kc; energy:
    energy = (K1 * d1**2 + 2 * kc * d1 * d2 + K2 * d2**2) / 2
    # Eqs. (4)-(6): dW = Fx1 X1 dZ1 + Fx2 X2 dZ2 + (Fx1 + Fx2) h dtheta
    work = Fx1 * X1 * (dZ - a * dth) + Fx2 * X2 * (dZ + b * dth) + (Fx1 + Fx2) * h * dth
    q_z, q_theta = sp.diff(work, dZ), sp.diff(work, dth)         # eqs. (7), (8)
    solution = sp.solve([sp.diff(energy, Z) - q_z, sp.diff(energy, th) - q_theta], [Z, th],
                        dict=True)[0]
    return solution[Z], solution[th]


def code(kc, x1=X1, x2=X2):
    return closed_form(a=a, b=b, cg_height=h, front_stiffness=K1, rear_stiffness=K2,
                       coupling_stiffness=kc, front_force=Fx1, rear_force=Fx2,
                       front_derivative=x1, rear_derivative=x2)


def same(x, y):
    return sp.simplify(sp.together(x - y)) == 0


@pytest.mark.parametrize("kc", [sp.Integer(0), Kc], ids=["conventional", "coupled"])
def test_attitude_equals_matrix_solution(kc):
    z_ss, theta_ss = derived_steady_state(kc)
    result = code(kc)
    assert same(result["bounce"], z_ss)
    assert same(result["pitch"], theta_ss)


@pytest.mark.parametrize("kc", [sp.Integer(0), Kc], ids=["conventional", "coupled"])
def test_components_are_load_transfer_and_each_geometry(kc):
    z, theta = derived_steady_state(kc)
    theta0 = theta.subs({X1: 0, X2: 0})
    theta1 = theta.subs({X2: 0}) - theta0
    theta2 = theta.subs({X1: 0}) - theta0
    result = code(kc)
    assert same(result["theta0"], theta0)
    assert same(result["theta1"], theta1)
    assert same(result["theta2"], theta2)
    assert same(result["theta0"] + result["theta1"] + result["theta2"], result["pitch"])


@pytest.mark.parametrize("kc", [sp.Integer(0), Kc], ids=["conventional", "coupled"])
def test_deflections_follow_eq_1(kc):
    z, theta = derived_steady_state(kc)
    result = code(kc)
    assert same(result["front_deflection"], z - a * theta)
    assert same(result["rear_deflection"], z + b * theta)


def test_corrected_effectiveness_formulas_of_the_errata():
    """Errata 3 and 8: the ratios, in the paper's own lambda = Fx2/Fx1 substitution."""
    lam, fx = sp.symbols("lambda F_x", positive=True)
    L = a + b
    paper_lambda = {Fx1: fx / (1 + lam), Fx2: lam * fx / (1 + lam)}
    result = {k: sp.sympify(v).subs(paper_lambda) for k, v in code(Kc).items()}
    front = -(K2 + Kc) * L * X1 / ((1 + lam) * h * (K1 + K2 + 2 * Kc))
    rear = lam * (K1 + Kc) * L * X2 / ((1 + lam) * h * (K1 + K2 + 2 * Kc))
    assert same(result["theta1"] / result["theta0"], front)
    assert same(result["theta2"] / result["theta0"], rear)
    # Conventional (eqs. (14), (15) with the wheelbase restored)
    conv = {k: sp.sympify(v).subs(paper_lambda) for k, v in code(sp.Integer(0)).items()}
    assert same(conv["theta1"] / conv["theta0"], -K2 * L * X1 / ((1 + lam) * (K1 + K2) * h))
    # ... whereas eq. (14) as printed lacks L, so it is not the ratio:
    printed_14 = -K2 * X1 / ((1 + lam) * (K1 + K2) * h)
    assert not same(conv["theta1"] / conv["theta0"], printed_14)


def test_hundred_percent_anti_cancels_pitch_and_bounce():
    """Derivatives with anti_percent = 100 at both axles: no pitch and no bounce."""
    L = a + b
    fx = Fx1 + Fx2
    x1 = fx * h / (L * Fx1)            # 100 = 100 (Fx1/Fx) X1 L/h
    x2 = -fx * h / (L * Fx2)           # 100 = -100 (Fx2/Fx) X2 L/h
    result = code(Kc, x1, x2)
    assert same(result["bounce"], 0)
    assert same(result["pitch"], 0)
    assert same(result["front_anti_percent"], 100)
    assert same(result["rear_anti_percent"], 100)
