"""Ride dynamics of the pitch-and-bounce model: matrices, modes, time response.

The equations of motion ``M q'' + C q' + K q = Q(t)`` of a
:class:`service.model.systems.System`: for the body, eq. (9) of [1] (conventional)
and eqs. (17)-(19) (coupled), as corrected in ``docs/ERRATA.md`` (errata 4-6).
Modes and time responses are written for any number of coordinates.

Modal quantities follow python-control's ``damp``: for a pole ``s``,
``wn = |s|`` and ``zeta = -Re(s)/wn``. The time response to a longitudinal force
that ramps linearly and is then held is integrated exactly (matrix exponential of
the system augmented with the ramp), not by a fixed-step scheme.

References
----------
.. [1] "The effect of suspension geometry on a vehicle ride characteristics during
   deceleration and acceleration", eqs. (9), (16)-(19).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from service.lazy import numpy as np

from .errors import ModelInputError
from .params import Load, Vehicle
from .systems import System, body_system

__all__ = ["Mode", "system_modes", "modes", "ride_indices", "time_response", "ramp_response",
           "response_summary", "sample_count", "SETTLING_BAND"]

#: Band around the steady state that counts as settled [-] (2 %).
SETTLING_BAND = 0.02

TWO_PI = 2.0 * math.pi


@dataclass
class Mode:
    """One vibration mode."""

    name: str
    natural_frequency: float      #: undamped natural frequency [Hz]
    damping_ratio: float          #: zeta = -Re(s)/|s| [-]
    damped_frequency: float       #: |Im(s)|/(2 pi) [Hz]; 0 when overdamped
    shape: dict[str, float]       #: by coordinate, scaled to bounce 1 (or pitch 1)
    node: float | None            #: centre of oscillation, forward of the c.g. [m]; None: bounce


def _finite(matrix):
    """``matrix``, or :class:`ModelInputError` if inputs of extreme magnitude (a mass of
    1e-300 kg, say) made it overflow."""
    if not np.all(np.isfinite(matrix)):
        raise ModelInputError("the inputs are of a magnitude that makes the equations of "
                              "motion overflow to non-finite numbers; use physical values")
    return matrix


def _undamped(m, k):
    """Undamped angular frequencies [rad/s] and M-orthonormal shapes (columns)."""
    scale = 1.0 / np.sqrt(np.diag(m))
    omega2, vectors = np.linalg.eigh(_finite(k * scale[:, None] * scale[None, :]))
    return np.sqrt(np.clip(omega2, 0.0, None)), vectors * scale[:, None]


def _damped_poles(m, c, k):
    """Poles of the damped system and the position part of their eigenvectors."""
    n = m.shape[0]
    m_inv = np.linalg.inv(m)
    state = np.block([[np.zeros((n, n)), np.eye(n)], [-m_inv @ k, -m_inv @ c]])
    poles, vectors = np.linalg.eig(_finite(state))
    return poles, vectors[:n, :]


def _pair_modal(poles):
    """``(wn, zeta, wd)`` of the two poles of one mode (a complex pair or two reals)."""
    s1, s2 = poles
    if abs(s1.imag) > 0 or abs(s2.imag) > 0:
        s = s1 if s1.imag > 0 else s2
        wn = abs(s)
        return wn, -s.real / wn, abs(s.imag)
    product = (s1 * s2).real                  # overdamped: (s - s1)(s - s2) = s^2 + 2 z wn s + wn^2
    wn = math.sqrt(max(product, 0.0))
    return wn, -(s1 + s2).real / (2.0 * wn), 0.0


def _owners(m, shapes, vectors, poles):
    """The undamped mode each pole belongs to: the one its eigenvector most resembles
    (M-weighted cosine), two poles per mode; by closeness of ``|s|`` if ambiguous."""
    n = m.shape[0]
    weights = np.abs(shapes.T @ m @ vectors)
    weights /= np.sqrt(np.real(np.einsum("ij,ik,kj->j", vectors.conj(), m, vectors)))
    owner = np.argmax(weights, axis=0)
    if any(np.count_nonzero(owner == i) != 2 for i in range(n)):
        order = np.argsort(np.abs(poles))
        owner = np.empty(2 * n, int)
        for i in range(n):
            owner[order[2 * i:2 * i + 2]] = i
    return owner


def system_modes(system: System) -> list[Mode]:
    """The modes of ``system`` by rising undamped frequency, not yet named.

    Undamped frequencies and shapes solve ``(K - w^2 M) phi = 0``. Damping ratios
    and damped frequencies come from the poles of the damped state matrix, each
    assigned to the undamped mode its eigenvector most resembles, a complex pair or
    two real (overdamped) poles per mode. Shapes are scaled to ``bounce`` 1 (or
    ``pitch`` 1 where the bounce is nil); ``node`` is ``bounce/pitch``, the point
    forward of the c.g. that does not move (None for a pure bounce).
    """
    m, c, k = system.mass, system.damping, system.stiffness
    omega, shapes = _undamped(m, k)
    if not system.undamped:
        poles, vectors = _damped_poles(m, c, k)
        owner = _owners(m, shapes, vectors, poles)
    coordinates = system.coordinates
    result = []
    for i in range(len(coordinates)):
        vector = dict(zip(coordinates, shapes[:, i]))
        z, theta = vector["bounce"], vector["pitch"]
        if abs(z) >= 1e-12 * np.max(np.abs(shapes[:, i])):
            scale, node = z, (z / theta if theta != 0 else None)
        else:
            scale, node = theta, 0.0
        if system.undamped:
            wn, zeta, wd = omega[i], 0.0, omega[i]
        else:
            wn, zeta, wd = _pair_modal(poles[owner == i])
        result.append(Mode("", float(omega[i] / TWO_PI), float(zeta), float(wd / TWO_PI),
                           {name: float(value / scale) for name, value in vector.items()},
                           None if node is None else float(node)))
    return result


def _name_body_modes(pair: list[Mode]) -> None:
    """Name the two body modes: the one whose node lies farther from the c.g. is
    ``bounce`` (a pure bounce has no node), the other ``pitch``."""
    far = [math.inf if mode.node is None else abs(mode.node) for mode in pair]
    bounce = 0 if far[0] >= far[1] else 1
    pair[bounce].name, pair[1 - bounce].name = "bounce", "pitch"


def modes(vehicle: Vehicle) -> list[Mode]:
    """The two modes of the body, by rising frequency, named ``bounce`` and ``pitch``.

    Raises :class:`ModelInputError` when the frequencies are not finite and positive
    (inputs of extreme magnitude).
    """
    with np.errstate(all="ignore"):
        modal = system_modes(body_system(vehicle))
    _name_body_modes(modal)
    _check_finite_modes(modal)
    return modal


def _check_finite_modes(modal: list[Mode]) -> None:
    for mode in modal:
        numbers = [mode.natural_frequency, mode.damping_ratio, mode.damped_frequency,
                   *mode.shape.values(), 0.0 if mode.node is None else mode.node]
        if not (all(math.isfinite(x) for x in numbers) and mode.natural_frequency > 0):
            raise ModelInputError("the inputs are of a magnitude that makes the modes "
                                  "overflow to non-finite numbers; use physical values")


def ride_indices(vehicle: Vehicle, modal: list[Mode]) -> dict:
    """The numbers behind Olley's ride criteria.

    Returns
    -------
    dict
        ``front_frequency``, ``rear_frequency``: each axle's uncoupled ride frequency
        ``sqrt(K/m_axle)/(2 pi)`` [Hz], ``m_axle`` the static axle share of the mass
        (``M b/L`` front, ``M a/L`` rear) and ``K`` the axle's stiffness (``K1 + Kc``,
        ``K2 + Kc`` when coupled); ``pitch_to_bounce_ratio``, pitch over bounce mode
        frequency [-]; ``dynamic_index`` ``I_y/(M a b)`` [-].
    """
    body, kc = vehicle.body, vehicle.coupling_stiffness
    mass, a, b = (np.float64(x) for x in (body.mass, body.a, body.b))
    wheelbase = a + b
    by_name = {mode.name: np.float64(mode.natural_frequency) for mode in modal}
    with np.errstate(all="ignore"):
        front = np.sqrt((vehicle.front.spring.static_rate + kc) / (mass * b / wheelbase))
        rear = np.sqrt((vehicle.rear.spring.static_rate + kc) / (mass * a / wheelbase))
        result = {"front_frequency": float(front / TWO_PI), "rear_frequency": float(rear / TWO_PI),
                  "pitch_to_bounce_ratio": float(by_name["pitch"] / by_name["bounce"]),
                  "dynamic_index": float(body.pitch_inertia / (mass * a * b))}
    if not all(math.isfinite(v) for v in result.values()):
        raise ModelInputError("the inputs are of a magnitude that makes the ride indices "
                              "overflow to non-finite numbers; use physical values")
    return result


def sample_count(duration: float, time_step: float, limit: int | None = None) -> int:
    """Number of samples ``0, h, 2h, ... <= duration`` of a run.

    Raises :class:`ModelInputError` when there would be more than ``limit`` (or the
    ratio is not even finite).
    """
    ratio = duration / time_step
    if not math.isfinite(ratio) or (limit is not None and ratio + 1 > limit):
        # a count is an integer: "100001 samples", not "1e+05"
        shown = (str(math.floor(ratio + 1e-9) + 1) if math.isfinite(ratio) and ratio < 1e15
                 else f"{ratio + 1:.4g}" if math.isfinite(ratio) else "too many")
        cap = f" over the cap of {limit} samples" if limit is not None else ""
        raise ModelInputError(f"{shown} samples are{cap}; use a longer time_step or a "
                              "shorter duration", parameter="simulation")
    return int(math.floor(ratio + 1e-9)) + 1


def _augmented(m, c, k, q):
    """System of ``x = (q, q', r, r')`` with the load ``Q r(t)`` and ``r'' = 0``."""
    n = m.shape[0]
    m_inv = np.linalg.inv(m)
    aug = np.zeros((2 * n + 2, 2 * n + 2))
    aug[0:n, n:2 * n] = np.eye(n)
    aug[n:2 * n, 0:n] = -m_inv @ k
    aug[n:2 * n, n:2 * n] = -m_inv @ c
    aug[n:2 * n, 2 * n] = m_inv @ q
    aug[2 * n, 2 * n + 1] = 1.0
    return _finite(aug)


def ramp_response(system: System, *, duration, time_step, rise_time=0.0) -> dict:
    """``q(t)`` from rest as the load ``Q`` ramps up over ``rise_time`` and is held.

    The load rises linearly from 0 at ``t = 0`` to ``Q`` at ``t = rise_time`` (a step
    when 0) and is then held. The state, augmented with the ramp ``r(t)`` and its
    rate, evolves exactly by the matrix exponential over each interval; the kink at
    ``rise_time`` is stepped to exactly.

    Returns
    -------
    dict
        ``time`` [s] and one array per coordinate of the system.
    """
    from scipy.linalg import expm

    n = len(system.coordinates)
    aug = _augmented(system.mass, system.damping, system.stiffness, system.forces)
    count = sample_count(duration, time_step)
    time = np.arange(count) * time_step
    states = np.empty((count, 2 * n + 2))
    x = np.zeros(2 * n + 2)
    if rise_time > 0:
        x[2 * n + 1] = 1.0 / rise_time
    else:
        x[2 * n] = 1.0
    step = expm(aug * time_step)
    states[0] = x
    t = 0.0
    ramping = rise_time > 0
    for i in range(1, count):
        t_next = time[i]
        if ramping and t_next >= rise_time:
            x = expm(aug * (rise_time - t)) @ x
            x[2 * n], x[2 * n + 1] = 1.0, 0.0         # held from here on
            x = expm(aug * (t_next - rise_time)) @ x
            ramping = False
        else:
            x = step @ x
        states[i] = x
        t = t_next
    if not np.all(np.isfinite(states)):
        raise ModelInputError("the time response overflowed; use physical values",
                              parameter="simulation")
    return {"time": time, **{name: states[:, i].copy()
                             for i, name in enumerate(system.coordinates)}}


def time_response(vehicle: Vehicle, load: Load, *, duration, time_step,
                  rise_time=0.0) -> dict:
    """Bounce [m] and pitch [rad] of the body from rest under a ramped ``load``
    (:func:`ramp_response` of :func:`service.model.systems.body_system`)."""
    return ramp_response(body_system(vehicle, load), duration=duration, time_step=time_step,
                         rise_time=rise_time)


def response_summary(time, series, steady, settles: bool) -> dict:
    """Peak, overshoot and settling time of one response ``series`` towards ``steady``.

    Returns
    -------
    dict
        ``peak``: the value of largest magnitude [as series]; ``overshoot_percent``:
        how far the response goes past ``steady``, in % of it (0 if it never does;
        None if ``steady`` is 0); ``settling_time``: the time after which the
        response stays within :data:`SETTLING_BAND` of ``steady`` [s], None if it
        does not settle within the run or never settles (no damping).
    """
    series = np.asarray(series)
    peak = float(series[np.argmax(np.abs(series))])
    if steady == 0:
        return {"peak": peak, "overshoot_percent": None, "settling_time": None}
    beyond = float(np.max(series * math.copysign(1.0, steady))) - abs(steady)
    overshoot = max(0.0, beyond / abs(steady) * 100.0)
    settling = None
    if settles:
        outside = np.flatnonzero(np.abs(series - steady) > SETTLING_BAND * abs(steady))
        if outside.size == 0:
            settling = 0.0
        elif outside[-1] + 1 < series.size:
            settling = float(time[outside[-1] + 1])
    return {"peak": peak, "overshoot_percent": overshoot, "settling_time": settling}
