"""The damped Newton iteration of one contact state of the nonlinear whole car, compiled.

The equations of :mod:`service.model.whole_car_nonlinear` for one point (its residual
and scales, its Jacobian, its damped steps, halvings and tolerances, a lifted corner's
row ``N0_j + F_j = 0``): :func:`_newton` iterates one state from a start, in numba's
compiled loops, for :mod:`service.model.whole_car_states`. The linear systems are
reduced by the body's rigid motion at three corners on the ground to four equations in
the corners' deflections (:func:`_factor`), solved on tuples (the compiler keeps them in
registers).
Numba's cache does not follow calls into other modules: :func:`service.model.compiled.warm`
drops the cached loops of the modules that call these when this one changes.
"""

from __future__ import annotations

from typing import Any

import numba
import numpy as np

__all__: list[str] = []

#: The iteration's tolerance, its limits and the scale floor
#: (:mod:`service.model.whole_car_nonlinear`'s).
_TOLERANCE = 1e-10
_ITERATIONS = 60
_HALVINGS = 30
_FLOOR = 1e-4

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
def _interp(tab: Any, row: int, n: int, j: int, d: float) -> Any:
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
        force, rate = s[0] * d, s[0]
    stop = 0.0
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
        return s[5], 0.0
    row, n = 6 * axle + 3, mt[5]
    j = _segment(tab, row, n, d)
    inside = (d >= tab[row, 0]) & (d < tab[row, n - 1])
    return _interp(tab, row, n, j, d), (tab[row + 2, j] if inside else 0.0)


