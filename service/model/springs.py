"""Suspension springs at the wheel: force change against deflection, and its rate.

A spring is an object with ``force(d)`` [N] and ``rate(d)`` [N/m] of the deflection
``d`` from the static position (compression positive), and ``static_rate`` [N/m], the
rate that linear analyses (modes, ride) use. Parameters may be floats or numpy arrays
(a sweep), and so may ``d``: the arithmetic broadcasts. A piecewise-linear spring
also lists its ``breakpoints`` (the deflections [m] where its rate changes), so that
the steady state can be solved exactly segment by segment, and its ``stop_force(d)``
[N] (0 without stops).
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields, is_dataclass
from functools import cached_property
from typing import Any

from service.lazy import numpy as np

__all__ = ["Linear", "Curve", "Stop", "WithStops", "Spring", "TABLE", "spring_parameters"]

#: Field metadata of a table (a curve's points): one array whatever the points, never
#: one value per point of a sweep.
TABLE = {"table": True}


@dataclass(frozen=True)
class Linear:
    """A linear spring, ``force = K d``.

    Parameters
    ----------
    stiffness : float or array
        Effective spring stiffness at the wheel K [N/m].
    """

    stiffness: Any

    #: Whether force is linear in the deflection (the closed forms apply).
    linear = True

    @property
    def static_rate(self) -> Any:
        """Rate about the static position [N/m]."""
        return self.stiffness

    def force(self, deflection: Any) -> Any:
        """Force change at the wheel [N] for a deflection [m], compression positive."""
        return self.stiffness * deflection

    def rate(self, deflection: Any) -> Any:
        """Rate dF/dd [N/m] at a deflection [m]."""
        return self.stiffness + 0.0 * deflection

    #: Deflections where the rate changes [m]: none.
    breakpoints = ()

    def stop_force(self, deflection: Any) -> Any:
        """Force of the stops [N]: none."""
        return 0.0 * deflection


def _above(x: Any) -> Any:
    """``max(x, 0)`` [unit of x], elementwise; plain Python for one float point (a
    comparison, cheaper than a call of the builtin ``max``; the same float, ``x``
    itself unless ``x < 0``)."""
    if type(x) is float:
        return 0.0 if x < 0.0 else x
    return np.maximum(x, 0.0)


def _below(x: Any) -> Any:
    """``min(x, 0)`` [unit of x], elementwise; plain Python for one float point (as
    the builtin ``min``: ``x`` itself unless ``x > 0``)."""
    if type(x) is float:
        return 0.0 if x > 0.0 else x
    return np.minimum(x, 0.0)


def _where(condition: Any, value: Any) -> Any:
    """``value`` where ``condition``, else 0 [unit of value]; plain Python for one
    float point."""
    if type(condition) is bool and type(value) is float:
        return value if condition else 0.0
    return np.where(condition, value, 0.0)


def _table_slopes(x: Any, y: Any) -> Any:
    """Slopes of the segments of a table [unit of y per unit of x]."""
    return np.diff(y) / np.diff(x)


@dataclass(frozen=True)
class Curve:
    """A tabulated spring: force change against deflection, linear between points and
    continued with the end segments' slopes beyond.

    Parameters
    ----------
    deflections : sequence of float
        Deflections from the static position [m], strictly increasing, 0 among them.
    forces : sequence of float
        Force changes at the wheel [N], strictly increasing, 0 at deflection 0.
    """

    deflections: Any = field(metadata=TABLE)
    forces: Any = field(metadata=TABLE)

    linear = False

    def __post_init__(self) -> None:
        object.__setattr__(self, "deflections", np.asarray(self.deflections, dtype=float))
        object.__setattr__(self, "forces", np.asarray(self.forces, dtype=float))

    @cached_property
    def slopes(self) -> Any:
        """Slopes of the segments [N/m] (computed once: the table does not change)."""
        return _table_slopes(self.deflections, self.forces)

    @property
    def static_rate(self) -> Any:
        """Mean slope of the segments that meet at deflection 0 [N/m]."""
        at = int(np.flatnonzero(self.deflections == 0.0)[0])
        slopes = self.slopes
        meeting = slopes[max(at - 1, 0):at + 1]
        return float(np.mean(meeting))

    @property
    def breakpoints(self) -> Any:
        """The table's deflections [m]."""
        return tuple(self.deflections)

    def force(self, deflection: Any) -> Any:
        """Force change [N] at a deflection [m]."""
        x, f, slopes = self.deflections, self.forces, self.slopes
        d = np.asarray(deflection, dtype=float)
        return (np.interp(d, x, f) + slopes[0] * np.minimum(d - x[0], 0.0)
                + slopes[-1] * np.maximum(d - x[-1], 0.0))

    def rate(self, deflection: Any) -> Any:
        """Rate dF/dd [N/m] at a deflection [m] (the right-hand slope at a point)."""
        d = np.asarray(deflection, dtype=float)
        index = np.clip(np.searchsorted(self.deflections, d, side="right") - 1, 0,
                        len(self.deflections) - 2)
        return self.slopes[index]

    def stop_force(self, deflection: Any) -> Any:
        """Force of the stops [N]: none."""
        return 0.0 * np.asarray(deflection, dtype=float)


