"""POST /v1/response v1.1: roads, force profiles and the 4-DOF half car, against
scipy.integrate.solve_ivp on the equations of docs/DYNAMICS.md, written here."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from schemas import TimeResponse

CAR = {"mass": 1500.0, "pitch_inertia": 2100.0, "a": 1.2, "b": 1.5, "cg_height": 0.55}
FRONT = {"stiffness": 30000.0, "damping": 2500.0, "unsprung_mass": 80.0,
         "tyre_stiffness": 220000.0, "tyre_damping": 150.0, "derivative": -0.3}
REAR = {"stiffness": 35000.0, "damping": 2200.0, "unsprung_mass": 70.0,
        "tyre_stiffness": 200000.0, "tyre_damping": 120.0, "derivative": 0.2}
BRAKING = {"force": -8000.0, "front_fraction": 0.7}
WHEELS = ("unsprung_mass", "tyre_stiffness", "tyre_damping")


def request(front=FRONT, rear=REAR, longitudinal=BRAKING, simulation=None, road=None):
    body = {"vehicle": dict(CAR),
            "suspension": {"type": "conventional", "front": dict(front), "rear": dict(rear)},
            "simulation": simulation or {"duration": 2.0, "time_step": 0.001}}
    if longitudinal is not None:
        body["longitudinal"] = dict(longitudinal)
    if road is not None:
        body["road"] = road
    return body


def rigid(axle):
    return {k: v for k, v in axle.items() if k not in WHEELS}


def reference(time, front, rear, height, slope, force_scale, longitudinal=BRAKING,
              springs=None, derivatives=None, max_step=0.005, with_accelerations=False):
    """solve_ivp (tight tolerance) of docs/DYNAMICS.md, term by term.

    ``height(x)``, ``slope(x)``: the road [m] and dh/dx; the front wheel at x = V t, the
    rear at V t - L (V folded into the callables). r = -height (down positive).
    ``springs``, ``derivatives``: the axles' spring force S(s) [N] and D(s) [-] when not
    linear and constant.
    """
    a, b, h = CAR["a"], CAR["b"], CAR["cg_height"]
    fx = longitudinal["force"] if longitudinal else 0.0
    fx1 = fx * (longitudinal["front_fraction"] if longitudinal else 0.0)
    fx2 = fx - fx1
    k1, k2 = front.get("stiffness"), rear.get("stiffness")
    c1, c2 = front["damping"], rear["damping"]
    d1, d2 = front.get("derivative", 0.0), rear.get("derivative", 0.0)
    wheels = "unsprung_mass" in front

    def road(t):
        return -height(t), -slope(t)            # r (front, rear) and r'

    def rhs(t, y):
        s = force_scale(t)
        g1, g2 = fx1 * s * d1, fx2 * s * d2       # replaced below for derivative curves
        r, dr = road(t)
        if wheels:
            z, th, z1, z2, dz, dth, dz1, dz2 = y
        else:
            z, th, dz, dth = y
            z1, z2, dz1, dz2 = r[0], r[1], dr[0], dr[1]
        s1, s2 = z - a * th - z1, z + b * th - z2
        spring1, spring2 = (k1 * s1, k2 * s2) if springs is None else (springs[0](s1),
                                                                        springs[1](s2))
        p1 = spring1 + c1 * (dz - a * dth - dz1)
        p2 = spring2 + c2 * (dz + b * dth - dz2)
        if derivatives is not None:
            g1, g2 = fx1 * s * derivatives[0](s1), fx2 * s * derivatives[1](s2)
        ms = CAR["mass"] - (front["unsprung_mass"] + rear["unsprung_mass"] if wheels else 0)
        ddz = (-(p1 + p2) + g1 + g2) / ms
        ddth = (a * p1 - b * p2 - a * g1 + b * g2 + fx * s * h) / CAR["pitch_inertia"]
        if not wheels:
            return [dz, dth, ddz, ddth]
        t1 = front["tyre_stiffness"] * (z1 - r[0]) + front["tyre_damping"] * (dz1 - dr[0])
        t2 = rear["tyre_stiffness"] * (z2 - r[1]) + rear["tyre_damping"] * (dz2 - dr[1])
        ddz1 = (p1 - t1 - g1) / front["unsprung_mass"]
        ddz2 = (p2 - t2 - g2) / rear["unsprung_mass"]
        return [dz, dth, dz1, dz2, ddz, ddth, ddz1, ddz2]

    n = 8 if wheels else 4
    solution = solve_ivp(rhs, (0.0, time[-1]), np.zeros(n), t_eval=time, method="DOP853",
                         rtol=1e-11, atol=1e-14, max_step=max_step)
    assert solution.success
    if with_accelerations:
        return solution.y, np.array([rhs(t, y)[n // 2:] for t, y in zip(time, solution.y.T)]).T
    return solution.y


async def post(client, body):
    response = await client.post("/v1/response", json=body)
    assert response.status_code == 200, response.text
    result = response.json()
    TimeResponse.model_validate(result)
    return result


def bump_road(speed, start, length, height):
    """Cosine bump at speed V: height and slope against time, for (front, rear)."""
    wheelbase = CAR["a"] + CAR["b"]

    def shape(x):
        inside = (x >= start) & (x <= start + length)
        return np.where(inside, height * (1 - np.cos(2 * math.pi * (x - start) / length)) / 2, 0)

    def rate(x):
        inside = (x >= start) & (x <= start + length)
        return np.where(inside, height * math.pi / length
                        * np.sin(2 * math.pi * (x - start) / length), 0)

    def at(f, t, per_time):
        x = np.array([speed * t, speed * t - wheelbase])
        return f(x) * (speed if per_time else 1.0)

    return (lambda t: at(shape, t, False)), (lambda t: at(rate, t, True))


@pytest.mark.slow  # solve_ivp reference at a relative 1e-11
async def test_four_dof_over_a_bump_against_solve_ivp(client):
    road = {"speed": 10.0, "bump": {"start": 2.0, "length": 0.6, "height": 0.04}}
    body = request(longitudinal=None, road=road,
                   simulation={"duration": 1.5, "time_step": 0.0005})
    result = await post(client, body)
    assert result["model"] == "4-dof"
    time = np.asarray(result["time"])
    height, slope = bump_road(10.0, 2.0, 0.6, 0.04)
    y = reference(time, FRONT, REAR, height, slope, lambda t: 0.0, None)
    # The service holds the road linear between samples: for this bump (curvature
    # 0.04/2*(2 pi*10/0.6)^2 = 219 m/s^2 in time) the input differs by at most
    # h^2/8*219 = 7e-6 m from the cosine, 0.02 % of its height; the outputs follow
    # to the same order: 0.05 % of each peak.
    for name, row in (("bounce", 0), ("pitch", 1)):
        peak = np.max(np.abs(y[row]))
        assert np.max(np.abs(np.asarray(result[name]) - y[row])) <= 5e-4 * peak
    for side, row in (("front", 2), ("rear", 3)):
        wheel = np.asarray(result[side]["wheel"])
        assert np.max(np.abs(wheel - y[row])) <= 5e-4 * np.max(np.abs(y[row]))
    # the wheels go up (negative, z down) over the bump; the rear L/V = 0.27 s later
    front_peak = time[np.argmin(result["front"]["wheel"])]
    rear_peak = time[np.argmin(result["rear"]["wheel"])]
    assert rear_peak - front_peak == pytest.approx(2.7 / 10.0, abs=0.01)
    assert result["steady_state"] == {"bounce": 0.0, "pitch": 0.0}
    assert result["front"]["stop_force"] == [0.0] * len(time)


async def test_pothole_drops_the_wheel(client):
    road = {"speed": 8.0, "bump": {"start": 1.0, "length": 0.4, "height": -0.03}}
    result = await post(client, request(longitudinal=None, road=road))
    wheel = np.asarray(result["front"]["wheel"])
    assert wheel.max() > 0.01 and wheel.min() > -0.01          # down positive
    assert result["time"][int(np.argmax(wheel))] == pytest.approx(1.2 / 8.0, abs=0.03)
    tyre = np.asarray(result["front"]["tyre_load_change"])
    assert tyre.min() < 0                                        # the tyre unloads


@pytest.mark.slow  # solve_ivp reference at a relative 1e-11
async def test_two_dof_braking_profile_against_solve_ivp_and_the_steady_state(client):
    profile = {"time": [0.0, 0.3, 1.0], "scale": [0.0, 1.0, 0.5]}
    body = request(rigid(FRONT), rigid(REAR),
                   simulation={"duration": 10.0, "time_step": 0.005, "force_profile": profile})
    result = await post(client, body)
    assert result["model"] == "2-dof"
    assert result["front"]["wheel"] is None and result["front"]["tyre_load_change"] is None
    time = np.asarray(result["time"])
    y = reference(time, rigid(FRONT), rigid(REAR), lambda t: np.zeros(2),
                  lambda t: np.zeros(2),
                  lambda t: float(np.interp(t, profile["time"], profile["scale"])))
    for name, row in (("bounce", 0), ("pitch", 1)):
        np.testing.assert_allclose(result[name], y[row], rtol=0,
                                   atol=1e-7 * np.max(np.abs(y[row])))
    # the final force is half the full one: the steady state of a -4000 N request
    half = request(rigid(FRONT), rigid(REAR), {"force": -4000.0, "front_fraction": 0.7})
    del half["simulation"]
    steady = (await client.post("/v1/steady-state", json=half)).json()
    assert result["steady_state"] == {"bounce": steady["bounce"], "pitch": steady["pitch"]}
    assert result["bounce"][-1] == pytest.approx(steady["bounce"], rel=1e-4)
    # accelerations are the second derivative of the series
    acc = np.gradient(np.gradient(result["bounce"], time), time)
    assert np.asarray(result["bounce_acceleration"])[400:-5] == pytest.approx(acc[400:-5],
                                                                             abs=1e-4)


async def test_long_four_dof_braking_run_settles_to_the_steady_state_with_tyres(client):
    body = request(simulation={"duration": 12.0, "time_step": 0.004, "rise_time": 0.2})
    result = await post(client, body)
    steady_body = {k: v for k, v in body.items() if k != "simulation"}
    steady = (await client.post("/v1/steady-state", json=steady_body)).json()
    assert steady["front"]["tyre_deflection"] != 0
    assert result["steady_state"] == {"bounce": steady["bounce"], "pitch": steady["pitch"]}
    for key in ("bounce", "pitch"):
        assert result[key][-1] == pytest.approx(steady[key], rel=1e-6)
    for side in ("front", "rear"):
        assert result[side]["suspension_deflection"][-1] == pytest.approx(
            steady[side]["deflection"], rel=1e-6)
        assert result[side]["tyre_load_change"][-1] == pytest.approx(
            steady[side]["load_change"], rel=1e-6)
    # by hand: T = Fx h/L = -8000*0.55/2.7 = -1629.63 N, front tyre load +1629.63 N
    assert result["front"]["tyre_load_change"][-1] == pytest.approx(8000 * 0.55 / 2.7, rel=1e-6)


async def test_random_road_is_the_same_for_the_same_seed(client):
    def body(seed):
        return request(longitudinal=None, road={"speed": 20.0, "class": "D", "seed": seed},
                       simulation={"duration": 2.0, "time_step": 0.002})
    first, again, other = [await post(client, body(seed)) for seed in (3, 3, 4)]
    assert first["bounce"] == again["bounce"]
    assert first["bounce"] != other["bounce"]
    assert max(map(abs, first["bounce"])) > 1e-3                  # a class D road moves it


@pytest.mark.parametrize("change,loc", [
    (lambda b: b.update(road={"speed": 0.0, "bump": {"start": 1, "length": 1, "height": 0.1}}),
     ["road", "speed"]),
    (lambda b: b.update(road={"speed": -3.0, "class": "C"}), ["road", "speed"]),
    (lambda b: b.update(road={"speed": 3.0, "class": "Z"}), ["road", "class"]),
    (lambda b: b.update(road={"speed": 3.0, "profile": {"distance": [0, 2, 1],
                                                        "height": [0, 0.1, 0]}}),
     ["road", "profile", "distance"]),
    (lambda b: b.update(road={"speed": 3.0, "profile": {"distance": [0, 1, 2],
                                                        "height": [0, 0.1]}}),
     ["road", "profile"]),
    (lambda b: b.update(road={"speed": 3.0, "seed": 2,
                              "bump": {"start": 1, "length": 1, "height": 0.1}}), ["road"]),
    (lambda b: b.pop("longitudinal"), []),
    (lambda b: b["simulation"].update(rise_time=0.1,
                                      force_profile={"time": [0, 1], "scale": [0, 1]}),
     ["simulation"]),
    (lambda b: b["simulation"].update(force_profile={"time": [0, 0], "scale": [0, 1]}),
     ["simulation", "force_profile", "time"]),
    (lambda b: [b["suspension"][s].pop("unsprung_mass") for s in ("front", "rear")],
     ["suspension", "front", "tyre_stiffness"]),
    (lambda b: b["suspension"]["front"].pop("unsprung_mass"),
     ["suspension", "front", "unsprung_mass"]),
])
async def test_response_422s_name_the_field(client, change, loc):
    body = request()
    change(body)
    response = await client.post("/v1/response", json=body)
    assert response.status_code == 422, response.text
    assert response.headers["content-type"] == "application/problem+json"
    assert response.json()["errors"][0]["loc"] == ["body", *loc]


@pytest.mark.parametrize("four_dof", [False, True])
async def test_ramp_ending_between_samples_is_exact(client, four_dof):
    """rise_time 0.1234 s is no multiple of the 0.01 s step: the samples still follow
    the ramp exactly (against solve_ivp with the kink as a break point)."""
    front, rear = (FRONT, REAR) if four_dof else (rigid(FRONT), rigid(REAR))
    body = request(front, rear, simulation={"duration": 1.0, "time_step": 0.01,
                                            "rise_time": 0.1234})
    result = await post(client, body)
    time = np.asarray(result["time"])
    y = reference(time, front, rear, lambda t: np.zeros(2), lambda t: np.zeros(2),
                  lambda t: min(t / 0.1234, 1.0))
    for name, row in (("bounce", 0), ("pitch", 1)):
        np.testing.assert_allclose(result[name], y[row], rtol=0,
                                   atol=1e-7 * np.max(np.abs(y[row])))


@pytest.mark.slow  # solve_ivp reference at a relative 1e-11
async def test_four_dof_with_a_bump_stop_over_a_bump_against_solve_ivp(client):
    """Braking into a bump with a bump stop of 10 mm clearance at the front: the service
    locates each contact as an event; the reference integrates the same equations with
    max(s - c, 0) in the spring, no events, at a relative 1e-11 with 1 ms steps."""
    front = {**FRONT, "bump_stop": {"clearance": 0.01, "stiffness": 300000.0}}
    road = {"speed": 10.0, "bump": {"start": 3.0, "length": 0.6, "height": 0.04}}
    body = request(front, REAR, simulation={"duration": 2.0, "time_step": 0.001,
                                            "rise_time": 0.1}, road=road)
    result = await post(client, body)
    time = np.asarray(result["time"])
    # the service takes the road linear between its samples: so does the reference here,
    # so that the comparison measures the integration of the stop contacts alone
    exact, _ = bump_road(10.0, 3.0, 0.6, 0.04)
    samples = np.array([exact(t) for t in time])
    segment = np.diff(samples, axis=0) / 0.001

    def height(t):
        return np.array([np.interp(t, time, samples[:, i]) for i in (0, 1)])

    def slope(t):
        return segment[min(int(t / 0.001), len(segment) - 1)]

    def stop(s):
        return 300000.0 * max(s - 0.01, 0.0)

    y, ddq = reference(time, front, REAR, height, slope, lambda t: min(t / 0.1, 1.0),
                       springs=(lambda s: 30000.0 * s + stop(s), lambda s: 35000.0 * s),
                       max_step=1e-3, with_accelerations=True)
    for name, row in (("bounce", 0), ("pitch", 1)):
        peak = np.max(np.abs(y[row]))
        assert np.max(np.abs(np.asarray(result[name]) - y[row])) <= 1e-6 * peak
    for name, row in (("bounce_acceleration", 0), ("pitch_acceleration", 1)):
        peak = np.max(np.abs(ddq[row]))
        assert np.max(np.abs(np.asarray(result[name]) - ddq[row])) <= 1e-6 * peak
    s1 = y[0] - CAR["a"] * y[1] - y[2]
    deflection = np.asarray(result["front"]["suspension_deflection"])
    assert np.max(np.abs(deflection - s1)) <= 1e-6 * np.max(np.abs(s1))
    force = np.asarray(result["front"]["stop_force"])
    assert force.max() > 1000                                  # the stop is hit
    np.testing.assert_allclose(force, 300000.0 * np.maximum(deflection - 0.01, 0.0),
                               rtol=1e-12, atol=1e-9)
    assert result["rear"]["stop_force"] == [0.0] * len(time)
    steady_body = {k: v for k, v in body.items() if k not in ("simulation", "road")}
    steady = (await client.post("/v1/steady-state", json=steady_body)).json()
    assert result["steady_state"] == {"bounce": steady["bounce"], "pitch": steady["pitch"]}


@pytest.mark.slow  # solve_ivp reference at a relative 1e-11
async def test_two_dof_spring_and_derivative_curves_against_solve_ivp(client):
    """A tabulated front spring (stiffer in bump) and a rear derivative curve, braking:
    against the reference with the same tables by numpy.interp."""
    curve = {"deflection": [-0.1, 0.0, 0.02, 0.1], "force": [-2500.0, 0.0, 600.0, 6000.0]}
    front = {**rigid(FRONT), "spring_curve": curve}
    del front["stiffness"]
    rear = {**rigid(REAR), "derivative_curve": {"deflection": [-0.05, 0.05],
                                                "derivative": [0.1, 0.3]}}
    del rear["derivative"]
    body = request(front, rear, simulation={"duration": 3.0, "time_step": 0.002,
                                            "rise_time": 0.15})
    result = await post(client, body)
    assert result["model"] == "2-dof"
    time = np.asarray(result["time"])
    slopes = np.diff(curve["force"]) / np.diff(curve["deflection"])

    def spring(s):
        inside = np.interp(s, curve["deflection"], curve["force"])
        return float(inside + slopes[0] * min(s + 0.1, 0) + slopes[-1] * max(s - 0.1, 0))

    y = reference(time, front, rear, lambda t: np.zeros(2), lambda t: np.zeros(2),
                  lambda t: min(t / 0.15, 1.0), springs=(spring, lambda s: 35000.0 * s),
                  derivatives=(lambda s: -0.3, lambda s: float(np.interp(s, [-0.05, 0.05],
                                                                         [0.1, 0.3]))),
                  max_step=1e-3)
    for name, row in (("bounce", 0), ("pitch", 1)):
        peak = np.max(np.abs(y[row]))
        assert np.max(np.abs(np.asarray(result[name]) - y[row])) <= 1e-6 * peak
    steady_body = {k: v for k, v in body.items() if k != "simulation"}
    steady = (await client.post("/v1/steady-state", json=steady_body)).json()
    assert result["steady_state"] == {"bounce": steady["bounce"], "pitch": steady["pitch"]}
