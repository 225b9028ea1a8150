"""POST /v1/ride against references written here.

The half car's complex responses are solved in the test from the equations of
docs/DYNAMICS.md (matrices assembled by hand from the energies), the road PSD
is ISO 8608's ``Gd(n0) (n/n0)^-2`` met at speed V, the Wk and We weightings are the
Annex A filters of docs/DYNAMICS.md written out, and the rms integrals are
done with scipy.integrate.quad (adaptive), not on the service's grid.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from scipy import integrate, linalg

from schemas.ride import RideResponse

G = 9.80665
CAR = {"mass": 1500.0, "pitch_inertia": 2100.0, "a": 1.2, "b": 1.5, "cg_height": 0.55}
FRONT = {"stiffness": 30000.0, "damping": 2500.0, "unsprung_mass": 80.0,
         "tyre_stiffness": 220000.0, "tyre_damping": 150.0}
REAR = {"stiffness": 35000.0, "damping": 2200.0, "unsprung_mass": 70.0,
        "tyre_stiffness": 200000.0, "tyre_damping": 120.0}
WHEEL_KEYS = ("unsprung_mass", "tyre_stiffness", "tyre_damping")


def ride_body(front=FRONT, rear=REAR, vehicle=CAR, **extra):
    return {"vehicle": dict(vehicle),
            "suspension": {"type": "conventional", "front": dict(front), "rear": dict(rear)},
            "road": {"speed": 20.0, "class": "C"}, **extra}


def two_dof(axle):
    return {k: v for k, v in axle.items() if k not in WHEEL_KEYS}


class Reference:
    """Complex responses per metre of road height (up), from the hand-made matrices."""

    def __init__(self, front, rear, vehicle, speed):
        self.a, self.b, self.speed = vehicle["a"], vehicle["b"], speed
        a, b = self.a, self.b
        self.wheels = "unsprung_mass" in front
        k1, k2, c1, c2 = front["stiffness"], rear["stiffness"], front["damping"], rear["damping"]
        if self.wheels:
            m1, m2 = front["unsprung_mass"], rear["unsprung_mass"]
            self.kt = (front["tyre_stiffness"], rear["tyre_stiffness"])
            self.ct = (front["tyre_damping"], rear["tyre_damping"])
            self.m = np.diag([vehicle["mass"] - m1 - m2, vehicle["pitch_inertia"], m1, m2])

            def assemble(k1, k2, t1, t2):
                return np.array([[k1 + k2, -a * k1 + b * k2, -k1, -k2],
                                 [-a * k1 + b * k2, a * a * k1 + b * b * k2, a * k1, -b * k2],
                                 [-k1, a * k1, k1 + t1, 0.0],
                                 [-k2, -b * k2, 0.0, k2 + t2]])
            self.k = assemble(k1, k2, *self.kt)
            self.c = assemble(c1, c2, *self.ct)
        else:
            self.m = np.diag([vehicle["mass"], vehicle["pitch_inertia"]])
            self.k = np.array([[k1 + k2, -a * k1 + b * k2],
                               [-a * k1 + b * k2, a * a * k1 + b * b * k2]])
            self.c = np.array([[c1 + c2, -a * c1 + b * c2],
                               [-a * c1 + b * c2, a * a * c1 + b * b * c2]])
        self.k12 = (k1, k2)
        self.c12 = (c1, c2)

    def solve(self, f):
        """Dict of complex outputs at one frequency f [Hz]."""
        w = 2 * math.pi * f
        r = -np.array([1.0, np.exp(-1j * w * (self.a + self.b) / self.speed)])   # down
        (k1, k2), (c1, c2) = self.k12, self.c12
        if self.wheels:
            kt, ct = self.kt, self.ct
            force = np.array([0, 0, (kt[0] + 1j * w * ct[0]) * r[0],
                              (kt[1] + 1j * w * ct[1]) * r[1]])
        else:   # the road moves the spring and damper bases: s = Z -+ ... - r
            p1, p2 = (k1 + 1j * w * c1) * r[0], (k2 + 1j * w * c2) * r[1]
            force = np.array([p1 + p2, -self.a * p1 + self.b * p2])
        q = linalg.solve(self.k - w * w * self.m + 1j * w * self.c, force)
        z, theta = q[0], q[1]
        wheel = (q[2], q[3]) if self.wheels else (r[0], r[1])
        out = {"bounce_acceleration": -w * w * z, "pitch_acceleration": -w * w * theta,
               "front_suspension_travel": z - self.a * theta - wheel[0],
               "rear_suspension_travel": z + self.b * theta - wheel[1]}
        if self.wheels:
            out["front_tyre_load"] = (self.kt[0] + 1j * w * self.ct[0]) * (q[2] - r[0])
            out["rear_tyre_load"] = (self.kt[1] + 1j * w * self.ct[1]) * (q[3] - r[1])
        return out

    def peaks(self):
        n = self.m.shape[0]
        state = np.block([[np.zeros((n, n)), np.eye(n)],
                          [-linalg.solve(self.m, self.k), -linalg.solve(self.m, self.c)]])
        poles = linalg.eigvals(state)
        return sorted(p.imag / (2 * math.pi) for p in poles if p.imag > 0)


def road_psd(f, speed, roughness, waviness=2.0):
    """ISO 8608 in time frequency: Gd(f/V)/V, Gd(n) = Gd(0.1) (n/0.1)^-w [m^2/Hz]."""
    return roughness * ((f / speed) / 0.1) ** -waviness / speed


def weighting(name, f):
    """|H| of ISO 2631-1 Annex A's Wk or We (docs/DYNAMICS.md), written out."""
    s = 2j * math.pi * f
    w = lambda x: 2 * math.pi * x  # noqa: E731
    w1, w2 = w(0.4), w(100.0)
    hh = 1 / (1 + math.sqrt(2) * w1 / s + (w1 / s) ** 2)
    hl = 1 / (1 + math.sqrt(2) * s / w2 + (s / w2) ** 2)
    if name == "Wk":
        w3, w4, q4, w5, q5, w6, q6 = w(12.5), w(12.5), 0.63, w(2.37), 0.91, w(3.35), 0.91
        ht = (1 + s / w3) / (1 + s / (q4 * w4) + (s / w4) ** 2)
        hs = ((w5 / w6) ** 2 * (1 + s / (q5 * w5) + (s / w5) ** 2)
              / (1 + s / (q6 * w6) + (s / w6) ** 2))
        return abs(hh * hl * ht * hs)
    w3, w4, q4 = w(1.0), w(1.0), 0.63
    return abs(hh * hl * (1 + s / w3) / (1 + s / (q4 * w4) + (s / w4) ** 2))


