"""Whether a state of the nonlinear whole car is unique and stable, compiled.

The checks of :mod:`service.model.whole_car_nonlinear` (uniqueness: every corner's
net rate positive, the car stiff with every corner at its smallest) and of
:func:`service.model.whole_car.stable` (the body's stiffness on the wheels on the
ground at a state's rates), for one point, each by a margin: a check that comes near
its bound says no, and the point goes to the batched path, which decides it.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .whole_car_newton import _columns, _geometry, _inline, _jit, _pivot, _spring

__all__ = ["MARGIN"]

#: Leading minors (of unit-diagonal matrices) and net rates within this share of their
#: size of a check's bound are left to the batched path [-].
MARGIN = 1e-9
_MARGIN = MARGIN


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
def _definite3(m: Any) -> Any:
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
def _stable(corners: Any, lifted: Any, cn: Any, g: Any, klin: Any) -> Any:
    """Whether a state is stable by a margin: the body's stiffness on its wheels on
    the ground at the state's rates, ``J_G^T ((T^-1)_GG + C_G)^-1 J_G - W_s h1 e3
    e3^T``, positive definite (:func:`service.model.whole_car.stable`)."""
    t = (_tangent(0, corners, klin), _tangent(1, corners, klin), _tangent(2, corners, klin),
         _tangent(3, corners, klin))
    ct = (cn[0][5], cn[1][5], cn[2][5], cn[3][5])
    if lifted < 0:
        return _series_definite(t, ct, cn, g)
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
def _series_definite(t: Any, ct: Any, cn: Any, g: Any) -> Any:
    """Whether ``J^T (T^-1 + C)^-1 J - W_s h1 e3 e3^T`` of the corner matrix ``t``
    (rows) and the tyres' compliances ``ct`` is positive definite by a margin."""
    # (T^-1 + C)^-1 = (I + T C)^-1 T: one solve
    regular, m = _solve4(((1.0 + t[0][0] * ct[0], t[0][1] * ct[1], t[0][2] * ct[2],
                           t[0][3] * ct[3]) + t[0],
                          (t[1][0] * ct[0], 1.0 + t[1][1] * ct[1], t[1][2] * ct[2],
                           t[1][3] * ct[3]) + t[1],
                          (t[2][0] * ct[0], t[2][1] * ct[1], 1.0 + t[2][2] * ct[2],
                           t[2][3] * ct[3]) + t[2],
                          (t[3][0] * ct[0], t[3][1] * ct[1], t[3][2] * ct[2],
                           1.0 + t[3][3] * ct[3]) + t[3]))
    return regular and _definite3(_stiffness(m, cn, g))


@_inline
def _tangent(k: int, corners: Any, klin: Any) -> Any:
    """Row ``k`` of the corner matrix at a state's rates."""
    rate, kl = corners[k][1], klin[k]
    return (kl[0] + (rate if k == 0 else 0.0), kl[1] + (rate if k == 1 else 0.0),
            kl[2] + (rate if k == 2 else 0.0), kl[3] + (rate if k == 3 else 0.0))


@_inline
def _unit_row(k: int, lifted: Any, row: Any, ct: Any) -> Any:
    """Row ``k`` of ``(T^-1)_GG + C_G`` with the lifted corner's row and column unit."""
    if k == lifted:
        return (1.0 if k == 0 else 0.0, 1.0 if k == 1 else 0.0, 1.0 if k == 2 else 0.0,
                1.0 if k == 3 else 0.0)
    return (0.0 if lifted == 0 else row[0] + (ct[0] if k == 0 else 0.0),
            0.0 if lifted == 1 else row[1] + (ct[1] if k == 1 else 0.0),
            0.0 if lifted == 2 else row[2] + (ct[2] if k == 2 else 0.0),
            0.0 if lifted == 3 else row[3] + (ct[3] if k == 3 else 0.0))


@_inline
def _without(k: int, lifted: Any, row: Any) -> Any:
    """Row ``k`` with the lifted corner's row and column 0."""
    if k == lifted:
        return (0.0, 0.0, 0.0, 0.0)
    return (0.0 if lifted == 0 else row[0], 0.0 if lifted == 1 else row[1],
            0.0 if lifted == 2 else row[2], 0.0 if lifted == 3 else row[3])


@_jit
def _unique(cn: Any, g: Any, klin: Any, sv: Any, meta: Any, tab: Any, points: Any,
            m: Any, work: Any) -> Any:
    """Whether each corner's net rate ``f'(d)/2 - |Fx_axle D'(d)|`` is positive on every
    segment of its curves, and the car stiff with every corner at its smallest, by a
    margin (:func:`service.model.whole_car_nonlinear._check_unique`); and whether then
    the no-lift state is stable at every deflection (:func:`_stable`), by a margin."""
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
            return False, False
        m[2 * axle, 2 * axle] += least
        m[2 * axle + 1, 2 * axle + 1] += least
    if not _definite(m, 4, work):
        return False, False
    # every state's corner matrix T holds at least these rates (T - K_min is a
    # nonnegative diagonal), and (T^-1 + C)^-1 grows with T: the no-lift state of
    # every deflection is stable where it is stable with K_min
    smallest = ((m[0, 0], m[0, 1], m[0, 2], m[0, 3]), (m[1, 0], m[1, 1], m[1, 2], m[1, 3]),
                (m[2, 0], m[2, 1], m[2, 2], m[2, 3]), (m[3, 0], m[3, 1], m[3, 2], m[3, 3]))
    stable = _series_definite(smallest, (cn[0][5], cn[1][5], cn[2][5], cn[3][5]), cn, g)
    return _definite3(_stiffness(smallest, cn, g)), stable
