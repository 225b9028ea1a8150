"""The plain case of the nonlinear whole car, compiled point by point.

The same equations and iteration as :mod:`service.model.whole_car_nonlinear` (spring
curves, stops and derivative curves at the corners; its residual, scales, Jacobian,
damped Newton steps and tolerances), for one point at a time: the linear car at the
springs' static rates starts it, the no-lift state is iterated, and a point is plain
where every step of the batched path would decide it the same way with room to spare:

- its corners' net rates are positive and its stiffness with every corner at its
  smallest positive definite by a margin (uniqueness, section 1);
- the no-lift state converges, its loads clear zero by :data:`~service.model.whole_car_nonlinear.NEAR` of
  the weight and the linear car's lifted wheels sit in the ground by that share of
  their travel (the single-lift states are then left unsolved there too);
- the state is stable by a margin (its stiffness on the four wheels at the solution's
  rates positive definite) and, with the split, the three variants converge.

Every other point goes to the batched path, which alone decides lift, refusals and
convergence failures. The answer's rows are made by
:func:`service.model.whole_car_kernel.given_rows`.
"""

from __future__ import annotations

from typing import Any

import numba
import numpy as np

from .geometry import Constant
from .geometry import Curve as GeometryCurve
from .springs import Curve, Linear, WithStops

__all__ = ["newton_states"]

#: The iteration's tolerance, its limits and the scale floor
#: (:mod:`service.model.whole_car_nonlinear`'s).
_TOLERANCE = 1e-10
_ITERATIONS = 60
_HALVINGS = 30
_FLOOR = 1e-4
_NEAR = 1e-2
#: :mod:`service.model.whole_car`'s: a load counts as non-negative down to this share of
#: the weight, a lifted wheel as clear up to this share of the travel, two states as one
#: within this share of the weight [-].
_LOAD_TOLERANCE = 1e-9
_LENGTH_TOLERANCE = 1e-9
_SAME_TOLERANCE = 1e-6
#: Leading minors (of unit-diagonal matrices) and net rates within this share of their
#: size of a check's bound are left to the batched path [-].
_MARGIN = 1e-9

#: No corner lifted: an int64, not a literal, so that the compiled helpers taking a
#: corner are compiled once, not once more for the literal.
_NONE = np.int64(-1)

_inline = numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
_jit = numba.njit(cache=True, nogil=True, error_model="numpy")

# A point's numbers travel as tuples, arrays only where a table or a scratch matrix is
# read: an array handed to a helper costs reference counting at every call.
#   cn[k]: corner k's (x, y, N0, axle load, lateral geometry force, tyre compliance, Fx)
#   g: (kref, W_s h1, W, e0, e1, e2); klin[k]: row k of the corner matrix without springs
#   sv[axle]: (spring rate, bump clearance, bump rate, rebound clearance, rebound rate,
#   derivative); meta[axle]: (spring table, bump, rebound, geometry table, spring table
#   length, geometry table length); tab rows 6 axle + (x, force, slope, x, dX/dZ, slope)


@_inline
def _segment(tab: Any, row: int, n: int, d: float) -> int:
    """The segment of the table in ``tab[row, :n]`` that holds ``d``, the end ones
    beyond (numpy's ``searchsorted(..., "right") - 1`` clipped)."""
    j = 0
    while j + 1 <= n - 2 and tab[row, j + 1] <= d:
        j += 1
    return j


@_inline
def _interp(tab: Any, row: int, n: int, j: int, d: float) -> float:
    """``np.interp`` of ``d`` in the table ``tab[row:row + 3]`` (x, y, slope), ``j`` the
    segment of ``d``."""
    if d <= tab[row, 0]:
        return tab[row + 1, 0]
    if d >= tab[row, n - 1]:
        return tab[row + 1, n - 1]
    return tab[row + 2, j] * (d - tab[row, j]) + tab[row + 1, j]


@_inline
def _spring(d: float, s: Any, mt: Any, tab: Any, axle: int) -> Any:
    """An axle's spring at the deflection ``d``: force, rate and stop force
    (:mod:`service.model.springs`)."""
    if mt[0]:                                # a table, continued with its end slopes
        row, n = 6 * axle, mt[4]
        j = _segment(tab, row, n, d)
        force = (_interp(tab, row, n, j, d) + tab[row + 2, 0] * min(d - tab[row, 0], 0.0)
                 + tab[row + 2, n - 2] * max(d - tab[row, n - 1], 0.0))
        rate = tab[row + 2, j]
    else:
        force, rate = s[0] * d, s[0] + 0.0 * d
    stop = 0.0 * d
    if mt[1]:
        stop = stop + s[2] * max(d - s[1], 0.0)
        rate = rate + (s[2] if d >= s[1] else 0.0)
    if mt[2]:
        stop = stop + s[4] * min(d + s[3], 0.0)
        rate = rate + (s[4] if d < -s[3] else 0.0)
    return force + stop, rate, stop


@_inline
def _geometry(d: float, s: Any, mt: Any, tab: Any, axle: int) -> Any:
    """An axle's derivative dX/dZ at the deflection ``d`` and its slope
    (:mod:`service.model.geometry`)."""
    if not mt[3]:
        return s[5] + 0.0 * d, 0.0 * d
    row, n = 6 * axle + 3, mt[5]
    j = _segment(tab, row, n, d)
    inside = (d >= tab[row, 0]) & (d < tab[row, n - 1])
    return _interp(tab, row, n, j, d), (tab[row + 2, j] if inside else 0.0)