def quad_rms(ref, name, roughness, band=(0.5, 80.0), weight=None, seat=None):
    def power(f):
        out = ref.solve(f)
        value = (out[name] if seat is None
                 else out["bounce_acceleration"] - seat * out["pitch_acceleration"])
        scale = 1.0 if weight is None else weighting(weight, f) ** 2
        return abs(value) ** 2 * road_psd(f, ref.speed, roughness) * scale

    points = [p for p in ref.peaks() if band[0] < p < band[1]]
    # split the band at the peaks so that quad resolves each narrow one
    edges = sorted({band[0], band[1], *points})
    total = sum(integrate.quad(power, lo, hi, limit=2000, epsabs=0, epsrel=1e-10)[0]
                for lo, hi in zip(edges, edges[1:]))
    return math.sqrt(total)


async def post_ride(client, body):
    response = await client.post("/v1/ride", json=body)
    assert response.status_code == 200, response.text
    result = response.json()
    RideResponse.model_validate(result)
    return result


@pytest.mark.slow  # adaptive quadrature reference
async def test_four_dof_rms_against_adaptive_quadrature(client):
    body = ride_body(seats=[{"name": "driver", "x": 0.3}])
    result = await post_ride(client, body)
    assert result["model"] == "4-dof"
    roughness = 256e-6                                  # class C
    assert result["road"] == {"speed": 20.0, "class": "C", "roughness": roughness,
                              "waviness": 2.0}
    ref = Reference(FRONT, REAR, CAR, 20.0)
    for name in ("bounce_acceleration", "pitch_acceleration", "front_suspension_travel",
                 "rear_suspension_travel", "front_tyre_load", "rear_tyre_load"):
        assert result["rms"][name] == pytest.approx(quad_rms(ref, name, roughness), rel=5e-3)
    static_front = CAR["mass"] * G * CAR["b"] / 2.7
    assert result["rms"]["front_load_ratio"] == pytest.approx(
        result["rms"]["front_tyre_load"] / static_front, rel=1e-12)
    comfort = result["comfort"]
    vertical = quad_rms(ref, "bounce_acceleration", roughness, weight="Wk")
    pitch = quad_rms(ref, "pitch_acceleration", roughness, weight="We")
    assert comfort["vertical"] == pytest.approx(vertical, rel=5e-3)
    assert comfort["pitch"] == pytest.approx(pitch, rel=5e-3)
    assert comfort["total"] == pytest.approx(math.hypot(vertical, 0.4 * pitch), rel=5e-3)
    seat = quad_rms(ref, None, roughness, weight="Wk", seat=0.3)
    assert comfort["seats"]["driver"]["vertical"] == pytest.approx(seat, rel=5e-3)
    assert comfort["seats"]["driver"]["total"] == pytest.approx(math.hypot(seat, 0.4 * pitch),
                                                                rel=5e-3)
    # Annex C's overlapping bands (docs/DYNAMICS.md) that hold the total
    bands = [(0, 0.315, "not uncomfortable"), (0.315, 0.63, "a little uncomfortable"),
             (0.5, 1.0, "fairly uncomfortable"), (0.8, 1.6, "uncomfortable"),
             (1.25, 2.5, "very uncomfortable"), (2.0, math.inf, "extremely uncomfortable")]
    assert comfort["reaction"] == [n for lo, hi, n in bands if lo <= comfort["total"] < hi]


