"""The model's parameters as typed objects: body, axles, suspension, load.

Every field is a float or a numpy array (one value per point of a sweep, a batch or
a column request): the model's functions broadcast. The objects only gather
parameters (as pvlib's ``PVSystem`` does); the physics stays in pure functions.
The service builds them from a validated request in one place
(``service/evaluate/adapters.py``). Model errors name parameters by their path here
(``"front.spring"``, ``"coupling_stiffness"``, ``"body.wheelbase"``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cache
from typing import TYPE_CHECKING, Any

from service.lazy import numpy as np

from .errors import ModelInputError, first_false_index, first_true_index
from .geometry import Constant

if TYPE_CHECKING:
    from .geometry import Geometry
    from .springs import Spring
    from .values import Value

__all__ = ["STANDARD_GRAVITY", "WHEELBASE_TOLERANCE", "Body", "Axle", "Vehicle", "Load",
           "split_force", "check_suspension"]

#: Standard gravity g [m/s^2] (ISO 80000-3), used to convert weight and mass.
STANDARD_GRAVITY = 9.80665
#: How far a given wheelbase may differ from ``a + b`` [m].
WHEELBASE_TOLERANCE = 1e-3


@dataclass(frozen=True)
class Body:
    """The rigid (sprung) body.

    Parameters
    ----------
    a, b : float or array
        Distances from the c.g. to the front and rear axles [m].
    cg_height : float or array
        Height h of the c.g. above the ground [m].
    mass : float or array, optional
        Vehicle mass M [kg] (W/g when a weight is given); None when unknown.
    pitch_inertia : float or array, optional
        Pitch moment of inertia I_y about the c.g. [kg m^2]; None when unknown.
    """

    a: Value
    b: Value
    cg_height: Value
    mass: Value | None = None
    pitch_inertia: Value | None = None

    @property
    def wheelbase(self) -> Value:
        """L = a + b [m]."""
        return self.a + self.b

    @property
    def weight(self) -> Value | None:
        """W = M g [N], or None when the mass is unknown."""
        return None if self.mass is None else self.mass * STANDARD_GRAVITY

    def check(self, wheelbase: Value | None = None) -> None:
        """Raise :class:`ModelInputError` unless ``wheelbase`` [m], when given, equals
        ``a + b`` within :data:`WHEELBASE_TOLERANCE`."""
        if wheelbase is not None:
            difference: Any = abs(wheelbase - self.wheelbase)
            index = first_true_index(difference > WHEELBASE_TOLERANCE)
            if index is not None:
                raise ModelInputError(
                    f"wheelbase must equal a + b within {WHEELBASE_TOLERANCE * 1000:g} mm",
                    parameter="body.wheelbase", index=index)


@dataclass(frozen=True)
class Axle:
    """One axle (both wheels): spring, damper, geometry, tyres and unsprung mass.

    Parameters
    ----------
    spring : :class:`service.model.springs.Linear` or another spring
        The suspension spring at the wheel (1K1 or 2K2 when coupled).
    geometry : :class:`service.model.geometry.Constant` or another geometry
        The suspension derivative dX/dZ, possibly varying with travel.
    damping : float or array
        Damping coefficient C [N s/m]; 0 when not given.
    tyre_stiffness : float or array, optional
        Tyre vertical stiffness Kt in series with the suspension [N/m]; None: rigid.
    tyre_damping : float or array
        Tyre damping Ct [N s/m].
    unsprung_mass : float or array, optional
        Unsprung mass of the axle's wheels [kg]; None: no wheel degrees of freedom.
    track : float or array, optional
        Wheel centre to wheel centre [m]; None: the pitch-plane car (one wheel per axle).
        A corner has half of the axle's spring, damper, tyre and unsprung mass.
    anti_roll_bar : float or array
        Roll stiffness the axle's anti-roll bar adds [N m/rad]; 0: none.
    roll_centre_height : float or array
        Height of the axle's roll centre above the ground at static [m]; may be < 0.
    """

    spring: Spring
    geometry: Geometry = field(default_factory=lambda: Constant(0.0))
    damping: Value = 0.0
    tyre_stiffness: Value | None = None
    tyre_damping: Value = 0.0
    unsprung_mass: Value | None = None
    track: Value | None = None
    anti_roll_bar: Value = 0.0
    roll_centre_height: Value = 0.0

    @property
    def linear(self) -> bool:
        """Whether spring and geometry are linear (the closed forms apply)."""
        return self.spring.linear and self.geometry.linear


@dataclass(frozen=True)
class Vehicle:
    """A body on a front and a rear axle, optionally interconnected.

    Parameters
    ----------
    body : Body
    front, rear : Axle
        The front (index 1) and rear (index 2) axles.
    coupling_stiffness : float or array
        Coupling stiffness Kc = 1K2 = 2K1 [N/m]; 0 for a conventional suspension.
        On the whole car it is shared by the two sides (Kc/2 between FL-RL, FR-RR).
    interconnection : array, optional
        A symmetric corner stiffness matrix [N/m] of shape ``(4, 4)``, or
        ``(*points, 4, 4)`` over a sweep, corners FL FR RL RR, added to the springs',
        bars' and coupling's (MODEL_NOTES section 7); None: none. Whole car only.
    """

    body: Body
    front: Axle
    rear: Axle
    coupling_stiffness: Value = 0.0
    interconnection: Any | None = None

    @property
    def whole_car(self) -> bool:
        """Whether the car has four corners (both axles have a track)."""
        return self.front.track is not None and self.rear.track is not None

    def check(self, wheelbase: Value | None = None) -> None:
        """Raise :class:`ModelInputError` unless the vehicle has one static attitude.

        ``wheelbase`` [m], when given, must equal ``a + b`` within
        :data:`WHEELBASE_TOLERANCE`; the suspension matrix must be positive definite
        (:func:`check_suspension`); a whole car's stiffness too, and its interconnection
        symmetric (:func:`service.model.whole_car_matrix.check_whole_car`), checked
        first unless the car is coupled (whose own check keeps its message).
        """
        self.body.check(wheelbase)
        if (self.front.track is None) != (self.rear.track is None):
            raise ModelInputError("a whole car has a track on both axles", parameter="track")
        if self.interconnection is not None and not self.whole_car:
            raise ModelInputError("an interconnection needs the whole car: give the track",
                                  parameter="interconnection")
        whole: Any = _whole_car_check() if self.whole_car else None
        kc = self.coupling_stiffness
        coupled = kc != 0.0 if type(kc) is float else bool(np.any(kc))
        if whole is not None and not coupled:      # its messages name the motion
            whole(self)
        check_suspension(self.front.spring.static_rate, self.rear.spring.static_rate,
                         self.coupling_stiffness)
        if whole is not None and coupled:          # a coupled car's own check first
            whole(self)


@dataclass(frozen=True)
class Load:
    """Longitudinal ground forces of the axles, negative when braking.

    Parameters
    ----------
    front_force, rear_force : float or array
        Fx1 and Fx2 [N].
    front_lateral_force, rear_lateral_force : float or array
        Fy1 and Fy2 [N]: ground forces along y (right), positive in a right-hand turn;
        whole car only.
    """

    front_force: Value
    rear_force: Value
    front_lateral_force: Value = 0.0
    rear_lateral_force: Value = 0.0

    @property
    def lateral_force(self) -> Value:
        """Fy = Fy1 + Fy2 [N]."""
        return self.front_lateral_force + self.rear_lateral_force

    @property
    def force(self) -> Value:
        """Fx = Fx1 + Fx2 [N]."""
        return self.front_force + self.rear_force

    @classmethod
    def split(cls, force: Value, *, force_ratio: Value | None = None,
              front_fraction: Value | None = None) -> Load:
        """Split a total force Fx [N] by ``force_ratio`` lambda = Fx1/Fx2 [-] (the
        paper's Table 2 definition; its eq. (11) substitutes the reciprocal: erratum 1)
        or by ``front_fraction`` Fx1/Fx [-]: exactly one of the two."""
        return cls(*split_force(force, force_ratio=force_ratio, front_fraction=front_fraction))


def split_force(force: Value, *, force_ratio: Value | None = None,
                front_fraction: Value | None = None) -> tuple[Value, Value]:
    """``(Fx1, Fx2)`` [N] of :meth:`Load.split`, for a caller that adds more to the load
    than the axle forces (one load built, not two)."""
    if (force_ratio is None) == (front_fraction is None):
        raise ModelInputError("give exactly one of force_ratio and front_fraction",
                              parameter="load")
    if front_fraction is None:
        assert force_ratio is not None
        front_fraction = force_ratio / (1.0 + force_ratio)
    front = force * front_fraction
    return front, force - front


@cache
def _whole_car_check() -> Callable[[Vehicle], None]:
    """:func:`service.model.whole_car_matrix.check_whole_car`, imported on first use (it
    builds on these classes) and kept."""
    from .whole_car_matrix import check_whole_car

    return check_whole_car


def check_suspension(front_stiffness: Value, rear_stiffness: Value,
                     coupling_stiffness: Value = 0.0) -> None:
    """Raise :class:`ModelInputError` unless the suspension matrix is positive definite.

    The suspension matrix ``Ks = [[K1, Kc], [Kc, K2]]`` (eq. (16) with Maxwell
    reciprocity ``1K2 = 2K1 = Kc``) is positive definite when ``K1 > 0`` and
    ``K1 K2 > Kc^2``; only then does the body have a unique static attitude.

    Parameters
    ----------
    front_stiffness, rear_stiffness : float or array
        K1 and K2 (1K1 and 2K2 when coupled) [N/m].
    coupling_stiffness : float or array
        Kc = 1K2 = 2K1 [N/m]; 0 for a conventional suspension.
    """
    k1, k2, kc = front_stiffness, rear_stiffness, coupling_stiffness
    index = first_false_index((k1 > 0) & (k1 * k2 > kc * kc))
    if index is not None:
        raise ModelInputError(
            "the suspension matrix [[K1, Kc], [Kc, K2]] must be positive definite "
            "(K1 > 0 and K1*K2 > Kc^2): the coupling stiffness is too large for the "
            "axle stiffnesses",
            parameter="coupling_stiffness", index=index)
