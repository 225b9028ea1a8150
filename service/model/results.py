"""The typed result of the steady state: which keys an answer may hold.

It is a plain dict at run time (a :class:`typing.TypedDict` adds nothing to it), so
that the answers' encoders and the output getters of :mod:`service.model.quantities`
read it as any dict, while the type checker knows each key. Each value is a float
for one point and an array of the points' shape for a sweep, as the caller's inputs
were: :data:`Number`, which leaves that to the caller, who knows which it gave.
"""

from __future__ import annotations

from typing import Any, TypeAlias, TypedDict

__all__ = ["Number", "SteadyState"]

#: One result: a float for one point, an array over the points of a sweep.
Number: TypeAlias = Any


class SteadyState(TypedDict, total=False):
    """A steady state (:func:`service.model.attitude.steady_state`) or a part of one.

    :func:`~service.model.attitude.closed_form` gives the attitude, its pitch
    components and the axles' forces and deflections;
    :func:`~service.model.attitude.nonlinear` the same with the stop forces, the
    pitch components left out where the split is not wanted;
    :func:`~service.model.attitude.add_tyres` the tyre deflections;
    :func:`~service.model.attitude.wheel_loads` the load changes, wheel loads and
    gradients; a traction question
    those of :func:`service.model.pitchplane.traction`. Units as in
    :func:`~service.model.attitude.closed_form` and
    :func:`~service.model.attitude.wheel_loads`.
    """

    bounce: Number
    pitch: Number
    theta0: Number
    theta1: Number
    theta2: Number
    front_effectiveness: Number
    rear_effectiveness: Number
    front_vertical_force: Number
    rear_vertical_force: Number
    front_deflection: Number
    rear_deflection: Number
    front_anti_percent: Number
    rear_anti_percent: Number
    front_derivative: Number
    rear_derivative: Number
    front_stop_force: Number
    rear_stop_force: Number
    front_tyre_deflection: Number
    rear_tyre_deflection: Number
    front_load_change: Number
    rear_load_change: Number
    front_wheel_load: Number
    rear_wheel_load: Number
    pitch_gradient: Number
    bounce_gradient: Number
    traction_max_acceleration_g: Number
    traction_limited_by: Number
    front_utilisation: Number
    rear_utilisation: Number
    traction_wheelspin: Number
