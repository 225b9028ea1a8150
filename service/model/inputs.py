"""From the request's plain data (nested dicts) to the parameters of the model.

A request body, once validated, is dumped to nested dicts of numbers. Any of its
numbers may be replaced by a numpy array (a sweep axis, or a batch column): the
arithmetic below broadcasts, so one resolver serves single requests, batches and
sweeps. Cross-field rules that depend on the numbers (the wheelbase equals
``a + b``; the coupled suspension matrix is positive definite) are checked here, in
array form, so that they hold for every point of a sweep as well.
"""

from __future__ import annotations

from .attitude import (
    STANDARD_GRAVITY,
    ModelInputError,
    axle_forces,
    check_suspension,
    first_true_index,
    longitudinal_force,
)
from .geometry import OUTBOARD, derivative_from_svic

__all__ = ["WHEELBASE_TOLERANCE", "axle_derivative", "steady_state_inputs", "dynamics_inputs"]

#: How far a given wheelbase may differ from ``a + b`` [m].
WHEELBASE_TOLERANCE = 1e-3


def axle_derivative(axle: str, data: dict):
    """The suspension derivative dX/dZ [-] of one axle's data: given, or from its SVIC."""
    derivative = data.get("derivative")
    if derivative is not None:
        return derivative
    centre = data["instant_centre"]
    return derivative_from_svic(
        axle, centre["distance"], centre["height"],
        data.get("torque_reaction") or OUTBOARD, data.get("wheel_radius"),
    )


def _check_wheelbase(vehicle: dict) -> None:
    wheelbase = vehicle.get("wheelbase")
    if wheelbase is None:
        return
    index = first_true_index(abs(wheelbase - (vehicle["a"] + vehicle["b"])) > WHEELBASE_TOLERANCE)
    if index is not None:
        raise ModelInputError(
            f"wheelbase must equal a + b within {WHEELBASE_TOLERANCE * 1000:g} mm",
            loc=("vehicle", "wheelbase"), index=index,
        )


def _stiffnesses(suspension: dict):
    """``(K1, K2, Kc)`` [N/m] of the suspension data, checked positive definite."""
    coupling = suspension.get("coupling_stiffness")
    if coupling is None:
        coupling = 0.0
    front, rear = suspension["front"]["stiffness"], suspension["rear"]["stiffness"]
    check_suspension(front, rear, coupling)
    return front, rear, coupling


def _longitudinal(vehicle: dict, longitudinal: dict):
    """Front and rear longitudinal forces ``(Fx1, Fx2)`` [N]."""
    front_force = longitudinal.get("front_force")
    if front_force is not None:
        return front_force, longitudinal["rear_force"]
    force = longitudinal.get("force")
    if force is None:
        force = longitudinal_force(
            longitudinal["acceleration_g"], weight=vehicle.get("weight"), mass=vehicle.get("mass")
        )
    return axle_forces(force, force_ratio=longitudinal.get("force_ratio"),
                       front_fraction=longitudinal.get("front_fraction"))


def steady_state_inputs(body: dict) -> dict:
    """Keyword arguments of :func:`service.model.attitude.steady_state` for a request.

    Parameters
    ----------
    body : dict
        The request's data: ``vehicle``, ``suspension`` and ``longitudinal`` as in
        the public contract, numbers as floats or arrays.

    Raises
    ------
    ModelInputError
        The wheelbase differs from ``a + b``, or the suspension matrix is not
        positive definite.
    """
    vehicle, suspension = body["vehicle"], body["suspension"]
    _check_wheelbase(vehicle)
    front_stiffness, rear_stiffness, coupling = _stiffnesses(suspension)
    front, rear = suspension["front"], suspension["rear"]
    front_force, rear_force = _longitudinal(vehicle, body["longitudinal"])
    return {
        "a": vehicle["a"],
        "b": vehicle["b"],
        "cg_height": vehicle["cg_height"],
        "front_stiffness": front_stiffness,
        "rear_stiffness": rear_stiffness,
        "coupling_stiffness": coupling,
        "front_force": front_force,
        "rear_force": rear_force,
        "front_derivative": axle_derivative("front", front),
        "rear_derivative": axle_derivative("rear", rear),
    }


def dynamics_inputs(body: dict) -> dict:
    """Keyword arguments of :func:`service.model.dynamics.modes` for a request.

    Mass from ``mass`` or ``weight/g``; absent damping is 0.

    Raises
    ------
    ModelInputError
        Mass or pitch inertia missing, the wheelbase differs from ``a + b``, or the
        suspension matrix is not positive definite.
    """
    vehicle, suspension = body["vehicle"], body["suspension"]
    _check_wheelbase(vehicle)
    mass = vehicle.get("mass")
    if mass is None and vehicle.get("weight") is not None:
        mass = vehicle["weight"] / STANDARD_GRAVITY
    if mass is None or vehicle.get("pitch_inertia") is None:
        raise ModelInputError("the dynamics need vehicle.pitch_inertia and vehicle.mass or "
                              "vehicle.weight", loc=("vehicle",))
    front_stiffness, rear_stiffness, coupling = _stiffnesses(suspension)
    front, rear = suspension["front"], suspension["rear"]
    return {
        "mass": mass,
        "pitch_inertia": vehicle["pitch_inertia"],
        "a": vehicle["a"],
        "b": vehicle["b"],
        "front_stiffness": front_stiffness,
        "rear_stiffness": rear_stiffness,
        "coupling_stiffness": coupling,
        "front_damping": front.get("damping") or 0.0,
        "rear_damping": rear.get("damping") or 0.0,
    }
