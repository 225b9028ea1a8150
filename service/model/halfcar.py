"""The pitch-plane half car on a rough road: 4-DOF (and 2-DOF) modes and ride.

Coordinates (docs/DYNAMICS.md; z down, pitch nose-up, as everywhere):
``q = (Z, theta, z1, z2)``, body bounce and pitch at the c.g. and the front and rear
wheel (unsprung) displacements, from static. Suspension deflections
``s = T q``, ``T = [[1, -a, -1, 0], [1, b, 0, -1]]`` (compression positive), tyre
deflections ``t_i = z_i - r_i`` with ``r_i`` the road's downward displacement under
wheel ``i``. With ``Ks = [[K1, Kc], [Kc, K2]]``, ``Cs = diag(C1, C2)``,
``Kt = diag(Kt1, Kt2)``, ``Ct = diag(Ct1, Ct2)`` and ``E = [[0, 0], [0, 0], [1, 0], [0, 1]]``
(the wheel rows):

``M q'' + C q' + K q = Kr r + Cr r'``, ``M = diag(Ms, I_y, m1, m2)``,
``K = T^T Ks T + E Kt E^T``, ``C = T^T Cs T + E Ct E^T``, ``Kr = E Kt``, ``Cr = E Ct``,

``Ms = M - m1 - m2`` the sprung mass. Without unsprung masses (the 2-DOF body of
:mod:`service.model.dynamics`) the road moves the spring and damper bases:
``s = T2 q - r``, ``T2 = [[1, -a], [1, b]]``, so ``Kr = T2^T Ks`` and ``Cr = T2^T Cs``.

On a single track the rear wheel meets the front wheel's road ``L/V`` later:
``r2(t) = r1(t - L/V)``, ``r2 = exp(-i w L/V) r1`` in frequency. Frequency responses
here are per metre of road *height* (up positive), i.e. ``r1 = -1``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from service.lazy import numpy as np

from .comfort import ISO_2631_BAND, PITCH_FACTOR, comfort_reactions, weighting_response
from .dynamics import (
    Mode,
    _check_finite_modes,
    _damped_poles,
    _owners,
    _pair_modal,
    _undamped,
    ride_indices,
    sample_count,
)
from .errors import ModelInputError, parameter_name
from .params import STANDARD_GRAVITY, Axle, Body, Vehicle, check_suspension
from .road import check_speed, temporal_psd
from .springs import Linear
from .systems import body_system

__all__ = ["RideSystem", "ride_system", "ride_parameters", "ride_system_of", "HalfCarMode",
           "modes", "ride_rates",
           "frequency_response", "rms_grid", "ride", "check_band", "MAX_BAND_FREQUENCY",
           "road_displacements", "time_response", "nonlinear_time_response"]

TWO_PI = 2.0 * math.pi

#: Highest frequency a ride band may reach [Hz].
MAX_BAND_FREQUENCY = 200.0

#: Names of the four modes of the half car, as classified by :func:`modes`.
MODE_NAMES = ("bounce", "pitch", "front_wheel_hop", "rear_wheel_hop")


@dataclass(frozen=True)
class RideSystem:
    """Linear matrices of the half car about static (see the module notes).

    ``m``, ``c``, ``k`` are n x n (n = 2 or 4), ``kr``, ``cr`` n x 2 (road inputs
    ``r = (r1, r2)``, down positive). The suspension deflections are
    ``s = travel @ q + travel_road @ r``. Tyre quantities are None for the 2-DOF body.
    """

    model: str                       #: "2-dof" or "4-dof"
    m: Any
    c: Any
    k: Any
    kr: Any
    cr: Any
    travel: Any                   #: 2 x n [-, m/rad]
    travel_road: Any              #: 2 x 2 [-]
    a: float                         #: c.g. to front axle [m]
    b: float                         #: c.g. to rear axle [m]
    mass: float                      #: whole vehicle M [kg]
    tyre_stiffness: tuple | None     #: (Kt1, Kt2) [N/m]
    tyre_damping: tuple | None       #: (Ct1, Ct2) [N s/m]

    @property
    def wheelbase(self) -> float:
        """L = a + b [m]."""
        return self.a + self.b


def _positive(value, loc, what) -> None:
    if not (value is not None and math.isfinite(value) and value > 0):
        raise ModelInputError(f"{what} must be a finite number > 0", parameter=parameter_name(loc))


def ride_system(*, mass, pitch_inertia, a, b, front_stiffness, rear_stiffness,
                coupling_stiffness=0.0, front_damping=0.0, rear_damping=0.0,
                front_tyre_stiffness=None, rear_tyre_stiffness=None,
                front_tyre_damping=0.0, rear_tyre_damping=0.0,
                front_unsprung_mass=None, rear_unsprung_mass=None) -> RideSystem:
    """Matrices of the 4-DOF half car, or of the 2-DOF body without unsprung masses.

    Parameters
    ----------
    mass : float
        Whole vehicle mass M [kg] (sprung plus unsprung).
    pitch_inertia : float
        Pitch moment of inertia of the sprung body about its c.g. I_y [kg m^2].
    a, b : float
        Distances from the c.g. to the front and rear axles [m] (the sprung c.g. is
        taken at the same place).
    front_stiffness, rear_stiffness, coupling_stiffness : float
        Suspension rates K1, K2 and Kc at the wheels [N/m] (Kc = 0 conventional).
    front_damping, rear_damping : float
        Suspension damping C1, C2 [N s/m].
    front_tyre_stiffness, rear_tyre_stiffness : float, optional
        Tyre rates Kt1, Kt2 [N/m]; required with unsprung masses, refused without.
    front_tyre_damping, rear_tyre_damping : float
        Tyre damping Ct1, Ct2 [N s/m].
    front_unsprung_mass, rear_unsprung_mass : float, optional
        Unsprung mass of each axle's wheels m1, m2 [kg]; both or neither.

    Returns
    -------
    RideSystem
        ``model`` "4-dof" with unsprung masses, else "2-dof".
    """
    front, rear = ("suspension", "front"), ("suspension", "rear")
    _positive(mass, ("vehicle", "mass"), "the vehicle mass")
    _positive(pitch_inertia, ("vehicle", "pitch_inertia"), "pitch_inertia")
    check_suspension(front_stiffness, rear_stiffness, coupling_stiffness)
    for loc, value in (((*front, "damping"), front_damping), ((*rear, "damping"), rear_damping),
                       ((*front, "tyre_damping"), front_tyre_damping),
                       ((*rear, "tyre_damping"), rear_tyre_damping)):
        if not (math.isfinite(value) and value >= 0):
            raise ModelInputError("damping must be a finite number >= 0",
                                  parameter=parameter_name(loc))
    ks = np.array([[front_stiffness, coupling_stiffness],
                   [coupling_stiffness, rear_stiffness]], dtype=float)
    cs = np.diag([float(front_damping), float(rear_damping)])
    if (front_unsprung_mass is None) != (rear_unsprung_mass is None):
        missing = front if front_unsprung_mass is None else rear
        raise ModelInputError("unsprung_mass must be given on both axles or on neither",
                              parameter=parameter_name((*missing, "unsprung_mass")))
    if front_unsprung_mass is None:
        for side, kt in ((front, front_tyre_stiffness), (rear, rear_tyre_stiffness)):
            if kt is not None:
                raise ModelInputError("tyre_stiffness in dynamics needs unsprung_mass on "
                                      "both axles (the 4-DOF half car)",
                                      parameter=parameter_name((*side, "tyre_stiffness")))
        body = body_system(Vehicle(Body(a, b, 0.0, mass, pitch_inertia),
                                   Axle(Linear(front_stiffness), damping=front_damping),
                                   Axle(Linear(rear_stiffness), damping=rear_damping),
                                   coupling_stiffness))
        m, c, k = body.mass, body.damping, body.stiffness
        t2 = np.array([[1.0, -a], [1.0, b]])
        return RideSystem("2-dof", m, c, k, t2.T @ ks, t2.T @ cs, t2, -np.eye(2),
                          float(a), float(b), float(mass), None, None)
    for side, value, what in ((front, front_unsprung_mass, "unsprung_mass"),
                              (rear, rear_unsprung_mass, "unsprung_mass"),
                              (front, front_tyre_stiffness, "tyre_stiffness"),
                              (rear, rear_tyre_stiffness, "tyre_stiffness")):
        _positive(value, (*side, what), what)
    sprung = mass - front_unsprung_mass - rear_unsprung_mass
    if not sprung > 0:
        raise ModelInputError("the unsprung masses must be less than the vehicle mass",
                              parameter=parameter_name((*front, "unsprung_mass")))
    t = np.array([[1.0, -a, -1.0, 0.0], [1.0, b, 0.0, -1.0]])
    wheels = np.array([[0.0, 0.0], [0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    kt = np.diag([float(front_tyre_stiffness), float(rear_tyre_stiffness)])
    ct = np.diag([float(front_tyre_damping), float(rear_tyre_damping)])
    m = np.diag([float(sprung), float(pitch_inertia), float(front_unsprung_mass),
                 float(rear_unsprung_mass)])
    k = t.T @ ks @ t + wheels @ kt @ wheels.T
    c = t.T @ cs @ t + wheels @ ct @ wheels.T
    return RideSystem("4-dof", m, c, k, wheels @ kt, wheels @ ct, t, np.zeros((2, 2)),
                      float(a), float(b), float(mass),
                      (float(front_tyre_stiffness), float(rear_tyre_stiffness)),
                      (float(front_tyre_damping), float(rear_tyre_damping)))


def ride_parameters(vehicle: Vehicle) -> dict:
    """The keyword parameters of :func:`ride_system` for a typed ``vehicle`` (one point).

    Springs enter with their static rate (``spring.static_rate``: a spring curve's mean
    slope of the segments that meet at 0), stops and geometry are left out: these are
    the equations linearised about static.

    Parameters
    ----------
    vehicle : :class:`service.model.params.Vehicle`
        The body (mass M of the whole vehicle [kg], pitch inertia I_y of the sprung
        body [kg m^2]) and its axles.

    Returns
    -------
    dict
        ``mass``, ``pitch_inertia``, ``a``, ``b``, ``front_stiffness``,
        ``rear_stiffness``, ``coupling_stiffness``, and each axle's ``damping``,
        ``tyre_stiffness``, ``tyre_damping`` and ``unsprung_mass`` prefixed by
        ``front_`` or ``rear_``.
    """
    body = vehicle.body
    parameters = {"mass": body.mass, "pitch_inertia": body.pitch_inertia, "a": body.a,
                  "b": body.b, "coupling_stiffness": vehicle.coupling_stiffness}
    for side in ("front", "rear"):
        axle = getattr(vehicle, side)
        parameters.update({f"{side}_stiffness": axle.spring.static_rate,
                           f"{side}_damping": axle.damping,
                           f"{side}_tyre_stiffness": axle.tyre_stiffness,
                           f"{side}_tyre_damping": axle.tyre_damping,
                           f"{side}_unsprung_mass": axle.unsprung_mass})
    return parameters


def ride_system_of(vehicle: Vehicle) -> RideSystem:
    """:func:`ride_system` of a typed ``vehicle`` (:func:`ride_parameters`)."""
    return ride_system(**ride_parameters(vehicle))


@dataclass
class HalfCarMode(Mode):
    """One vibration mode of the half car: a body :class:`Mode` plus the wheels.

    ``shape`` is ``{bounce [m], pitch [rad], front_wheel [m], rear_wheel [m]}`` and
    ``wheels`` ``(front, rear)`` [m] in the same scale: body modes scaled to bounce 1
    (pitch 1 for a pure pitch), wheel-hop modes to their own wheel 1. ``body_energy``
    is the body's share of the mode's
    kinetic energy [-].
    """

    wheels: tuple[float, float] = (0.0, 0.0)
    body_energy: float = 1.0


def modes(**parameters) -> list[HalfCarMode]:
    """The four modes of the 4-DOF half car, by rising undamped frequency.

    Takes the parameters of :func:`ride_system` (with unsprung masses). Undamped
    frequencies and shapes solve ``(K - w^2 M) phi = 0``; damping ratios and damped
    frequencies come from the damped poles, assigned to the modes as in
    :func:`service.model.dynamics.modes`. The two modes with the largest body share
    of kinetic energy (``Ms Z^2 + I_y theta^2`` over ``phi^T M phi``) are the body modes,
    the one whose node lies farther from the c.g. ``bounce`` and the other ``pitch``; of
    the wheel modes, the one with more front-wheel energy is ``front_wheel_hop``.

    Returns
    -------
    list of HalfCarMode
    """
    system = ride_system(**parameters)
    if system.model != "4-dof":
        raise ModelInputError("the 4-DOF modes need unsprung_mass and tyre_stiffness on "
                              "both axles", parameter="front.unsprung_mass")
    with np.errstate(all="ignore"):
        result = _modes(system)
    _check_finite_modes([*result])
    return result


def _modes(system: RideSystem) -> list[HalfCarMode]:
    m, c, k = system.m, system.c, system.k
    omega, shapes = _undamped(m, k)
    undamped = not np.any(c)
    if not undamped:
        poles, vectors = _damped_poles(m, c, k)
        owner = _owners(m, shapes, vectors, poles)
    mass_diag = np.diag(m)
    energy = mass_diag[:, None] * shapes**2
    body_share = (energy[0] + energy[1]) / energy.sum(axis=0)
    body = np.sort(np.argsort(-body_share)[:2])
    wheel = [i for i in range(4) if i not in body]
    front_hop = wheel[0] if energy[2, wheel[0]] >= energy[2, wheel[1]] else wheel[1]
    result = []
    for i in range(4):
        phi = shapes[:, i]
        if i in body:
            scale = phi[0] if abs(phi[0]) >= 1e-12 * abs(phi[1]) else phi[1]
        else:
            scale = phi[2] if i == front_hop else phi[3]
        phi = phi / scale
        pure_bounce = abs(phi[1]) * system.wheelbase <= 1e-12 * abs(phi[0])
        node = None if pure_bounce else float(phi[0] / phi[1])
        if undamped:
            wn, zeta, wd = omega[i], 0.0, omega[i]
        else:
            wn, zeta, wd = _pair_modal(poles[owner == i])
        result.append(HalfCarMode("", float(omega[i] / TWO_PI), float(zeta), float(wd / TWO_PI),
                                  {"bounce": float(phi[0]), "pitch": float(phi[1]),
                                   "front_wheel": float(phi[2]), "rear_wheel": float(phi[3])},
                                  node,
                                  (float(phi[2]), float(phi[3])), float(body_share[i])))
    far = [math.inf if result[i].node is None else abs(result[i].node) for i in body]
    bounce = body[0] if far[0] >= far[1] else body[1]
    for i in range(4):
        if i in body:
            result[i].name = "bounce" if i == bounce else "pitch"
        else:
            result[i].name = "front_wheel_hop" if i == front_hop else "rear_wheel_hop"
    return result


def ride_rates(**parameters) -> dict:
    """Ride rates, wheel-hop frequencies and Olley's ride indices of the 4-DOF car.

    Takes the parameters of :func:`ride_system` (with unsprung masses).

    Returns
    -------
    dict
        ``front_ride_rate``, ``rear_ride_rate``: suspension and tyre in series,
        ``K Kt/(K + Kt)`` [N/m], ``K`` the axle's rate in bounce (``K1 + Kc``,
        ``K2 + Kc``); ``front_hop_frequency``, ``rear_hop_frequency``:
        ``sqrt((K_i + Kt_i)/m_i)/(2 pi)`` [Hz], the wheel bouncing between its spring
        (direct rate K1 or K2, the body held still) and its tyre; and the entries of
        :func:`service.model.dynamics.ride_indices` computed with the ride rates on the
        sprung mass ``Ms`` (``front_frequency``, ``rear_frequency`` [Hz],
        ``pitch_to_bounce_ratio`` of the 4-DOF modes, ``dynamic_index`` ``I_y/(Ms a b)``).
    """
    system = ride_system(**parameters)
    if system.model != "4-dof":
        raise ModelInputError("ride rates need unsprung_mass and tyre_stiffness on both axles",
                              parameter="front.unsprung_mass")
    p = parameters
    kc = p.get("coupling_stiffness", 0.0)
    assert system.tyre_stiffness is not None and system.tyre_damping is not None
    kt1, kt2 = system.tyre_stiffness
    k1, k2 = p["front_stiffness"] + kc, p["rear_stiffness"] + kc
    rate1, rate2 = k1 * kt1 / (k1 + kt1), k2 * kt2 / (k2 + kt2)
    hop1 = math.sqrt((p["front_stiffness"] + kt1) / p["front_unsprung_mass"]) / TWO_PI
    hop2 = math.sqrt((p["rear_stiffness"] + kt2) / p["rear_unsprung_mass"]) / TWO_PI
    sprung = Vehicle(Body(p["a"], p["b"], 0.0, float(system.m[0, 0]), p["pitch_inertia"]),
                     Axle(Linear(rate1)), Axle(Linear(rate2)))
    indices = ride_indices(sprung, list(modes(**parameters)))
    if not all(math.isfinite(x) for x in (rate1, rate2, hop1, hop2)):
        raise ModelInputError("the inputs are of a magnitude that makes the ride rates "
                              "overflow to non-finite numbers; use physical values")
    return {"front_ride_rate": rate1, "rear_ride_rate": rate2,
            "front_hop_frequency": hop1, "rear_hop_frequency": hop2, **indices}


def check_band(low, high) -> None:
    """Raise :class:`ModelInputError` unless ``0 < low < high <= 200`` [Hz]."""
    if not (math.isfinite(low) and 0 < low <= MAX_BAND_FREQUENCY):
        raise ModelInputError(f"the band's low frequency must be in (0, "
                              f"{MAX_BAND_FREQUENCY:g}] Hz", parameter="band.low")
    if not (math.isfinite(high) and low < high <= MAX_BAND_FREQUENCY):
        raise ModelInputError(f"the band's high frequency must be above low and at most "
                              f"{MAX_BAND_FREQUENCY:g} Hz", parameter="band.high")


def _check_damped(system, parameters) -> object:
    """The damped poles [rad/s], after checking that the ride is damped.

    Both suspensions need damping (the body modes take theirs from it), and every pole
    must lie left of the imaginary axis: an undamped mode's response to the road is
    unbounded. :class:`ModelInputError` naming the damping otherwise.
    """
    for side in ("front", "rear"):
        if not parameters.get(f"{side}_damping", 0.0) > 0:
            raise ModelInputError("the ride on a rough road needs suspension damping > 0 "
                                  "on both axles",
                                  parameter=parameter_name(("suspension", side, "damping")))
    poles, _ = _damped_poles(system.m, system.c, system.k)
    if not np.all(poles.real < -1e-9 * np.abs(poles)):
        raise ModelInputError("the ride on a rough road needs damping: a mode of the car is "
                              "undamped, so its response to the road is unbounded",
                              parameter="")
    return poles


def _response(system, frequency, speed, seats=None) -> dict:
    """Complex responses per metre of road height at ``frequency`` [Hz] (see
    :func:`frequency_response`)."""
    f = np.asarray(frequency, dtype=float)
    w = TWO_PI * f
    iw = 1j * w
    delay = system.wheelbase / speed
    road = -np.stack([np.ones_like(iw), np.exp(-iw * delay)], axis=-1)     # r per height
    dynamic = (system.k[None] - (w**2)[:, None, None] * system.m[None]
               + iw[:, None, None] * system.c[None])
    forcing = (system.kr[None] + iw[:, None, None] * system.cr[None]) @ road[..., None]
    q = np.linalg.solve(dynamic, forcing)[..., 0]
    acceleration = -(w**2)[:, None] * q[:, :2]
    travel = q @ system.travel.T + road @ system.travel_road.T
    out = {"bounce_acceleration": acceleration[:, 0], "pitch_acceleration": acceleration[:, 1],
           "front_suspension_travel": travel[:, 0], "rear_suspension_travel": travel[:, 1],
           "front_tyre_load": None, "rear_tyre_load": None}
    if system.model == "4-dof":
        tyre = q[:, 2:4] - road
        for i, side in enumerate(("front", "rear")):
            out[f"{side}_tyre_load"] = (system.tyre_stiffness[i]
                                        + iw * system.tyre_damping[i]) * tyre[:, i]
    out["seats"] = {name: acceleration[:, 0] - x * acceleration[:, 1]
                    for name, x in (seats or {}).items()}
    return out


def frequency_response(*, frequency, speed, seats=None, **parameters) -> dict:
    """Complex frequency responses of the half car to the road, wheelbase delay included.

    Parameters
    ----------
    frequency : array
        Frequencies f [Hz], > 0.
    speed : float
        Forward speed V [m/s], > 0: the rear wheel's road lags by ``L/V``.
    seats : dict, optional
        Seat name -> position x forward of the c.g. [m].
    **parameters
        Those of :func:`ride_system`.

    Returns
    -------
    dict
        Per metre of road height under the front wheel (up positive), in the model's
        signs (down positive, nose-up positive): ``bounce_acceleration`` Z'' [m/s^2 per m],
        ``pitch_acceleration`` theta'' [rad/s^2 per m], ``front_suspension_travel``,
        ``rear_suspension_travel`` (compression) [m per m], ``front_tyre_load``,
        ``rear_tyre_load`` (the tyre's dynamic load, more load positive) [N per m], None
        for the 2-DOF body; ``seats``: name -> vertical acceleration ``Z'' - x theta''``
        [m/s^2 per m]. Complex arrays the shape of ``frequency``.
    """
    check_speed(speed)
    return _response(ride_system(**parameters), frequency, speed, seats)


def rms_grid(system, speed, band, poles=None):
    """The internal frequency grid [Hz] on which :func:`ride` integrates its rms values.

    The union of a log-spaced grid (1 % steps), about each lightly damped pole
    ``s = -sigma +/- i w_d`` a grid ``f_d + (sigma/2 pi) sinh(u)`` out to 200 half-power
    half-widths with steps of 0.1 of one at the peak, and, where the wheelbase filter
    ``exp(-i w L/V)`` turns faster than the log grid follows, a uniform grid of 24
    points per period ``V/L``. The trapezoidal rule on it is within 0.5 % of the
    exact integral (tests compare it with adaptive quadrature).
    """
    low, high = band
    parts = [np.geomspace(low, high, int(math.ceil(math.log(high / low) / math.log(1.01))) + 1)]
    if poles is None:
        poles = _damped_poles(system.m, system.c, system.k)[0]
    u = np.sinh(np.linspace(-math.asinh(200.0), math.asinh(200.0), 121))
    for s in poles[poles.imag > 0]:
        parts.append(s.imag / TWO_PI + (-s.real / TWO_PI) * u)
    step = speed / (24.0 * system.wheelbase)
    start = max(low, 100.0 * step)                   # where 1 % of f exceeds the step
    if start < high:
        count = int(math.ceil((high - start) / step)) + 1
        if count > 400_000:
            raise ModelInputError("the speed is too low for the band: the wheelbase delay "
                                  "makes the response too fine to integrate",
                                  parameter="road.speed")
        parts.append(np.linspace(start, high, count))
    grid = np.unique(np.concatenate(parts))
    return grid[(grid >= low) & (grid <= high)]


def ride(*, speed, roughness, waviness=2.0, band=ISO_2631_BAND, seats=None,
         frequency=None, **parameters) -> dict:
    """Ride of the half car on an ISO 8608 road: transmissibilities, rms, comfort.

    Every rms is ``sqrt(integral |H(f)|^2 G(f) df)`` over ``band``, with
    ``G(f) = Gd(f/V)/V`` the road's PSD (:func:`service.model.road.temporal_psd`), on
    the grid of :func:`rms_grid`. The comfort values weight the acceleration with
    ISO 2631-1's Wk (vertical) and We (pitch): ``sqrt(integral |W|^2 |H|^2 G df)``.

    Parameters
    ----------
    speed : float
        Forward speed V [m/s], > 0.
    roughness : float
        Gd(n0) at n0 = 0.1 cycles/m [m^3] (:data:`service.model.road.ISO_8608_CLASSES`).
    waviness : float
        w [-].
    band : tuple of float
        ``(low, high)`` of the rms integrals [Hz], ``0 < low < high <= 200``.
    seats : dict, optional
        Seat name -> x forward of the c.g. [m].
    frequency : array, optional
        Frequencies [Hz] at which to return the transmissibilities.
    **parameters
        Those of :func:`ride_system`; the ride needs damping.

    Returns
    -------
    dict
        ``model``; ``frequency`` [Hz] and ``transmissibility`` (the magnitudes of
        :func:`frequency_response` there, with ``seats``), when ``frequency`` is given;
        ``rms``: ``bounce_acceleration`` [m/s^2], ``pitch_acceleration`` [rad/s^2],
        ``front_suspension_travel``, ``rear_suspension_travel`` [m],
        ``front_tyre_load``, ``rear_tyre_load`` [N] and ``front_load_ratio``,
        ``rear_load_ratio`` (over the static axle loads ``M g b/L``, ``M g a/L``) [-],
        the tyre entries None for the 2-DOF body; ``comfort``: ``vertical`` (Wk at the
        c.g.) [m/s^2], ``pitch`` (We) [rad/s^2], ``total``
        ``sqrt(vertical^2 + (0.4 pitch)^2)`` [m/s^2], ``reaction`` (ISO 2631-1 Annex C)
        and ``seats``: name -> ``{vertical, total, reaction}``.
    """
    check_speed(speed)
    check_band(*band)
    if not (math.isfinite(roughness) and roughness > 0):
        raise ModelInputError("the road roughness Gd(n0) must be > 0 [m^3]",
                              parameter="road.roughness")
    if not math.isfinite(waviness):
        raise ModelInputError("the road waviness must be finite", parameter="road.waviness")
    for name, x in (seats or {}).items():
        if not math.isfinite(x):
            raise ModelInputError(f"seat {name!r}: x must be finite [m]", parameter="seats")
    system = ride_system(**parameters)
    poles = _check_damped(system, parameters)
    grid = rms_grid(system, speed, band, poles)
    road = temporal_psd(grid, speed, roughness, waviness)
    h = _response(system, grid, speed, seats)

    def rms(values, weight=None):
        power = np.abs(values) ** 2 * road
        if weight is not None:
            power = power * np.abs(weight) ** 2
        return float(math.sqrt(np.trapezoid(power, grid)))

    names = ("bounce_acceleration", "pitch_acceleration", "front_suspension_travel",
             "rear_suspension_travel", "front_tyre_load", "rear_tyre_load")
    values = {name: None if h[name] is None else rms(h[name]) for name in names}
    weight = system.mass * STANDARD_GRAVITY
    static = {"front": weight * system.b / system.wheelbase,
              "rear": weight * system.a / system.wheelbase}
    for side in ("front", "rear"):
        load = values[f"{side}_tyre_load"]
        values[f"{side}_load_ratio"] = None if load is None else load / static[side]
    wk, we = weighting_response("Wk", grid), weighting_response("We", grid)
    vertical = rms(h["bounce_acceleration"], wk)
    pitch = rms(h["pitch_acceleration"], we)
    total = math.hypot(vertical, PITCH_FACTOR * pitch)
    seat_comfort = {}
    for name, response in h["seats"].items():
        seat_vertical = rms(response, wk)
        seat_total = math.hypot(seat_vertical, PITCH_FACTOR * pitch)
        seat_comfort[name] = {"vertical": seat_vertical, "total": seat_total,
                              "reaction": comfort_reactions(seat_total)}
    numbers = [vertical, pitch, *(v for v in values.values() if v is not None),
               *(c["vertical"] for c in seat_comfort.values())]
    if not all(math.isfinite(x) for x in numbers):
        raise ModelInputError("the inputs are of a magnitude that makes the ride overflow to "
                              "non-finite numbers; use physical values")
    result = {"model": system.model, "rms": values,
              "comfort": {"vertical": vertical, "pitch": pitch, "total": total,
                          "reaction": comfort_reactions(total), "seats": seat_comfort}}
    if frequency is not None:
        curves = _response(system, frequency, speed, seats)
        result["frequency"] = np.asarray(frequency, dtype=float)
        magnitudes: dict[str, Any] = {
            name: (value if value is None else np.abs(value)) if name != "seats"
            else {seat: np.abs(v) for seat, v in value.items()}
            for name, value in curves.items()}
        result["transmissibility"] = magnitudes
        arrays = [v for k, v in magnitudes.items() if k != "seats"]
        arrays += list(magnitudes["seats"].values())
        if not all(np.all(np.isfinite(v)) for v in arrays if v is not None):
            raise ModelInputError("the inputs are of a magnitude that makes the "
                                  "transmissibilities overflow; use physical values")
    return result


def road_displacements(time, speed, wheelbase, height):
    """Road displacement under each wheel, down positive, from a profile of distance.

    The front wheel is at distance ``V t`` and the rear wheel ``L`` behind it, so
    ``r1 = -height(V t)`` and ``r2 = -height(V t - L)``.

    Parameters
    ----------
    time : array
        Times t [s].
    speed : float
        Forward speed V [m/s], > 0.
    wheelbase : float
        L [m].
    height : callable
        Road height [m], up positive, as a function of distance [m] (numpy arrays in and
        out), e.g. :func:`service.model.road.cosine_bump` with its shape bound.

    Returns
    -------
    numpy.ndarray
        ``(len(time), 2)``: ``r1``, ``r2`` [m].
    """
    check_speed(speed)
    x = speed * np.asarray(time, dtype=float)
    return -np.stack([height(x), height(x - wheelbase)], axis=-1)


def _split_step(aug, x, start, end, points, inputs, rates, profile_time, profile_scale):
    """The state at ``end`` from ``x`` at ``start`` [s], the force scale following its
    profile exactly through the ``points`` inside the interval, the road its samples'
    straight line (``inputs``, ``rates`` at ``start``)."""
    from scipy.linalg import expm

    size = x.size
    edges = [start, *sorted(points), end]
    for t0, t1 in zip(edges, edges[1:]):
        s0, s1 = np.interp([t0, t1], profile_time, profile_scale)
        road = inputs[:2] + rates[:2] * (t0 - start)
        z = np.concatenate([x, road, [s0], rates[:2], [(s1 - s0) / (t1 - t0)]])
        x = (expm(aug * (t1 - t0)) @ z)[:size]
    return x


def time_response(*, duration, time_step, road=None, force_scale=None, force_profile=None,
                  cg_height=0.0, front_force=0.0, rear_force=0.0, front_derivative=0.0,
                  rear_derivative=0.0, **parameters) -> dict:
    """Response of the linear half car from rest to a road and a longitudinal force.

    ``M q'' + C q' + K q = Kr r(t) + Cr r'(t) + Q s(t)``: ``r`` the road under the wheels,
    ``Q`` the generalized force of the full longitudinal force (virtual work,
    ``Q = T^T (Fx1 D1, Fx2 D2) + (0, Fx h, 0, 0)``: the geometry forces act on the
    suspension deflections, the load-transfer moment on pitch) and ``s`` its scale.
    The inputs are linear between samples (first-order hold); the state, augmented with
    each input and its rate over the step, evolves exactly by one matrix exponential
    ``expm(A h)`` (as :func:`service.model.dynamics.time_response` does for its ramp),
    so there is no integration error for such inputs. A smooth road sampled at ``h``
    is followed to ``O(h^2)`` of its curvature.

    Parameters
    ----------
    duration, time_step : float
        Length of the run and sample interval h [s].
    road : array, optional
        ``(samples, 2)`` road displacements ``r1``, ``r2`` [m], down positive, at the
        sample times (:func:`road_displacements`); level road by default.
    force_scale : array, optional
        Scale s of the longitudinal force at the sample times [-] (a ramp, a tabulated
        profile); 1 throughout by default.
    force_profile : tuple of arrays, optional
        Instead of ``force_scale``: ``(times [s], scales [-])``, the scale linear between
        points and held beyond them (``numpy.interp``). Sample intervals that hold a
        point of the profile are split there, so the response is exact for it whatever
        the time step (a ramp's end between two samples, say).
    cg_height : float
        Height h of the c.g. [m].
    front_force, rear_force : float
        Longitudinal axle forces Fx1, Fx2 at scale 1 [N], negative when braking.
    front_derivative, rear_derivative : float
        Suspension derivatives D1, D2 [-].
    **parameters
        Those of :func:`ride_system`.

    Returns
    -------
    dict
        ``model``; ``time`` [s]; ``bounce`` Z [m], ``pitch`` theta [rad],
        ``bounce_acceleration`` [m/s^2], ``pitch_acceleration`` [rad/s^2];
        ``front``, ``rear``: ``suspension_deflection`` (compression) [m], and for the
        4-DOF car ``wheel`` (displacement, down positive) [m] and ``tyre_load_change``
        (``Kt t + Ct t'``, more load positive) [N], else None.
    """
    from scipy.linalg import expm

    system = ride_system(**parameters)
    n = system.m.shape[0]
    if not (math.isfinite(time_step) and time_step > 0):
        raise ModelInputError("time_step must be > 0 [s]", parameter="simulation.time_step")
    if not (math.isfinite(duration) and duration >= 0):
        raise ModelInputError("duration must be >= 0 [s]", parameter="simulation.duration")
    count = sample_count(duration, time_step)
    time = np.arange(count) * time_step
    r = np.zeros((count, 2)) if road is None else np.asarray(road, dtype=float)
    if r.shape != (count, 2):
        raise ModelInputError(f"the road needs ({count}, 2) samples", parameter="road")
    splits: dict[int, list] = {}
    if force_profile is not None:
        if force_scale is not None:
            raise ModelInputError("give force_scale or force_profile, not both",
                                  parameter="simulation.force_profile")
        profile_time, profile_scale = (np.asarray(v, dtype=float) for v in force_profile)
        force_scale = np.interp(time, profile_time, profile_scale)
        for t in profile_time[(profile_time > 0) & (profile_time < time[-1])]:
            i = int(t // time_step)
            if min(t - time[i], time[min(i + 1, count - 1)] - t) > 1e-9 * time_step:
                splits.setdefault(i, []).append(float(t))
    if force_scale is None:
        force_scale = np.ones(count)
    scale = np.asarray(force_scale, dtype=float)
    if scale.shape != (count,):
        raise ModelInputError(f"the force scale needs {count} samples",
                              parameter="simulation.force_profile")
    g = np.array([front_force * front_derivative, rear_force * rear_derivative])
    q_force = system.travel.T @ g
    q_force[1] += (front_force + rear_force) * cg_height
    m_inv = np.linalg.inv(system.m)
    inputs = np.column_stack([r, scale])                          # u = (r1, r2, s)
    rates = np.zeros_like(inputs)
    rates[:-1] = np.diff(inputs, axis=0) / time_step              # u' over each step
    if count > 1:
        rates[-1] = rates[-2]
    b_u = m_inv @ np.column_stack([system.kr, q_force])           # q'' per u
    b_du = m_inv @ np.column_stack([system.cr, np.zeros(n)])      # q'' per u'
    size = 2 * n + 6
    aug = np.zeros((size, size))
    aug[:n, n:2 * n] = np.eye(n)
    aug[n:2 * n, :n] = -m_inv @ system.k
    aug[n:2 * n, n:2 * n] = -m_inv @ system.c
    aug[n:2 * n, 2 * n:2 * n + 3] = b_u
    aug[n:2 * n, 2 * n + 3:] = b_du
    aug[2 * n:2 * n + 3, 2 * n + 3:] = np.eye(3)
    step = expm(aug * time_step)
    phi, gamma = step[:2 * n, :2 * n], step[:2 * n, 2 * n:]
    forced = np.column_stack([inputs, rates]) @ gamma.T           # input part of each step
    states = np.empty((count, 2 * n))
    x = np.zeros(2 * n)
    states[0] = x
    for i in range(1, count):
        if i - 1 in splits:
            x = _split_step(aug, x, time[i - 1], time[i], splits[i - 1], inputs[i - 1],
                            rates[i - 1], profile_time, profile_scale)
        else:
            x = phi @ x + forced[i - 1]
        states[i] = x
    if not np.all(np.isfinite(states)):
        raise ModelInputError("the time response overflowed; use physical values",
                              parameter="simulation")
    q, dq = states[:, :n], states[:, n:]
    ddq = (-q @ system.k.T - dq @ system.c.T) @ m_inv.T + inputs @ b_u.T + rates @ b_du.T
    travel = q @ system.travel.T + r @ system.travel_road.T
    result = {"model": system.model, "time": time, "bounce": q[:, 0], "pitch": q[:, 1],
              "bounce_acceleration": ddq[:, 0], "pitch_acceleration": ddq[:, 1]}
    for i, side in enumerate(("front", "rear")):
        series = {"suspension_deflection": travel[:, i], "wheel": None, "tyre_load_change": None}
        if system.tyre_stiffness is not None and system.tyre_damping is not None:
            series["wheel"] = q[:, 2 + i]
            series["tyre_load_change"] = (system.tyre_stiffness[i] * (q[:, 2 + i] - r[:, i])
                                          + system.tyre_damping[i] * (dq[:, 2 + i] - rates[:, i]))
        result[side] = series
    return result


#: Relative and absolute tolerances of the nonlinear integration [-, m or rad].
NONLINEAR_RTOL, NONLINEAR_ATOL = 1e-10, 1e-13
#: Most integration segments (stop contacts and kinks) of one nonlinear run.
MAX_SEGMENTS = 10_000


def nonlinear_time_response(vehicle: Vehicle, *, duration, time_step, road=None,
                            force_profile=None, front_force=0.0, rear_force=0.0) -> dict:
    """Response of the half car with spring curves, stops or derivative curves.

    The equations of docs/DYNAMICS.md with the springs' forces
    ``S_1 = spring_1(s_1) + Kc s_2``, ``S_2 = spring_2(s_2) + Kc s_1`` (stops included)
    and the geometry forces ``g_i = Fx_i s(t) D_i(s_i)``, integrated by
    :func:`scipy.integrate.solve_ivp` (DOP853, relative tolerance
    :data:`NONLINEAR_RTOL`). Every kink of a spring, stop or derivative curve is an
    event: the integration stops at the contact and restarts from it, so no step
    straddles a kink; so do the inputs' kinks (the road's samples where its slope
    changes, the force profile's points).

    Parameters
    ----------
    vehicle : :class:`service.model.params.Vehicle`
        One vehicle, mass and pitch inertia known.
    duration, time_step : float
        Length of the run and sample interval [s].
    road : array, optional
        ``(samples, 2)`` road displacements [m], down positive, at the sample times,
        linear between them; level by default.
    force_profile : tuple of arrays, optional
        ``(times [s], scales [-])`` of the longitudinal force, linear between points and
        held beyond; the full force throughout by default.
    front_force, rear_force : float
        Longitudinal axle forces Fx1, Fx2 at scale 1 [N].

    Returns
    -------
    dict
        As :func:`time_response`, each axle's series with ``stop_force`` [N] (bump > 0,
        rebound < 0).
    """
    from scipy.integrate import solve_ivp

    system = ride_system_of(vehicle)
    count = sample_count(duration, time_step)
    time = np.arange(count) * time_step
    r = np.zeros((count, 2)) if road is None else np.asarray(road, dtype=float)
    rates = np.zeros_like(r)
    if count > 1:
        rates[:-1] = np.diff(r, axis=0) / time_step
        rates[-1] = rates[-2]
    profile_time, profile_scale = (np.asarray(v, dtype=float)
                                   for v in (force_profile or ([0.0], [1.0])))
    body = vehicle.body
    a, b, height = float(body.a), float(body.b), float(body.cg_height)
    axles = (vehicle.front, vehicle.rear)
    springs = [axle.spring for axle in axles]
    geometry = [axle.geometry for axle in axles]
    damping = [float(axle.damping) for axle in axles]
    kc = float(vehicle.coupling_stiffness)
    wheels = system.model == "4-dof"
    masses = np.diag(system.m)
    kt = system.tyre_stiffness or (0.0, 0.0)
    ct = system.tyre_damping or (0.0, 0.0)
    fx1, fx2 = float(front_force), float(rear_force)
    n = masses.size
    end_time = float(time[-1])
    kinks = [float(t) for t in profile_time if 0 < t < end_time]
    turns = np.flatnonzero(np.any(np.diff(rates[:-1], axis=0) != 0, axis=1)) + 1
    bounds = np.unique(np.concatenate([[0.0, end_time], time[turns], kinks]))

    def span_inputs(start, stop):
        """Road (value at ``start``, rate) and force scale (value, rate) over a span."""
        i = min(int(0.5 * (start + stop) // time_step), count - 1)
        road0 = r[i] + rates[i] * (start - time[i])
        s0, s1 = np.interp([start, stop], profile_time, profile_scale)
        return road0, rates[i], s0, (s1 - s0) / (stop - start)

    def deflections(t, y, start, road0, road_rate):
        q, dq = y[:n], y[n:]
        if wheels:
            base, base_rate = q[2:4], dq[2:4]
        else:
            base, base_rate = road0 + road_rate * (t - start), road_rate
        s = np.array([q[0] - a * q[1], q[0] + b * q[1]]) - base
        ds = np.array([dq[0] - a * dq[1], dq[0] + b * dq[1]]) - base_rate
        return s, ds

    def accelerations(t, y, start, road0, road_rate, s0, scale_rate):
        s, ds = deflections(t, y, start, road0, road_rate)
        scale = s0 + scale_rate * (t - start)
        spring = [float(springs[0].force(s[0])) + kc * s[1],
                  float(springs[1].force(s[1])) + kc * s[0]]
        p = [spring[i] + damping[i] * ds[i] for i in (0, 1)]
        g = [fx1 * scale * float(geometry[0].derivative(s[0])),
             fx2 * scale * float(geometry[1].derivative(s[1]))]
        ddq = np.empty(n)
        ddq[0] = (-(p[0] + p[1]) + g[0] + g[1]) / masses[0]
        ddq[1] = (a * p[0] - b * p[1] - a * g[0] + b * g[1]
                  + (fx1 + fx2) * scale * height) / masses[1]
        if wheels:
            road_now = road0 + road_rate * (t - start)
            for i in (0, 1):
                tyre = kt[i] * (y[2 + i] - road_now[i]) + ct[i] * (y[n + 2 + i] - road_rate[i])
                ddq[2 + i] = (p[i] - tyre - g[i]) / masses[2 + i]
        return ddq

    points = [(i, float(x)) for i in (0, 1)
              for x in sorted(set(springs[i].breakpoints) | set(geometry[i].breakpoints))]
    states = np.zeros((count, 2 * n))
    y = np.zeros(2 * n)
    t, filled, fired, segments = 0.0, 1, None, 0
    while t < end_time:
        segments += 1
        if segments > MAX_SEGMENTS:
            raise ModelInputError("the nonlinear run has too many stop contacts and kinks to "
                                  "integrate; use a shorter duration", parameter="simulation")
        k = min(int(np.searchsorted(bounds, t, side="right")) - 1, bounds.size - 2)
        start, stop = t, float(bounds[k + 1])
        inputs = span_inputs(start, stop)
        s_now, _ = deflections(t, y, start, inputs[0], inputs[1])
        events, owners = [], []
        for index, (axle, x) in enumerate(points):
            def event(tt, yy, axle=axle, x=x, start=start, inputs=inputs):
                return deflections(tt, yy, start, inputs[0], inputs[1])[0][axle] - x
            event.terminal = True  # type: ignore[attr-defined]
            if fired is not None and fired[0] == index:
                event.direction = -fired[1]  # type: ignore[attr-defined]
            elif abs(s_now[axle] - x) <= 1e-15 + 1e-12 * abs(x):
                stop = min(stop, start + time_step)        # at the kink: step off it first
                continue
            events.append(event)
            owners.append(index)

        def rhs(tt, yy, start=start, inputs=inputs):
            return np.concatenate([yy[n:], accelerations(tt, yy, start, *inputs)])

        solution = solve_ivp(rhs, (start, stop), y, method="DOP853", rtol=NONLINEAR_RTOL,
                             atol=NONLINEAR_ATOL, events=events or None, dense_output=True)
        if solution.status < 0:
            raise ModelInputError(f"the nonlinear integration failed: {solution.message}",
                                  parameter="simulation")
        fired = None
        t_next, y_next = stop, solution.y[:, -1]
        if solution.status == 1:
            for j, hits in enumerate(solution.t_events):
                if len(hits):
                    t_next, y_next = float(hits[0]), solution.y_events[j][0]
                    _, ds = deflections(t_next, y_next, start, inputs[0], inputs[1])
                    axle = points[owners[j]][0]
                    fired = (owners[j], 1.0 if ds[axle] >= 0 else -1.0)
                    break
        last = int(np.searchsorted(time, t_next, side="right"))
        if t_next >= end_time:
            last = count
        if last > filled:
            states[filled:last] = solution.sol(np.minimum(time[filled:last], t_next)).T
            filled = last
        t, y = t_next, y_next
    if not np.all(np.isfinite(states)):
        raise ModelInputError("the time response overflowed; use physical values",
                              parameter="simulation")
    q, dq = states[:, :n], states[:, n:]
    # the same equations at every sample at once (the springs broadcast)
    base, base_rate = (q[:, 2:4], dq[:, 2:4]) if wheels else (r, rates)
    travel = np.column_stack([q[:, 0] - a * q[:, 1], q[:, 0] + b * q[:, 1]]) - base
    rate = np.column_stack([dq[:, 0] - a * dq[:, 1], dq[:, 0] + b * dq[:, 1]]) - base_rate
    scale = np.interp(time, profile_time, profile_scale)
    p = [springs[i].force(travel[:, i]) + kc * travel[:, 1 - i] + damping[i] * rate[:, i]
         for i in (0, 1)]
    g = [force * scale * geometry[i].derivative(travel[:, i])
         for i, force in enumerate((fx1, fx2))]
    ddq = np.empty((count, n))
    ddq[:, 0] = (-(p[0] + p[1]) + g[0] + g[1]) / masses[0]
    ddq[:, 1] = (a * p[0] - b * p[1] - a * g[0] + b * g[1]
                 + (fx1 + fx2) * scale * height) / masses[1]
    if wheels:
        for i in (0, 1):
            tyre = kt[i] * (q[:, 2 + i] - r[:, i]) + ct[i] * (dq[:, 2 + i] - rates[:, i])
            ddq[:, 2 + i] = (p[i] - tyre - g[i]) / masses[2 + i]
    result = {"model": system.model, "time": time, "bounce": q[:, 0], "pitch": q[:, 1],
              "bounce_acceleration": ddq[:, 0], "pitch_acceleration": ddq[:, 1]}
    for i, side in enumerate(("front", "rear")):
        series = {"suspension_deflection": travel[:, i], "wheel": None, "tyre_load_change": None,
                  "stop_force": np.asarray(springs[i].stop_force(travel[:, i]), dtype=float)
                  + np.zeros(count)}
        if wheels:
            series["wheel"] = q[:, 2 + i]
            series["tyre_load_change"] = kt[i] * (q[:, 2 + i] - r[:, i]) + ct[i] * (
                dq[:, 2 + i] - rates[:, i])
        result[side] = series
    return result
