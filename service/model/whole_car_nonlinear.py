"""The whole car with spring curves, stops and derivative curves at its corners.

Each corner has half of its axle: a spring's force at the corner is half the axle's
at that deflection (stops included), its derivative ``dX/dZ`` the axle's curve at the
corner's own deflection; bars, the coupling and the interconnection stay linear
(``K_lin``), and so do the tyres. With ``F = f(d) + K_lin d`` the suspension forces
and ``sigma_i = N_axle/(N_axle + c_i(d_i))`` the share of a corner's suspension force
that reaches the ground (``c_i = Fx_axle D_i(d_i) + Fy_axle E_i``, the geometry of
MODEL_NOTES.md section 7), a corner on the ground carries ``N_i = sigma_i (N0_i + F_i)``
and the equations of :mod:`service.model.whole_car` hold with these forces: the body's
three, and per corner ``u_i = d_i + (N_i - N0_i)/kt_i`` on the ground or
``N0_i + F_i = 0`` lifted.

The residual is piecewise smooth in ``(q, d)``: a damped semismooth Newton iteration
(stacked ``(..., 7, 7)`` Jacobians in one batched solve per step, of the unconverged
points alone) solves the no-lift state of every point, then the four single-lift states
of the points where one may hold (:func:`_far`: elsewhere the no-lift state's loads
clear zero by a margin and the linear car's lifted wheels sit in the ground, the lift
states far from holding), each started from the linear car at the springs' static
rates, and the states are kept as for the linear car (loads, clearance,
stability at the solution's rates). Uniqueness as in section 1: every corner's net
rate ``f'(d)/2 - |Fx_axle D'(d)|`` positive on every segment of its curves, and the
car stiff (corner and body matrices positive definite) with every corner at its
smallest; otherwise refused, never one root of several.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, is_dataclass, replace
from types import SimpleNamespace
from typing import TYPE_CHECKING, Any

from service.lazy import numpy as np

from .errors import ModelInputError, first_false_index, first_true_index
from .geometry import Curve as GeometryCurve
from .springs import spring_parameters
from .whole_car import choose
from .whole_car_matrix import corner_matrix, flat_chunk, positive_definite
from .whole_car_outputs import outputs, split_rows

if TYPE_CHECKING:
    from .params import Vehicle
    from .values import FloatArray
    from .whole_car import _Car

__all__ = ["TOLERANCE", "MAX_ITERATIONS", "Corners", "corner_numbers", "corner_parts",
           "nonlinear_rows", "take_corners"]

#: Relative tolerance of every equation of the nonlinear car [-].
TOLERANCE = 1e-10
#: Newton iterations before the solver gives up.
MAX_ITERATIONS = 60
#: The share of the weight below which the equations' terms count as of its size [-].
_FLOOR = 1e-4


@dataclass(frozen=True)
class Corners:
    """The axles' springs and geometries of a chunk of points, their swept numbers
    flattened to the chunk's."""

    springs: tuple[Any, Any]
    geometries: tuple[Any, Any]


def _flat(part: Any, shape: tuple[int, ...], start: int, stop: int) -> Any:
    """A spring, stop or geometry whose numbers (not its tables) are those of the
    points ``start:stop`` of a sweep of ``shape``, flat."""
    if isinstance(part, GeometryCurve):          # tables only
        return part
    changes = {}
    for f in fields(part):
        value = getattr(part, f.name)
        if f.metadata.get("table") or value is None:
            continue
        if is_dataclass(value):
            changes[f.name] = _flat(value, shape, start, stop)
        else:
            full = np.broadcast_to(np.asarray(value, dtype=float), shape)
            changes[f.name] = np.ascontiguousarray(flat_chunk(full, start, stop))
    return replace(part, **changes)


def corner_numbers(vehicle: Vehicle) -> list[Any]:
    """The numbers of the axles' springs and geometries that a sweep may hold."""
    numbers = []
    for axle in (vehicle.front, vehicle.rear):
        numbers += spring_parameters(axle.spring)
        if not isinstance(axle.geometry, GeometryCurve):
            numbers.append(axle.geometry.value)
    return numbers