async def test_two_dof_moves_the_spring_bases_and_has_no_tyre_outputs(client):
    body = ride_body(two_dof(FRONT), two_dof(REAR),
                     road={"speed": 15.0, "roughness": 1e-4, "waviness": 2.0},
                     band={"low": 1.0, "high": 40.0})
    result = await post_ride(client, body)
    assert result["model"] == "2-dof"
    assert result["band"] == {"low": 1.0, "high": 40.0}
    ref = Reference(two_dof(FRONT), two_dof(REAR), CAR, 15.0)
    for name in ("bounce_acceleration", "pitch_acceleration", "front_suspension_travel"):
        assert result["rms"][name] == pytest.approx(
            quad_rms(ref, name, 1e-4, band=(1.0, 40.0)), rel=5e-3)
    for name in ("front_tyre_load", "rear_tyre_load", "front_load_ratio", "rear_load_ratio"):
        assert result["rms"][name] is None
    assert result["transmissibility"]["front_tyre_load"] is None


async def test_transmissibilities_against_a_direct_complex_solve(client):
    body = ride_body(seats=[{"name": "rear bench", "x": -0.7}],
                     frequencies={"start": 0.8, "stop": 30.0, "num": 7})
    result = await post_ride(client, body)
    f = np.geomspace(0.8, 30.0, 7)
    np.testing.assert_allclose(result["frequency"], f, rtol=1e-12)
    ref = Reference(FRONT, REAR, CAR, 20.0)
    curves = result["transmissibility"]
    for i, fi in enumerate(f):
        out = ref.solve(fi)
        for name, value in out.items():
            assert curves[name][i] == pytest.approx(abs(value), rel=1e-9)
        seat = out["bounce_acceleration"] + 0.7 * out["pitch_acceleration"]
        assert curves["seats"]["rear bench"][i] == pytest.approx(abs(seat), rel=1e-9)


