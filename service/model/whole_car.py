"""The steady state of the whole car: four corners, roll, lateral load transfer, lift.

The linear car of MODEL_NOTES.md section 7 (spring curves, stops and derivative
curves: :mod:`service.model.whole_car_nonlinear`, the same equations). Unknowns are
the body's ``q = (Z, theta, phi)`` and the corners' suspension deflections ``d`` (FL
FR RL RR, compression positive); the corners move by ``u = J q``
(:mod:`service.model.whole_car_matrix`).

- Ground forces: each axle's ``Fx`` and ``Fy`` are shared between its wheels in
  proportion to their loads; by virtual work they act on the suspension as the
  geometry forces ``g_i = (N_i/N_axle) c_i``, ``c_i = Fx_axle D_i + Fy_axle E_i``,
  ``E = -2 h_r/t`` on the left wheel and ``+2 h_r/t`` on the right. The axle loads
  ``N_axle`` are statically determined (the pitch plane's, grade and aero included),
  so with ``N_i = N0_i + (K d)_i - g_i`` the geometry stays linear:
  ``g_i = s_i (N0_i + (K d)_i)``, ``s_i = c_i/(N_axle + c_i)``.
- The body: ``J^T dN = e + W_s h1 phi e3``, ``dN = K d - g`` the tyre load changes,
  ``e = (dW1 + dW2, b dW2 - a dW1, -Fy h)`` (``(0, Fx h, -Fy h)`` on a level road in
  still air), ``W_s h1 phi`` the c.g. shift of roll (``W_s`` the sprung weight,
  ``h1 = h - h_ra``).
- A corner on the ground: ``u_i = d_i + dN_i/kt_i`` (``kt_i`` half the axle's tyre
  rate; rigid: ``d_i = u_i``). A lifted corner: ``N_i = 0``, so no ground force and
  ``N0_i + (K d)_i = 0``, its wheel clear of the ground, ``u_i - d_i <= -N0_i/kt_i``.

Wheel lift is a complementarity: the no-lift state and each single-lift state are
solved (five linear systems of seven unknowns per point; a lift changes one row, so
one batched solve of the no-lift system gives all five, :func:`_all_states`), and the
states whose conditions hold are kept: every load at least ``-LOAD_TOLERANCE W``, a
lifted wheel at most ``LENGTH_TOLERANCE`` times the state's largest travel below its
free height, and the state stable, its stiffness on the wheels left on the ground
positive definite (a lifted state may be an equilibrium that the weight's roll moment
tips, which is none to rest in). At the lift threshold the no-lift and the lift
states are one state (their loads agree within ``SAME_TOLERANCE W``): that one
answers. No state: the car would tip (two wheels off, which the small-angle
model cannot follow); two different states: refused, never one picked.

The usual point is answered without these systems by compiled loops
(:mod:`service.model.whole_car_point`: on rigid tyres the no-lift state's three
unknowns; on tyres or nonlinear, the states iterated point by point), where every decision
clears its bound by a margin; only the other points are solved as above, so the
refusals and every close call are decided here alone.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

from service.lazy import numpy as np

from .checks import check_finite
from .errors import ModelInputError, first_true_index
from .pitchplane import RoadLoad, load_changes_of
from .pitchplane import traction as traction_answer
from .whole_car_matrix import (
    body_jacobian,
    corner_matrix,
    corner_positions,
    flat_chunk,
    positive_definite,
    sprung_weight,
)
from .whole_car_outputs import keys, linear_outputs, split_rows
from .whole_car_point import newton_rows, plain_rows, point_rows

if TYPE_CHECKING:
    from .params import Load, Vehicle
    from .results import SteadyState
    from .values import FloatArray

__all__ = ["LOAD_TOLERANCE", "LENGTH_TOLERANCE", "SAME_TOLERANCE", "CHUNK", "whole_car"]

#: A corner load counts as non-negative down to ``-LOAD_TOLERANCE W`` [-].
LOAD_TOLERANCE = 1e-9
#: A lifted wheel counts as clear of the ground up to this share of the state's largest
#: travel below its free height [-].
LENGTH_TOLERANCE = 1e-9
#: Two states whose corner loads agree within ``SAME_TOLERANCE W`` are one state [-].
SAME_TOLERANCE = 1e-6
#: Points solved per batched call (up to four 7x7 systems of five right-hand sides
#: each, with the split), to bound the memory.
CHUNK = 32768

#: The types of one point's numbers, all plain floats (others: numpy floats, arrays).
_FLOAT = {float}
#: The parameters of a whole car, in the order of :func:`_parameters`.
_NAMES = ("a", "b", "h", "k1", "k2", "kc", "tf", "tr", "bar_f", "bar_r", "hr_f", "hr_r",
          "ct1", "ct2", "x1", "x2", "fx1", "fx2", "fy1", "fy2", "dw1", "dw2", "w", "ws")


def _parameters(vehicle: Vehicle, load: Load) -> list[Any]:
    """The car's and the load's numbers, in the order of :data:`_NAMES`."""
    body, front, rear = vehicle.body, vehicle.front, vehicle.rear
    weight = body.weight
    if weight is None:
        raise ModelInputError("the whole car needs the mass (or the weight): the corner "
                              "loads and the c.g. shift of roll are made of it",
                              parameter="body.mass")
    dw1, dw2 = load_changes_of(body, load)

    def compliance(kt: Any) -> Any:
        return 0.0 if kt is None else 2.0 / kt          # a corner's tyre: Kt/2

    return [body.a, body.b, body.cg_height, front.spring.static_rate,
            rear.spring.static_rate, vehicle.coupling_stiffness, front.track, rear.track,
            front.anti_roll_bar, rear.anti_roll_bar, front.roll_centre_height,
            rear.roll_centre_height, compliance(front.tyre_stiffness),
            compliance(rear.tyre_stiffness), _at_static(front.geometry),
            _at_static(rear.geometry), load.front_force, load.rear_force,
            load.front_lateral_force, load.rear_lateral_force, dw1, dw2, weight,
            sprung_weight(vehicle)]


def _at_static(geometry: Any) -> Any:
    """The derivative dX/dZ at the static position (a float for one point)."""
    value = geometry.derivative(0.0)
    if type(value) is float:
        return value
    return float(value) if np.ndim(value) == 0 else value


class _Car:
    """One chunk of points (flat arrays of ``m``): the parts of its systems that do not
    depend on the geometry's shares, and its systems (:meth:`system`)."""

    def __init__(self, p: dict[str, FloatArray], interconnection: FloatArray | None) -> None:
        self.p = p
        a, b = p["a"], p["b"]
        self.wheelbase = a + b
        x, y = corner_positions(a, b, p["tf"], p["tr"])
        self.y = y
        self.jac = body_jacobian(x, y)                                     # (m, 4, 3)
        self.k = corner_matrix(p["k1"], p["k2"], p["tf"], p["tr"], p["bar_f"], p["bar_r"],
                               p["kc"], interconnection)                   # (m, 4, 4)
        w = p["w"]
        self.n0 = np.stack([w * b, w * b, w * a, w * a], axis=-1) / (2.0 * self.wheelbase)[:, None]
        front_axle = w * b / self.wheelbase + p["dw1"]
        rear_axle = w * a / self.wheelbase + p["dw2"]
        self.axle = np.stack([front_axle, front_axle, rear_axle, rear_axle], axis=-1)
        self.ct = np.stack([p["ct1"], p["ct1"], p["ct2"], p["ct2"]], axis=-1)
        self.h1 = p["h"] - (b * p["hr_f"] + a * p["hr_r"]) / self.wheelbase
        self.e = np.stack([p["dw1"] + p["dw2"], b * p["dw2"] - a * p["dw1"],
                           -(p["fy1"] + p["fy2"]) * p["h"]], axis=-1)
        ef, er = 2.0 * p["hr_f"] / p["tf"], 2.0 * p["hr_r"] / p["tr"]
        self.lateral = np.stack([-p["fy1"] * ef, p["fy1"] * ef, -p["fy2"] * er,
                                 p["fy2"] * er], axis=-1)
        # rows scaled to forces: a corner's kinematic row by a typical corner rate
        self.kref = ((np.abs(p["k1"]) + np.abs(p["k2"])) / 4.0 + 1.0)[:, None]

    def shares(self, x1: FloatArray, x2: FloatArray) -> FloatArray:
        """``s_i = c_i/(N_axle + c_i)`` (``(m, 4)``) of the derivatives ``D1, D2``."""
        p = self.p
        longitudinal = np.stack([p["fx1"] * x1, p["fx1"] * x1, p["fx2"] * x2, p["fx2"] * x2],
                                axis=-1)
        c = longitudinal + self.lateral
        with np.errstate(divide="ignore", invalid="ignore"):
            shares: FloatArray = c / (self.axle + c)
        return shares

    def system(self, s: FloatArray, lifted: FloatArray | None = None
               ) -> tuple[FloatArray, FloatArray]:
        """The system ``A x = r`` of ``x = (q, d)`` (``(m, ..., 7, 7)``, ``(m, ..., 7)``)
        for the shares ``s`` (``(m, ..., 4)``, the variants of a split along the inner
        axes), every corner on the ground, or those of ``lifted`` (bool, as ``s``)
        lifted."""
        extra = (slice(None),) + (None,) * (s.ndim - 2)
        k, jac, n0 = self.k[extra], self.jac[extra], self.n0[extra]
        kref, ct = self.kref[extra], self.ct[extra]
        net = (1.0 - s)[..., None] * k                      # dN = net d - s N0
        body = np.swapaxes(jac, -1, -2) @ net                # (m, ..., 3, 4)
        roll = np.zeros((*s.shape[:-1], 3, 3))
        roll[..., 2, 2] = -(self.p["ws"] * self.h1)[extra]
        lead = s.shape[:-1]
        ground = np.concatenate([np.broadcast_to(kref[..., None] * jac, (*lead, 4, 3)),
                                 -kref[..., None] * (np.eye(4) + ct[..., None] * net)], axis=-1)
        a = np.concatenate([np.concatenate([roll, body], axis=-1), ground], axis=-2)
        r = np.concatenate([self.e[extra] + np.einsum("...ki,...k->...i", jac, s * n0),
                            -kref * ct * s * n0], axis=-1)
        if lifted is not None:
            a[..., 3:, :] = np.where(lifted[..., None], self.lift_rows[extra], a[..., 3:, :])
            r[..., 3:] = np.where(lifted, -n0, r[..., 3:])
        return a, r

    @property
    def lift_rows(self) -> FloatArray:
        """The rows ``(0, 0, 0, K_j)`` of a lifted corner's ``N0_j + (K d)_j = 0``
        (``(m, 4, 7)``), whose right-hand side is ``-N0_j``."""
        return np.concatenate([np.zeros((*self.k.shape[:-1], 3)), self.k], axis=-1)


