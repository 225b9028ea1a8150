"""Brake balance of a two-axle vehicle with a fixed front-rear brake force split.

A rigid vehicle braking at the rate ``z`` (deceleration in units of g) on level
ground, with the front axle carrying the share ``phi = Fx1/Fx`` of the brake force
(the paper's force ratio ``lambda = Fx1/Fx2 = phi/(1 - phi)``). Aerodynamic and
rolling resistance are neglected, so that the ground brake force is ``z W``. The
formulas, each given with its function, are the textbook ones of [2]; the checks are those of
UN ECE R13 (and R13-H) Annex 10, section 3.1 (EU Directive 71/320/EEC, Annex II).

Every function takes Python floats or numpy arrays of rates alike, except
:func:`regulation_failures` and :func:`brake_balance`, which work on their own
check grid.

References
----------
.. [1] UN ECE Regulation No. 13-H, Annex 5 (and No. 13, Annex 10), "Distribution of
   braking among the axles of vehicles", sections 3.1.1 (the k-line) and 3.1.2
   (the front axle's adhesion utilisation above the rear's).
.. [2] Limpert, R., "Brake Design and Safety", 3rd ed., SAE, 2011, chapter 7
   (adhesion utilisation, ideal distribution, braking efficiency).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any, cast

from service.lazy import numpy as np

from .errors import ModelInputError, first_false_index

if TYPE_CHECKING:
    import numpy.typing as npt

    from .results import BrakeBalance
    from .values import FloatArray, Value

__all__ = [
    "REGULATION_STEP", "K_LINE", "FRONT_ABOVE_REAR", "axle_loads", "adhesion_utilisation",
    "ideal_front_fraction", "critical_deceleration", "critical_rate", "locks_first", "efficiency",
    "max_deceleration", "regulation_grid", "regulation_failures", "check_rates",
    "brake_balance",
]

#: Step of the grid of braking rates on which the regulation's rules are checked [g].
REGULATION_STEP = 0.005

#: The k-line of R13 Annex 10 3.1.1: for k in [K_MIN, K_MAX], z >= Z0 + SLOPE (k - K_MIN).
K_LINE = {"k_min": 0.20, "k_max": 0.80, "z0": 0.10, "slope": 0.85}

#: R13 Annex 10 3.1.2, by vehicle category: the range of rates [g] over which the
#: front axle's utilisation curve must lie above the rear's, and for M1 the range
#: in which an inversion is allowed while the rear curve stays within ``margin``
#: above the line k = z.
FRONT_ABOVE_REAR: dict[str, dict[str, Any]] = {
    "M1": {"from": 0.15, "to": 0.80, "inversion": (0.30, 0.45), "margin": 0.05},
    "N1": {"from": 0.15, "to": 0.50, "inversion": None, "margin": None},
}

#: Relative tolerance within which the two axles' utilisations count as equal [-].
EQUAL_TOLERANCE = 1e-9


def axle_loads(weight: Value, a: Value, b: Value, cg_height: Value,
               z: Value) -> tuple[Value, Value]:
    """Dynamic axle normal loads while braking at the rate ``z``.

    Parameters
    ----------
    weight : float
        Vehicle weight W [N].
    a, b : float
        Distances from the c.g. to the front and to the rear axle [m].
    cg_height : float
        Height h of the c.g. above the ground [m].
    z : float or array
        Braking rate, deceleration over g [g].

    Returns
    -------
    tuple
        ``(N1, N2)`` front and rear normal loads [N]:
        ``N1 = W (b + z h)/L``, ``N2 = W (a - z h)/L``.
    """
    wheelbase = a + b
    transfer = z * cg_height
    return weight * (b + transfer) / wheelbase, weight * (a - transfer) / wheelbase


def adhesion_utilisation(a: Value, b: Value, cg_height: Value, front_fraction: Value,
                         z: Value) -> tuple[Value, Value]:
    """Adhesion utilisation of each axle: its brake force over its normal load.

    Parameters
    ----------
    a, b : float
        Distances from the c.g. to the front and to the rear axle [m].
    cg_height : float
        Height h of the c.g. above the ground [m].
    front_fraction : float
        Front share phi = Fx1/Fx of the brake force [-].
    z : float or array
        Braking rate [g]; below ``a/h`` (the rear axle keeps some load).

    Returns
    -------
    tuple
        ``(f1, f2)`` [-]: ``f1 = phi z L/(b + z h)``, ``f2 = (1 - phi) z L/(a - z h)``,
        the friction coefficient each axle needs so as not to lock.
    """
    wheelbase = a + b
    transfer = z * cg_height
    return (front_fraction * z * wheelbase / (b + transfer),
            (1.0 - front_fraction) * z * wheelbase / (a - transfer))


def ideal_front_fraction(a: Value, b: Value, cg_height: Value, z: Value) -> Value:
    """The front share that makes both axles use the same adhesion, ``(b + z h)/L`` [-].

    Parameters
    ----------
    a, b : float
        Distances from the c.g. to the front and to the rear axle [m].
    cg_height : float
        Height h of the c.g. above the ground [m].
    z : float or array
        Braking rate [g].
    """
    return (b + z * cg_height) / (a + b)


def critical_deceleration(a: float, b: float, cg_height: float,
                          front_fraction: float) -> float | None:
    """The braking rate at which both axles lock together, ``z* = (phi L - b)/h`` [g].

    The installed share equals the ideal one there (``phi_ideal(z*) = phi``), so
    ``f1 = f2 = z*``. Below z* the front axle is over-braked and locks first, above
    it the rear.

    Parameters
    ----------
    a, b : float
        Distances from the c.g. to the front and to the rear axle [m].
    cg_height : float
        Height h of the c.g. above the ground [m].
    front_fraction : float
        Front share phi = Fx1/Fx of the brake force [-].

    Returns
    -------
    float or None
        z* [g]; None when it is not positive (then the rear locks first at every
        rate: ``f1 > f2`` exactly where ``z h < phi L - b``).
    """
    rate = cast(float, critical_rate(a, b, cg_height, front_fraction))   # floats in
    return rate if rate > 0 else None


def critical_rate(a: Value, b: Value, cg_height: Value, front_fraction: Value) -> Value:
    """``(phi L - b)/h`` [g]: the rate z* of :func:`critical_deceleration` where it is
    positive; of one design or, broadcast, of many."""
    return (front_fraction * (a + b) - b) / cg_height


def _which(front: Value, rear: Value) -> npt.NDArray[np.str_]:
    """'front', 'rear' or 'both' (equal to a relative EQUAL_TOLERANCE), elementwise."""
    front, rear = np.asarray(front, dtype=float), np.asarray(rear, dtype=float)
    scale = np.maximum(np.abs(front), np.abs(rear))
    both = (np.abs(front - rear) <= EQUAL_TOLERANCE * scale) & np.isfinite(scale)
    return np.where(both, "both", np.where(front > rear, "front", "rear"))


def locks_first(f1: Value, f2: Value) -> npt.NDArray[np.str_]:
    """Which axle locks first as the brake pressure rises: the one of higher utilisation.

    Parameters
    ----------
    f1, f2 : float or array
        Front and rear adhesion utilisation [-].

    Returns
    -------
    numpy.ndarray
        ``'front'``, ``'rear'``, or ``'both'`` where ``f1 = f2`` (at z*), elementwise.
    """
    return _which(f1, f2)


def efficiency(z: Value, f1: Value, f2: Value) -> Value:
    """Braking efficiency ``E = z/max(f1, f2)`` [-]: the rate reached per unit of the
    adhesion the most demanding axle needs (1 at the ideal distribution, never above).

    Parameters
    ----------
    z : float or array
        Braking rate, > 0 [g].
    f1, f2 : float or array
        Front and rear adhesion utilisation [-].
    """
    return z / np.maximum(f1, f2)


def max_deceleration(a: Value, b: Value, cg_height: Value, front_fraction: Value,
                     adhesion: Value) -> tuple[FloatArray, npt.NDArray[np.str_]]:
    """The largest braking rate with no axle locked, on a road of adhesion ``mu``.

    The front axle locks where ``f1 = mu``, at ``mu b/(phi L - mu h)`` (only where
    ``phi L > mu h``: otherwise the front never reaches ``mu``); the rear where
    ``f2 = mu``, at ``mu a/((1 - phi) L + mu h)``. The answer is the lower of the two.

    Parameters
    ----------
    a, b : float
        Distances from the c.g. to the front and to the rear axle [m].
    cg_height : float
        Height h of the c.g. above the ground [m].
    front_fraction : float
        Front share phi = Fx1/Fx of the brake force [-].
    adhesion : float or array
        Tyre-road adhesion coefficient mu, > 0 [-].

    Returns
    -------
    tuple
        ``(z, locks)``: the rate [g] and the axle that locks there (``'front'``,
        ``'rear'`` or ``'both'``), as arrays shaped like ``adhesion``.

    Raises
    ------
    ModelInputError
        At that rate the rear axle would carry no load (``z >= a/h``: only when all
        the braking is on the front axle), naming the parameter ``"adhesion"`` and the
        rate's index.
    """
    mu = np.asarray(adhesion, dtype=float)
    wheelbase, h, phi = a + b, cg_height, front_fraction
    front_span = phi * wheelbase - mu * h
    with np.errstate(divide="ignore", invalid="ignore"):
        front = np.where(front_span > 0, mu * b / front_span, np.inf)
    rear = mu * a / ((1.0 - phi) * wheelbase + mu * h)
    rate = np.minimum(front, rear)
    index = first_false_index(rate < a / h)
    if index is not None:
        raise ModelInputError(
            f"at adhesion {float(np.ravel(mu)[index]):g} the rear axle would lift off "
            f"(z >= a/h = {a / h:g}) before any axle locks",
            parameter="adhesion", index=index)
    return rate, _which(rear, front)   # the lower rate is the axle that locks


def check_rates(a: Value, cg_height: Value, z: Value,
                parameter: str = "decelerations") -> None:
    """Raise :class:`ModelInputError` where the rear axle would carry no load.

    Parameters
    ----------
    a : float
        Distance from the c.g. to the front axle [m].
    cg_height : float
        Height h of the c.g. above the ground [m].
    z : float or array
        Braking rates [g]; each must be below ``a/h``, where ``N2 = 0``.
    parameter : str
        The model parameter the rates are (``"decelerations"``), named by the error.
    """
    index = first_false_index(np.asarray(z) < a / cg_height)
    if index is not None:
        raise ModelInputError(
            f"at z = {float(np.ravel(z)[index]):g} g the rear axle would carry no load "
            f"(z >= a/h = {a / cg_height:g}); brake at lower rates",
            parameter=parameter, index=index)


def regulation_grid(top: float = 0.80) -> FloatArray:
    """The rates ``0, 0.005, ..., top`` [g] on which the regulation is checked.

    ``k/200`` is the double nearest to each multiple of 0.005, so that the rule's
    bounds (0.15, 0.30, 0.45, 0.50, 0.80) are grid points exactly.
    """
    steps = round(top / REGULATION_STEP)
    return np.arange(steps + 1) / round(1 / REGULATION_STEP)


def _ranges(z: FloatArray, failing: npt.NDArray[np.bool_],
            rule: str) -> list[dict[str, Any]]:
    """The runs of consecutive failing grid points as ``{rule, from, to}`` [g]."""
    failures = []
    start = None
    for i, bad in enumerate(failing):
        if bad and start is None:
            start = i
        if start is not None and (not bad or i == len(failing) - 1):
            end = i if bad else i - 1
            failures.append({"rule": rule, "from": float(z[start]), "to": float(z[end])})
            start = None
    return failures


def regulation_failures(a: float, b: float, cg_height: float, front_fraction: float,
                        category: str) -> list[dict[str, Any]]:
    """Where the distribution breaks UN ECE R13 Annex 10 3.1 (one load state).

    - ``k_line`` (3.1.1): at every rate where an axle's utilisation k is between
      0.2 and 0.8, ``z >= 0.10 + 0.85 (k - 0.20)``. Since ``k <= 0.8`` makes the
      bound at most 0.61, no rate above 0.8 can fail, so the check grid 0..0.8 is
      complete.
    - ``front_above_rear`` (3.1.2): ``f1 >= f2`` for every z in the category's range
      (M1: 0.15 to 0.8, N1: 0.15 to 0.5); for M1 between 0.30 and 0.45 the rear
      curve may be above the front's if ``f2 <= z + 0.05``. Grid rates at or above
      ``a/h`` (the rear axle unloaded) count as the rear locking first.

    Parameters
    ----------
    a, b : float
        Distances from the c.g. to the front and to the rear axle [m].
    cg_height : float
        Height h of the c.g. above the ground [m].
    front_fraction : float
        Front share phi = Fx1/Fx of the brake force [-].
    category : {'M1', 'N1'}
        The vehicle category of the regulation.

    Returns
    -------
    list of dict
        ``{"rule", "from", "to"}``: each range [g] of consecutive check-grid rates
        (step :data:`REGULATION_STEP`) that fail a rule, by rule then rate.
    """
    rule = FRONT_ABOVE_REAR[category]
    z = regulation_grid()
    unloaded = z >= a / cg_height
    safe = np.where(unloaded, 0.0, z)
    f1, f2 = adhesion_utilisation(a, b, cg_height, front_fraction, safe)
    f2 = np.where(unloaded, np.inf, f2)

    line = K_LINE
    k_fails = np.zeros(z.shape, dtype=bool)
    for k in (f1, f2):
        in_range = (k >= line["k_min"]) & (k <= line["k_max"])
        k_fails |= in_range & (z < line["z0"] + line["slope"] * (k - line["k_min"]))

    inverted = f2 > f1 * (1.0 + EQUAL_TOLERANCE)
    order_fails = inverted & (z >= rule["from"]) & (z <= rule["to"])
    if rule["inversion"] is not None:
        low, high = rule["inversion"]
        allowed = (z >= low) & (z <= high) & (f2 <= z + rule["margin"])
        order_fails &= ~allowed
    return [*_ranges(z, k_fails, "k_line"), *_ranges(z, order_fails, "front_above_rear")]


def _check_finite(values: dict[str, Any]) -> None:
    for name, value in values.items():
        index = first_false_index(np.isfinite(value))
        if index is not None:
            raise ModelInputError(
                f"the inputs are of a magnitude that makes {name} overflow to a "
                "non-finite number; use physical values", index=index)


def brake_balance(*, a: float, b: float, cg_height: float, front_fraction: float,
                  decelerations: Value, adhesion: Value, category: str = "M1",
                  weight: float | None = None, grade: float = 0.0) -> BrakeBalance:
    """Everything about one fixed brake distribution: loads, utilisation, locking,
    efficiency, limits on given roads and the regulation's verdict.

    Parameters
    ----------
    a, b : float
        Distances from the c.g. to the front and to the rear axle [m].
    cg_height : float
        Height h of the c.g. above the ground [m].
    front_fraction : float
        Front share phi = Fx1/Fx of the brake force, in [0, 1] [-].
    decelerations : array
        Braking rates z, each > 0 and below ``a/h`` [g].
    adhesion : array
        Tyre-road adhesion coefficients mu, each > 0 [-].
    category : {'M1', 'N1'}
        The vehicle category of the regulation.
    weight : float, optional
        Vehicle weight W [N]; without it the axle loads are None.
    grade : float
        Road angle alpha, uphill positive [rad]: the loads, utilisations, limits and
        z* of :func:`service.model.pitchplane.graded_braking`; the regulation is
        checked on level ground, where R13 defines it. Uphill, a rate at or below
        ``sin(alpha)`` needs no brake force: its axle loads, ideal share, utilisations
        and efficiency are NaN, and its ``locks_first`` is ``'none'``.

    Returns
    -------
    dict
        ``critical_deceleration`` z* [g] or None; ``deceleration`` [g];
        ``axle_load`` ``{"front", "rear"}`` N1, N2 [N] or None;
        ``ideal_front_fraction`` [-]; ``adhesion_utilisation`` ``{"front", "rear"}``
        [-]; ``locks_first`` (strings); ``efficiency`` [-]; ``max_deceleration``
        ``[{"adhesion", "deceleration", "locks"}]``; ``regulation``
        ``{"category", "passes", "failures"}``.

    Raises
    ------
    ModelInputError
        A rate at which the rear axle carries no load (parameter ``"decelerations"``),
        an adhesion at which it would lift off before locking, or a result that
        overflows.
    """
    if grade:
        return _graded_balance(a=a, b=b, cg_height=cg_height, front_fraction=front_fraction,
                               decelerations=decelerations, adhesion=adhesion,
                               category=category, weight=weight, grade=grade)
    z = np.asarray(decelerations, dtype=float)
    mu = np.asarray(adhesion, dtype=float)
    check_rates(a, cg_height, z)
    with np.errstate(over="ignore", invalid="ignore"):    # overflow is checked below
        f1, f2 = adhesion_utilisation(a, b, cg_height, front_fraction, z)
        limit, locks = max_deceleration(a, b, cg_height, front_fraction, mu)
        loads = None if weight is None else axle_loads(weight, a, b, cg_height, z)
        ideal = ideal_front_fraction(a, b, cg_height, z)
        eff = efficiency(z, f1, f2)
    _check_finite({"adhesion_utilisation": (f1, f2), "ideal_front_fraction": ideal,
                   "efficiency": eff, "max_deceleration": limit,
                   **({"axle_load": loads} if loads is not None else {})})
    critical = critical_deceleration(a, b, cg_height, front_fraction)
    if critical is not None and not math.isfinite(critical):
        raise ModelInputError("the inputs are of a magnitude that makes "
                              "critical_deceleration overflow; use physical values")
    failures = regulation_failures(a, b, cg_height, front_fraction, category)
    return {
        "critical_deceleration": critical,
        "deceleration": z,
        "axle_load": None if loads is None else {"front": loads[0], "rear": loads[1]},
        "ideal_front_fraction": ideal,
        "adhesion_utilisation": {"front": f1, "rear": f2},
        "locks_first": locks_first(f1, f2).tolist(),
        "efficiency": eff,
        "max_deceleration": [{"adhesion": float(m), "deceleration": float(r), "locks": str(k)}
                             for m, r, k in zip(mu, limit, locks)],
        "regulation": {"category": category, "passes": not failures, "failures": failures},
    }


def _graded_balance(*, a: float, b: float, cg_height: float, front_fraction: float,
                    decelerations: Value, adhesion: Value, category: str,
                    weight: float | None, grade: float) -> BrakeBalance:
    """:func:`brake_balance` on a grade (:func:`service.model.pitchplane.graded_braking`)."""
    from .pitchplane import graded_braking

    with np.errstate(over="ignore", invalid="ignore"):
        result = graded_braking(a=a, b=b, cg_height=cg_height, front_fraction=front_fraction,
                                decelerations=decelerations, adhesion=adhesion, grade=grade,
                                weight=weight)
    limit, rear, front = result.pop("max_deceleration")
    braked = result.pop("braked")
    f1, f2 = result["adhesion_utilisation"]["front"], result["adhesion_utilisation"]["rear"]
    loads = result["axle_load"]
    _check_finite({"adhesion_utilisation": (f1[braked], f2[braked]),  # NaN: no brake force
                   "ideal_front_fraction": result["ideal_front_fraction"][braked],
                   "efficiency": result["efficiency"][braked], "max_deceleration": limit,
                   **({"axle_load": (loads["front"][braked], loads["rear"][braked])}
                      if loads else {})})
    critical = result["critical_deceleration"]
    if critical is not None and not math.isfinite(critical):
        raise ModelInputError("the inputs are of a magnitude that makes "
                              "critical_deceleration overflow; use physical values")
    failures = regulation_failures(a, b, cg_height, front_fraction, category)
    mu = np.asarray(adhesion, dtype=float)
    return {
        "critical_deceleration": critical,
        "deceleration": result["deceleration"],
        "axle_load": loads,
        "ideal_front_fraction": result["ideal_front_fraction"],
        "adhesion_utilisation": result["adhesion_utilisation"],
        "efficiency": result["efficiency"],
        "locks_first": np.where(braked, locks_first(f1, f2), "none").tolist(),
        "max_deceleration": [{"adhesion": float(m), "deceleration": float(r), "locks": str(k)}
                             for m, r, k in zip(mu, limit, _which(rear, front))],
        "regulation": {"category": category, "passes": not failures, "failures": failures},
    }
