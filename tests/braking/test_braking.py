"""Brake balance against a hand-worked example, a symbolic derivation, independent
root finds and brute-force scans written here, and the regulation's rules."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import brentq

from service.model.braking import (
    adhesion_utilisation,
    axle_loads,
    brake_balance,
    check_rates,
    critical_deceleration,
    efficiency,
    ideal_front_fraction,
    locks_first,
    max_deceleration,
    regulation_failures,
    regulation_grid,
)
from service.model.braking_columns import braking_columns
from service.model.errors import ModelInputError

# The worked example: W = 15000 N, a = 1.2 m, b = 1.4 m, h = 0.6 m (L = 2.6 m),
# 70 % of the brake force on the front axle.
W, A, B, H, PHI = 15000.0, 1.2, 1.4, 0.6, 0.7
L = A + B


def first_principles(z, phi, a=A, b=B, h=H):
    """Utilisations from moment balance about the rear and the front contact patch.

    Braking at z g, the ground force z W acts at the ground, h below the c.g.:
    N1 L = W b + z W h and N2 L = W a - z W h; each axle's brake force over its load.
    """
    n1 = (W * b + z * W * h) / (a + b)
    n2 = (W * a - z * W * h) / (a + b)
    return phi * z * W / n1, (1 - phi) * z * W / n2


def test_hand_worked_example():
    # z* = (phi L - b)/h = (0.7*2.6 - 1.4)/0.6 = 0.42/0.6 = 0.7
    assert critical_deceleration(A, B, H, PHI) == pytest.approx(0.7, rel=1e-12)
    # z = 0.5: N1 = 15000*1.7/2.6 = 9807.692 N, N2 = 15000*0.9/2.6 = 5192.308 N;
    # f1 = 0.7*0.5*15000/9807.692 = 0.91/1.7, f2 = 0.3*0.5*15000/5192.308 = 0.39/0.9
    n1, n2 = axle_loads(W, A, B, H, 0.5)
    assert (n1, n2) == (pytest.approx(9807.6923077, rel=1e-10),
                        pytest.approx(5192.3076923, rel=1e-10))
    f1, f2 = adhesion_utilisation(A, B, H, PHI, 0.5)
    assert f1 == pytest.approx(0.91 / 1.7, rel=1e-12)      # 0.535294
    assert f2 == pytest.approx(0.39 / 0.9, rel=1e-12)      # 0.433333
    assert ideal_front_fraction(A, B, H, 0.5) == pytest.approx(1.7 / 2.6, rel=1e-12)
    assert efficiency(0.5, f1, f2) == pytest.approx(1.7 / 1.82, rel=1e-12)   # 0.934066
    # z = 0.9: f1 = 0.7*0.9*2.6/1.94 = 1.638/1.94, f2 = 0.3*0.9*2.6/0.66 = 0.702/0.66
    f1, f2 = adhesion_utilisation(A, B, H, PHI, 0.9)
    assert f1 == pytest.approx(1.638 / 1.94, rel=1e-12)    # 0.844330
    assert f2 == pytest.approx(0.702 / 0.66, rel=1e-12)    # 1.063636
    assert efficiency(0.9, f1, f2) == pytest.approx(0.66 / 0.78, rel=1e-12)  # 0.846154
    assert locks_first([0.91 / 1.7, f1], [0.39 / 0.9, f2]).tolist() == ["front", "rear"]


def test_loads_balance_the_weight_and_the_pitching_moment():
    z = np.linspace(0.0, 1.5, 31)
    n1, n2 = axle_loads(W, A, B, H, z)
    np.testing.assert_allclose(n1 + n2, W, rtol=1e-12)
    # moments about the c.g.: N1 a - N2 b = (z W) h
    np.testing.assert_allclose(n1 * A - n2 * B, z * W * H, rtol=1e-12, atol=1e-9)


def test_utilisation_from_first_principles():
    z = np.linspace(0.01, 1.5, 50)
    for phi in (0.0, 0.3, 0.7, 1.0):
        expected = first_principles(z, phi)
        np.testing.assert_allclose(adhesion_utilisation(A, B, H, phi, z), expected, rtol=1e-12)


@pytest.mark.parametrize("phi", [0.6, 0.7, 0.8, 0.95])
def test_critical_deceleration_is_where_the_curves_cross(phi):
    crossing = brentq(lambda z: np.subtract(*first_principles(z, phi)), 1e-6, A / H - 1e-6,
                      xtol=1e-14)
    assert critical_deceleration(A, B, H, phi) == pytest.approx(crossing, abs=1e-10)
    f1, f2 = first_principles(crossing, phi)
    assert f1 == pytest.approx(crossing, rel=1e-9)          # both at k = z there
    assert ideal_front_fraction(A, B, H, crossing) == pytest.approx(phi, rel=1e-12)


def test_no_critical_deceleration_when_the_rear_always_locks_first():
    # phi L <= b: f1 > f2 needs z h < phi L - b <= 0, so the rear locks first at every rate
    assert critical_deceleration(A, B, H, 0.5) is None        # 0.5*2.6 = 1.3 < 1.4
    assert critical_deceleration(A, B, H, 0.4) is None
    z = np.linspace(0.01, 1.9, 50)
    f1, f2 = first_principles(z, 0.5)
    assert np.all(f2 > f1) and set(locks_first(f1, f2).tolist()) == {"rear"}
    # just past it, a small positive z* is reported: (phi L - b)/h = 0.003
    assert critical_deceleration(A, B, H, (B + H * 0.003) / L) == pytest.approx(0.003)


@pytest.mark.slow  # symbolic derivation
def test_symbolic_derivation():
    z, mu, phi, a, b, h = sp.symbols("z mu phi a b h", positive=True)
    wheelbase = a + b
    f1 = phi * z * wheelbase / (b + z * h)
    f2 = (1 - phi) * z * wheelbase / (a - z * h)
    (z_star,) = sp.solve(sp.Eq(f1, f2), z)
    values = {a: A, b: B, h: H, phi: PHI}
    assert float(z_star.subs(values)) == pytest.approx(critical_deceleration(A, B, H, PHI))
    (front,) = sp.solve(sp.Eq(f1, mu), z)
    (rear,) = sp.solve(sp.Eq(f2, mu), z)
    for adhesion in (0.3, 0.5, 0.9):
        limits = {**values, mu: adhesion}
        expected = min(float(front.subs(limits)), float(rear.subs(limits)))
        rate, _ = max_deceleration(A, B, H, PHI, adhesion)
        assert float(rate) == pytest.approx(expected, rel=1e-12)


def test_max_deceleration_by_hand():
    # mu = 0.5: front 0.5*1.4/(1.82 - 0.3) = 0.7/1.52, rear 0.6/1.08: the front locks
    # mu = 0.8: front 1.12/1.34, rear 0.8*1.2/(0.78 + 0.48) = 0.96/1.26: the rear locks
    # mu = 0.7 = z*: both
    rate, locks = max_deceleration(A, B, H, PHI, [0.5, 0.8, 0.7])
    np.testing.assert_allclose(rate, [0.7 / 1.52, 0.96 / 1.26, 0.7], rtol=1e-12)
    assert locks.tolist() == ["front", "rear", "both"]


@pytest.mark.parametrize("phi", [0.0, 0.3, 0.62, 0.7, 0.9, 1.0])
@pytest.mark.parametrize("mu", [0.2, 0.5, 0.8, 1.1])
def test_max_deceleration_against_a_brute_force_scan(phi, mu):
    z = np.arange(1, 200_000) * 1e-5          # 0.00001 .. 1.99999 g, below a/h = 2
    f1, f2 = first_principles(z, phi)
    ok = np.maximum(f1, f2) <= mu
    largest = z[np.flatnonzero(~ok)[0] - 1] if not ok.all() else z[-1]
    rate, locks = max_deceleration(A, B, H, phi, mu)
    assert float(rate) == pytest.approx(largest, abs=1e-5)
    f1, f2 = first_principles(float(rate), phi)
    expected = "front" if f1 > f2 + 1e-6 else "rear" if f2 > f1 + 1e-6 else "both"
    assert str(locks) == expected


def test_front_only_braking_with_more_grip_than_the_rear_can_hold():
    # all braking on the front and mu = 1: the front locks at mu b/(L - mu h) = 1.05 g,
    # but the rear lifts at a/h: with a = 0.5 m, a/h = 0.833 g comes first
    with pytest.raises(ModelInputError) as caught:
        max_deceleration(0.5, 2.1, H, 1.0, [0.3, 1.0])
    assert (caught.value.parameter, caught.value.index) == ("adhesion", 1)


def test_efficiency_is_one_at_the_ideal_point_and_never_above():
    z = np.linspace(0.05, 1.5, 300)
    for phi in (0.2, 0.6, 0.7, 0.9):
        f1, f2 = first_principles(z, phi)
        eff = efficiency(z, f1, f2)
        assert np.all(eff <= 1 + 1e-12)
    f1, f2 = first_principles(0.7, PHI)
    assert efficiency(0.7, f1, f2) == pytest.approx(1.0, rel=1e-9)


def test_rates_that_unload_the_rear_axle_are_refused():
    check_rates(A, H, [0.5, 1.99])
    for rates in ([0.5, 2.0], [2.5]):
        with pytest.raises(ModelInputError) as caught:
            check_rates(A, H, rates)
        assert caught.value.parameter == "decelerations"


def test_regulation_grid_holds_the_rule_bounds_exactly():
    z = regulation_grid()
    assert z[0] == 0 and z[-1] == 0.8 and np.allclose(np.diff(z), 0.005)
    for bound in (0.15, 0.3, 0.45, 0.5, 0.8):
        assert bound in z


def k_line_holds(z, k):
    """UN ECE R13 Annex 10 3.1.1, written out: z >= 0.10 + 0.85 (k - 0.20) if 0.2 <= k <= 0.8."""
    return not (0.2 <= k <= 0.8) or z >= 0.10 + 0.85 * (k - 0.20)


def grid_ceil(z):
    """The first grid point above a root (the rule holds with equality at the root)."""
    return math.floor(z / 0.005 + 1) * 0.005


def test_a_distribution_that_passes_both_categories():
    # phi = 0.75: z* = (1.95 - 1.4)/0.6 = 0.917 > 0.8, the front stays above the rear;
    # and a dense scan written here finds the k-line held on both axles
    assert regulation_failures(A, B, H, 0.75, "M1") == []
    assert regulation_failures(A, B, H, 0.75, "N1") == []
    for z in np.linspace(0.001, 0.8, 4000):
        assert all(k_line_holds(z, k) for k in first_principles(z, 0.75))


def test_front_above_rear_fails_past_the_critical_rate():
    # phi = 0.7: z* = 0.7, so the rear is above the front from 0.7 to M1's 0.8;
    # the first grid point past 0.7 is 0.705. N1 stops at 0.5: it passes.
    failures = regulation_failures(A, B, H, 0.7, "M1")
    assert failures == [{"rule": "front_above_rear", "from": pytest.approx(0.705),
                         "to": pytest.approx(0.8)}]
    assert regulation_failures(A, B, H, 0.7, "N1") == []


def test_front_above_rear_fails_for_n1():
    # phi = 0.6: z* = (1.56 - 1.4)/0.6 = 0.2667: N1 fails from 0.27 to 0.5
    failures = regulation_failures(A, B, H, 0.6, "N1")
    assert failures == [{"rule": "front_above_rear", "from": pytest.approx(0.27),
                         "to": pytest.approx(0.5)}]


def test_m1_inversion_allowed_between_030_and_045_within_the_margin():
    # z* = 0.35 exactly (phi = (1.4 + 0.6*0.35)/2.6): the rear is above from 0.35, but
    # up to 0.45 that is allowed: f2(0.45) = (0.99/2.6)*0.45*2.6/0.93 = 0.479 <= 0.50.
    phi = (B + H * 0.35) / L
    assert first_principles(0.45, phi)[1] == pytest.approx(0.99 * 0.45 / 0.93)
    assert regulation_failures(A, B, H, phi, "M1") == [
        {"rule": "front_above_rear", "from": pytest.approx(0.455), "to": pytest.approx(0.8)}]
    # N1 has no such allowance: it fails from 0.355 to 0.5
    assert regulation_failures(A, B, H, phi, "N1") == [
        {"rule": "front_above_rear", "from": pytest.approx(0.355), "to": pytest.approx(0.5)}]


def test_m1_inversion_beyond_the_margin_fails():
    # phi = 0.585: z* = 0.2017 < 0.30, so the inversion from 0.205 to 0.295 fails; in
    # 0.30..0.45 it is allowed until f2 passes z + 0.05 (a root found here), then fails.
    phi = 0.585
    z_star = brentq(lambda z: np.subtract(*first_principles(z, phi)), 0.01, 1.0)
    margin = brentq(lambda z: first_principles(z, phi)[1] - z - 0.05, 0.3, 0.45)
    assert 0.3 < margin < 0.45
    assert regulation_failures(A, B, H, phi, "M1") == [
        {"rule": "front_above_rear", "from": pytest.approx(grid_ceil(z_star)),
         "to": pytest.approx(0.295)},
        {"rule": "front_above_rear", "from": pytest.approx(grid_ceil(margin)),
         "to": pytest.approx(0.8)}]


def test_k_line_fails_on_the_front_axle():
    # phi = 0.9 (z* = 1.57: the front always above). The front fails the k-line from the
    # root of z = 0.85 f1 - 0.07 until f1 leaves [0.2, 0.8] at f1 = 0.8,
    # z = 0.8*1.4/(2.34 - 0.48) = 0.60215.
    low = brentq(lambda z: 0.10 + 0.85 * (first_principles(z, 0.9)[0] - 0.2) - z, 0.1, 0.3)
    high = 0.8 * 1.4 / (2.34 - 0.48)
    assert first_principles(high, 0.9)[0] == pytest.approx(0.8)
    for category in ("M1", "N1"):
        assert regulation_failures(A, B, H, 0.9, category) == [
            {"rule": "k_line", "from": pytest.approx(grid_ceil(low)),
             "to": pytest.approx(math.floor(high / 0.005) * 0.005)}]


def test_k_line_fails_on_the_rear_axle():
    # phi = 0.3: the rear needs f2 = 1.82 z/(1.2 - 0.6 z); it fails from the root of
    # z = 0.85 f2 - 0.07 until f2 = 0.8 at z = 0.96/(1.82 + 0.48) = 0.41739
    low = brentq(lambda z: 0.10 + 0.85 * (first_principles(z, 0.3)[1] - 0.2) - z, 0.1, 0.3)
    high = 0.96 / 2.30
    failures = regulation_failures(A, B, H, 0.3, "M1")
    assert failures[0] == {"rule": "k_line", "from": pytest.approx(grid_ceil(low)),
                           "to": pytest.approx(math.floor(high / 0.005) * 0.005)}
    # and the rear is above the front at every rate of M1's range
    assert failures[1:] == [{"rule": "front_above_rear", "from": pytest.approx(0.15),
                             "to": pytest.approx(0.8)}]


def test_a_rear_axle_that_unloads_within_the_range_fails_front_above_rear():
    # a/h = 0.5/1.0 = 0.5 < 0.8 with z* = (0.95*2.5 - 2.0)/1.0 = 0.375: the rear is above
    # from 0.38 and unloaded from 0.5; M1's inversion margin fails before 0.45
    failures = regulation_failures(0.5, 2.0, 1.0, 0.95, "M1")
    assert failures[-1]["rule"] == "front_above_rear"
    assert failures[-1]["to"] == pytest.approx(0.8) and failures[-1]["from"] < 0.5


def test_brake_balance_gathers_everything():
    result = brake_balance(a=A, b=B, cg_height=H, front_fraction=PHI,
                           decelerations=[0.5, 0.7, 0.9], adhesion=[0.5, 0.8], weight=W)
    assert result["critical_deceleration"] == pytest.approx(0.7)
    assert result["locks_first"] == ["front", "both", "rear"]
    np.testing.assert_allclose(result["axle_load"]["front"],
                               [15000 * 1.7 / 2.6, 15000 * 1.82 / 2.6, 15000 * 1.94 / 2.6])
    assert [m["locks"] for m in result["max_deceleration"]] == ["front", "rear"]
    assert result["regulation"] == {"category": "M1", "passes": False, "failures": [
        {"rule": "front_above_rear", "from": pytest.approx(0.705), "to": pytest.approx(0.8)}]}
    unweighed = brake_balance(a=A, b=B, cg_height=H, front_fraction=PHI,
                              decelerations=[0.5], adhesion=[0.5], category="N1")
    assert unweighed["axle_load"] is None and unweighed["regulation"]["passes"]


def test_overflow_is_a_model_error_not_inf():
    with pytest.raises(ModelInputError):
        brake_balance(a=1e308, b=1e308, cg_height=1.0, front_fraction=0.5,
                      decelerations=[0.5], adhesion=[0.5], weight=1e308)


# --- the columns of many designs against the brake balance of each -------------------

designs = st.tuples(st.floats(0.8, 2.0), st.floats(0.8, 2.0), st.floats(0.2, 1.0),
                    st.floats(0.3, 0.95), st.floats(0.05, 0.95), st.floats(0.2, 1.3))


@settings(max_examples=40, deadline=None, derandomize=True)
@given(st.lists(designs, min_size=1, max_size=6), st.sampled_from(["M1", "N1"]))
def test_the_columns_of_many_designs_are_each_designs_brake_balance(rows, category):
    # one implementation of the closed forms, two shapes: every column of each design
    # equals its own brake balance at its rate (relative 1e-12, NaN for no z*)
    rows = [(a, b, h, phi, z * a / h, mu) for a, b, h, phi, z, mu in rows]  # z < a/h
    a, b, h, phi, z, mu = (np.array(column) for column in zip(*rows))
    columns = braking_columns(a=a, b=b, cg_height=h, front_fraction=phi, deceleration=z,
                              adhesion=mu, category=category)
    for i, (ai, bi, hi, phii, zi, mui) in enumerate(rows):
        one = brake_balance(a=ai, b=bi, cg_height=hi, front_fraction=phii,
                            decelerations=[zi], adhesion=[mui], category=category)
        expected = {
            "critical_deceleration": one["critical_deceleration"],
            "efficiency": float(one["efficiency"][0]),
            "adhesion_utilisation.front": float(one["adhesion_utilisation"]["front"][0]),
            "adhesion_utilisation.rear": float(one["adhesion_utilisation"]["rear"][0]),
            "max_deceleration": one["max_deceleration"][0]["deceleration"],
            "regulation.passes": 1.0 if one["regulation"]["passes"] else 0.0}
        for name, want in expected.items():
            got = float(columns[name][i])
            if want is None:
                assert math.isnan(got), (name, i)
            else:
                assert got == pytest.approx(want, rel=1e-12, abs=0), (name, i)