def _solve(a: FloatArray, r: FloatArray) -> tuple[FloatArray, FloatArray]:
    """The solutions of a stack of systems (one batched call) and whether each system
    was regular (a singular one gives NaN)."""
    try:
        return np.linalg.solve(a, r[..., None])[..., 0], np.ones(r.shape[:-1], dtype=bool)
    except np.linalg.LinAlgError:            # some singular: those answer NaN
        with np.errstate(all="ignore"):
            regular = np.abs(np.linalg.det(a)) > 0
        safe = np.where(regular[..., None, None], a, np.eye(a.shape[-1]))
        x = np.linalg.solve(safe, r[..., None])[..., 0]
        return np.where(regular[..., None], x, np.nan), regular


def _all_states(car: _Car, s: FloatArray) -> tuple[FloatArray, FloatArray]:
    """The solutions ``x`` of the five contact states (``(m, ..., 5, 7)``: none lifted,
    then FL, FR, RL, RR lifted) for the shares ``s`` (``(m, ..., 4)``, the variants of
    a split along the inner axes), and whether each state's system was regular.

    A lift changes one row of the no-lift system ``A0``: one batched solve of ``A0``
    with the right-hand side and the four unit columns of the corner rows gives every
    state by the Sherman-Morrison formula, ``x_j = z_j - y_j (w_j . z_j)/(1 + w_j . y_j)``
    (``y_j = A0^-1 e_j``, ``w_j`` the change of row ``j``, ``z_j`` the no-lift solution
    moved by the change of the right-hand side). A singular ``A0`` solves the five
    systems one by one (stacked)."""
    a0, r0 = car.system(s)
    lead = r0.shape[:-1]
    columns = np.zeros((*lead, 7, 5))
    columns[..., 0] = r0
    columns[..., 3:, 1:] = np.eye(4)
    try:
        solved = np.linalg.solve(a0, columns)
    except np.linalg.LinAlgError:            # no regular no-lift state somewhere
        lifted = np.concatenate([np.zeros((1, 4), dtype=bool), np.eye(4, dtype=bool)])
        a, r = car.system(np.repeat(s[..., None, :], 5, axis=-2),
                          np.broadcast_to(lifted, (*lead, 5, 4)))
        return _solve(a, r)
    extra = (slice(None),) + (None,) * (s.ndim - 2)
    x0, y = solved[..., 0], np.swapaxes(solved[..., 1:], -1, -2)     # (..., 7), (..., 4, 7)
    w = car.lift_rows[extra] - a0[..., 3:, :]
    shift = -car.n0[extra] - r0[..., 3:]
    z = x0[..., None, :] + shift[..., None] * y
    denominator = 1.0 + np.sum(w * y, axis=-1)
    regular = np.abs(denominator) > 1e-12
    with np.errstate(all="ignore"):
        lifts = z - y * (np.sum(w * z, axis=-1) / denominator)[..., None]
    x = np.concatenate([x0[..., None, :], lifts], axis=-2)
    return x, np.concatenate([np.ones((*lead, 1), dtype=bool), regular], axis=-1)