async def test_wheelbase_delay_cancels_bounce_in_antiphase(client):
    """A symmetric car (a = b, equal axles) bounces on the mean of its wheels' roads:
    |1 + exp(-i w L/V)|/2 = |cos(pi f L/V)|, zero where the rear input is in antiphase,
    f L/V = 1/2. At V = 2 L f_b the bounce transmissibility at the body's bounce
    frequency f_b = sqrt(2 K/M)/(2 pi) vanishes; at V = L f_b (in phase) it does not."""
    vehicle = {**CAR, "a": 1.35, "b": 1.35}
    axle = {"stiffness": 30000.0, "damping": 2000.0}
    fb = math.sqrt(2 * 30000.0 / 1500.0) / (2 * math.pi)
    grid = {"start": fb, "stop": 2 * fb, "num": 2}
    answers = {}
    for phase, speed in (("antiphase", 2 * 2.7 * fb), ("in phase", 2.7 * fb)):
        body = ride_body(axle, axle, vehicle, road={"speed": speed, "class": "B"},
                         frequencies=grid)
        answers[phase] = (await post_ride(client, body))["transmissibility"]
    in_phase = answers["in phase"]["bounce_acceleration"][0]
    assert answers["antiphase"]["bounce_acceleration"][0] < 1e-9 * in_phase
    assert answers["antiphase"]["pitch_acceleration"][0] > 0.1
    # in phase: no pitch at all
    assert answers["in phase"]["pitch_acceleration"][0] < 1e-9 * in_phase


@pytest.mark.slow  # a figure
async def test_ride_plot(client):
    body = ride_body(seats=[{"name": "driver", "x": 0.3}])
    response = await client.post("/v1/ride", json=body, headers={"accept": "image/svg+xml"})
    assert response.status_code == 200 and response.headers["content-type"] == "image/svg+xml"
    assert ET.fromstring(response.content).tag.endswith("svg")
    assert "frequency f [Hz]" in response.text and "seat driver" in response.text
    assert "dynamic tyre load" in response.text
    png = await client.post("/v1/ride", json=body, headers={"accept": "image/png"})
    assert png.content[:8] == b"\x89PNG\r\n\x1a\n"


def _set(path, value):
    def change(body):
        *parents, last = path
        node = body
        for part in parents:
            node = node[part]
        if value is None:
            node.pop(last)
        else:
            node[last] = value
    return change


@pytest.mark.parametrize("change,loc", [
    (_set(("road", "speed"), 0.0), ["road", "speed"]),
    (_set(("road", "speed"), -5.0), ["road", "speed"]),
    (_set(("road", "class"), "J"), ["road", "class"]),
    (lambda b: b["road"].update(roughness=1e-4), ["road"]),
    (lambda b: b["road"].update(waviness=2.5), ["road"]),
    (lambda b: b.update(band={"low": 0.0, "high": 80.0}), ["band", "low"]),
    (lambda b: b.update(band={"low": 0.5, "high": 250.0}), ["band", "high"]),
    (lambda b: b.update(band={"low": 10.0, "high": 5.0}), ["band"]),
    (lambda b: b.update(frequencies={"start": 5.0, "stop": 1.0}), ["frequencies"]),
    (_set(("suspension", "front", "damping"), None), ["suspension", "front", "damping"]),
    (_set(("suspension", "rear", "damping"), 0.0), ["suspension", "rear", "damping"]),
    (_set(("suspension", "rear", "unsprung_mass"), None),
     ["suspension", "rear", "unsprung_mass"]),
    (lambda b: [b["suspension"][s].pop(k) for s in ("front", "rear")
                for k in ("unsprung_mass",)], ["suspension", "front", "tyre_stiffness"]),
    (lambda b: b.update(seats=[{"name": "x", "x": 0.1}, {"name": "x", "x": 0.2}]), []),
    (_set(("vehicle", "pitch_inertia"), None), ["vehicle"]),
])
async def test_ride_422s_name_the_field(client, change, loc):
    body = ride_body()
    change(body)
    response = await client.post("/v1/ride", json=body)
    assert response.status_code == 422, response.text
    assert response.headers["content-type"] == "application/problem+json"
    assert response.json()["errors"][0]["loc"] == ["body", *loc]


async def test_too_low_a_speed_for_the_band_is_a_422(client):
    body = ride_body(road={"speed": 0.001, "class": "A"})
    response = await client.post("/v1/ride", json=body)
    assert response.status_code == 422
    assert response.json()["errors"][0]["loc"] == ["body", "road", "speed"]