@_inline
def _corner(k: int, x: Any, lifted: int, on: float, c: Any, g: Any, kl: Any, s: Any,
            mt: Any, tab: Any) -> Any:
    """Corner ``k``'s residual and its scale at ``x``, and what the Jacobian and the
    answer read of it: (sigma, rate, base, dsigma, change, stop force, derivative,
    load), as :func:`service.model.whole_car_nonlinear._evaluate`."""
    axle = 0 if k < 2 else 1
    d = x[3 + k]
    force, rate, stop = _spring(d, s, mt, tab, axle)
    derivative, slope = _geometry(d, s, mt, tab, axle)
    derivative, slope = on * derivative, on * slope
    forces = force / 2.0 + (kl[0] * x[3] + kl[1] * x[4] + kl[2] * x[5] + kl[3] * x[6])
    xk, yk, n0, axle_load, lateral, ct, fx = c
    cc = fx * derivative + lateral
    sigma = axle_load / (axle_load + cc)
    base = n0 + forces
    up = k == lifted
    load = 0.0 if up else sigma * base
    change = load - n0
    u = x[0] - xk * x[1] + yk * x[2]
    kref = g[0]
    if up:
        residual, size = base, abs(n0) + abs(forces)
    else:
        residual = kref * (u - d - ct * change)
        size = kref * (abs(u) + abs(d) + ct * (abs(change) + _FLOOR * n0)) + 1e-300
    dsigma = -axle_load * fx * slope / (axle_load + cc) ** 2
    return residual, size, (sigma, rate / 2.0, base, dsigma, change, stop / 2.0,
                            derivative, load)


@_inline
def _evaluate(x: Any, lifted: int, on0: float, on1: float, cn: Any, g: Any, klin: Any,
              sv: Any, meta: Any, tab: Any) -> Any:
    """The residual (7), its scale (7) and the corners' numbers (:func:`_corner`) of
    the state ``x`` with the corner ``lifted`` (-1: none) and each axle's geometry
    on or off."""
    r0, s0, c0 = _corner(0, x, lifted, on0, cn[0], g, klin[0], sv[0], meta[0], tab)
    r1, s1, c1 = _corner(1, x, lifted, on0, cn[1], g, klin[1], sv[0], meta[0], tab)
    r2, s2, c2 = _corner(2, x, lifted, on1, cn[2], g, klin[2], sv[1], meta[1], tab)
    r3, s3, c3 = _corner(3, x, lifted, on1, cn[3], g, klin[3], sv[1], meta[1], tab)
    ch = (c0[4], c1[4], c2[4], c3[4])
    shift, w, e0, e1, e2 = g[1], g[2], g[3], g[4], g[5]
    xs = (cn[0][0], cn[1][0], cn[2][0], cn[3][0])
    ys = (cn[0][1], cn[1][1], cn[2][1], cn[3][1])
    body0 = ch[0] + ch[1] + ch[2] + ch[3] - e0
    body1 = -xs[0] * ch[0] + -xs[1] * ch[1] + -xs[2] * ch[2] + -xs[3] * ch[3] - e1
    body2 = ys[0] * ch[0] + ys[1] * ch[1] + ys[2] * ch[2] + ys[3] * ch[3] - e2 - shift * x[2]
    floor = _FLOOR * w
    size0 = abs(ch[0]) + abs(ch[1]) + abs(ch[2]) + abs(ch[3]) + abs(e0) + floor
    size1 = (abs(ch[0]) * abs(xs[0]) + abs(ch[1]) * abs(xs[1]) + abs(ch[2]) * abs(xs[2])
             + abs(ch[3]) * abs(xs[3]) + abs(e1) + floor)
    size2 = (abs(ch[0]) * abs(ys[0]) + abs(ch[1]) * abs(ys[1]) + abs(ch[2]) * abs(ys[2])
             + abs(ch[3]) * abs(ys[3]) + abs(e2) + floor + abs(shift * x[2]))
    return ((body0, body1, body2, r0, r1, r2, r3), (size0, size1, size2, s0, s1, s2, s3),
            (c0, c1, c2, c3))


@_inline
def _row(k: int, corners: Any, lifted: int, cn: Any, g: Any, klin: Any, rhs: float) -> Any:
    """Corner ``k``'s row of the residual's Jacobian at an evaluation, with ``rhs``."""
    kref, c, kl = g[0], cn[k], klin[k]
    if k == lifted:                          # N0_k + F_k = 0: the tangent's row
        rate = corners[k][1]
        return (0.0, 0.0, 0.0, kl[0] + (rate if k == 0 else 0.0),
                kl[1] + (rate if k == 1 else 0.0), kl[2] + (rate if k == 2 else 0.0),
                kl[3] + (rate if k == 3 else 0.0), rhs, 0.0, 0.0, 0.0, 0.0)
    dl = _loads_row(k, corners, lifted, klin)
    ct = c[5]
    return (kref, -kref * c[0], kref * c[1], -kref * ((1.0 if k == 0 else 0.0) + ct * dl[0]),
            -kref * ((1.0 if k == 1 else 0.0) + ct * dl[1]),
            -kref * ((1.0 if k == 2 else 0.0) + ct * dl[2]),
            -kref * ((1.0 if k == 3 else 0.0) + ct * dl[3]), rhs, 0.0, 0.0, 0.0, 0.0)