def _states(car: _Car, x: FloatArray, s: FloatArray) -> dict[str, FloatArray]:
    """The load changes of the states ``x`` (``(m, S, 7)``) of the linear car."""
    net = (1.0 - s)[:, :, None] * car.k
    change = np.einsum("mij,msj->msi", net, x[..., 3:]) - (s * car.n0)[:, None, :]
    return {"change": change}


#: The corners on the ground in each contact state.
_GROUND = ((0, 1, 2, 3), (1, 2, 3), (0, 2, 3), (0, 1, 3), (0, 1, 2))


def stable(car: _Car, points: Any, states: Any, tangent: FloatArray | None = None) -> Any:
    """Whether each of the contact ``states`` (``(n, S)`` bool, asked at the chunk's
    ``points``) is one the car can rest in: the body's stiffness on the wheels on the
    ground, ``J_G^T ((K^-1)_GG + C_G)^-1 J_G - W_s h1 e3 e3^T`` (the suspension in
    series with the tyres' compliances ``C``, a lifted corner's suspension carrying
    nothing), positive definite. A state that is not is an unstable equilibrium (the
    weight's roll moment beats what the wheels on the ground hold) and no answer; on
    rigid tyres the no-lift state is stable by the car's check. ``tangent``: each
    state's own corner matrix (``(m, 5, 4, 4)``, a nonlinear car's rates at its
    deflections) in place of the car's."""
    ct, jac = car.ct[points], car.jac[points]
    with np.errstate(all="ignore"):
        compliance: Any = np.linalg.inv(car.k[points]) if tangent is None else None
    ok = np.ones(states.shape, dtype=bool)
    for state, ground in enumerate(_GROUND):
        if not np.any(states[:, state]):
            continue
        index = np.asarray(ground)
        with np.errstate(all="ignore"):      # a state's own rates: inverted where asked
            flexible = compliance if tangent is None else np.linalg.inv(tangent[points, state])
        sub = flexible[:, index[:, None], index[None, :]] + ct[:, index][:, :, None] * \
            np.eye(index.size)
        with np.errstate(all="ignore"):
            corner = np.linalg.inv(sub)
        part = jac[:, index]
        stiffness = np.swapaxes(part, 1, 2) @ corner @ part
        stiffness[:, 2, 2] -= car.p["ws"][points] * car.h1[points]
        ok[:, state] = positive_definite(stiffness)
    return ok


