"""Suspension springs at the wheel: force change against deflection, and its rate.

A spring is an object with ``force(d)`` [N] and ``rate(d)`` [N/m] of the deflection
``d`` from the static position (compression positive), and ``static_rate`` [N/m], the
rate that linear analyses (modes, ride) use. Parameters may be floats or numpy arrays
(a sweep), and so may ``d``: the arithmetic broadcasts.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

__all__ = ["Linear"]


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
    def static_rate(self):
        """Rate about the static position [N/m]."""
        return self.stiffness

    def force(self, deflection):
        """Force change at the wheel [N] for a deflection [m], compression positive."""
        return self.stiffness * deflection

    def rate(self, deflection):
        """Rate dF/dd [N/m] at a deflection [m]."""
        return self.stiffness + 0.0 * deflection