@_inline
def _loads_row(k: int, corners: Any, lifted: int, klin: Any) -> Any:
    """Row ``k`` of the load changes' derivative by the deflections, ``sigma_k T_k``
    with ``base_k dsigma_k`` on the diagonal (0 for a lifted corner)."""
    if k == lifted:
        return (0.0, 0.0, 0.0, 0.0)
    sigma, rate, base, dsigma = corners[k][0], corners[k][1], corners[k][2], corners[k][3]
    kl = klin[k]
    return (sigma * (kl[0] + (rate if k == 0 else 0.0)) + (base * dsigma if k == 0 else 0.0),
            sigma * (kl[1] + (rate if k == 1 else 0.0)) + (base * dsigma if k == 1 else 0.0),
            sigma * (kl[2] + (rate if k == 2 else 0.0)) + (base * dsigma if k == 2 else 0.0),
            sigma * (kl[3] + (rate if k == 3 else 0.0)) + (base * dsigma if k == 3 else 0.0))


@_inline
def _jacobian(corners: Any, lifted: int, cn: Any, g: Any, klin: Any, r: Any) -> Any:
    """The residual's Jacobian at an evaluation as rows, ``-r`` their right-hand side."""
    d0 = _loads_row(0, corners, lifted, klin)
    d1 = _loads_row(1, corners, lifted, klin)
    d2 = _loads_row(2, corners, lifted, klin)
    d3 = _loads_row(3, corners, lifted, klin)
    b0, b1, b2 = _columns(d0, d1, d2, d3, cn)
    return ((0.0, 0.0, 0.0, b0[0], b0[1], b0[2], b0[3], -r[0], 0.0, 0.0, 0.0, 0.0),
            (0.0, 0.0, 0.0, b1[0], b1[1], b1[2], b1[3], -r[1], 0.0, 0.0, 0.0, 0.0),
            (0.0, 0.0, -g[1], b2[0], b2[1], b2[2], b2[3], -r[2], 0.0, 0.0, 0.0, 0.0),
            _row(0, corners, lifted, cn, g, klin, -r[3]),
            _row(1, corners, lifted, cn, g, klin, -r[4]),
            _row(2, corners, lifted, cn, g, klin, -r[5]),
            _row(3, corners, lifted, cn, g, klin, -r[6]))


@_inline
def _sub(r: Any, f: float, p: Any) -> Any:
    """The row ``r - f p``."""
    return (r[0] - f * p[0], r[1] - f * p[1], r[2] - f * p[2], r[3] - f * p[3],
            r[4] - f * p[4], r[5] - f * p[5], r[6] - f * p[6], r[7] - f * p[7],
            r[8] - f * p[8], r[9] - f * p[9], r[10] - f * p[10], r[11] - f * p[11])


@_inline
def _pivot(c: int, top: Any, other: Any) -> Any:
    """The two rows, the one of the larger entry in column ``c`` first."""
    if abs(other[c]) > abs(top[c]):
        return other, top
    return top, other


@_inline
def _eliminate(c: int, top: Any, other: Any) -> Any:
    """``other`` with its column ``c`` eliminated by ``top``."""
    return _sub(other, other[c] / top[c], top)


@_jit
def _solve(a: Any) -> Any:
    """Elimination with partial pivoting of the 7 x 7 system whose rows ``a`` hold its
    right-hand sides in columns 7 to 11: whether it was regular, and the triangular
    rows (:func:`_back` solves them)."""
    r0, r1, r2, r3, r4, r5, r6 = a
    r0, r1 = _pivot(0, r0, r1)
    r0, r2 = _pivot(0, r0, r2)
    r0, r3 = _pivot(0, r0, r3)
    r0, r4 = _pivot(0, r0, r4)
    r0, r5 = _pivot(0, r0, r5)
    r0, r6 = _pivot(0, r0, r6)
    r1, r2, r3 = _eliminate(0, r0, r1), _eliminate(0, r0, r2), _eliminate(0, r0, r3)
    r4, r5, r6 = _eliminate(0, r0, r4), _eliminate(0, r0, r5), _eliminate(0, r0, r6)
    r1, r2 = _pivot(1, r1, r2)
    r1, r3 = _pivot(1, r1, r3)
    r1, r4 = _pivot(1, r1, r4)
    r1, r5 = _pivot(1, r1, r5)
    r1, r6 = _pivot(1, r1, r6)
    r2, r3, r4 = _eliminate(1, r1, r2), _eliminate(1, r1, r3), _eliminate(1, r1, r4)
    r5, r6 = _eliminate(1, r1, r5), _eliminate(1, r1, r6)
    r2, r3 = _pivot(2, r2, r3)
    r2, r4 = _pivot(2, r2, r4)
    r2, r5 = _pivot(2, r2, r5)
    r2, r6 = _pivot(2, r2, r6)
    r3, r4 = _eliminate(2, r2, r3), _eliminate(2, r2, r4)
    r5, r6 = _eliminate(2, r2, r5), _eliminate(2, r2, r6)
    r3, r4 = _pivot(3, r3, r4)
    r3, r5 = _pivot(3, r3, r5)
    r3, r6 = _pivot(3, r3, r6)
    r4, r5, r6 = _eliminate(3, r3, r4), _eliminate(3, r3, r5), _eliminate(3, r3, r6)
    r4, r5 = _pivot(4, r4, r5)
    r4, r6 = _pivot(4, r4, r6)
    r5, r6 = _eliminate(4, r4, r5), _eliminate(4, r4, r6)
    r5, r6 = _pivot(5, r5, r6)
    r6 = _eliminate(5, r5, r6)
    regular = ((r0[0] != 0.0) & (r1[1] != 0.0) & (r2[2] != 0.0) & (r3[3] != 0.0)
               & (r4[4] != 0.0) & (r5[5] != 0.0) & (r6[6] != 0.0))
    return regular, (r0, r1, r2, r3, r4, r5, r6)