def choose(car: _Car, x: FloatArray, change: FloatArray, regular: Any,
           tangent: FloatArray | None = None) -> tuple[Any, FloatArray, Any, Any]:
    """The contact state of every point (0 none lifted, ``j + 1`` corner ``j``), its
    solution ``x`` (``(m, 7)``), and where no state holds and where two different
    ones do, from the five states' solutions ``x`` (``(m, 5, 7)``),
    load changes and regularity; ``tangent``: the states' own corner matrices, whose
    stability is then asked of every state (:func:`stable`)."""
    q, d = x[..., :3], x[..., 3:]
    u = np.einsum("mij,msj->msi", car.jac, q)
    for j in range(4):                       # a lifted corner carries nothing, exactly
        change[:, j + 1, j] = -car.n0[:, j]
    loads = car.n0[:, None, :] + change
    w = car.p["w"][:, None, None]
    conditions = loads >= -LOAD_TOLERANCE * w
    wheel = u - d                                       # the wheel's travel, down positive
    scale = np.max(np.abs(u) + np.abs(d) + (car.n0 * car.ct)[:, None, :], axis=-1)
    for j in range(4):
        conditions[:, j + 1, j] = (wheel[:, j + 1, j] <= -car.n0[:, j] * car.ct[:, j]
                                   + LENGTH_TOLERANCE * scale[:, j + 1])
    holds = np.all(conditions, axis=-1) & regular
    ask = holds.copy()
    if tangent is None:
        ask[:, 0] &= np.any(car.ct != 0, axis=-1)      # rigid: the check's
    points = np.flatnonzero(np.any(ask, axis=1))
    if points.size:
        holds[points] &= stable(car, points, ask[points], tangent)
    chosen = np.argmax(holds, axis=1)
    first = np.take_along_axis(loads, chosen[:, None, None], axis=1)
    same = np.all(np.abs(loads - first) <= SAME_TOLERANCE * w, axis=-1)
    two = np.any(holds & ~same, axis=1)
    none = ~np.any(holds, axis=1)
    return chosen, np.take_along_axis(x, chosen[:, None, None], axis=1)[:, 0], none, two