def corner_parts(vehicle: Vehicle, shape: tuple[int, ...], start: int, stop: int) -> Corners:
    """:class:`Corners` of the points ``start:stop`` of a sweep of ``shape``."""
    axles = (vehicle.front, vehicle.rear)
    return Corners(tuple(_flat(a.spring, shape, start, stop) for a in axles),
                   tuple(_flat(a.geometry, shape, start, stop) for a in axles))


def _evaluate(car: _Car, parts: Corners, klin: FloatArray, x: FloatArray, lifted: FloatArray,
              on: FloatArray) -> dict[str, Any]:
    """Residual ``(m, S, 7)`` and its scale of the states ``x`` with the corners
    ``lifted`` and each axle's geometry ``on`` (``(S, 2)``, 0 or 1), with what
    :func:`_jacobian` needs."""
    p = car.p
    q, d = x[..., :3], x[..., 3:]
    columns: dict[str, list[FloatArray]] = {k: [] for k in ("f", "rate", "stop", "D", "slope")}
    for i in range(4):
        axle = 0 if i < 2 else 1
        di = d[:, :, i].T                                   # (S, m): the sweep's axis last
        spring, geometry = parts.springs[axle], parts.geometries[axle]
        scale = on[:, axle][:, None]
        for key, value in (("f", spring.force(di) / 2.0), ("rate", spring.rate(di) / 2.0),
                           ("stop", spring.stop_force(di) / 2.0),
                           ("D", scale * geometry.derivative(di)),
                           ("slope", scale * geometry.slope(di))):
            columns[key].append(np.broadcast_to(value, di.shape).T)
    f, rate, stop, derivative, slope = (np.stack(columns[k], axis=-1) for k in (
        "f", "rate", "stop", "D", "slope"))
    forces = f + d @ np.swapaxes(klin, -1, -2)
    fx = np.stack([p["fx1"], p["fx1"], p["fx2"], p["fx2"]], axis=-1)[:, None, :]
    axle_load = car.axle[:, None, :]
    c = fx * derivative + car.lateral[:, None, :]
    sigma = axle_load / (axle_load + c)
    base = car.n0[:, None, :] + forces
    loads = np.where(lifted, 0.0, sigma * base)
    change = loads - car.n0[:, None, :]
    jac_t = np.swapaxes(car.jac, -1, -2)                    # (m, 3, 4)
    u = q @ jac_t
    shift = (p["ws"] * car.h1)[:, None]
    body = change @ car.jac - car.e[:, None, :]
    body[..., 2] -= shift * q[..., 2]
    kref, ct = car.kref[:, None, :], car.ct[:, None, :]
    ground = kref * (u - d - ct * change)
    residual = np.concatenate([body, np.where(lifted, base, ground)], axis=-1)
    # the body's terms, at least a ten-thousandth of the weight (in N, N m): the load
    # changes are differences of loads of the weight's size, exact to its rounding
    size = np.abs(change) @ np.abs(car.jac) + np.abs(car.e)[:, None, :] + (
        _FLOOR * p["w"])[:, None, None]
    size[..., 2] += np.abs(shift * q[..., 2])
    corner_size = np.where(lifted, np.abs(car.n0[:, None, :]) + np.abs(forces),
                           kref * (np.abs(u) + np.abs(d) + ct * (
                               np.abs(change) + _FLOOR * car.n0[:, None, :])) + 1e-300)
    tangent = rate[..., None] * np.eye(4) + klin[:, None]
    return {"residual": residual, "scale": np.concatenate([size, corner_size], axis=-1),
            "change": change, "base": base, "loads": loads, "stop": stop, "D": derivative,
            "tangent": tangent, "sigma": sigma,
            "dsigma": -axle_load * fx * slope / (axle_load + c) ** 2}


