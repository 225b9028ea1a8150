"""The plain case of the nonlinear whole car, compiled point by point.

The same equations and iteration as :mod:`service.model.whole_car_nonlinear` (spring
curves, stops and derivative curves at the corners; its residual, scales, Jacobian,
damped Newton steps and tolerances), for one point at a time: the linear car at the
springs' static rates starts it, the no-lift state is iterated, and a point is plain
where every step of the batched path would decide it the same way with room to spare:

- its corners' net rates are positive and its stiffness with every corner at its
  smallest positive definite by a margin (uniqueness, section 1);
- the no-lift state converges (:mod:`service.model.whole_car_newton`); where its
  loads clear zero by ``NEAR`` of the weight, the linear car's lifted wheels sit in
  the ground by that share of their travel and it is stable, it answers (the
  single-lift states are left unsolved there, as in the batched path);
- elsewhere every single-lift state is iterated too and the states are chosen as
  :func:`service.model.whole_car.choose` does: the first that holds and is stable,
  another holding one the same state;
- every condition, stability and comparison clears its bound by a margin
  (:mod:`service.model.whole_car_stability`) and, with the split, the three variants
  converge;
- no ratio of the answer is one of rounding-size numbers (:func:`_rounding`), whichever
  rows are asked.

Every other point goes to the batched path, which alone decides refusals (no state,
two states, not unique) and convergence failures. The answer's rows are made by
:func:`given_rows`.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .geometry import Constant
from .geometry import Curve as GeometryCurve
from .springs import Curve, Linear, WithStops
from .whole_car_kernel import (
    SMALL,
    _answer,
    _corner_matrix,
    _linkage,
    _parameters_of,
    _percent,
    _roll_of,
    _rows_of,
)
from .whole_car_newton import _apply, _factor, _inline, _jit, _newton
from .whole_car_stability import MARGIN as _MARGIN
from .whole_car_stability import _stable, _unique

__all__ = ["given_rows", "newton_states"]

_NEAR = 1e-2
#: :mod:`service.model.whole_car`'s: a load counts as non-negative down to this share of
#: the weight, a lifted wheel as clear up to this share of the travel, two states as one
#: within this share of the weight [-].
_LOAD_TOLERANCE = 1e-9
_LENGTH_TOLERANCE = 1e-9
_SAME_TOLERANCE = 1e-6
#: No corner lifted: an int64, not a literal, so that the compiled helpers taking a
#: corner are compiled once, not once more for the literal.
_NONE = np.int64(-1)


@_jit
def _start(cn: Any, g: Any, k: Any, x1: float, x2: float) -> Any:
    """The linear car at static rates (:meth:`service.model.whole_car._Car.system`):
    whether its systems are regular, its no-lift state and its four single-lift
    states by the Sherman-Morrison form of :func:`service.model.whole_car._all_states`."""
    kref = g[0]
    c = (cn[0][6] * x1 + cn[0][4], cn[1][6] * x1 + cn[1][4], cn[2][6] * x2 + cn[2][4],
         cn[3][6] * x2 + cn[3][4])
    s = (c[0] / (cn[0][3] + c[0]), c[1] / (cn[1][3] + c[1]), c[2] / (cn[2][3] + c[2]),
         c[3] / (cn[3][3] + c[3]))
    net = (_scaled(1.0 - s[0], k[0]), _scaled(1.0 - s[1], k[1]), _scaled(1.0 - s[2], k[2]),
           _scaled(1.0 - s[3], k[3]))
    sn = (s[0] * cn[0][2], s[1] * cn[1][2], s[2] * cn[2][2], s[3] * cn[3][2])
    rb = (g[3] + (sn[0] + sn[1] + sn[2] + sn[3]),
          g[4] + (-cn[0][0] * sn[0] + -cn[1][0] * sn[1] + -cn[2][0] * sn[2]
                  + -cn[3][0] * sn[3]),
          g[5] + (cn[0][1] * sn[0] + cn[1][1] * sn[1] + cn[2][1] * sn[2] + cn[3][1] * sn[3]))
    r0 = (-kref * cn[0][5] * sn[0], -kref * cn[1][5] * sn[1], -kref * cn[2][5] * sn[2],
          -kref * cn[3][5] * sn[3])
    # the no-lift system is the residual's Jacobian at the static rates: L_k = net_k
    regular, f = _factor(net, _NONE, (0.0, 0.0, 0.0, 0.0), cn, g)
    x0 = _apply(f, _NONE, g, rb, r0)
    zero = (0.0, 0.0, 0.0)
    ok0, l0 = _lift_state(0, _apply(f, _NONE, g, zero, (1.0, 0.0, 0.0, 0.0)), x0,
                          _lift_row(0, cn, g, k, s), r0, cn)
    ok1, l1 = _lift_state(1, _apply(f, _NONE, g, zero, (0.0, 1.0, 0.0, 0.0)), x0,
                          _lift_row(1, cn, g, k, s), r0, cn)
    ok2, l2 = _lift_state(2, _apply(f, _NONE, g, zero, (0.0, 0.0, 1.0, 0.0)), x0,
                          _lift_row(2, cn, g, k, s), r0, cn)
    ok3, l3 = _lift_state(3, _apply(f, _NONE, g, zero, (0.0, 0.0, 0.0, 1.0)), x0,
                          _lift_row(3, cn, g, k, s), r0, cn)
    return regular & ok0 & ok1 & ok2 & ok3, x0, (l0, l1, l2, l3)


@_inline
def _scaled(f: float, row: Any) -> Any:
    """The 4-row ``f row``."""
    return (f * row[0], f * row[1], f * row[2], f * row[3])


@_inline
def _lift_state(j: int, y: Any, x0: Any, wj: Any, r0: Any, cn: Any) -> Any:
    """Corner ``j``'s single-lift state from the no-lift state ``x0`` and
    ``y = A0^-1 e_j``, and whether its denominator is not of rounding's size."""
    moved = -cn[j][2] - r0[j]
    z = (x0[0] + moved * y[0], x0[1] + moved * y[1], x0[2] + moved * y[2],
         x0[3] + moved * y[3], x0[4] + moved * y[4], x0[5] + moved * y[5],
         x0[6] + moved * y[6])
    denominator = 1.0 + (wj[0] * y[0] + wj[1] * y[1] + wj[2] * y[2] + wj[3] * y[3]
                         + wj[4] * y[4] + wj[5] * y[5] + wj[6] * y[6])
    t = (wj[0] * z[0] + wj[1] * z[1] + wj[2] * z[2] + wj[3] * z[3] + wj[4] * z[4]
         + wj[5] * z[5] + wj[6] * z[6]) / denominator
    return abs(denominator) > _MARGIN, (z[0] - y[0] * t, z[1] - y[1] * t, z[2] - y[2] * t,
                                        z[3] - y[3] * t, z[4] - y[4] * t, z[5] - y[5] * t,
                                        z[6] - y[6] * t)


