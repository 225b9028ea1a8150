"""The reference formulation of the steady state: ``K q = Q`` solved as a matrix system.

Eqs. (9), (10) and (19) of [1] in their matrix form, for scalars, against which the
closed forms of :func:`service.model.attitude.closed_form` are checked.

References
----------
.. [1] "The effect of suspension geometry on a vehicle ride characteristics during
   deceleration and acceleration". Corrected equations: ``docs/ERRATA.md``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from service.lazy import numpy as np

if TYPE_CHECKING:
    from .values import FloatArray

__all__ = ["stiffness_matrix", "generalized_forces", "solve_stiffness_system"]


def stiffness_matrix(a: float, b: float, front_stiffness: float, rear_stiffness: float,
                     coupling_stiffness: float = 0.0) -> FloatArray:
    """Body stiffness matrix ``K = T^T Ks T`` for ``q = (Z, theta)`` [N/m, N, N m/rad].

    ``T = [[1, -a], [1, b]]`` maps ``q`` to the wheel deflections (eq. (1)) and
    ``Ks = [[K1, Kc], [Kc, K2]]`` the deflections to the suspension forces
    (eq. (16)). With ``Kc = 0`` this is the stiffness part of eq. (9); with the
    coupling it is the corrected stiffness part of eq. (19) (erratum 6).
    Scalars only: this is the reference formulation.
    """
    t = np.array([[1.0, -a], [1.0, b]])
    ks = np.array(
        [[front_stiffness, coupling_stiffness], [coupling_stiffness, rear_stiffness]]
    )
    k: FloatArray = t.T @ ks @ t
    return k


def generalized_forces(a: float, b: float, cg_height: float, front_force: float,
                       rear_force: float, front_derivative: float,
                       rear_derivative: float) -> FloatArray:
    """Generalized forces ``Q = (Q_z, Q_theta)`` from virtual work [N, N m].

    From eqs. (4)-(6) of [1]: ``dW = Fx1 dX/dZ|1 dZ1 + Fx2 dX/dZ|2 dZ2 + Fx h dtheta``
    with ``dZ1 = dZ - a dtheta`` and ``dZ2 = dZ + b dtheta``, so
    ``Q_z = Fx1 dX/dZ|1 + Fx2 dX/dZ|2`` (eq. (7)) and
    ``Q_theta = -a Fx1 dX/dZ|1 + b Fx2 dX/dZ|2 + Fx h`` (eq. (8), corrected sign of
    the front term: erratum 2). Scalars only: this is the reference formulation.
    """
    g1 = front_force * front_derivative
    g2 = rear_force * rear_derivative
    return np.array([g1 + g2, -a * g1 + b * g2 + (front_force + rear_force) * cg_height])


def solve_stiffness_system(a: float, b: float, cg_height: float, front_stiffness: float,
                           rear_stiffness: float, coupling_stiffness: float,
                           front_force: float, rear_force: float,
                           front_derivative: float, rear_derivative: float) -> FloatArray:
    """Reference steady state: solve ``K q = Q`` (eq. (10), and eq. (19) at rest).

    Returns
    -------
    numpy.ndarray
        ``(Z, theta)``: bounce [m] (down positive) and pitch [rad] (nose-up positive).
    """
    k = stiffness_matrix(a, b, front_stiffness, rear_stiffness, coupling_stiffness)
    q = generalized_forces(a, b, cg_height, front_force, rear_force, front_derivative,
                           rear_derivative)
    return np.linalg.solve(k, q)