def raise_refusals(p: dict[str, FloatArray], none: FloatArray, two: FloatArray,
                   offset: int) -> None:
    """ModelInputError at the first point where no contact state holds or two do."""
    for bad, message in ((none, "no equilibrium with three wheels on the ground exists: the "
                          "car would tip (a second wheel lifts, which this model cannot "
                          "follow)"),
                         (two, "two equilibria with a wheel lifted exist: the answer is not "
                          "unique")):
        index = first_true_index(bad)
        if index is not None:
            lateral = p["fy1"][index] + p["fy2"][index] != 0
            raise ModelInputError(message, parameter="lateral" if lateral else "longitudinal",
                                  index=offset + index)


def _chunk(p: dict[str, FloatArray], interconnection: FloatArray | None, split: bool,
           offset: int, parts: Any = None) -> FloatArray:
    """The results of one chunk of points by the batched systems (every contact state
    of every point): one row per key of :func:`keys`; ``parts``: a nonlinear car's
    corners (:class:`service.model.whole_car_nonlinear.Corners`)."""
    car = _Car(p, interconnection)
    if parts is not None:
        from .whole_car_nonlinear import nonlinear_rows  # it builds on this module

        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            return nonlinear_rows(car, parts, interconnection, split, offset)
    s = car.shares(p["x1"], p["x2"])
    if split:                   # the split's variants: the geometries off, each alone on
        zero = 0.0 * p["x1"]
        shares = np.stack([s, *(car.shares(x1, x2) for x1, x2 in (
            (zero, zero), (p["x1"], zero), (zero, p["x2"])))], axis=1)      # (m, 4, 4)
    else:
        shares = s[:, None]
    states, regular = _all_states(car, shares)
    chosen, x, none, two = choose(car, states[:, 0], _states(car, states[:, 0], s)["change"],
                                  regular[:, 0])
    raise_refusals(p, none, two, offset)
    with np.errstate(divide="ignore", invalid="ignore"):
        rows = linear_outputs(car, s, chosen, x)
        if split:               # the variants in the answer's contact state
            at = chosen[:, None, None]
            pitches = np.take_along_axis(states[:, 1:, :, 1], at, axis=2)[:, :, 0]
            pitches = np.where(np.take_along_axis(regular[:, 1:], at, axis=2)[:, :, 0],
                               pitches, np.nan)
            rows = np.concatenate([rows, split_rows(pitches, x[:, 1])])
    return rows


