"""Vibration modes of a :class:`service.model.systems.LinearSystem`, and ride indices.

Modal quantities follow python-control's ``damp``: for a pole ``s``, ``wn = |s|`` and
``zeta = -Re(s)/wn``. Undamped frequencies and shapes solve ``(K - w^2 M) phi = 0``;
damping ratios and damped frequencies come from the poles of the damped state matrix,
each assigned to the undamped mode its eigenvector most resembles (M-weighted cosine),
a complex pair or two real (overdamped) poles per mode.

Naming, for any system whose coordinates start with ``bounce`` and ``pitch``: the two
modes with the largest body share of kinetic energy (``Ms Z^2 + I_y theta^2`` over
``phi^T M phi``) are the body modes, the one whose node lies farther from the c.g.
``bounce`` and the other ``pitch``; each other coordinate (a wheel) names, in order, the
remaining mode with the most energy in it ``<coordinate>_hop``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

from service.lazy import numpy as np

from .errors import ModelInputError
from .systems import SUSPENSION, TYRES, LinearSystem, axle_positions, finite

if TYPE_CHECKING:
    import numpy.typing as npt

    from .params import FloatArray
    ComplexArray = npt.NDArray[np.complex128]

__all__ = ["Mode", "MODE_FIELDS", "modes", "modes_many", "damped_poles", "ride_indices",
           "ride_rates"]

TWO_PI = 2.0 * math.pi


@dataclass
class Mode:
    """One vibration mode."""

    name: str
    natural_frequency: float      #: undamped natural frequency [Hz]
    damping_ratio: float          #: zeta = -Re(s)/|s| [-]
    damped_frequency: float       #: |Im(s)|/(2 pi) [Hz]; 0 when overdamped
    shape: dict[str, float]       #: by coordinate: body modes scaled to bounce 1 (or
    #: pitch 1 for a pure pitch), wheel modes to their own wheel 1
    node: float | None            #: centre of oscillation, forward of the c.g. [m]; None: bounce
    body_energy: float = 1.0      #: the body's share of the mode's kinetic energy [-]


#: The fields of a mode that the service reports.
MODE_FIELDS = ("name", "natural_frequency", "damping_ratio", "damped_frequency", "shape",
               "node")


def _undamped(m: FloatArray, k: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Undamped angular frequencies [rad/s] and M-orthonormal shapes (columns); of each
    design of a stack (one batched eigen-solve)."""
    scale = 1.0 / np.sqrt(np.diagonal(m, axis1=-2, axis2=-1))
    omega2, vectors = np.linalg.eigh(finite(k * scale[..., :, None] * scale[..., None, :]))
    return np.sqrt(np.clip(omega2, 0.0, None)), vectors * scale[..., :, None]


def damped_poles(system: LinearSystem) -> tuple[ComplexArray, ComplexArray]:
    """Poles [rad/s] of the damped system and the position part of their eigenvectors."""
    poles, vectors = np.linalg.eig(system.state_matrix())
    return poles, vectors[:system.size, :]


def _pair_modal(poles: ComplexArray) -> tuple[float, float, float]:
    """``(wn, zeta, wd)`` of the two poles of one mode (a complex pair or two reals)."""
    s1, s2 = poles
    if abs(s1.imag) > 0 or abs(s2.imag) > 0:
        s = s1 if s1.imag > 0 else s2
        wn = abs(s)
        return wn, -s.real / wn, abs(s.imag)
    product = (s1 * s2).real                  # overdamped: (s - s1)(s - s2) = s^2 + 2 z wn s + wn^2
    wn = math.sqrt(max(product, 0.0))
    return wn, -(s1 + s2).real / (2.0 * wn), 0.0


def _owners(m: FloatArray, shapes: FloatArray, vectors: ComplexArray,
            poles: ComplexArray) -> npt.NDArray[np.intp]:
    """The undamped mode each pole belongs to: the one its eigenvector most resembles
    (M-weighted cosine), two poles per mode; by closeness of ``|s|`` if ambiguous.
    Of each design of a stack, along the leading axis."""
    n = m.shape[-1]
    weights = np.abs(np.swapaxes(shapes, -1, -2) @ m @ vectors)
    weights /= np.sqrt(np.real(np.einsum("...ij,...ik,...kj->...j", vectors.conj(), m,
                                         vectors)))[..., None, :]
    owner: npt.NDArray[np.intp] = np.argmax(weights, axis=-2)
    counts = np.count_nonzero(owner[..., None, :] == np.arange(n)[:, None], axis=-1)
    ambiguous = np.any(counts != 2, axis=-1)
    if np.any(ambiguous):
        by_size = np.argsort(np.abs(poles), axis=-1)
        paired = np.empty_like(owner)
        np.put_along_axis(paired, by_size, np.repeat(np.arange(n), 2), axis=-1)
        owner = np.where(ambiguous[..., None], paired, owner)
    return owner


