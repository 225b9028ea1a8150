"""The brake balance of many designs at once, each at its own braking rate.

The columns of :func:`service.model.braking.brake_balance` that are one number per
design, for arrays of designs: the closed forms of :mod:`service.model.braking`
broadcast over the designs; the regulation's verdict is
:func:`service.model.braking.regulation_failures` once per distinct design.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

from service.lazy import numpy as np
from service.model.braking import (
    adhesion_utilisation,
    check_rates,
    critical_rate,
    efficiency,
    max_deceleration,
    regulation_failures,
)
from service.model.errors import ModelInputError, first_false_index

if TYPE_CHECKING:
    from service.model.values import Value

__all__ = ["BRAKING_COLUMNS", "braking_columns"]

#: The columns, by their path in the ``/v1/braking`` answer.
BRAKING_COLUMNS = ("critical_deceleration", "efficiency", "adhesion_utilisation.front",
                   "adhesion_utilisation.rear", "max_deceleration", "regulation.passes")


def braking_columns(*, a: Value, b: Value, cg_height: Value, front_fraction: Value,
                    deceleration: Value, adhesion: Value, category: str = "M1",
                    names: Sequence[str] = BRAKING_COLUMNS) -> dict[str, Value]:
    """Brake-balance numbers of designs (floats or arrays, broadcast together).

    Parameters
    ----------
    a, b, cg_height : float or array
        c.g. to front axle, to rear axle, c.g. height [m].
    front_fraction : float or array
        Front share phi = Fx1/Fx of the brake force [-].
    deceleration : float or array
        Each design's braking rate z, > 0 and below a/h [g].
    adhesion : float
        Road adhesion mu, > 0 [-].
    category : {'M1', 'N1'}
        The regulation's vehicle category.
    names : sequence of str
        The columns wanted (of :data:`BRAKING_COLUMNS`).

    Returns
    -------
    dict
        ``critical_deceleration`` z* [g] (NaN when none); ``efficiency``
        ``z/max(f1, f2)`` [-]; ``adhesion_utilisation.front`` and ``.rear`` f1, f2 at
        z [-]; ``max_deceleration`` on mu [g]; ``regulation.passes`` 1 or 0.

    Raises
    ------
    ModelInputError
        (parameter ``"load"``) where a design does not brake (z <= 0 or unknown
        weight), or brakes so hard that the rear axle is unloaded; (``"adhesion"``)
        where the rear axle would lift off before any axle locks on mu.
    """
    z = np.asarray(deceleration, dtype=float)
    index = first_false_index(z > 0)
    if index is not None:
        raise ModelInputError("the braking outputs need a braking design: a weight or mass "
                              "and longitudinal.acceleration_g < 0 (or a negative force)",
                              parameter="load", index=index)
    check_rates(a, cg_height, z, parameter="load")
    out: dict[str, Value] = {}
    wanted = set(names)
    if wanted & {"efficiency", "adhesion_utilisation.front", "adhesion_utilisation.rear"}:
        f1, f2 = adhesion_utilisation(a, b, cg_height, front_fraction, z)
        out.update({"adhesion_utilisation.front": f1, "adhesion_utilisation.rear": f2,
                    "efficiency": efficiency(z, f1, f2)})
    if "critical_deceleration" in wanted:
        rate = critical_rate(a, b, cg_height, front_fraction)
        out["critical_deceleration"] = np.where(rate > 0, rate, np.nan)
    if "max_deceleration" in wanted:
        out["max_deceleration"] = max_deceleration(a, b, cg_height, front_fraction,
                                                   adhesion + 0.0 * z)[0]
    if "regulation.passes" in wanted:
        rows = np.stack(np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in
                                              (a, b, cg_height, front_fraction, z))), -1)
        flat = rows.reshape(-1, 5)
        unique, inverse = np.unique(flat[:, :4], axis=0, return_inverse=True)
        passes = np.array([0.0 if regulation_failures(float(row[0]), float(row[1]),
                                                      float(row[2]), float(row[3]), category)
                           else 1.0 for row in unique])
        out["regulation.passes"] = passes[inverse.ravel()].reshape(rows.shape[:-1])
    if not all(np.all(np.isfinite(out[n])) for n in names if n != "critical_deceleration"):
        bad = next(n for n in names if n != "critical_deceleration"
                   and not np.all(np.isfinite(out[n])))
        raise ModelInputError(f"the inputs make {bad} overflow; use physical values",
                              parameter="load",
                              index=first_false_index(np.isfinite(out[bad])))
    return {n: out[n] for n in names}