@_inline
def _back(t: Any, c: int) -> Any:
    """The solution of the right-hand side in column ``c`` of triangular rows ``t``."""
    r0, r1, r2, r3, r4, r5, r6 = t
    x6 = r6[c] / r6[6]
    x5 = (r5[c] - r5[6] * x6) / r5[5]
    x4 = (r4[c] - r4[5] * x5 - r4[6] * x6) / r4[4]
    x3 = (r3[c] - r3[4] * x4 - r3[5] * x5 - r3[6] * x6) / r3[3]
    x2 = (r2[c] - r2[3] * x3 - r2[4] * x4 - r2[5] * x5 - r2[6] * x6) / r2[2]
    x1 = (r1[c] - r1[2] * x2 - r1[3] * x3 - r1[4] * x4 - r1[5] * x5 - r1[6] * x6) / r1[1]
    x0 = (r0[c] - r0[1] * x1 - r0[2] * x2 - r0[3] * x3 - r0[4] * x4 - r0[5] * x5
          - r0[6] * x6) / r0[0]
    return (x0, x1, x2, x3, x4, x5, x6)


@_inline
def _merit(r: Any, scale: Any) -> float:
    """The sum of the squared scaled residuals."""
    total = 0.0
    for j in range(7):
        total += (r[j] / scale[j]) ** 2
    return total


@_jit
def _newton(x: Any, lifted: int, on0: float, on1: float, cn: Any, g: Any, klin: Any,
            sv: Any, meta: Any, tab: Any) -> Any:
    """The damped Newton iteration of :mod:`service.model.whole_car_nonlinear` on the
    state with the corner ``lifted`` (-1: none) from ``x``: whether it converged, the
    solution and its corners' numbers."""
    r, scale, corners = _evaluate(x, lifted, on0, on1, cn, g, klin, sv, meta, tab)
    for _ in range(_ITERATIONS):
        done = True
        for j in range(7):
            done = done & (abs(r[j]) <= _TOLERANCE * scale[j])
        if done:
            return True, x, corners
        regular, t = _solve(_jacobian(corners, lifted, cn, g, klin, r))
        if not regular:
            return False, x, corners
        step = _back(t, 7)
        merit = _merit(r, scale)
        factor = 1.0
        rt, st, ct = r, scale, corners
        for _h in range(_HALVINGS):
            rt, st, ct = _evaluate(_moved(x, factor, step), lifted, on0, on1, cn, g, klin, sv,
                                   meta, tab)
            if not _merit(rt, scale) > merit:
                break
            factor = factor / 2.0
        # as the batched path: a step that never reduced the residual is taken at the
        # last factor, the evaluation kept that of the last trial
        x, r, scale, corners = _moved(x, factor, step), rt, st, ct
    return False, x, corners


@_inline
def _moved(x: Any, factor: float, step: Any) -> Any:
    """``x`` moved by ``factor`` times ``step``."""
    return (x[0] + factor * step[0], x[1] + factor * step[1], x[2] + factor * step[2],
            x[3] + factor * step[3], x[4] + factor * step[4], x[5] + factor * step[5],
            x[6] + factor * step[6])


@_inline
def _definite(m: Any, n: int, work: Any) -> bool:
    """Whether the symmetric ``m[:n, :n]`` is positive definite by a margin: a
    positive diagonal and, scaled to a unit one, every leading minor above
    :data:`_MARGIN` (products of the pivots of an elimination without exchanges)."""
    for j in range(n):
        if not m[j, j] > 0.0:
            return False
    for j in range(n):
        for k in range(n):
            work[j, k] = m[j, k] / np.sqrt(m[j, j]) / np.sqrt(m[k, k])
    minor = 1.0
    for col in range(n):
        minor *= work[col, col]
        if not minor > _MARGIN:
            return False
        for row in range(col + 1, n):
            factor = work[row, col] / work[col, col]
            for j in range(col, n):
                work[row, j] -= factor * work[col, j]
    return True


@_inline
def _body(m: Any, n: int, ground: Any, cn: Any, g: Any, out: Any) -> None:
    """``J_G^T m J_G`` less ``W_s h1`` in roll into ``out`` (3 x 3) of the corner
    matrix ``m`` (``n`` x ``n``) of the corners ``ground``."""
    for p in range(3):
        for q in range(3):
            total = 0.0
            for j in range(n):
                cj = cn[ground[j]]
                jp = 1.0 if p == 0 else (-cj[0] if p == 1 else cj[1])
                for k in range(n):
                    ck = cn[ground[k]]
                    total += jp * m[j, k] * (1.0 if q == 0 else (-ck[0] if q == 1 else ck[1]))
            out[p, q] = total
    out[2, 2] -= g[1]


@_inline
def _sub8(r: Any, f: float, p: Any) -> Any:
    """The 8-row ``r - f p``."""
    return (r[0] - f * p[0], r[1] - f * p[1], r[2] - f * p[2], r[3] - f * p[3],
            r[4] - f * p[4], r[5] - f * p[5], r[6] - f * p[6], r[7] - f * p[7])