def _plain_chunk(p: dict[str, Any], interconnection: Any, parts: Any, split: bool,
                 rows_of: list[int] | None, out: FloatArray) -> Any:
    """:func:`newton_rows` of a linear chunk on rigid tyres, by :func:`plain_rows`."""
    plain, _ = plain_rows(p, interconnection, split, rows_of, out)
    return np.flatnonzero(~np.broadcast_to(np.asarray(plain, dtype=bool), (out.shape[1],)))


def _general_point(values: list[Any], interconnection: Any, split: bool,
                   names: tuple[str, ...], parts: Any, rows_of: list[int] | None
                   ) -> dict[str, Any]:
    """One point (floats) by the batched path: a chunk of one."""
    flat = np.array(values[:len(_NAMES)])[:, None]
    rows = _chunk(dict(zip(_NAMES, flat)), None if interconnection is None
                  else interconnection[None], split, 0, parts)
    return dict(zip(names, (rows[:, 0] if rows_of is None else rows[rows_of, 0]).tolist()))


def _one_point(values: list[Any], interconnection: Any, split: bool,
               names: tuple[str, ...], parts: Any, rows_of: list[int] | None,
               linear: bool) -> dict[str, Any]:
    """One point (floats: ``values`` of :func:`_parameters`, then the corners' numbers
    of a nonlinear car): plain in a compiled loop, else by the batched path (``parts``:
    the corners of a car on tyres or nonlinear, for the Newton loop, else None;
    ``rows_of``: the rows of ``names``, None all; ``linear``: solved in closed form)."""
    if parts is None:
        plain, point = point_rows(values, interconnection, split)
        if plain:                                      # the usual case, in floats
            return dict(zip(names, point if rows_of is None else [point[i] for i in rows_of]))
    else:
        out = np.empty((len(names), 1))
        if not newton_rows(dict(zip(_NAMES, values)), interconnection, parts, split,
                           rows_of, out).size:
            return dict(zip(names, out[:, 0].tolist()))
    return _general_point(values, interconnection, split, names, None if linear else parts,
                          rows_of)


