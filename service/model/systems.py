"""Linear(ised) mechanical systems ``M q'' + C q' + K q = Q``: what modes, statics and
time responses share.

A :class:`System` holds its coordinates' names, the mass, damping and stiffness
matrices and the generalized force ``Q`` of the longitudinal load. The 2-DOF body
of the paper (eq. (9), coupled eqs. (17)-(19), as corrected in ``docs/ERRATA.md``):
``q = (Z, theta)``, ``M = diag(M, I_y)``, ``C = T^T diag(C1, C2) T``,
``K = T^T Ks T``, ``T = [[1, -a], [1, b]]``, ``Ks = [[K1, Kc], [Kc, K2]]``. Springs
enter with their static rate: these are the equations linearised about static.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from service.lazy import numpy as np

from .attitude import generalized_forces, stiffness_matrix
from .errors import ModelInputError
from .params import Load, Vehicle

__all__ = ["System", "body_system"]


@dataclass(frozen=True)
class System:
    """``M q'' + C q' + K q = Q r(t)`` with named coordinates.

    Parameters
    ----------
    coordinates : tuple of str
        Names of the coordinates of ``q``, in order (``("bounce", "pitch")``).
    mass, damping, stiffness : numpy.ndarray
        M, C and K, each n x n [kg, kg m^2; N s/m ...; N/m ...].
    forces : numpy.ndarray, optional
        Q, the generalized force of the full longitudinal load [N, N m]; None when
        the system is built without a load.
    """

    coordinates: tuple[str, ...]
    mass: Any
    damping: Any
    stiffness: Any
    forces: Any = None

    @property
    def undamped(self) -> bool:
        return not np.any(self.damping)

    def static(self):
        """The static deflection ``q = K^-1 Q`` under the full load."""
        return np.linalg.solve(self.stiffness, self.forces)


def _float(value, parameter: str, what: str) -> float:
    """One point's parameter as a float (dynamics take single vehicles)."""
    if value is None:
        raise ModelInputError(f"the dynamics need {what}", parameter=parameter)
    return float(value)


def body_system(vehicle: Vehicle, load: Load | None = None) -> System:
    """The 2-DOF pitch-and-bounce body of ``vehicle`` (one point, not arrays).

    Raises :class:`ModelInputError` when the mass or the pitch inertia is unknown.
    """
    body, front, rear = vehicle.body, vehicle.front, vehicle.rear
    mass = _float(body.mass, "body.mass", "the mass (or weight)")
    inertia = _float(body.pitch_inertia, "body.pitch_inertia", "the pitch inertia")
    a, b = float(body.a), float(body.b)
    t = np.array([[1.0, -a], [1.0, b]])
    m = np.diag([mass, inertia])
    c = t.T @ np.diag([float(front.damping), float(rear.damping)]) @ t
    k = stiffness_matrix(a, b, float(front.spring.static_rate), float(rear.spring.static_rate),
                         float(vehicle.coupling_stiffness))
    q = None
    if load is not None:
        q = generalized_forces(a, b, float(body.cg_height), float(load.front_force),
                               float(load.rear_force), float(front.geometry.value),
                               float(rear.geometry.value))
    return System(("bounce", "pitch"), m, c, k, q)