@_inline
def _lift_row(j: int, cn: Any, g: Any, k: Any, s: Any) -> Any:
    """A lift's change of corner ``j``'s row of the no-lift system."""
    kref, c = g[0], cn[j]
    net = ((1.0 - s[j]) * k[j][0], (1.0 - s[j]) * k[j][1], (1.0 - s[j]) * k[j][2],
           (1.0 - s[j]) * k[j][3])
    return (-kref, kref * c[0], -kref * c[1],
            k[j][0] + kref * ((1.0 if j == 0 else 0.0) + c[5] * net[0]),
            k[j][1] + kref * ((1.0 if j == 1 else 0.0) + c[5] * net[1]),
            k[j][2] + kref * ((1.0 if j == 2 else 0.0) + c[5] * net[2]),
            k[j][3] + kref * ((1.0 if j == 3 else 0.0) + c[5] * net[3]))


@_inline
def _constants(v: Any, ic: Any) -> Any:
    """A point's ``cn``, ``g``, ``klin`` and the linear car's corner matrix at static
    rates (:class:`service.model.whole_car._Car`'s terms)."""
    a, b, h, k1, k2, tf, tr = v[0], v[1], v[2], v[3], v[4], v[6], v[7]
    hr_f, hr_r, ct1, ct2 = v[10], v[11], v[12], v[13]
    fx1, fx2, fy1, fy2, dw1, dw2, w, ws = v[16], v[17], v[18], v[19], v[20], v[21], v[22], v[23]
    wheelbase = a + b
    half = 2.0 * wheelbase
    front_axle, rear_axle = w * b / wheelbase + dw1, w * a / wheelbase + dw2
    ef, er = 2.0 * hr_f / tf, 2.0 * hr_r / tr
    cn = ((a, -(tf / 2.0), w * b / half, front_axle, -fy1 * ef, ct1, fx1),
          (a, tf / 2.0, w * b / half, front_axle, fy1 * ef, ct1, fx1),
          (-b, -(tr / 2.0), w * a / half, rear_axle, -fy2 * er, ct2, fx2),
          (-b, tr / 2.0, w * a / half, rear_axle, fy2 * er, ct2, fx2))
    h1 = h - (b * hr_f + a * hr_r) / wheelbase
    g = ((abs(k1) + abs(k2)) / 4.0 + 1.0, ws * h1, w, dw1 + dw2, b * dw2 - a * dw1,
         -(fy1 + fy2) * h)
    r0, r1, r2, r3 = _linkage(v)
    klin = ((r0[0] + ic[0], r0[1] + ic[1], r0[2] + ic[2], r0[3] + ic[3]),
            (r1[0] + ic[4], r1[1] + ic[5], r1[2] + ic[6], r1[3] + ic[7]),
            (r2[0] + ic[8], r2[1] + ic[9], r2[2] + ic[10], r2[3] + ic[11]),
            (r3[0] + ic[12], r3[1] + ic[13], r3[2] + ic[14], r3[3] + ic[15]))
    kf, kr = k1 / 2.0, k2 / 2.0
    k = ((klin[0][0] + kf, klin[0][1], klin[0][2], klin[0][3]),
         (klin[1][0], klin[1][1] + kf, klin[1][2], klin[1][3]),
         (klin[2][0], klin[2][1], klin[2][2] + kr, klin[2][3]),
         (klin[3][0], klin[3][1], klin[3][2], klin[3][3] + kr))
    return cn, g, klin, k