@_inline
def _solve4(a: Any) -> Any:
    """``X`` of ``M X = B`` by elimination with partial pivoting, the rows ``a`` holding
    ``M`` (4 x 4) and ``B`` (4 x 4): whether ``M`` was regular, and ``X``'s rows."""
    r0, r1, r2, r3 = a
    r0, r1 = _pivot(0, r0, r1)
    r0, r2 = _pivot(0, r0, r2)
    r0, r3 = _pivot(0, r0, r3)
    r1, r2, r3 = (_sub8(r1, r1[0] / r0[0], r0), _sub8(r2, r2[0] / r0[0], r0),
                  _sub8(r3, r3[0] / r0[0], r0))
    r1, r2 = _pivot(1, r1, r2)
    r1, r3 = _pivot(1, r1, r3)
    r2, r3 = _sub8(r2, r2[1] / r1[1], r1), _sub8(r3, r3[1] / r1[1], r1)
    r2, r3 = _pivot(2, r2, r3)
    r3 = _sub8(r3, r3[2] / r2[2], r2)
    regular = (r0[0] != 0.0) & (r1[1] != 0.0) & (r2[2] != 0.0) & (r3[3] != 0.0)
    c0, c1 = _back4((r0, r1, r2, r3), 4), _back4((r0, r1, r2, r3), 5)
    c2, c3 = _back4((r0, r1, r2, r3), 6), _back4((r0, r1, r2, r3), 7)
    return regular, ((c0[0], c1[0], c2[0], c3[0]), (c0[1], c1[1], c2[1], c3[1]),
                     (c0[2], c1[2], c2[2], c3[2]), (c0[3], c1[3], c2[3], c3[3]))


@_inline
def _back4(t: Any, c: int) -> Any:
    """The solution of the right-hand side in column ``c`` of triangular 4 x 4 rows."""
    r0, r1, r2, r3 = t
    x3 = r3[c] / r3[3]
    x2 = (r2[c] - r2[3] * x3) / r2[2]
    x1 = (r1[c] - r1[2] * x2 - r1[3] * x3) / r1[1]
    x0 = (r0[c] - r0[1] * x1 - r0[2] * x2 - r0[3] * x3) / r0[0]
    return (x0, x1, x2, x3)


@_inline
def _definite3(m: Any) -> bool:
    """Whether the symmetric 3 x 3 ``m`` is positive definite by a margin: a positive
    diagonal and, scaled to a unit one, its leading minors above :data:`_MARGIN`."""
    if not ((m[0][0] > 0.0) & (m[1][1] > 0.0) & (m[2][2] > 0.0)):
        return False
    s = (1.0 / np.sqrt(m[0][0]), 1.0 / np.sqrt(m[1][1]), 1.0 / np.sqrt(m[2][2]))
    u01, u02, u12 = m[0][1] * s[0] * s[1], m[0][2] * s[0] * s[2], m[1][2] * s[1] * s[2]
    u10, u20, u21 = m[1][0] * s[1] * s[0], m[2][0] * s[2] * s[0], m[2][1] * s[2] * s[1]
    det = (1.0 * (1.0 - u12 * u21) - u01 * (u10 - u12 * u20) + u02 * (u10 * u21 - u20))
    return (1.0 - u01 * u10 > _MARGIN) & (det > _MARGIN)


@_inline
def _stiffness(m: Any, cn: Any, g: Any) -> Any:
    """``J^T m J`` less ``W_s h1`` in roll (rows) of a 4 x 4 corner matrix ``m``."""
    b0, b1, b2 = _columns(m[0], m[1], m[2], m[3], cn)
    x = (cn[0][0], cn[1][0], cn[2][0], cn[3][0])
    y = (cn[0][1], cn[1][1], cn[2][1], cn[3][1])
    return (_times_j(b0, x, y, 0.0), _times_j(b1, x, y, 0.0), _times_j(b2, x, y, g[1]))


@_inline
def _times_j(b: Any, x: Any, y: Any, roll: float) -> Any:
    """The row ``b J`` less ``roll`` in roll."""
    return (b[0] + b[1] + b[2] + b[3], -x[0] * b[0] + -x[1] * b[1] + -x[2] * b[2] + -x[3] * b[3],
            y[0] * b[0] + y[1] * b[1] + y[2] * b[2] + y[3] * b[3] - roll)