def _jacobian(car: _Car, state: dict[str, Any], lifted: FloatArray) -> FloatArray:
    """The Jacobian ``(m, S, 7, 7)`` of the residual of an evaluation (:func:`_evaluate`)
    of the states with the corners ``lifted``."""
    dloads = state["sigma"][..., None] * state["tangent"]
    diagonal = np.einsum("...ii->...i", dloads)              # a view: its diagonal
    diagonal += state["base"] * state["dsigma"]
    np.copyto(dloads, 0.0, where=lifted[..., None])
    jac_t = np.swapaxes(car.jac, -1, -2)                    # (m, 3, 4)
    kref, ct = car.kref[:, None, :], car.ct[:, None, :]
    jacobian = np.zeros((*dloads.shape[:-2], 7, 7))
    jacobian[..., 2, 2] = -(car.p["ws"] * car.h1)[:, None]
    jacobian[..., :3, 3:] = jac_t[:, None] @ dloads
    jacobian[..., 3:, :3] = kref[..., None] * car.jac[:, None]
    jacobian[..., 3:, 3:] = -kref[..., None] * (np.eye(4) + ct[..., None] * dloads)
    corner_rows = lifted[..., None]
    np.copyto(jacobian[..., 3:, :3], 0.0, where=corner_rows)
    np.copyto(jacobian[..., 3:, 3:], state["tangent"], where=corner_rows)
    return jacobian


def _take(part: Any, rows: Any) -> Any:
    """A flat spring, stop or geometry (:func:`_flat`) at the points ``rows`` alone."""
    if isinstance(part, GeometryCurve):
        return part
    changes = {}
    for f in fields(part):
        value = getattr(part, f.name)
        if f.metadata.get("table") or value is None:
            continue
        changes[f.name] = _take(value, rows) if is_dataclass(value) else value[rows]
    return replace(part, **changes)


def take_corners(parts: Corners, rows: Any) -> Corners:
    """Flat :class:`Corners` at the points ``rows`` of theirs alone."""
    return Corners(tuple(_take(part, rows) for part in parts.springs),
                   tuple(_take(part, rows) for part in parts.geometries))


#: What :func:`nonlinear_rows` reads of the states' evaluations.
_KEPT = ("change", "tangent", "base", "loads", "stop", "D")
#: The share of the weight (of the travel) by which a no-lift state's loads and the
#: linear car's lifted wheels clear their bounds for the single-lift states to be left
#: unsolved [-].
NEAR = 1e-2

#: What :func:`_evaluate` reads of a car.
_CAR_FIELDS = ("jac", "axle", "lateral", "n0", "e", "h1", "kref", "ct")


def _subset(car: _Car, parts: Corners, klin: FloatArray, rows: Any
            ) -> tuple[Any, Corners, FloatArray]:
    """The car, corners and linear corner matrices of the points ``rows`` alone."""
    sub = SimpleNamespace(p={key: value[rows] for key, value in car.p.items()},
                          **{name: getattr(car, name)[rows] for name in _CAR_FIELDS})
    return sub, take_corners(parts, rows), klin[rows]


def _newton(car: _Car, parts: Corners, klin: FloatArray, x: FloatArray, lifted: FloatArray,
            on: FloatArray) -> tuple[FloatArray, FloatArray, dict[str, Any]]:
    """Damped semismooth Newton iteration from ``x``: the solutions, whether each
    converged, and the evaluation there. Each step iterates the points whose states
    have not all converged, alone."""
    from .whole_car import _solve

    state = _evaluate(car, parts, klin, x, lifted, on)
    x = x.copy()
    done = np.zeros(x.shape[:-1], dtype=bool)
    for _ in range(MAX_ITERATIONS):
        done = np.all(np.abs(state["residual"]) <= TOLERANCE * state["scale"], axis=-1)
        if np.all(done):
            break
        rows = np.flatnonzero(~np.all(done, axis=1))
        every = rows.size == x.shape[0]
        sub, sub_parts, sub_klin = (car, parts, klin) if every else _subset(car, parts, klin,
                                                                             rows)
        sub_x, sub_lifted, sub_done = (x, lifted, done) if every else (
            x[rows], lifted[rows], done[rows])
        current = state if every else {key: value[rows] for key, value in state.items()}
        residual, scale = current["residual"], current["scale"]
        step, regular = _solve(_jacobian(sub, current, sub_lifted), -residual)
        step = np.where((regular & ~sub_done)[..., None], step, 0.0)
        merit = np.sum((residual / scale) ** 2, axis=-1)
        factor = np.ones(sub_done.shape)
        for _ in range(30):             # halve the step where it does not reduce |r|
            trial = _evaluate(sub, sub_parts, sub_klin, sub_x + factor[..., None] * step,
                              sub_lifted, on)
            worse = (np.sum((trial["residual"] / scale) ** 2, axis=-1) > merit) & ~sub_done
            if not np.any(worse):
                break
            factor = np.where(worse, factor / 2.0, factor)
        if every:
            x, state = x + factor[..., None] * step, trial     # the last trial is at x
        else:
            x[rows] = sub_x + factor[..., None] * step
            for key, value in trial.items():
                state[key][rows] = value
    return x, done, state


