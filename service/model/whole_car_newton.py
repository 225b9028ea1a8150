"""The damped Newton iteration of one contact state of the nonlinear whole car, compiled.

The equations of :mod:`service.model.whole_car_nonlinear` for one point (its residual
and scales, its Jacobian, its damped steps, halvings and tolerances, a lifted corner's
row ``N0_j + F_j = 0``): :func:`_newton` iterates one state from a start, in numba's
compiled loops, for :mod:`service.model.whole_car_states`. The linear systems are solved
by elimination with partial pivoting on tuples (the compiler keeps them in registers).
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
def _row(k: int, corners: Any, lifted: Any, cn: Any, g: Any, klin: Any, rhs: float) -> Any:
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
def _jacobian(corners: Any, lifted: Any, cn: Any, g: Any, klin: Any, r: Any) -> Any:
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
        regular, t = _solve(_jacobian(corners, lifted, cn, g, klin, r))
        if not regular:
            return False, x, corners
        base, step, factor, merit = x, _back(t, 7), 1.0, _merit(r, scale)
        steps, halvings = steps + 1, 0


@_inline
def _moved(x: Any, factor: float, step: Any) -> Any:
    """``x`` moved by ``factor`` times ``step``."""
    return (x[0] + factor * step[0], x[1] + factor * step[1], x[2] + factor * step[2],
            x[3] + factor * step[3], x[4] + factor * step[4], x[5] + factor * step[5],
            x[6] + factor * step[6])