@dataclass(frozen=True)
class Stop:
    """A bump or rebound stop at the wheel.

    Parameters
    ----------
    clearance : float or array
        Travel from the static position before the stop engages [m], >= 0.
    stiffness : float or array
        Rate of the stop at the wheel [N/m], > 0.
    """

    clearance: Any
    stiffness: Any


@dataclass(frozen=True)
class WithStops:
    """A spring with optional bump and rebound stops: the bump stop adds
    ``k (d - c)`` for ``d > c``, the rebound stop ``k (d + c)`` for ``d < -c``.

    Parameters
    ----------
    spring : Linear or Curve
        The spring without its stops.
    bump, rebound : Stop, optional
        The stops; None when absent.
    """

    spring: Any
    bump: Any = None
    rebound: Any = None

    linear = False

    @property
    def static_rate(self) -> Any:
        """The spring's static rate [N/m]: linear analyses do not see the stops."""
        return self.spring.static_rate

    @property
    def breakpoints(self) -> Any:
        """The spring's breakpoints and the stops' engagement deflections [m]."""
        points = tuple(self.spring.breakpoints)
        if self.bump is not None:
            points += (self.bump.clearance,)
        if self.rebound is not None:
            points += (-self.rebound.clearance,)
        return points

    def stop_force(self, deflection: Any) -> Any:
        """Force of the stops [N]: > 0 in the bump stop, < 0 in the rebound stop."""
        force = 0.0 * deflection
        bump, rebound = self.bump, self.rebound
        if bump is not None:
            force = force + bump.stiffness * _above(deflection - bump.clearance)
        if rebound is not None:
            force = force + rebound.stiffness * _below(deflection + rebound.clearance)
        return force

    def force(self, deflection: Any) -> Any:
        """Force change of spring and stops [N] at a deflection [m]."""
        return self.spring.force(deflection) + self.stop_force(deflection)

    def rate(self, deflection: Any) -> Any:
        """Rate [N/m] at a deflection [m] (right-hand at a kink)."""
        rate = self.spring.rate(deflection)
        bump, rebound = self.bump, self.rebound
        if bump is not None:
            rate = rate + _where(deflection >= bump.clearance, bump.stiffness)
        if rebound is not None:
            rate = rate + _where(deflection < -rebound.clearance, rebound.stiffness)
        return rate


#: Any spring of the model.
Spring = Linear | Curve | WithStops


def spring_parameters(spring: Any) -> list[Any]:
    """The parameters of a spring that may be swept [N/m, m]: every field of its
    dataclass and of the springs and stops it holds, but tables (:data:`TABLE`) and the
    stops it has not (None)."""
    numbers: list[Any] = []
    for f in fields(spring):
        value = getattr(spring, f.name)
        if f.metadata.get("table") or value is None:
            continue
        if is_dataclass(value):
            numbers += spring_parameters(value)
        else:
            numbers.append(value)
    return numbers