@_jit
def _stable(corners: Any, lifted: int, cn: Any, g: Any, klin: Any) -> bool:
    """Whether a state is stable by a margin: the body's stiffness on its wheels on
    the ground at the state's rates, ``J_G^T ((T^-1)_GG + C_G)^-1 J_G - W_s h1 e3
    e3^T``, positive definite (:func:`service.model.whole_car.stable`)."""
    t = (_tangent(0, corners, klin), _tangent(1, corners, klin), _tangent(2, corners, klin),
         _tangent(3, corners, klin))
    ct = (cn[0][5], cn[1][5], cn[2][5], cn[3][5])
    if lifted < 0:                           # (T^-1 + C)^-1 = (I + T C)^-1 T
        regular, m = _solve4(((1.0 + t[0][0] * ct[0], t[0][1] * ct[1], t[0][2] * ct[2],
                               t[0][3] * ct[3]) + t[0],
                              (t[1][0] * ct[0], 1.0 + t[1][1] * ct[1], t[1][2] * ct[2],
                               t[1][3] * ct[3]) + t[1],
                              (t[2][0] * ct[0], t[2][1] * ct[1], 1.0 + t[2][2] * ct[2],
                               t[2][3] * ct[3]) + t[2],
                              (t[3][0] * ct[0], t[3][1] * ct[1], t[3][2] * ct[2],
                               1.0 + t[3][3] * ct[3]) + t[3]))
    else:
        regular, f = _solve4((t[0] + (1.0, 0.0, 0.0, 0.0), t[1] + (0.0, 1.0, 0.0, 0.0),
                              t[2] + (0.0, 0.0, 1.0, 0.0), t[3] + (0.0, 0.0, 0.0, 1.0)))
        # (T^-1)_GG + C_G, the lifted corner's row and column a unit one (its inverse's
        # row and column then the unit's: set to 0, it carries nothing)
        e = (_unit_row(0, lifted, f[0], ct), _unit_row(1, lifted, f[1], ct),
             _unit_row(2, lifted, f[2], ct), _unit_row(3, lifted, f[3], ct))
        ok, inverse = _solve4((e[0] + (1.0, 0.0, 0.0, 0.0), e[1] + (0.0, 1.0, 0.0, 0.0),
                               e[2] + (0.0, 0.0, 1.0, 0.0), e[3] + (0.0, 0.0, 0.0, 1.0)))
        regular = regular & ok
        m = (_without(0, lifted, inverse[0]), _without(1, lifted, inverse[1]),
             _without(2, lifted, inverse[2]), _without(3, lifted, inverse[3]))
    return regular and _definite3(_stiffness(m, cn, g))


@_inline
def _tangent(k: int, corners: Any, klin: Any) -> Any:
    """Row ``k`` of the corner matrix at a state's rates."""
    rate, kl = corners[k][1], klin[k]
    return (kl[0] + (rate if k == 0 else 0.0), kl[1] + (rate if k == 1 else 0.0),
            kl[2] + (rate if k == 2 else 0.0), kl[3] + (rate if k == 3 else 0.0))


@_inline
def _unit_row(k: int, lifted: int, row: Any, ct: Any) -> Any:
    """Row ``k`` of ``(T^-1)_GG + C_G`` with the lifted corner's row and column unit."""
    if k == lifted:
        return (1.0 if k == 0 else 0.0, 1.0 if k == 1 else 0.0, 1.0 if k == 2 else 0.0,
                1.0 if k == 3 else 0.0)
    return (0.0 if lifted == 0 else row[0] + (ct[0] if k == 0 else 0.0),
            0.0 if lifted == 1 else row[1] + (ct[1] if k == 1 else 0.0),
            0.0 if lifted == 2 else row[2] + (ct[2] if k == 2 else 0.0),
            0.0 if lifted == 3 else row[3] + (ct[3] if k == 3 else 0.0))


@_inline
def _without(k: int, lifted: int, row: Any) -> Any:
    """Row ``k`` with the lifted corner's row and column 0."""
    if k == lifted:
        return (0.0, 0.0, 0.0, 0.0)
    return (0.0 if lifted == 0 else row[0], 0.0 if lifted == 1 else row[1],
            0.0 if lifted == 2 else row[2], 0.0 if lifted == 3 else row[3])


@_jit
def _unique(cn: Any, g: Any, klin: Any, sv: Any, meta: Any, tab: Any, points: Any,
            m: Any, work: Any) -> bool:
    """Whether each corner's net rate ``f'(d)/2 - |Fx_axle D'(d)|`` is positive on every
    segment of its curves, and the car stiff with every corner at its smallest, by a
    margin (:func:`service.model.whole_car_nonlinear._check_unique`)."""
    for j in range(4):
        for k in range(4):
            m[j, k] = klin[j][k]
    for axle in range(2):
        s, mt = sv[axle], meta[axle]
        count = 1
        points[0] = 0.0
        if mt[0]:
            for j in range(mt[4]):
                points[count] = tab[6 * axle, j]
                count += 1
        if mt[1]:
            points[count] = s[1]
            count += 1
        if mt[2]:
            points[count] = -s[3]
            count += 1
        if mt[3]:
            for j in range(mt[5]):
                points[count] = tab[6 * axle + 3, j]
                count += 1
        for j in range(1, count):            # insertion sort: a few points
            value, k = points[j], j - 1
            while k >= 0 and points[k] > value:
                points[k + 1] = points[k]
                k -= 1
            points[k + 1] = value
        fx = abs(cn[2 * axle][6])
        least, size = np.inf, 0.0
        for j in range(-1, count):
            low = points[0] - 1.0 if j == -1 else points[j]
            high = points[count - 1] + 1.0 if j == count - 1 else points[j + 1]
            if high > low:
                middle = (low + high) / 2.0
                rate = _spring(middle, s, mt, tab, axle)[1] / 2.0
                slope = fx * abs(_geometry(middle, s, mt, tab, axle)[1])
                least = min(least, rate - slope)
                size = max(size, abs(rate) + slope)
        if not least > _MARGIN * size:
            return False
        m[2 * axle, 2 * axle] += least
        m[2 * axle + 1, 2 * axle + 1] += least
    if not _definite(m, 4, work):
        return False
    _body(m, 4, (0, 1, 2, 3), cn, g, work)
    for j in range(3):
        for k in range(3):
            m[j, k] = work[j, k]
    return _definite(m, 3, work)