@_inline
def _holds(x: Any, corners: Any, lifted: Any, cn: Any, g: Any) -> Any:
    """Whether a solved state's conditions hold (every load at least
    ``-LOAD_TOLERANCE W``, a lifted wheel clear of the ground), and whether one is
    within :data:`_MARGIN` of its bound (the batched path's to tell)."""
    w = g[2]
    holds, close = True, False
    bound = -_LOAD_TOLERANCE * w
    for k in range(4):
        if k != lifted:                      # a lifted corner's load is 0, exactly
            load = cn[k][2] + corners[k][4]
            holds = holds & (load >= bound)
            close = close | (abs(load - bound) <= _MARGIN * abs(w))
    if lifted >= 0:
        travel = 0.0
        for k in range(4):
            u = x[0] - cn[k][0] * x[1] + cn[k][1] * x[2]
            travel = max(travel, abs(u) + abs(x[3 + k]) + cn[k][2] * cn[k][5])
        c = cn[lifted]
        wheel = x[0] - c[0] * x[1] + c[1] * x[2] - x[3 + lifted]
        bound = -c[2] * c[5] + _LENGTH_TOLERANCE * travel
        holds = holds & (wheel <= bound)
        close = close | (abs(wheel - bound) <= _MARGIN * travel)
    return holds, close


@_inline
def _far(corners: Any, lifts: Any, cn: Any, g: Any) -> bool:
    """Whether the single-lift states are far from holding
    (:func:`service.model.whole_car_nonlinear._far`)."""
    far = True
    for k in range(4):
        far = far & (cn[k][2] + corners[k][4] >= _NEAR * g[2])
    for j in range(4):
        x = lifts[j]
        travel = 0.0
        for k in range(4):
            u = x[0] - cn[k][0] * x[1] + cn[k][1] * x[2]
            travel = max(travel, abs(u) + abs(x[3 + k]) + cn[k][2] * cn[k][5])
        wheel = x[0] - cn[j][0] * x[1] + cn[j][1] * x[2] - x[3 + j]
        far = far & (wheel > -cn[j][2] * cn[j][5] + _NEAR * travel)
    return far


