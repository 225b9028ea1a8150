"""The 4-DOF half car over HTTP: /v1/modes with unsprung masses and its 422s.

References are written here, independently of service/model/halfcar.py: the
equations of motion of docs/DYNAMICS.md assembled entry by entry from the
kinetic and potential energy, solved with scipy.linalg.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import linalg

from schemas import ModesResponse

# A mid-size car: whole mass 1500 kg, sprung pitch inertia 2100 kg m^2.
CAR = {"mass": 1500.0, "pitch_inertia": 2100.0, "a": 1.2, "b": 1.5, "cg_height": 0.55}
FRONT = {"stiffness": 30000.0, "damping": 2500.0, "unsprung_mass": 80.0,
         "tyre_stiffness": 220000.0, "tyre_damping": 150.0}
REAR = {"stiffness": 35000.0, "damping": 2200.0, "unsprung_mass": 70.0,
        "tyre_stiffness": 200000.0, "tyre_damping": 120.0}


def modal_body(front=FRONT, rear=REAR, **suspension):
    return {"vehicle": dict(CAR), "suspension": {"type": "conventional", "front": dict(front),
                                                 "rear": dict(rear), **suspension}}


def reference_matrices(front=FRONT, rear=REAR, kc=0.0):
    """M, C, K of q = (Z, theta, z1, z2) from the energies, written out by hand.

    V = K1 s1^2/2 + K2 s2^2/2 + Kc s1 s2 + Kt1 z1^2/2 + Kt2 z2^2/2 with
    s1 = Z - a theta - z1, s2 = Z + b theta - z2; C likewise from the dissipation.
    """
    a, b = CAR["a"], CAR["b"]
    m1, m2 = front["unsprung_mass"], rear["unsprung_mass"]
    sprung = CAR["mass"] - m1 - m2

    def assemble(k1, k2, kc, kt1, kt2):
        # d^2 V / dq_i dq_j, term by term
        return np.array([
            [k1 + k2 + 2 * kc, -a * k1 + b * k2 + kc * (b - a), -k1 - kc, -k2 - kc],
            [-a * k1 + b * k2 + kc * (b - a), a * a * k1 + b * b * k2 - 2 * a * b * kc,
             a * k1 - b * kc, -b * k2 + a * kc],
            [-k1 - kc, a * k1 - b * kc, k1 + kt1, kc],
            [-k2 - kc, -b * k2 + a * kc, kc, k2 + kt2]])

    m = np.diag([sprung, CAR["pitch_inertia"], m1, m2])
    k = assemble(front["stiffness"], rear["stiffness"], kc, front["tyre_stiffness"],
                 rear["tyre_stiffness"])
    c = assemble(front["damping"], rear["damping"], 0.0, front["tyre_damping"],
                 rear["tyre_damping"])
    return m, c, k


async def test_four_modes_match_an_eigen_solve(client):
    response = await client.post("/v1/modes", json=modal_body())
    assert response.status_code == 200
    body = response.json()
    ModesResponse.model_validate(body)
    assert body["model"] == "4-dof"
    m, c, k = reference_matrices()
    omega2, vectors = linalg.eigh(k, m)
    expected = np.sqrt(omega2) / (2 * math.pi)
    got = [mode["natural_frequency"] for mode in body["modes"]]
    np.testing.assert_allclose(got, expected, rtol=1e-9)
    assert got == sorted(got)
    names = [mode["name"] for mode in body["modes"]]
    assert sorted(names[:2]) == ["bounce", "pitch"]
    assert sorted(names[2:]) == ["front_wheel_hop", "rear_wheel_hop"]
    for mode, vector in zip(body["modes"], vectors.T):
        shape = mode["shape"]
        got_vector = [shape["bounce"], shape["pitch"], shape["front_wheel"], shape["rear_wheel"]]
        # the same direction as the reference eigenvector (any scale)
        cosine = abs(np.dot(got_vector, vector)) / (np.linalg.norm(got_vector)
                                                    * np.linalg.norm(vector))
        assert cosine == pytest.approx(1.0, abs=1e-9)
        own = {"front_wheel_hop": "front_wheel", "rear_wheel_hop": "rear_wheel"}
        if mode["name"] in own:
            assert shape[own[mode["name"]]] == 1.0
        else:
            assert shape["bounce"] == 1.0
            assert mode["node"] == pytest.approx(shape["bounce"] / shape["pitch"], rel=1e-12)
    # damped poles of the state matrix, independently: each mode's |Im s|/(2 pi)
    n = 4
    state = np.block([[np.zeros((n, n)), np.eye(n)],
                      [-linalg.solve(m, k), -linalg.solve(m, c)]])
    poles = linalg.eigvals(state)
    upper = poles[poles.imag > 0]
    np.testing.assert_allclose(sorted(mode["damped_frequency"] for mode in body["modes"]),
                               sorted(upper.imag / (2 * math.pi)), rtol=1e-8)
    np.testing.assert_allclose(sorted(mode["damping_ratio"] for mode in body["modes"]),
                               sorted(-upper.real / abs(upper)), rtol=1e-8)


async def test_ride_rates_and_hop_frequencies_by_hand(client):
    ride = (await client.post("/v1/modes", json=modal_body())).json()["ride"]
    # K Kt/(K + Kt): 30000*220000/250000 = 26400; 35000*200000/235000 = 29787.234...
    assert ride["front_ride_rate"] == pytest.approx(26400.0, rel=1e-12)
    assert ride["rear_ride_rate"] == pytest.approx(29787.2340425532, rel=1e-12)
    # sqrt((K + Kt)/m)/(2 pi): sqrt(250000/80)/(2 pi) = 8.8970 Hz; sqrt(235000/70) -> 9.2216
    assert ride["front_hop_frequency"] == pytest.approx(math.sqrt(250000 / 80) / (2 * math.pi))
    assert ride["front_hop_frequency"] == pytest.approx(8.8970, abs=5e-5)
    assert ride["rear_hop_frequency"] == pytest.approx(9.2216, abs=5e-5)
    # ride frequencies with the ride rates on the sprung mass's axle shares (1350 kg)
    front_share = 1350.0 * 1.5 / 2.7
    assert ride["front_frequency"] == pytest.approx(
        math.sqrt(26400.0 / front_share) / (2 * math.pi), rel=1e-12)
    assert ride["dynamic_index"] == pytest.approx(2100.0 / (1350.0 * 1.2 * 1.5), rel=1e-12)


async def test_coupled_four_dof_matches_the_eigen_solve(client):
    body = modal_body(type="coupled", coupling_stiffness=-4000.0)
    result = (await client.post("/v1/modes", json=body)).json()
    m, _, k = reference_matrices(kc=-4000.0)
    expected = np.sqrt(linalg.eigh(k, m, eigvals_only=True)) / (2 * math.pi)
    np.testing.assert_allclose([mode["natural_frequency"] for mode in result["modes"]],
                               expected, rtol=1e-9)


async def test_quarter_car_limit_gives_the_two_mass_frequencies(client):
    """A huge pitch inertia holds the body's pitch: with equal axles the car is then two
    quarter cars in parallel. In-phase motion is the textbook two-mass system, w^2 the
    roots of m_s m_u w^4 - (K m_u + (K + Kt) m_s) w^2 + K Kt = 0 with m_s the axle's
    share of the sprung mass; the wheels hopping in antiphase leave the body still,
    at sqrt((K + Kt)/m_u)."""
    body = modal_body()
    body["vehicle"]["pitch_inertia"] = 1e9
    body["vehicle"]["a"] = body["vehicle"]["b"] = 1.35       # equal axle shares: 675 kg
    same = {**FRONT, "damping": 0.0, "tyre_damping": 0.0}
    body["suspension"]["front"] = body["suspension"]["rear"] = same
    body["vehicle"]["mass"] = 2 * 675.0 + 2 * 80.0
    result = (await client.post("/v1/modes", json=body)).json()
    ms, mu, k, kt = 675.0, 80.0, 30000.0, 220000.0
    poly = [ms * mu, -(k * mu + (k + kt) * ms), k * kt]
    roots = np.sort(np.sqrt(np.roots(poly).real)) / (2 * math.pi)
    by_name = {mode["name"]: mode["natural_frequency"] for mode in result["modes"]}
    assert by_name["bounce"] == pytest.approx(roots[0], rel=1e-9)
    assert by_name["pitch"] < 0.05
    hops = sorted([by_name["front_wheel_hop"], by_name["rear_wheel_hop"]])
    np.testing.assert_allclose(hops, sorted([roots[1], math.sqrt((k + kt) / mu) / (2 * math.pi)]),
                               rtol=1e-6)


async def test_two_dof_answer_is_unchanged_but_for_the_model(client):
    body = modal_body(front={"stiffness": 38000.0}, rear={"stiffness": 34000.0})
    body["vehicle"] = {"mass": 1600.0, "pitch_inertia": 1600.0 * 0.95**2, "a": 1.3, "b": 1.6,
                       "cg_height": 0.5}
    result = (await client.post("/v1/modes", json=body)).json()
    assert result["model"] == "2-dof"
    assert [mode["name"] for mode in result["modes"]] == ["bounce", "pitch"]
    assert set(result["modes"][0]["shape"]) == {"bounce", "pitch"}
    assert "front_ride_rate" not in result["ride"]
    # the v1 worked example (tests/dynamics/test_dynamics_route.py): 1.0655 Hz and 1.6303 Hz
    assert result["modes"][0]["natural_frequency"] == pytest.approx(1.0655, abs=5e-5)
    assert result["modes"][1]["natural_frequency"] == pytest.approx(1.6303, abs=5e-5)


@pytest.mark.parametrize("change,loc,words", [
    (lambda b: b["suspension"]["rear"].pop("unsprung_mass"),
     ["suspension", "rear", "unsprung_mass"], "both axles"),
    (lambda b: b["suspension"]["front"].pop("unsprung_mass"),
     ["suspension", "front", "unsprung_mass"], "both axles"),
    (lambda b: [b["suspension"][s].pop("unsprung_mass") for s in ("front", "rear")],
     ["suspension", "front", "tyre_stiffness"], "unsprung_mass"),
    (lambda b: b["suspension"]["rear"].pop("tyre_stiffness"),
     ["suspension", "rear", "tyre_stiffness"], "tyre_stiffness"),
    (lambda b: b["vehicle"].update(mass=140.0),
     ["suspension", "front", "unsprung_mass"], "less than the vehicle mass"),
    (lambda b: b["suspension"]["front"].update(unsprung_mass=0.0),
     ["suspension", "front", "unsprung_mass"], "greater than 0"),
    (lambda b: b["suspension"]["front"].update(tyre_damping=-1.0),
     ["suspension", "front", "tyre_damping"], "greater than or equal to 0"),
])
async def test_four_dof_422s_name_the_field(client, change, loc, words):
    body = modal_body()
    change(body)
    response = await client.post("/v1/modes", json=body)
    assert response.status_code == 422
    problem = response.json()
    assert response.headers["content-type"] == "application/problem+json"
    assert problem["errors"][0]["loc"] == ["body", *loc]
    assert words in problem["errors"][0]["msg"]