@_jit
def _start(cn: Any, g: Any, k: Any, x1: float, x2: float) -> Any:
    """The linear car at static rates (:meth:`service.model.whole_car._Car.system`):
    whether its systems are regular, its no-lift state and its four single-lift
    states by the Sherman-Morrison form of :func:`service.model.whole_car._all_states`."""
    kref, shift = g[0], g[1]
    c = (cn[0][6] * x1 + cn[0][4], cn[1][6] * x1 + cn[1][4], cn[2][6] * x2 + cn[2][4],
         cn[3][6] * x2 + cn[3][4])
    s = (c[0] / (cn[0][3] + c[0]), c[1] / (cn[1][3] + c[1]), c[2] / (cn[2][3] + c[2]),
         c[3] / (cn[3][3] + c[3]))
    net = (_scaled(1.0 - s[0], k[0]), _scaled(1.0 - s[1], k[1]), _scaled(1.0 - s[2], k[2]),
           _scaled(1.0 - s[3], k[3]))
    b0, b1, b2 = _columns(net[0], net[1], net[2], net[3], cn)
    sn = (s[0] * cn[0][2], s[1] * cn[1][2], s[2] * cn[2][2], s[3] * cn[3][2])
    r = (g[3] + (sn[0] + sn[1] + sn[2] + sn[3]),
         g[4] + (-cn[0][0] * sn[0] + -cn[1][0] * sn[1] + -cn[2][0] * sn[2]
                 + -cn[3][0] * sn[3]),
         g[5] + (cn[0][1] * sn[0] + cn[1][1] * sn[1] + cn[2][1] * sn[2] + cn[3][1] * sn[3]))
    rows = ((0.0, 0.0, 0.0, b0[0], b0[1], b0[2], b0[3], r[0], 0.0, 0.0, 0.0, 0.0),
            (0.0, 0.0, 0.0, b1[0], b1[1], b1[2], b1[3], r[1], 0.0, 0.0, 0.0, 0.0),
            (0.0, 0.0, -shift, b2[0], b2[1], b2[2], b2[3], r[2], 0.0, 0.0, 0.0, 0.0),
            _ground_row(0, cn, kref, net[0], sn[0]), _ground_row(1, cn, kref, net[1], sn[1]),
            _ground_row(2, cn, kref, net[2], sn[2]), _ground_row(3, cn, kref, net[3], sn[3]))
    r0 = (rows[3][7], rows[4][7], rows[5][7], rows[6][7])
    regular, t = _solve(rows)
    x0 = _back(t, 7)
    ok0, l0 = _lift_state(0, _back(t, 8), x0, _lift_row(0, cn, g, k, s), r0, cn)
    ok1, l1 = _lift_state(1, _back(t, 9), x0, _lift_row(1, cn, g, k, s), r0, cn)
    ok2, l2 = _lift_state(2, _back(t, 10), x0, _lift_row(2, cn, g, k, s), r0, cn)
    ok3, l3 = _lift_state(3, _back(t, 11), x0, _lift_row(3, cn, g, k, s), r0, cn)
    return regular & ok0 & ok1 & ok2 & ok3, x0, (l0, l1, l2, l3)


@_inline
def _scaled(f: float, row: Any) -> Any:
    """The 4-row ``f row``."""
    return (f * row[0], f * row[1], f * row[2], f * row[3])


@_inline
def _columns(d0: Any, d1: Any, d2: Any, d3: Any, cn: Any) -> Any:
    """The rows of ``J^T D`` of the corners' rows ``d0..d3`` of ``D``."""
    x = (cn[0][0], cn[1][0], cn[2][0], cn[3][0])
    y = (cn[0][1], cn[1][1], cn[2][1], cn[3][1])
    b0 = (d0[0] + d1[0] + d2[0] + d3[0], d0[1] + d1[1] + d2[1] + d3[1],
          d0[2] + d1[2] + d2[2] + d3[2], d0[3] + d1[3] + d2[3] + d3[3])
    b1 = (-x[0] * d0[0] + -x[1] * d1[0] + -x[2] * d2[0] + -x[3] * d3[0],
          -x[0] * d0[1] + -x[1] * d1[1] + -x[2] * d2[1] + -x[3] * d3[1],
          -x[0] * d0[2] + -x[1] * d1[2] + -x[2] * d2[2] + -x[3] * d3[2],
          -x[0] * d0[3] + -x[1] * d1[3] + -x[2] * d2[3] + -x[3] * d3[3])
    b2 = (y[0] * d0[0] + y[1] * d1[0] + y[2] * d2[0] + y[3] * d3[0],
          y[0] * d0[1] + y[1] * d1[1] + y[2] * d2[1] + y[3] * d3[1],
          y[0] * d0[2] + y[1] * d1[2] + y[2] * d2[2] + y[3] * d3[2],
          y[0] * d0[3] + y[1] * d1[3] + y[2] * d2[3] + y[3] * d3[3])
    return b0, b1, b2