def whole_car(vehicle: Vehicle, load: Load, *, split: bool = True,
              wanted: frozenset[str] | None = None) -> SteadyState:
    """Steady state of the whole car (MODEL_NOTES.md section 7), checked finite.

    Returns the keys of :class:`service.model.results.SteadyState`: ``bounce`` and
    ``pitch`` at the c.g., ``roll`` [rad]; per corner its deflection and tyre
    deflection [m], stop force, load change and wheel load [N], and ``lifted`` (1.0 or
    0.0); the axle keys as sums (loads, forces) or means (deflections) of their corners,
    with the pitch plane's derivative and anti percent; the pitch components
    ``theta0``, ``theta1``, ``theta2`` and the effectiveness by the symmetric split with
    each axle's derivative ``dX/dZ`` on or off, the contact state of the answer kept
    (left out when ``split`` is False); the lateral load transfer onto the outer wheel
    per axle (``(dN_outer - dN_inner)/2``, its geometric part ``Fy_i h_ri/t_i`` and the
    elastic rest) and the front share ``lltd_front_percent`` (NaN at ``Fy = 0``); the
    roll stiffnesses at static (:func:`~service.model.whole_car_matrix.roll_stiffnesses`),
    the roll axis and the gradients: ``pitch_gradient``, ``bounce_gradient`` per g of
    ``Fx`` (NaN at ``Fx = 0``) and ``roll_gradient`` ``W h1/(K_phi - W_s h1)`` [rad/g],
    the linearised car's roll per g of a lateral force ``Fy = W a_y`` (``W`` the whole
    weight, ``W_s`` the sprung one). Floats in, floats out; arrays broadcast.
    ``wanted``: the keys to answer (None: all; the wheel loads are kept where traction
    is asked), the others neither stored nor checked finite: a sweep's few outputs of
    many points.

    Raises
    ------
    ModelInputError
        Without the mass (``"body.mass"``); where no state with at most one wheel
        lifted holds, or two do (``"lateral"`` where ``Fy != 0``, else
        ``"longitudinal"``); for spring curves, stops or derivative curves, where the
        equilibrium cannot be shown unique or does not converge
        (:mod:`service.model.whole_car_nonlinear`); where a result overflows.
    """
    values = _parameters(vehicle, load)
    interconnection = (None if vehicle.interconnection is None
                       else np.asarray(vehicle.interconnection, dtype=float))
    names = keys(split)
    traction = isinstance(load, RoadLoad) and load.adhesion is not None
    rows_of = None
    if wanted is not None:
        wanted = wanted | {"front_wheel_load", "rear_wheel_load"} if traction else wanted
        rows_of = [i for i, key in enumerate(names) if key in wanted]
        names = tuple(names[i] for i in rows_of)
    linear = vehicle.front.linear and vehicle.rear.linear
    newton = not linear or (vehicle.front.tyre_stiffness is not None   # on tyres or
                            or vehicle.rear.tyre_stiffness is not None)  # nonlinear
    if newton:
        from .whole_car_nonlinear import corner_numbers, corner_parts, take_corners

        values += [] if linear else corner_numbers(vehicle)   # shaped as the sweep
    result: Any
    if (set(map(type, values)) == _FLOAT or all(isinstance(v, float) for v in values)) and (
            interconnection is None or interconnection.ndim == 2):     # one point: floats
        result = _one_point(values, interconnection, split, names, corner_parts(
            vehicle, (), 0, 1) if newton else None, rows_of, linear)
    else:
        p = dict(zip(_NAMES, values))
        shapes = [np.shape(v) for v in values]
        if interconnection is not None:
            shapes.append(interconnection.shape[:-2])
        shape = np.broadcast_shapes(*shapes)
        size = math.prod(shape)
        full = {name: np.broadcast_to(np.asarray(p[name], dtype=float), shape)
                for name in _NAMES}
        matrices = None
        if interconnection is not None and interconnection.ndim > 2:
            matrices = np.broadcast_to(interconnection, (*shape, 4, 4)).reshape(size, 4, 4)
        rows = np.empty((len(names), size))
        for start in range(0, max(size, 1), CHUNK):
            stop = min(start + CHUNK, size)
            ic = (matrices[start:stop] if matrices is not None
                  else None if interconnection is None else interconnection[None])
            parts = corner_parts(vehicle, shape, start, stop) if newton else None
            flat = {name: float(p[name]) if np.ndim(p[name]) == 0
                    else flat_chunk(full[name], start, stop) for name in _NAMES}
            rest = (newton_rows if newton else _plain_chunk)(
                flat, interconnection if matrices is None else ic, parts, split, rows_of,
                rows[:, start:stop])
            if rest.size == 0:
                continue
            ic = ic[rest] if matrices is not None and ic is not None else ic
            if parts is not None and rest.size < stop - start:
                parts = take_corners(parts, rest)
            chunk = {name: np.ascontiguousarray(flat_chunk(value, start, stop))[rest]
                     if rest.size < stop - start else
                     np.ascontiguousarray(flat_chunk(value, start, stop))
                     for name, value in full.items()}
            try:
                solved = _chunk(chunk, ic, split, 0, None if linear else parts)
                rows[:, start + rest] = solved if rows_of is None else solved[rows_of]
            except ModelInputError as error:  # its index among the chunk's points left
                if error.index is not None:
                    error.index = start + int(rest[error.index])
                raise
        result = {key: row.reshape(shape) for key, row in zip(names, rows)}
    if traction:
        assert isinstance(load, RoadLoad)
        result.update(traction_answer(vehicle, load, result["front_wheel_load"],
                                      result["rear_wheel_load"]))
    check_finite(result)
    answer: SteadyState = result
    return answer