@_inline
def _keep(state: int, x: Any, corners: Any, xs: Any, cs: Any) -> None:
    """Store a state's ``x`` and corners' numbers as ``state`` of ``xs`` and ``cs``."""
    for j in range(7):
        xs[state, j] = x[j]
    for c in range(4):
        for j in range(8):
            cs[state, c, j] = corners[c][j]


@_jit
def _choose(x: Any, corners: Any, holds: bool, near: bool, lifts: Any, cn: Any, g: Any,
            klin: Any, sv: Any, meta: Any, tab: Any, xs: Any, cs: Any) -> Any:
    """Every contact state of a point whose no-lift state (``x``, its conditions
    ``holds`` and ``near`` its bounds) is not plainly the answer, chosen as the batched
    path chooses (:func:`service.model.whole_car.choose`), into ``xs`` and ``cs``: the
    chosen state (0 none lifted, ``j + 1`` corner ``j``; -1 none) and whether a
    condition, a stability or a comparison of two states came too near its bound to
    tell (the batched path's, as are no state and two)."""
    _keep(0, x, corners, xs, cs)
    held = holds and not near and _stable(corners, _NONE, cn, g, klin)
    chosen = 0 if held else -1
    close = near
    for j in range(4):
        ok, xj, cj = _newton(lifts[j], j, 1.0, 1.0, cn, g, klin, sv, meta, tab)
        hj, nj = _holds(xj, cj, j, cn, g)
        close = close | (ok and nj)
        _keep(j + 1, xj, cj, xs, cs)
        if ok and hj and not nj and _stable(cj, j, cn, g, klin):
            if chosen < 0:
                chosen = j + 1
            else:                            # another state: the same one, or two
                for c in range(4):
                    gap = abs((0.0 if c == j else cn[c][2] + cj[c][4])
                              - (0.0 if c == chosen - 1 else cn[c][2] + cs[chosen, c, 4]))
                    close = close | (gap > _SAME_TOLERANCE / 2.0 * abs(g[2]))
    return chosen, close