@_inline
def _corner(k: int, x: Any, lifted: Any, on: float, c: Any, g: Any, kl: Any, s: Any,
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
    inverse = 1.0 / (axle_load + cc)
    sigma = axle_load * inverse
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
    dsigma = -sigma * fx * slope * inverse
    return residual, size, (sigma, rate / 2.0, base, dsigma, change, stop / 2.0,
                            derivative, load)


@_inline
def _evaluate(x: Any, lifted: Any, on0: float, on1: float, cn: Any, g: Any, klin: Any,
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
def _loads_row(k: int, corners: Any, lifted: Any, klin: Any) -> Any:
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
def _pivot(c: int, top: Any, other: Any) -> Any:
    """The two rows, the one of the larger entry in column ``c`` first."""
    if abs(other[c]) > abs(top[c]):
        return other, top
    return top, other


@_inline
def _swap(flag: bool, a: Any, b: Any) -> Any:
    """``a, b``, exchanged where ``flag``."""
    return (b, a) if flag else (a, b)


@_inline
def _less(r: Any, f: float, p: Any) -> Any:
    """The 4-row ``r - f p``."""
    return (r[0] - f * p[0], r[1] - f * p[1], r[2] - f * p[2], r[3] - f * p[3])


@_inline
def _lu(r0: Any, r1: Any, r2: Any, r3: Any) -> Any:
    """Elimination with partial pivoting of the 4 x 4 rows: whether it was regular,
    and the triangular rows, multipliers and exchanges :func:`_lu_solve` replays."""
    s1 = abs(r1[0]) > abs(r0[0])
    r0, r1 = _swap(s1, r0, r1)
    s2 = abs(r2[0]) > abs(r0[0])
    r0, r2 = _swap(s2, r0, r2)
    s3 = abs(r3[0]) > abs(r0[0])
    r0, r3 = _swap(s3, r0, r3)
    l1, l2, l3 = r1[0] / r0[0], r2[0] / r0[0], r3[0] / r0[0]
    r1, r2, r3 = _less(r1, l1, r0), _less(r2, l2, r0), _less(r3, l3, r0)
    s4 = abs(r2[1]) > abs(r1[1])
    r1, r2 = _swap(s4, r1, r2)
    s5 = abs(r3[1]) > abs(r1[1])
    r1, r3 = _swap(s5, r1, r3)
    l4, l5 = r2[1] / r1[1], r3[1] / r1[1]
    r2, r3 = _less(r2, l4, r1), _less(r3, l5, r1)
    s6 = abs(r3[2]) > abs(r2[2])
    r2, r3 = _swap(s6, r2, r3)
    l6 = r3[2] / r2[2]
    r3 = _less(r3, l6, r2)
    regular = (r0[0] != 0.0) & (r1[1] != 0.0) & (r2[2] != 0.0) & (r3[3] != 0.0)
    return regular, ((r0, r1, r2, r3), (l1, l2, l3, l4, l5, l6), (s1, s2, s3, s4, s5, s6))


@_inline
def _lu_solve(f: Any, b: Any) -> Any:
    """The solution of the right-hand side ``b`` (4) of the rows :func:`_lu` eliminated."""
    u, m, s = f
    b0, b1, b2, b3 = b
    b0, b1 = _swap(s[0], b0, b1)
    b0, b2 = _swap(s[1], b0, b2)
    b0, b3 = _swap(s[2], b0, b3)
    b1, b2, b3 = b1 - m[0] * b0, b2 - m[1] * b0, b3 - m[2] * b0
    b1, b2 = _swap(s[3], b1, b2)
    b1, b3 = _swap(s[4], b1, b3)
    b2, b3 = b2 - m[3] * b1, b3 - m[4] * b1
    b2, b3 = _swap(s[5], b2, b3)
    b3 = b3 - m[5] * b2
    x3 = b3 / u[3][3]
    x2 = (b2 - u[2][3] * x3) / u[2][2]
    x1 = (b1 - u[1][2] * x2 - u[1][3] * x3) / u[1][1]
    x0 = (b0 - u[0][1] * x1 - u[0][2] * x2 - u[0][3] * x3) / u[0][0]
    return (x0, x1, x2, x3)


@_inline
def _inverse3(a: Any, b: Any, c: Any) -> Any:
    """The determinant of the 3 x 3 matrix of rows ``a, b, c`` and its inverse's rows."""
    c0 = b[1] * c[2] - b[2] * c[1]
    c1 = b[2] * c[0] - b[0] * c[2]
    c2 = b[0] * c[1] - b[1] * c[0]
    det = a[0] * c0 + a[1] * c1 + a[2] * c2
    f = 1.0 / det
    return det, ((c0 * f, (a[2] * c[1] - a[1] * c[2]) * f, (a[1] * b[2] - a[2] * b[1]) * f),
                 (c1 * f, (a[0] * c[2] - a[2] * c[0]) * f, (a[2] * b[0] - a[0] * b[2]) * f),
                 (c2 * f, (a[1] * c[0] - a[0] * c[1]) * f, (a[0] * b[1] - a[1] * b[0]) * f))


@_inline
def _others(e: int, t: Any) -> Any:
    """The entries of the 4-tuple ``t`` but the ``e``-th, in order."""
    if e == 0:
        return (t[1], t[2], t[3])
    if e == 1:
        return (t[0], t[2], t[3])
    if e == 2:
        return (t[0], t[1], t[3])
    return (t[0], t[1], t[2])


@_inline
def _comb3(c: Any, rows: Any) -> Any:
    """``c[0] rows[0] + c[1] rows[1] + c[2] rows[2]`` of three 4-rows."""
    return (c[0] * rows[0][0] + c[1] * rows[1][0] + c[2] * rows[2][0],
            c[0] * rows[0][1] + c[1] * rows[1][1] + c[2] * rows[2][1],
            c[0] * rows[0][2] + c[1] * rows[1][2] + c[2] * rows[2][2],
            c[0] * rows[0][3] + c[1] * rows[1][3] + c[2] * rows[2][3])


# The systems (the residual's Jacobian, the linear car's) have one form in the body's
# motion u = (z, theta, phi) and the corners' deflections d:
#   body rows        sum_k J_k^T L_k d - W_s h1 phi e3 = r_b        (L_k: row k of dN/dd)
#   a corner down    kref (J_k u - (e_k + ct_k L_k) d) = r_k        (J_k = (1, -x_k, y_k))
#   a lifted corner  T_j d = r_j                                    (T_j: row j of dF/dd)
# Three corners on the ground give u = G^-1 ((e + ct L)_P d + r_P / kref), G the 3 x 3
# of their J_k (regular for any three corners of a car with a track and a wheelbase);
# the fourth corner's row (the warp, or the lifted corner's) and the body's three are
# then four equations in d, eliminated with partial pivoting.
@_inline
def _factor(dl: Any, lifted: Any, top: Any, cn: Any, g: Any) -> Any:
    """The reduced system of the rows ``dl`` (L_k, 4 x 4; the lifted corner's 0) and the
    lifted corner's ``top`` (T_j; unread without one): whether it is regular, and what
    :func:`_apply` reads."""
    b0, b1, b2 = _columns(dl[0], dl[1], dl[2], dl[3], cn)
    m = ((1.0 + cn[0][5] * dl[0][0], cn[0][5] * dl[0][1], cn[0][5] * dl[0][2],
          cn[0][5] * dl[0][3]),
         (cn[1][5] * dl[1][0], 1.0 + cn[1][5] * dl[1][1], cn[1][5] * dl[1][2],
          cn[1][5] * dl[1][3]),
         (cn[2][5] * dl[2][0], cn[2][5] * dl[2][1], 1.0 + cn[2][5] * dl[2][2],
          cn[2][5] * dl[2][3]),
         (cn[3][5] * dl[3][0], cn[3][5] * dl[3][1], cn[3][5] * dl[3][2],
          1.0 + cn[3][5] * dl[3][3]))
    j = ((1.0, -cn[0][0], cn[0][1]), (1.0, -cn[1][0], cn[1][1]), (1.0, -cn[2][0], cn[2][1]),
         (1.0, -cn[3][0], cn[3][1]))
    e = 3 if lifted < 0 else lifted
    jp, mp = _others(e, j), _others(e, m)
    det, gi = _inverse3(jp[0], jp[1], jp[2])
    q = (_comb3(gi[0], mp), _comb3(gi[1], mp), _comb3(gi[2], mp))
    if lifted < 0:
        w = _comb3(j[e], q)
        last = (w[0] - m[e][0], w[1] - m[e][1], w[2] - m[e][2], w[3] - m[e][3])
    else:
        last = top
    regular, lu = _lu(b0, b1, _less(b2, g[1], q[2]), last)
    return regular & (det != 0.0), (gi, q, j[e], lu)


@_inline
def _apply(f: Any, lifted: Any, g: Any, rb: Any, rc: Any) -> Any:
    """The solution ``(u, d)`` of the system :func:`_factor` reduced for the body's
    right-hand sides ``rb`` (3) and the corners' ``rc`` (4)."""
    gi, q, je, lu = f
    kref = g[0]
    e = 3 if lifted < 0 else lifted
    h = _others(e, rc)
    h = (h[0] / kref, h[1] / kref, h[2] / kref)
    p = (gi[0][0] * h[0] + gi[0][1] * h[1] + gi[0][2] * h[2],
         gi[1][0] * h[0] + gi[1][1] * h[1] + gi[1][2] * h[2],
         gi[2][0] * h[0] + gi[2][1] * h[1] + gi[2][2] * h[2])
    last = rc[e] if lifted >= 0 else rc[e] / kref - (je[0] * p[0] + je[1] * p[1]
                                                      + je[2] * p[2])
    d = _lu_solve(lu, (rb[0], rb[1], rb[2] + g[1] * p[2], last))
    return (q[0][0] * d[0] + q[0][1] * d[1] + q[0][2] * d[2] + q[0][3] * d[3] + p[0],
            q[1][0] * d[0] + q[1][1] * d[1] + q[1][2] * d[2] + q[1][3] * d[3] + p[1],
            q[2][0] * d[0] + q[2][1] * d[1] + q[2][2] * d[2] + q[2][3] * d[3] + p[2],
            d[0], d[1], d[2], d[3])


@_jit
def _step(corners: Any, lifted: Any, cn: Any, g: Any, klin: Any, r: Any) -> Any:
    """The Newton step ``-J^-1 r`` at an evaluation, and whether ``J`` was regular."""
    dl = (_loads_row(0, corners, lifted, klin), _loads_row(1, corners, lifted, klin),
          _loads_row(2, corners, lifted, klin), _loads_row(3, corners, lifted, klin))
    top = (0.0, 0.0, 0.0, 0.0)
    if lifted >= 0:                          # N0_j + F_j = 0: the tangent's row
        kl, rate = klin[lifted], corners[lifted][1]
        top = (kl[0] + (rate if lifted == 0 else 0.0), kl[1] + (rate if lifted == 1 else 0.0),
               kl[2] + (rate if lifted == 2 else 0.0), kl[3] + (rate if lifted == 3 else 0.0))
    regular, f = _factor(dl, lifted, top, cn, g)
    return regular, _apply(f, lifted, g, (-r[0], -r[1], -r[2]), (-r[3], -r[4], -r[5], -r[6]))


@_inline
def _merit(r: Any, scale: Any) -> float:
    """The sum of the squared scaled residuals."""
    total = 0.0
    for j in range(7):
        total += (r[j] / scale[j]) ** 2
    return total


@_jit
def _newton(x: Any, lifted: Any, on0: float, on1: float, cn: Any, g: Any, klin: Any,
            sv: Any, meta: Any, tab: Any) -> Any:
    """The damped Newton iteration of :mod:`service.model.whole_car_nonlinear` on the
    state with the corner ``lifted`` (-1: none) from ``x``: whether it converged, the
    solution and its corners' numbers."""
    # one evaluation, written once (the compiler inlines it): the start, then every
    # trial of every step
    base, step, factor, merit = x, (0.0,) * 7, 1.0, np.inf
    r, scale, corners = (0.0,) * 7, (1.0,) * 7, ((0.0,) * 8,) * 4
    steps = halvings = 0
    while True:
        trial = _moved(base, factor, step)
        rt, st, ct = _evaluate(trial, lifted, on0, on1, cn, g, klin, sv, meta, tab)
        worse = _merit(rt, scale) > merit
        if worse and halvings < _HALVINGS - 1:
            factor, halvings = factor / 2.0, halvings + 1
            continue
        # as the batched path: a step that never reduced the residual is taken at the
        # last factor, the evaluation kept that of the last trial
        x = _moved(base, factor / 2.0, step) if worse else trial
        r, scale, corners = rt, st, ct
        if steps == _ITERATIONS:
            return False, x, corners
        done = True
        for j in range(7):
            done = done & (abs(r[j]) <= _TOLERANCE * scale[j])
        if done:
            return True, x, corners
        regular, step = _step(corners, lifted, cn, g, klin, r)
        if not regular:
            return False, x, corners
        base, factor, merit = x, 1.0, _merit(r, scale)
        steps, halvings = steps + 1, 0


@_inline
def _moved(x: Any, factor: float, step: Any) -> Any:
    """``x`` moved by ``factor`` times ``step``."""
    return (x[0] + factor * step[0], x[1] + factor * step[1], x[2] + factor * step[2],
            x[3] + factor * step[3], x[4] + factor * step[4], x[5] + factor * step[5],
            x[6] + factor * step[6])