def _check_unique(car: _Car, parts: Corners, klin: FloatArray, offset: int,
                  interconnection: bool) -> None:
    """Refuse where uniqueness cannot be shown: a corner's net rate not positive on a
    segment, or the car not stiff with every corner at its smallest net rate."""
    p = car.p
    smallest = []
    for axle, name in ((0, "front"), (1, "rear")):
        spring, geometry = parts.springs[axle], parts.geometries[axle]
        m = p["w"].shape[0]
        points = np.sort(np.stack([np.broadcast_to(np.asarray(b, dtype=float), (m,)) for b in (
            0.0, *spring.breakpoints, *geometry.breakpoints)]), axis=0)
        points = np.concatenate([points[:1] - 1.0, points, points[-1:] + 1.0])
        middle = (points[:-1] + points[1:]) / 2.0
        fx = np.abs(p["fx1" if axle == 0 else "fx2"])
        rate = (np.broadcast_to(spring.rate(middle), middle.shape) / 2.0
                - fx * np.abs(np.broadcast_to(geometry.slope(middle), middle.shape)))
        least = np.min(np.where(points[1:] > points[:-1], rate, np.inf), axis=0)
        index = first_false_index(least > 0)
        if index is not None:
            raise ModelInputError(
                f"the {name} corners' equilibrium is not unique: their net rate "
                "dS/dd - |Fx*dD/dd| is not positive everywhere (a falling spring curve or "
                "a derivative that changes too fast with travel)", parameter=name,
                index=offset + index)
        smallest += [least, least]
    k = klin + np.stack(smallest, axis=-1)[..., None] * np.eye(4)
    body = np.swapaxes(car.jac, -1, -2) @ k @ car.jac
    body[:, 2, 2] -= p["ws"] * car.h1
    index = first_true_index(~(positive_definite(k) & positive_definite(body)))
    if index is not None:
        raise ModelInputError(
            "the whole car's equilibrium is not unique: with every corner at its smallest "
            "rate its stiffness is not positive definite",
            parameter="interconnection" if interconnection else "front.anti_roll_bar",
            index=offset + index)


def _far(car: _Car, start: FloatArray, done: Any, change: FloatArray) -> Any:
    """Whether each point's single-lift states are left unsolved: its no-lift state
    converged (``done``) and holds with a margin (every load at least :data:`NEAR` of the
    weight), and every single-lift state of the linear car at the springs' static
    rates (``start``) has its wheel in the ground by more than :data:`NEAR` of its
    travel."""
    w = car.p["w"]
    far = done & np.all(car.n0 + change >= NEAR * w[:, None], axis=-1)
    q, d = start[:, 1:, :3], start[:, 1:, 3:]
    u = q @ np.swapaxes(car.jac, -1, -2)
    scale = np.max(np.abs(u) + np.abs(d) + (car.n0 * car.ct)[:, None, :], axis=-1)
    for j in range(4):
        wheel = u[:, j, j] - d[:, j, j]
        far &= wheel > -car.n0[:, j] * car.ct[:, j] + NEAR * scale[:, j]
    return far