@_jit
def _kernel(p: Any, ic: Any, has_ic: bool, sp: Any, meta: Any, tab: Any, split: bool,
            motion: bool, out: Any) -> None:
    """Every point's state into ``out`` (rows: plain 1/0, x 7, change 4, stop 4,
    geometry 4, derivatives 2, lifted 4, pitches 3; with ``motion`` the first eight and
    the pitches alone)."""
    m, work = np.empty((4, 4)), np.empty((4, 4))
    xs, cs = np.empty((5, 7)), np.empty((5, 4, 8))
    points = np.empty(tab.shape[1] * 2 + 3)
    last, unique, stable = (0.0,) * 39, False, False
    for i in range(p.shape[1]):
        out[0, i] = 0.0
        v = p[:, i]
        col = i if has_ic else 0
        cn, g, klin, k = _constants(v, (ic[0, col], ic[1, col], ic[2, col], ic[3, col],
                                        ic[4, col], ic[5, col], ic[6, col], ic[7, col],
                                        ic[8, col], ic[9, col], ic[10, col], ic[11, col],
                                        ic[12, col], ic[13, col], ic[14, col], ic[15, col]))
        sv = ((sp[0, i], sp[1, i], sp[2, i], sp[3, i], sp[4, i], sp[5, i]),
              (sp[6, i], sp[7, i], sp[8, i], sp[9, i], sp[10, i], sp[11, i]))
        # uniqueness reads the springs, geometries, bars and corners alone (and Fx
        # where a derivative varies): a sweep's points mostly share them
        key = _unique_key(cn, g, klin, sv, meta)
        if i == 0 or key != last:
            unique, stable = _unique(cn, g, klin, sv, meta, tab, points, m, work)
            last = key
        if not unique:
            continue
        regular, x0, lifts = _start(cn, g, k, v[14], v[15])
        if not regular:
            continue
        ok, x, corners = _newton(x0, _NONE, 1.0, 1.0, cn, g, klin, sv, meta, tab)
        if not ok:
            continue
        holds, near = _holds(x, corners, _NONE, cn, g)
        if not (holds and not near and _far(corners, lifts, cn, g) and (stable or _stable(
                corners, _NONE, cn, g, klin))):
            chosen, close = _choose(x, corners, holds, near, lifts, cn, g, klin, sv, meta,
                                    tab, xs, cs)
            if chosen < 0 or close:
                continue
            if chosen > 0:                   # a lifted state: its numbers, as tuples
                x = (xs[chosen, 0], xs[chosen, 1], xs[chosen, 2], xs[chosen, 3],
                     xs[chosen, 4], xs[chosen, 5], xs[chosen, 6])
                corners = (_corner_of(cs, chosen, 0), _corner_of(cs, chosen, 1),
                           _corner_of(cs, chosen, 2), _corner_of(cs, chosen, 3))
            lifted = np.int64(chosen - 1)
        else:
            lifted = _NONE
        converged = True
        for j in range(7):
            out[1 + j, i] = x[j]
            converged = converged & np.isfinite(x[j])
        if split:
            for variant in range(3):
                on0, on1 = (0.0, 0.0) if variant == 0 else ((1.0, 0.0) if variant == 1
                                                           else (0.0, 1.0))
                ok, xv, _ = _newton(x, lifted, on0, on1, cn, g, klin, sv, meta, tab)
                converged = converged & ok
                out[26 + variant, i] = xv[1]
        if not motion:
            for c in range(4):
                up = c == lifted
                out[8 + c, i] = -cn[c][2] if up else corners[c][4]
                out[12 + c, i] = corners[c][5]
                out[16 + c, i] = 0.0 if up else corners[c][2] - corners[c][7]
                out[22 + c, i] = 1.0 if up else 0.0
            out[20, i] = (corners[0][6] + corners[1][6]) / 2.0
            out[21, i] = (corners[2][6] + corners[3][6]) / 2.0
        plain = converged and not _rounding(v, x, corners, lifted, cn, split, (
            out[26, i], out[27, i], out[28, i]))
        out[0, i] = 1.0 if plain else 0.0


@_inline
def _rounding(v: Any, x: Any, corners: Any, lifted: Any, cn: Any, split: bool,
              pitches: Any) -> bool:
    """Whether a ratio of the answer is one of rounding's size (the batched path's to
    answer, as the rigid car's kernel leaves it): the LLTD of lateral transfers within
    ``SMALL`` of the weight, or cancelling between the axles; with the split, the
    effectiveness of a theta0 within ``SMALL`` of the pitches it is made of, or of a
    longitudinal force within ``SMALL`` of the weight (the geometry's share of the
    residual then falls below the iteration's floor, and the variants do not move)."""
    ch = (-cn[0][2] if lifted == 0 else corners[0][4], -cn[1][2] if lifted == 1
          else corners[1][4], -cn[2][2] if lifted == 2 else corners[2][4],
          -cn[3][2] if lifted == 3 else corners[3][4])
    front, rear = ch[0] - ch[1], ch[2] - ch[3]
    size, w, fx, fy = abs(front) + abs(rear), abs(v[22]), v[16] + v[17], v[18] + v[19]
    small = fy != 0 and (size <= SMALL * w or abs(front + rear) <= SMALL * size)
    if split:
        th00, th10, th01 = pitches[0], pitches[1], pitches[2]
        small = small or (fx != 0 and abs(fx) <= SMALL * w) or (th00 != 0 and abs(
            th00) <= SMALL * (abs(th10) + abs(th01) + abs(x[1])))
    return bool(small)


@_inline
def _corner_of(cs: Any, state: int, c: int) -> Any:
    """Corner ``c``'s numbers of the state ``state`` kept in ``cs``."""
    return (cs[state, c, 0], cs[state, c, 1], cs[state, c, 2], cs[state, c, 3],
            cs[state, c, 4], cs[state, c, 5], cs[state, c, 6], cs[state, c, 7])


