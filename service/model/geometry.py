"""Suspension derivatives from the side-view instant centre (SVIC) of each wheel.

In side view, a wheel moves about its instant centre. For a small vertical travel
the fore-and-aft travel of the point where the longitudinal force acts, per unit
vertical travel, is the suspension derivative ``dX/dZ`` of [1]. The force acts at
the contact patch when the brake or drive torque is reacted by the upright
(outboard brakes, a live axle: ``outboard``) and, in effect, at the wheel centre
when it is reacted by the body (inboard brakes, half-shafts: ``inboard``). With
``phi`` the angle of the line from that point to the SVIC,

- front: ``dX/dZ|1 = +tan(phi)``, anti-dive under braking, anti-lift under drive;
- rear: ``dX/dZ|2 = -tan(phi)``, anti-lift under braking, anti-squat under drive.

``tan(phi) = height / distance`` (outboard) or ``(height - wheel_radius) / distance``
(inboard), ``distance`` measured horizontally from the contact patch towards the
c.g. A sketch with the signs is in ``docs/GEOMETRY.md``.

The resulting anti percentage of an axle is ``100 (Fx_axle/Fx) tan(phi) L/h``
(see :func:`service.model.attitude.steady_state`): the classical anti-dive and
anti-squat percentages of Milliken & Milliken, *Race Car Vehicle Dynamics*, ch. 17.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from service.lazy import numpy as np
from service.model.errors import ModelInputError, first_true_index

if TYPE_CHECKING:
    from service.model.values import Value

__all__ = ["OUTBOARD", "INBOARD", "svic_slope", "derivative_from_svic", "derivative_from_anti",
           "Constant", "Curve", "Geometry"]

OUTBOARD = "outboard"
INBOARD = "inboard"


def svic_slope(distance: Any, height: Any, torque_reaction: str = OUTBOARD,
               wheel_radius: Any = None) -> Any:
    """Slope ``tan(phi)`` of the line to the side-view instant centre [-].

    Parameters
    ----------
    distance : float or array
        Horizontal distance of the SVIC from the contact patch, towards the c.g. [m], > 0.
    height : float or array
        Height of the SVIC above the ground [m].
    torque_reaction : {"outboard", "inboard"}
        Where the brake or drive torque is reacted: the line starts at the contact
        patch (``outboard``) or at the wheel centre (``inboard``).
    wheel_radius : float or array, optional
        Loaded wheel radius [m]; required for ``inboard``.
    """
    if torque_reaction == OUTBOARD:
        return height / distance
    if torque_reaction == INBOARD:
        if wheel_radius is None:
            raise ValueError("an inboard torque reaction needs the wheel radius")
        return (height - wheel_radius) / distance
    raise ValueError(f"unknown torque reaction {torque_reaction!r}")


def derivative_from_svic(axle: str, distance: Any, height: Any,
                         torque_reaction: str = OUTBOARD, wheel_radius: Any = None) -> Any:
    """Suspension derivative ``dX/dZ`` of an axle from its SVIC [-].

    Parameters
    ----------
    axle : {"front", "rear"}
        Which axle: the derivative is ``+tan(phi)`` at the front, ``-tan(phi)`` at
        the rear, so an SVIC above the line resists dive, lift and squat.
    distance, height, torque_reaction, wheel_radius
        As for :func:`svic_slope`.
    """
    slope = svic_slope(distance, height, torque_reaction, wheel_radius)
    if axle == "front":
        return slope
    if axle == "rear":
        return -slope
    raise ValueError(f"unknown axle {axle!r}")


def derivative_from_anti(axle: str, anti_percent: Value, axle_force: Value, total_force: Value,
                         cg_height: Value, wheelbase: Value) -> Value:
    """Suspension derivative ``dX/dZ`` of an axle from its anti percentage [-].

    The inverse of the anti percentage of the steady state
    (:func:`service.model.attitude.steady_state`): front
    ``anti = 100 (Fx1/Fx) dX/dZ|1 L/h``, rear ``anti = -100 (Fx2/Fx) dX/dZ|2 L/h``
    (``docs/GEOMETRY.md``), so

    - front: ``dX/dZ|1 = +anti/100 h/L / (Fx1/Fx)``;
    - rear: ``dX/dZ|2 = -anti/100 h/L / (Fx2/Fx)``.

    Parameters
    ----------
    axle : {"front", "rear"}
        Which axle.
    anti_percent : float or array
        Anti-dive, anti-lift or anti-squat of the axle [%].
    axle_force, total_force : float or array
        The axle's longitudinal ground force Fx1 or Fx2 and the total Fx [N].
    cg_height, wheelbase : float or array
        h and L [m].

    Raises
    ------
    ModelInputError
        (parameter ``"<axle>.anti_percent"``) where the axle carries no force or the total
        force is 0: no geometry gives an anti percentage there.
    """
    if axle not in ("front", "rear"):
        raise ValueError(f"unknown axle {axle!r}")
    index = first_true_index((np.asarray(axle_force) == 0) | (np.asarray(total_force) == 0))
    if index is not None:
        raise ModelInputError(
            f"anti_percent needs a longitudinal force on the {axle} axle (and a total force "
            "that is not 0): with none, no geometry gives an anti percentage",
            parameter=f"{axle}.anti_percent", index=index)
    sign = 1.0 if axle == "front" else -1.0
    return sign * anti_percent / 100.0 * cg_height / wheelbase * total_force / axle_force


@dataclass(frozen=True)
class Constant:
    """Geometry whose suspension derivative does not vary with travel.

    A geometry is an object with ``derivative(d)``, the suspension derivative
    ``dX/dZ`` [-] at the deflection ``d`` [m], and ``slope(d)``, its rate of change
    [1/m]; ``linear`` says whether the derivative is constant (the closed forms
    apply). A derivative given directly and one from an instant centre
    (:func:`derivative_from_svic`) are both constant.

    Parameters
    ----------
    value : float or array
        Suspension derivative dX/dZ [-].
    """

    value: Any

    linear = True

    def derivative(self, deflection: Any) -> Any:
        """dX/dZ [-] at a deflection [m]."""
        return self.value + 0.0 * deflection

    def slope(self, deflection: Any) -> Any:
        """d(dX/dZ)/dd [1/m] at a deflection [m]."""
        return 0.0 * deflection

    #: Deflections where the slope changes [m]: none.
    breakpoints = ()


@dataclass(frozen=True)
class Curve:
    """Geometry whose suspension derivative varies with travel: a table, linear between
    points and held at the end values beyond.

    Parameters
    ----------
    deflections : sequence of float
        Suspension deflections [m], strictly increasing.
    derivatives : sequence of float
        dX/dZ [-] at those deflections.
    """

    deflections: Any
    derivatives: Any

    linear = False

    def __post_init__(self) -> None:
        object.__setattr__(self, "deflections", np.asarray(self.deflections, dtype=float))
        object.__setattr__(self, "derivatives", np.asarray(self.derivatives, dtype=float))

    @property
    def breakpoints(self) -> Any:
        """The table's deflections [m]."""
        return tuple(self.deflections)

    def derivative(self, deflection: Any) -> Any:
        """dX/dZ [-] at a deflection [m]."""
        return np.interp(deflection, self.deflections, self.derivatives)

    def slope(self, deflection: Any) -> Any:
        """d(dX/dZ)/dd [1/m] at a deflection [m] (right-hand at a point; 0 beyond)."""
        x = self.deflections
        slopes = np.diff(self.derivatives) / np.diff(x)
        d = np.asarray(deflection, dtype=float)
        index = np.clip(np.searchsorted(x, d, side="right") - 1, 0, len(x) - 2)
        inside = (d >= x[0]) & (d < x[-1])
        return np.where(inside, slopes[index], 0.0)


#: Any geometry of the model.
Geometry = Constant | Curve