def _states(car: _Car, parts: Corners, klin: FloatArray, start: FloatArray
            ) -> tuple[FloatArray, FloatArray, dict[str, Any], Any]:
    """:func:`_newton` of the five contact states from ``start`` (``(m, 5, 7)``), and
    which points' single-lift states are far from holding (:func:`_far`): those are
    left unconverged (no state to choose), the no-lift state's numbers in their
    place."""
    m = start.shape[0]
    x0, done0, state0 = _newton(car, parts, klin, start[:, :1], np.zeros((m, 1, 4), dtype=bool),
                                np.ones((1, 2)))
    x = np.repeat(x0, 5, axis=1)
    done = np.zeros((m, 5), dtype=bool)
    done[:, 0] = done0[:, 0]
    state = {key: np.repeat(value, 5, axis=1) for key, value in state0.items()
             if key in _KEPT}
    far = _far(car, start, done0[:, 0], state0["change"][:, 0])
    _lift_states(car, parts, klin, start, np.flatnonzero(~far), x, done, state)
    return x, done, state, far


def _lift_states(car: _Car, parts: Corners, klin: FloatArray, start: FloatArray, rows: Any,
                 x: FloatArray, done: FloatArray, state: dict[str, Any]) -> None:
    """Solve the single-lift states of the points ``rows`` into ``x``, ``done`` and
    ``state`` (:func:`_states`)."""
    if rows.size:
        sub, sub_parts, sub_klin = _subset(car, parts, klin, rows)
        lifted = np.broadcast_to(np.eye(4, dtype=bool), (rows.size, 4, 4))
        x1, done1, state1 = _newton(sub, sub_parts, sub_klin, start[rows, 1:], lifted,
                                    np.ones((4, 2)))
        x[rows, 1:], done[rows, 1:] = x1, done1
        for key, value in state.items():
            value[rows, 1:] = state1[key]


def nonlinear_rows(car: _Car, parts: Corners, interconnection: FloatArray | None,
                   split: bool, offset: int) -> FloatArray:
    """The rows of :func:`service.model.whole_car._chunk` for a nonlinear car (``car``
    the linear car at the springs' static rates, whose states start the iteration)."""
    from .whole_car import _all_states, raise_refusals

    p = car.p
    tf, tr = p["tf"], p["tr"]
    klin = corner_matrix(0.0 * tf, 0.0 * tr, tf, tr, p["bar_f"], p["bar_r"], p["kc"],
                         interconnection)
    _check_unique(car, parts, klin, offset, interconnection is not None)
    start, _ = _all_states(car, car.shares(p["x1"], p["x2"]))
    start = np.where(np.isfinite(start), start, 0.0)
    x, done, state, far = _states(car, parts, klin, start)
    chosen: Any
    chosen, solution, none, two = choose(car, x, state["change"].copy(), done,
                                         state["tangent"])
    late = np.flatnonzero(none & far)      # the no-lift state not stable: every state
    if late.size:
        _lift_states(car, parts, klin, start, late, x, done, state)
        chosen, solution, none, two = choose(car, x, state["change"].copy(), done,
                                             state["tangent"])
    unsolved = none & ~np.all(done, axis=1)
    index = first_true_index(unsolved)
    if index is not None:
        raise ModelInputError("the whole car's nonlinear equilibrium did not converge",
                              parameter="track", index=offset + index)
    raise_refusals(p, none, two, offset)
    pick = chosen[:, None, None]
    at = {key: np.take_along_axis(state[key], pick, axis=1)[:, 0] for key in (
        "change", "base", "loads", "stop", "D")}
    mask = chosen[:, None] == np.arange(1, 5)
    change = np.where(mask, -car.n0, at["change"])
    geometry = np.where(mask, 0.0, at["base"] - at["loads"])
    derivatives = np.stack([(at["D"][:, 0] + at["D"][:, 1]) / 2.0,
                            (at["D"][:, 2] + at["D"][:, 3]) / 2.0])
    rows = outputs(car, solution, change, geometry, mask, at["stop"], derivatives)
    if not split:
        return rows
    variants = np.asarray([(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)])
    x3, done3, _ = _newton(car, parts, klin, np.repeat(solution[:, None], 3, axis=1),
                           np.repeat(mask[:, None], 3, axis=1), variants)
    index = first_false_index(np.all(done3, axis=1))
    if index is not None:
        raise ModelInputError("the whole car's nonlinear equilibrium did not converge "
                              "with an axle's geometry off (the pitch components)",
                              parameter="track", index=offset + index)
    return np.concatenate([rows, split_rows(x3[:, :, 1], solution[:, 1])])