@_inline
def _unique_key(cn: Any, g: Any, klin: Any, sv: Any, meta: Any) -> Any:
    """What :func:`_unique` reads of a point (the tyres too: its stability)."""
    f, r = sv
    fx1 = cn[0][6] if meta[0][3] else 0.0
    fx2 = cn[2][6] if meta[1][3] else 0.0
    return (f[0], f[1], f[2], f[3], f[4], r[0], r[1], r[2], r[3], r[4], fx1, fx2, g[1],
            cn[0][5], cn[2][5],
            cn[0][0], cn[0][1], cn[1][0], cn[1][1], cn[2][0], cn[2][1], cn[3][0], cn[3][1],
            klin[0][0], klin[0][1], klin[0][2], klin[0][3], klin[1][0], klin[1][1],
            klin[1][2], klin[1][3], klin[2][0], klin[2][1], klin[2][2], klin[2][3],
            klin[3][0], klin[3][1], klin[3][2], klin[3][3])


def _table(tab: Any, row: int, x: Any, y: Any) -> int:
    """Write a table's points, values and slopes into ``tab``'s rows from ``row``: its
    length."""
    tab[row, :len(x)] = x
    tab[row + 1, :len(x)] = y
    tab[row + 2, :len(x) - 1] = np.diff(y) / np.diff(x)
    return len(x)