def _names(energy: FloatArray, nodes: list[float | None], coordinates: tuple[str, ...],
           body: list[int]) -> list[str]:
    """Names of the modes (module notes): ``body`` are the body modes' indices."""
    names = [""] * energy.shape[1]
    far = [math.inf if nodes[i] is None else abs(nodes[i] or 0.0) for i in body]
    bounce = body[0] if far[0] >= far[1] else body[1]
    for i in body:
        names[i] = "bounce" if i == bounce else "pitch"
    free = [i for i in range(len(names)) if i not in body]
    for row, coordinate in enumerate(coordinates[2:], start=2):
        if free:
            mode = max(free, key=lambda i: energy[row, i])
            names[mode] = f"{coordinate}_hop"
            free.remove(mode)
    return names


def _node(phi: FloatArray, length: float) -> float | None:
    """``bounce/pitch`` of a shape [m]: 0 for a pure pitch, None for a pure bounce
    (``length`` [m] sets what counts as nil)."""
    if not abs(phi[0]) >= 1e-12 * abs(phi[1]):
        return 0.0
    if abs(phi[1]) * length <= 1e-12 * abs(phi[0]):
        return None
    return float(phi[0] / phi[1])


def _check_finite(modal: list[Mode]) -> None:
    for mode in modal:
        numbers = [mode.natural_frequency, mode.damping_ratio, mode.damped_frequency,
                   *mode.shape.values(), 0.0 if mode.node is None else mode.node]
        if not (all(math.isfinite(x) for x in numbers) and mode.natural_frequency > 0):
            raise ModelInputError("the inputs are of a magnitude that makes the modes "
                                  "overflow to non-finite numbers; use physical values")


def modes(system: LinearSystem) -> list[Mode]:
    """The modes of ``system`` by rising undamped frequency, named (module notes).

    Shapes are scaled to ``bounce`` 1 (``pitch`` 1 where the bounce is nil) for body
    modes, to their own wheel 1 for the others; ``node`` is ``bounce/pitch``, the point
    forward of the c.g. that does not move (None for a pure bounce, 0 for a pure
    pitch). Raises :class:`ModelInputError` when the frequencies are not finite and
    positive (inputs of extreme magnitude).
    """
    with np.errstate(all="ignore"):
        result = _modes(system)
    _check_finite(result)
    return result


def modes_many(system: LinearSystem) -> list[list[Mode]]:
    """:func:`modes` of each design of a stack (:func:`service.model.systems.ride_system`
    of arrays): the undamped and the damped eigen-problems of all designs solved in one
    batched call each, each design's modes then named and scaled as :func:`modes` does.
    A refused design raises :class:`ModelInputError` with its ``index``."""
    if system.designs is None:
        return [modes(system)]
    with np.errstate(all="ignore"):
        omega, shapes = _undamped(system.mass, system.stiffness)
        damped = np.any(system.damping != 0, axis=(-2, -1))
        poles = vectors = owners = None
        if np.any(damped):
            poles, vectors = np.linalg.eig(system.state_matrix())
            vectors = vectors[:, :system.size, :]
            owners = _owners(system.mass, shapes, vectors, poles)
    result = []
    for i in range(system.designs):
        with np.errstate(all="ignore"):
            modal = _named(system, system.mass[i], omega[i], shapes[i],
                           (poles[i], owners[i]) if damped[i] and poles is not None
                           and owners is not None else None)
        try:
            _check_finite(modal)
        except ModelInputError as exc:
            exc.index = i
            raise
        result.append(modal)
    return result


def _modes(system: LinearSystem) -> list[Mode]:
    omega, shapes = _undamped(system.mass, system.stiffness)
    damped = None
    if not system.undamped:
        poles, vectors = damped_poles(system)
        damped = poles, _owners(system.mass, shapes, vectors, poles)
    return _named(system, system.mass, omega, shapes, damped)


def _named(system: LinearSystem, m: FloatArray, omega: FloatArray, shapes: FloatArray,
           damped: tuple[ComplexArray, npt.NDArray[np.intp]] | None) -> list[Mode]:
    """The modes of one design (``m`` its mass matrix) from its undamped frequencies and
    shapes and, when damped, its poles and the mode each belongs to (:func:`_owners`)."""
    n = system.size
    if damped is not None:
        poles, owner = damped
    energy = np.diag(m)[:, None] * shapes**2
    body_share = (energy[0] + energy[1]) / energy.sum(axis=0)
    body = sorted(int(i) for i in np.argsort(-body_share)[:2])
    length = math.sqrt(m[1, 1] / m[0, 0])      # radius of gyration of the body [m]
    nodes = [_node(shapes[:, i], length) for i in range(n)]
    names = _names(energy, nodes, system.coordinates, body)
    result = []
    for i in range(n):
        phi = shapes[:, i]
        if names[i].endswith("_hop"):
            scale = phi[system.coordinates.index(names[i][:-4])]
        else:
            scale = phi[0] if abs(phi[0]) >= 1e-12 * abs(phi[1]) else phi[1]
        phi, node = phi / scale, nodes[i]
        if damped is None:
            wn, zeta, wd = float(omega[i]), 0.0, float(omega[i])
        else:
            wn, zeta, wd = _pair_modal(poles[owner == i])
        result.append(Mode(names[i], float(omega[i] / TWO_PI), float(zeta), float(wd / TWO_PI),
                           {name: float(value) for name, value in zip(system.coordinates, phi)},
                           node, float(body_share[i])))
    return result


