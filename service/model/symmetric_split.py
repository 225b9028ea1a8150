"""The axles of the symmetric split: each with its geometry and without it.

The pitch components of a nonlinear car (:func:`service.model.attitude.nonlinear`)
solve the axle equilibria with each axle's geometry on and off; the four axles they
need share their springs, which for one point remember their answers, since the
solves ask the same spring at the same breakpoints.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from service.lazy import numpy as np

from .geometry import Constant
from .springs import spring_parameters

if TYPE_CHECKING:
    from .equilibrium import Sprung
    from .geometry import Geometry
    from .params import Vehicle
    from .springs import Spring
    from .values import Value

__all__ = ["Remembered", "is_point", "split_axles"]


def is_point(value: Value) -> bool:
    """Whether ``value`` is one number (a float or a 0-d array), not a sweep's array."""
    return type(value) is float or np.ndim(value) == 0


class Remembered:
    """One point's spring (its parameters floats) that remembers its force and rate at
    the deflections it was asked: the solves of a symmetric split ask the same spring
    at the same breakpoints, with the geometry on and off. The numbers are the
    spring's own; a deflection of 0 (whose sign the spring may keep) is not
    remembered."""

    def __init__(self, spring: Spring) -> None:
        self.spring = spring
        self.forces: dict[float, Value] = {}
        self.rates: dict[float, Value] = {}
        # what the solves read, taken once (a spring is frozen): an attribute looked up
        # through __getattr__ costs a failed lookup first, and a spring's breakpoints
        # are a property that builds its tuple anew
        self.breakpoints = spring.breakpoints
        self.stop_force = spring.stop_force
        self.linear = spring.linear

    def __getattr__(self, name: str) -> Any:       # static_rate, ...
        return getattr(self.spring, name)

    def force(self, deflection: Value) -> Value:
        if type(deflection) is not float or deflection == 0.0:
            value: Value = self.spring.force(deflection)
            return value
        found = self.forces.get(deflection)
        if found is None:
            found = self.forces[deflection] = self.spring.force(deflection)
        return found

    def rate(self, deflection: Value) -> Value:
        if type(deflection) is not float or deflection == 0.0:
            value: Value = self.spring.rate(deflection)
            return value
        found = self.rates.get(deflection)
        if found is None:
            found = self.rates[deflection] = self.spring.rate(deflection)
        return found


class _Sprung:
    """A spring and a geometry: what an axle's equilibrium reads (:class:`Sprung`),
    made for each solve of a split at less cost than an
    :class:`~service.model.params.Axle`."""

    __slots__ = ("spring", "geometry")

    def __init__(self, spring: Any, geometry: Geometry) -> None:
        self.spring, self.geometry = spring, geometry


def split_axles(vehicle: Vehicle) -> tuple[Sprung, Sprung, Sprung, Sprung]:
    """The axles of a symmetric split: ``(front, rear, front without geometry, rear
    without geometry)``, for :func:`service.model.equilibrium.solve_axles`. For one
    point (every parameter of the springs, :func:`~service.model.springs.spring_parameters`,
    a float), each axle's pair shares a spring that remembers its answers (the same
    numbers, asked once). They carry what the equilibrium reads, the spring and the
    geometry, alone."""
    springs: list[Any] = [vehicle.front.spring, vehicle.rear.spring]
    if is_point(vehicle.coupling_stiffness) and all(
            is_point(p) for spring in springs for p in spring_parameters(spring)):
        springs = [Remembered(spring) for spring in springs]
    return (_Sprung(springs[0], vehicle.front.geometry),
            _Sprung(springs[1], vehicle.rear.geometry),
            _Sprung(springs[0], _NO_GEOMETRY), _Sprung(springs[1], _NO_GEOMETRY))


#: No geometry: a derivative of 0.
_NO_GEOMETRY = Constant(0.0)