def _parts(parts: Any, size: int) -> Any:
    """The kernel's ``sp`` (12 x points), ``meta`` and ``tab`` of the axles' flat springs
    and geometries (:class:`service.model.whole_car_nonlinear.Corners`), or None for a
    kind it does not know."""
    sp = np.zeros((12, size))
    width = max([2] + [len(t.deflections) for t in (*parts.springs, *parts.geometries,
                                                    *(getattr(p, "spring", None)
                                                      for p in parts.springs))
                       if isinstance(t, (Curve, GeometryCurve))])
    tab = np.zeros((12, width))
    meta = []
    for axle, (spring, geometry) in enumerate(zip(parts.springs, parts.geometries)):
        row = 6 * axle
        stops = spring if isinstance(spring, WithStops) else None
        base = spring.spring if stops is not None else spring
        kind = [0, 0, 0, 0, 2, 2]
        if isinstance(base, Linear):
            sp[row] = base.stiffness
        elif isinstance(base, Curve):
            kind[0], kind[4] = 1, _table(tab, row, base.deflections, base.forces)
        else:
            return None
        for column, stop in ((1, None if stops is None else stops.bump),
                             (3, None if stops is None else stops.rebound)):
            if stop is not None:
                kind[(column + 1) // 2] = 1
                sp[row + column], sp[row + column + 1] = stop.clearance, stop.stiffness
        if isinstance(geometry, Constant):
            sp[row + 5] = geometry.value
        elif isinstance(geometry, GeometryCurve):
            kind[3], kind[5] = 1, _table(tab, row + 3, geometry.deflections,
                                         geometry.derivatives)
        else:
            return None
        meta.append(tuple(kind))
    return sp, tuple(meta), tab


#: The rows of the kernel's answer, by what they hold.
_ROWS: dict[str, Any] = {
    "plain": 0, "x": slice(1, 8), "change": slice(8, 12), "stop": slice(12, 16),
    "geometry": slice(16, 20), "derivatives": slice(20, 22), "lifted": slice(22, 26),
    "pitches": slice(26, 29)}


def newton_states(p: Any, ic: Any, parts: Any, split: bool, motion: bool = False) -> Any:
    """The plain points' states of the parameters ``p`` (:data:`whole_car_kernel.PARAMETERS`
    x points, the springs' static rates as ``k1, k2``) and the interconnection ``ic``
    (16 x points, or None) with the axles' flat springs and geometries ``parts``: a
    dict of ``plain`` (bool, per point) and, meaningful where plain, the state's ``x``
    (7 x points), the corners' ``change``, ``stop`` and ``geometry`` forces and
    ``lifted`` (4 x points each), the axles' ``derivatives`` (2 x points) and the
    split's ``pitches`` (3 x points; None without ``split``); None where the parts are
    of a kind the kernel does not know. With ``motion`` only ``plain``, ``x`` and
    ``pitches`` are written."""
    size = p.shape[1]
    arrays = _parts(parts, size)
    if arrays is None:
        return None
    sp, meta, tab = arrays
    out = np.empty((29, size))
    _kernel(p, np.zeros((16, 1)) if ic is None else ic, ic is not None, sp, meta, tab,
            split, motion, out)
    states = {key: out[rows] for key, rows in _ROWS.items()}
    states["plain"] = states["plain"] == 1.0
    if not split:
        states["pitches"] = None
    return states


@_jit
def _given(p: Any, ic: Any, has_ic: bool, x: Any, change: Any, stop: Any, geometry: Any,
           der: Any, lifted: Any, pitches: Any, kept: Any, o: Any) -> None:
    """The rows ``kept`` of the states (:func:`given_rows`) into ``o``."""
    for i in range(p.shape[1]):
        v = _parameters_of(p, i)
        a, b, h, hr_f, hr_r, w, ws = v[0], v[1], v[2], v[10], v[11], v[22], v[23]
        k = _corner_matrix(v, (ic[0, i], ic[1, i], ic[2, i], ic[3, i], ic[4, i], ic[5, i],
                               ic[6, i], ic[7, i], ic[8, i], ic[9, i], ic[10, i], ic[11, i],
                               ic[12, i], ic[13, i], ic[14, i], ic[15, i]), has_ic)
        wheelbase = a + b
        y = (-(v[6] / 2.0), v[6] / 2.0, -(v[7] / 2.0), v[7] / 2.0)
        h1 = h - (b * hr_f + a * hr_r) / wheelbase
        k_front, k_rear, k_roll, denominator = _roll_of(k, y, ws, h1)
        half = 2.0 * wheelbase
        n0 = (w * b / half, w * b / half, w * a / half, w * a / half)
        ct = (v[12], v[12], v[13], v[13])
        ch = (change[0, i], change[1, i], change[2, i], change[3, i])
        rows = _rows_of(v, (x[3, i], x[4, i], x[5, i], x[6, i]),
                        (ch[0] * ct[0], ch[1] * ct[1], ch[2] * ct[2], ch[3] * ct[3]),
                        (stop[0, i], stop[1, i], stop[2, i], stop[3, i]), ch,
                        (n0[0] + ch[0], n0[1] + ch[1], n0[2] + ch[2], n0[3] + ch[3]),
                        (geometry[0, i], geometry[1, i], geometry[2, i], geometry[3, i]),
                        (lifted[0, i], lifted[1, i], lifted[2, i], lifted[3, i]),
                        der[0, i], der[1, i], (x[0, i], x[1, i], x[2, i]),
                        (k_front, k_rear, k_roll, h1, denominator))
        th00, th10, th01, pitch = pitches[0, i], pitches[1, i], pitches[2, i], x[1, i]
        # the symmetric split (service.model.whole_car_outputs.split_rows)
        theta1 = (th10 - th00 + pitch - th01) / 2.0
        theta2 = (th01 - th00 + pitch - th10) / 2.0
        every = _answer(rows, (x[0, i], x[1, i], x[2, i]), (
            th00, theta1, theta2, _percent(theta1, th00), _percent(theta2, th00)))
        for r in range(kept.size):
            o[r, i] = every[kept[r]]


def given_rows(p: Any, ic: Any, x: Any, change: Any, stop: Any, geometry: Any, der: Any,
               lifted: Any, pitches: Any, kept: list[int]) -> Any:
    """The rows ``kept`` of :func:`service.model.whole_car_outputs.keys` (with the split
    where ``pitches`` is given) of the states :func:`newton_states` solved: the
    parameters ``p`` and ``ic`` as there, each state's ``x = (q, d)`` (7 x points), its
    corners' load changes, stop forces, geometry forces and lift (4 x points), the axles'
    derivatives (2 x points) and the split's pitches with both geometries off, the
    front's alone on and the rear's (3 x points, or None)."""
    o = np.empty((len(kept), p.shape[1]))
    _given(p, p[:16] if ic is None else ic, ic is not None, x, change, stop, geometry, der,
           lifted, x[:3] if pitches is None else pitches, np.asarray(kept, dtype=np.int64), o)
    return o