def _axle_geometry(system: LinearSystem) -> tuple[float, float, FloatArray]:
    """``a``, ``b`` [m] and ``Ks`` [N/m] of the suspension (``s = T q``, ``T[:, pitch]
    = (-a, b)``)."""
    suspension = system.element(SUSPENSION)
    assert suspension is not None
    return (*axle_positions(system), suspension.stiffness)


def _indices(mass: float, inertia: float, a: float, b: float, front_rate: float,
             rear_rate: float, modal: list[Mode]) -> dict[str, float]:
    wheelbase = a + b
    by_name = {mode.name: np.float64(mode.natural_frequency) for mode in modal}
    m = np.float64(mass)
    with np.errstate(all="ignore"):
        front = np.sqrt(front_rate / (m * b / wheelbase))
        rear = np.sqrt(rear_rate / (m * a / wheelbase))
        result = {"front_frequency": float(front / TWO_PI), "rear_frequency": float(rear / TWO_PI),
                  "pitch_to_bounce_ratio": float(by_name["pitch"] / by_name["bounce"]),
                  "dynamic_index": float(inertia / (m * a * b))}
    if not all(math.isfinite(v) for v in result.values()):
        raise ModelInputError("the inputs are of a magnitude that makes the ride indices "
                              "overflow to non-finite numbers; use physical values")
    return result


def ride_indices(system: LinearSystem, modal: list[Mode]) -> dict[str, float]:
    """The numbers behind Olley's ride criteria, of the 2-DOF body.

    Returns
    -------
    dict
        ``front_frequency``, ``rear_frequency``: each axle's uncoupled ride frequency
        ``sqrt(K/m_axle)/(2 pi)`` [Hz], ``m_axle`` the static axle share of the mass
        (``M b/L`` front, ``M a/L`` rear) and ``K`` the axle's stiffness (``K1 + Kc``,
        ``K2 + Kc`` when coupled); ``pitch_to_bounce_ratio``, pitch over bounce mode
        frequency [-]; ``dynamic_index`` ``I_y/(M a b)`` [-].
    """
    a, b, ks = _axle_geometry(system)
    kc = ks[0, 1]
    return _indices(float(system.mass[0, 0]), float(system.mass[1, 1]), a, b,
                    float(ks[0, 0] + kc), float(ks[1, 1] + kc), modal)


def ride_rates(system: LinearSystem, modal: list[Mode] | None = None) -> dict[str, float]:
    """Ride rates, wheel-hop frequencies and Olley's ride indices of the 4-DOF car.

    Returns
    -------
    dict
        ``front_ride_rate``, ``rear_ride_rate``: suspension and tyre in series,
        ``K Kt/(K + Kt)`` [N/m], ``K`` the axle's rate in bounce (``K1 + Kc``,
        ``K2 + Kc``); ``front_hop_frequency``, ``rear_hop_frequency``:
        ``sqrt((K_i + Kt_i)/m_i)/(2 pi)`` [Hz], the wheel bouncing between its spring
        (direct rate K1 or K2, the body held still) and its tyre; and the entries of
        :func:`ride_indices` computed with the ride rates on the sprung mass ``Ms``
        (``front_frequency``, ``rear_frequency`` [Hz], ``pitch_to_bounce_ratio`` of the
        4-DOF modes, ``dynamic_index`` ``I_y/(Ms a b)``).
    """
    tyres = system.element(TYRES)
    if tyres is None:
        raise ModelInputError("ride rates need unsprung_mass and tyre_stiffness on both axles",
                              parameter="front.unsprung_mass")
    a, b, ks = _axle_geometry(system)
    kc = float(ks[0, 1])
    kt1, kt2 = float(tyres.stiffness[0, 0]), float(tyres.stiffness[1, 1])
    k1, k2 = float(ks[0, 0]) + kc, float(ks[1, 1]) + kc
    rate1, rate2 = k1 * kt1 / (k1 + kt1), k2 * kt2 / (k2 + kt2)
    m = system.mass
    hop1 = math.sqrt((float(ks[0, 0]) + kt1) / float(m[2, 2])) / TWO_PI
    hop2 = math.sqrt((float(ks[1, 1]) + kt2) / float(m[3, 3])) / TWO_PI
    indices = _indices(float(m[0, 0]), float(m[1, 1]), a, b, rate1, rate2,
                       modes(system) if modal is None else modal)
    if not all(math.isfinite(x) for x in (rate1, rate2, hop1, hop2)):
        raise ModelInputError("the inputs are of a magnitude that makes the ride rates "
                              "overflow to non-finite numbers; use physical values")
    return {"front_ride_rate": rate1, "rear_ride_rate": rate2,
            "front_hop_frequency": hop1, "rear_hop_frequency": hop2, **indices}
