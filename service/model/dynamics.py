"""Ride dynamics of the pitch-and-bounce model: matrices, modes, time response.

The equations of motion are eq. (9) of [1] (conventional) and eqs. (17)-(19)
(coupled), as corrected in ``docs/ERRATA.md`` (errata 4-6): with ``q = (Z, theta)``,

``M q'' + C q' + K q = Q(t)``,  ``M = diag(M, I_y)``,  ``C = T^T diag(C1, C2) T``,
``K = T^T Ks T``,  ``T = [[1, -a], [1, b]]``,  ``Ks = [[K1, Kc], [Kc, K2]]``.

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

from .attitude import ModelInputError, generalized_forces, stiffness_matrix

__all__ = ["system_matrices", "Mode", "modes", "ride_indices", "time_response",
           "response_summary", "sample_count", "SETTLING_BAND"]

#: Band around the steady state that counts as settled [-] (2 %).
SETTLING_BAND = 0.02

TWO_PI = 2.0 * math.pi


def system_matrices(mass, pitch_inertia, a, b, front_stiffness, rear_stiffness,
                    coupling_stiffness=0.0, front_damping=0.0, rear_damping=0.0):
    """Mass, damping and stiffness matrices of ``q = (Z, theta)``.

    Parameters
    ----------
    mass : float
        Vehicle (sprung) mass M [kg].
    pitch_inertia : float
        Pitch moment of inertia I_y about the c.g. [kg m^2].
    a, b : float
        Distances from the c.g. to the front and rear axles [m].
    front_stiffness, rear_stiffness, coupling_stiffness : float
        K1, K2 and Kc [N/m] (Kc = 0 for a conventional suspension).
    front_damping, rear_damping : float
        C1 and C2 [N s/m].

    Returns
    -------
    tuple of numpy.ndarray
        ``(M, C, K)``, each 2 x 2.
    """
    t = np.array([[1.0, -a], [1.0, b]])
    m = np.diag([float(mass), float(pitch_inertia)])
    c = t.T @ np.diag([float(front_damping), float(rear_damping)]) @ t
    k = stiffness_matrix(a, b, front_stiffness, rear_stiffness, coupling_stiffness)
    return m, c, k


@dataclass
class Mode:
    """One vibration mode of the body."""

    name: str
    natural_frequency: float      #: undamped natural frequency [Hz]
    damping_ratio: float          #: zeta = -Re(s)/|s| [-]
    damped_frequency: float       #: |Im(s)|/(2 pi) [Hz]; 0 when overdamped
    shape: tuple[float, float]    #: (bounce [m], pitch [rad]), scaled to bounce 1 or pitch 1
    node: float | None            #: centre of oscillation, forward of the c.g. [m]; None: bounce


def _undamped(m, k):
    """Undamped angular frequencies [rad/s] and M-orthonormal shapes (columns)."""
    scale = 1.0 / np.sqrt(np.diag(m))
    omega2, vectors = np.linalg.eigh(k * scale[:, None] * scale[None, :])
    return np.sqrt(omega2), vectors * scale[:, None]


def _damped_poles(m, c, k):
    """Poles of the damped system and the position part of their eigenvectors."""
    m_inv = np.linalg.inv(m)
    state = np.block([[np.zeros((2, 2)), np.eye(2)], [-m_inv @ k, -m_inv @ c]])
    if not np.isfinite(state).all():
        raise _overflow("the modes")
    poles, vectors = np.linalg.eig(state)
    return poles, vectors[:2, :]


def _pair_modal(poles):
    """``(wn, zeta, wd)`` of the two poles of one mode (a complex pair or two reals)."""
    s1, s2 = poles
    if abs(s1.imag) > 0 or abs(s2.imag) > 0:
        s = s1 if s1.imag > 0 else s2
        wn = abs(s)
        return wn, -s.real / wn, abs(s.imag)
    product = (s1 * s2).real                  # overdamped: (s - s1)(s - s2) = s^2 + 2 z wn s + wn^2
    wn = math.sqrt(product)
    return wn, -(s1 + s2).real / (2.0 * wn), 0.0


def modes(mass, pitch_inertia, a, b, front_stiffness, rear_stiffness, coupling_stiffness=0.0,
          front_damping=0.0, rear_damping=0.0) -> list[Mode]:
    """The two modes, by rising undamped frequency, named ``bounce`` and ``pitch``.

    Undamped frequencies and shapes solve ``(K - w^2 M) phi = 0``. Damping ratios and
    damped frequencies come from the poles of the damped state matrix; each pole is
    assigned to the undamped mode its eigenvector most resembles (M-weighted cosine),
    a complex pair or two real (overdamped) poles per mode. The mode whose node lies
    farther from the c.g. is ``bounce`` (a pure bounce has no node).
    """
    m, c, k = system_matrices(mass, pitch_inertia, a, b, front_stiffness, rear_stiffness,
                              coupling_stiffness, front_damping, rear_damping)
    with np.errstate(over="ignore", invalid="ignore"):
        if not (np.isfinite(m).all() and np.isfinite(c).all() and np.isfinite(k).all()):
            raise _overflow("the modes")
        omega, shapes = _undamped(m, k)
    undamped = front_damping == 0 and rear_damping == 0
    if not undamped:
        with np.errstate(over="ignore", invalid="ignore"):
            poles, vectors = _damped_poles(m, c, k)
        weights = np.abs(shapes.T @ m @ vectors)
        weights /= np.sqrt(np.real(np.einsum("ij,ik,kj->j", vectors.conj(), m, vectors)))
        owner = np.argmax(weights, axis=0)
        if np.count_nonzero(owner == 0) != 2:   # ambiguous: pair by closeness of |s|
            order = np.argsort(np.abs(poles))
            owner = np.empty(4, int)
            owner[order[:2]], owner[order[2:]] = 0, 1
    result = []
    for i in range(2):
        z, theta = shapes[:, i]
        if abs(z) >= 1e-12 * abs(theta):
            shape, node = (1.0, theta / z), (z / theta if theta != 0 else None)
        else:
            shape, node = (0.0, 1.0), 0.0
        if undamped:
            wn, zeta, wd = omega[i], 0.0, omega[i]
        else:
            wn, zeta, wd = _pair_modal(poles[owner == i])
        result.append(Mode("", float(omega[i] / TWO_PI), float(zeta), float(wd / TWO_PI),
                           (float(shape[0]), float(shape[1])),
                           None if node is None else float(node)))
    if not all(math.isfinite(x) for mode in result
               for x in (mode.natural_frequency, mode.damping_ratio, mode.damped_frequency,
                         *mode.shape)):
        raise _overflow("the modes")
    far = [math.inf if mode.node is None else abs(mode.node) for mode in result]
    bounce = 0 if far[0] >= far[1] else 1
    result[bounce].name, result[1 - bounce].name = "bounce", "pitch"
    return result


def ride_indices(mass, pitch_inertia, a, b, front_stiffness, rear_stiffness,
                 coupling_stiffness=0.0, modal=None) -> dict:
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
    wheelbase = a + b
    front = math.sqrt((front_stiffness + coupling_stiffness) / (mass * b / wheelbase)) / TWO_PI
    rear = math.sqrt((rear_stiffness + coupling_stiffness) / (mass * a / wheelbase)) / TWO_PI
    modal = modal or modes(mass, pitch_inertia, a, b, front_stiffness, rear_stiffness,
                           coupling_stiffness)
    by_name = {mode.name: mode.natural_frequency for mode in modal}
    indices = {"front_frequency": front, "rear_frequency": rear,
               "pitch_to_bounce_ratio": float(by_name["pitch"] / by_name["bounce"])
               if by_name["bounce"] > 0 else math.inf,
               "dynamic_index": pitch_inertia / (mass * a * b)}
    if not all(math.isfinite(value) for value in indices.values()):
        raise _overflow("the ride indices")
    return indices


def _overflow(what: str) -> ModelInputError:
    return ModelInputError(f"the inputs are of a magnitude that makes {what} overflow to "
                           "non-finite numbers; use physical values")


def sample_count(duration: float, time_step: float, limit: int | None = None) -> int:
    """Number of samples ``0, h, 2h, ... <= duration`` of a run.

    Raises :class:`ModelInputError` when there would be more than ``limit`` (or the
    ratio is not even finite).
    """
    ratio = duration / time_step
    if not math.isfinite(ratio) or (limit is not None and ratio + 1 > limit):
        shown = f"{ratio + 1:.4g}" if math.isfinite(ratio) else "too many"
        cap = f" over the cap of {limit} samples" if limit is not None else ""
        raise ModelInputError(f"{shown} samples are{cap}; use a longer time_step or a "
                              "shorter duration", loc=("simulation",))
    return int(math.floor(ratio + 1e-9)) + 1


def _augmented(m, c, k, q):
    """System of ``x = (q, q', r, r')`` with the load ``Q r(t)`` and ``r''= 0``."""
    m_inv = np.linalg.inv(m)
    aug = np.zeros((6, 6))
    aug[0:2, 2:4] = np.eye(2)
    aug[2:4, 0:2] = -m_inv @ k
    aug[2:4, 2:4] = -m_inv @ c
    aug[2:4, 4] = m_inv @ q
    aug[4, 5] = 1.0
    return aug


def time_response(*, mass, pitch_inertia, a, b, cg_height, front_stiffness, rear_stiffness,
                  coupling_stiffness=0.0, front_damping=0.0, rear_damping=0.0, front_force,
                  rear_force, front_derivative=0.0, rear_derivative=0.0, duration,
                  time_step, rise_time=0.0) -> dict:
    """Bounce and pitch from rest as the longitudinal force ramps up and is held.

    The axle forces rise linearly from 0 at ``t = 0`` to their values at
    ``t = rise_time`` (a step when 0) and are then held. The state, augmented with
    the ramp ``r(t)`` and its rate, evolves exactly by the matrix exponential over
    each interval; the kink at ``rise_time`` is stepped to exactly.

    Returns
    -------
    dict
        ``time`` [s], ``bounce`` [m], ``pitch`` [rad] arrays.
    """
    from scipy.linalg import expm

    m, c, k = system_matrices(mass, pitch_inertia, a, b, front_stiffness, rear_stiffness,
                              coupling_stiffness, front_damping, rear_damping)
    q = generalized_forces(a, b, cg_height, front_force, rear_force, front_derivative,
                           rear_derivative)
    aug = _augmented(m, c, k, q)
    count = sample_count(duration, time_step)
    time = np.arange(count) * time_step
    states = np.empty((count, 6))
    x = np.zeros(6)
    if rise_time > 0:
        x[5] = 1.0 / rise_time
    else:
        x[4] = 1.0
    step = expm(aug * time_step)
    states[0] = x
    t = 0.0
    ramping = rise_time > 0
    for i in range(1, count):
        t_next = time[i]
        if ramping and t_next >= rise_time:
            x = expm(aug * (rise_time - t)) @ x
            x[4], x[5] = 1.0, 0.0                   # held from here on
            x = expm(aug * (t_next - rise_time)) @ x
            ramping = False
        else:
            x = step @ x
        states[i] = x
        t = t_next
    if not np.all(np.isfinite(states)):
        raise ModelInputError("the time response overflowed; use physical values",
                              loc=("simulation",))
    return {"time": time, "bounce": states[:, 0].copy(), "pitch": states[:, 1].copy()}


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