@_inline
def _ground_row(j: int, cn: Any, kref: float, net: Any, sn: float) -> Any:
    """Corner ``j``'s row of the linear car's no-lift system, with the unit column
    ``8 + j`` of the Sherman-Morrison form."""
    c = cn[j]
    ct = c[5]
    return (kref, -kref * c[0], kref * c[1], -kref * ((1.0 if j == 0 else 0.0) + ct * net[0]),
            -kref * ((1.0 if j == 1 else 0.0) + ct * net[1]),
            -kref * ((1.0 if j == 2 else 0.0) + ct * net[2]),
            -kref * ((1.0 if j == 3 else 0.0) + ct * net[3]), -kref * ct * sn,
            1.0 if j == 0 else 0.0, 1.0 if j == 1 else 0.0, 1.0 if j == 2 else 0.0,
            1.0 if j == 3 else 0.0)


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
    a, b, h, k1, k2, kc, tf, tr = v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]
    bar_f, bar_r, hr_f, hr_r, ct1, ct2 = v[8], v[9], v[10], v[11], v[12], v[13]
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
    bf, br, kh = bar_f / (tf * tf), bar_r / (tr * tr), kc / 2.0
    klin = ((bf + ic[0], -bf + ic[1], kh + ic[2], 0.0 + ic[3]),
            (-bf + ic[4], bf + ic[5], 0.0 + ic[6], kh + ic[7]),
            (kh + ic[8], 0.0 + ic[9], br + ic[10], -br + ic[11]),
            (0.0 + ic[12], kh + ic[13], -br + ic[14], br + ic[15]))
    kf, kr = k1 / 2.0, k2 / 2.0
    k = ((klin[0][0] + kf, klin[0][1], klin[0][2], klin[0][3]),
         (klin[1][0], klin[1][1] + kf, klin[1][2], klin[1][3]),
         (klin[2][0], klin[2][1], klin[2][2] + kr, klin[2][3]),
         (klin[3][0], klin[3][1], klin[3][2], klin[3][3] + kr))
    return cn, g, klin, k


@_inline
def _holds(x: Any, corners: Any, lifted: int, cn: Any, g: Any) -> Any:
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
            out: Any) -> None:
    """Every point's state into ``out`` (rows: plain 1/0, x 7, change 4, stop 4,
    geometry 4, derivatives 2, lifted 4, pitches 3)."""
    m, work = np.empty((4, 4)), np.empty((4, 4))
    xs, cs = np.empty((5, 7)), np.empty((5, 4, 8))
    points = np.empty(tab.shape[1] * 2 + 3)
    last, unique = (0.0,) * 37, False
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
            unique = _unique(cn, g, klin, sv, meta, tab, points, m, work)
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
        if holds and not near and _far(corners, lifts, cn, g) and _stable(
                corners, _NONE, cn, g, klin):
            chosen = 0
            _keep(0, x, corners, xs, cs)
        else:
            chosen, close = _choose(x, corners, holds, near, lifts, cn, g, klin, sv, meta,
                                    tab, xs, cs)
            if chosen < 0 or close:
                continue
        lifted = chosen - 1
        converged = True
        for j in range(7):
            out[1 + j, i] = xs[chosen, j]
            converged = converged & np.isfinite(xs[chosen, j])
        if split:
            xc = (xs[chosen, 0], xs[chosen, 1], xs[chosen, 2], xs[chosen, 3], xs[chosen, 4],
                  xs[chosen, 5], xs[chosen, 6])
            for variant in range(3):
                on0, on1 = (0.0, 0.0) if variant == 0 else ((1.0, 0.0) if variant == 1
                                                           else (0.0, 1.0))
                ok, xv, _ = _newton(xc, lifted, on0, on1, cn, g, klin, sv, meta, tab)
                converged = converged & ok
                out[26 + variant, i] = xv[1]
        for c in range(4):
            up = c == lifted
            out[8 + c, i] = -cn[c][2] if up else cs[chosen, c, 4]
            out[12 + c, i] = cs[chosen, c, 5]
            out[16 + c, i] = 0.0 if up else cs[chosen, c, 2] - cs[chosen, c, 7]
            out[22 + c, i] = 1.0 if up else 0.0
        out[20, i] = (cs[chosen, 0, 6] + cs[chosen, 1, 6]) / 2.0
        out[21, i] = (cs[chosen, 2, 6] + cs[chosen, 3, 6]) / 2.0
        out[0, i] = 1.0 if converged else 0.0


@_inline
def _unique_key(cn: Any, g: Any, klin: Any, sv: Any, meta: Any) -> Any:
    """What :func:`_unique` reads of a point."""
    f, r = sv
    fx1 = cn[0][6] if meta[0][3] else 0.0
    fx2 = cn[2][6] if meta[1][3] else 0.0
    return (f[0], f[1], f[2], f[3], f[4], r[0], r[1], r[2], r[3], r[4], fx1, fx2, g[1],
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
_ROWS = {"plain": 0, "x": slice(1, 8), "change": slice(8, 12), "stop": slice(12, 16),
         "geometry": slice(16, 20), "derivatives": slice(20, 22), "lifted": slice(22, 26),
         "pitches": slice(26, 29)}


def newton_states(p: Any, ic: Any, parts: Any, split: bool) -> Any:
    """The plain points' states of the parameters ``p`` (:data:`whole_car_kernel.PARAMETERS`
    x points, the springs' static rates as ``k1, k2``) and the interconnection ``ic``
    (16 x points, or None) with the axles' flat springs and geometries ``parts``: a
    dict of ``plain`` (bool, per point) and, meaningful where plain, the state's ``x``
    (7 x points), the corners' ``change``, ``stop`` and ``geometry`` forces and
    ``lifted`` (4 x points each), the axles' ``derivatives`` (2 x points) and the
    split's ``pitches`` (3 x points; None without ``split``); None where the parts are
    of a kind the kernel does not know."""
    size = p.shape[1]
    arrays = _parts(parts, size)
    if arrays is None:
        return None
    sp, meta, tab = arrays
    out = np.empty((29, size))
    _kernel(p, np.zeros((16, 1)) if ic is None else ic, ic is not None, sp, meta, tab,
            split, out)
    states = {key: out[rows] for key, rows in _ROWS.items()}
    states["plain"] = states["plain"] == 1.0
    if not split:
        states["pitches"] = None
    return states
