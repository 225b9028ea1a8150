"""The plain case of the linear whole car on rigid tyres, compiled point by point.

On rigid tyres every corner on the ground moves with the body, ``d = J q``, so the
no-lift state of :mod:`service.model.whole_car` is the body's 3x3 system
``M q = r``, ``M = J^T (1 - s) K J - W_s h1 e3 e3^T``, ``r = e + J^T (s N0)``. A
lifted corner ``j`` leaves a gap: ``d = J q + gamma e_j``, ``q = q0 + gamma t_j``
with ``t_j = -M^-1 J^T (1 - s) K e_j``, and ``(K d)_j = -N0_j`` gives ``gamma``: the
single-lift states are the no-lift state moved along one direction each (the
Sherman-Morrison form of the batched path, one 3x3 inverse for all five).

:func:`plain_kernel` (and :func:`plain_point`, one point in tuples of floats) answers,
per point, whether it is plain (the no-lift state holds with a margin, no single-lift
state comes near holding, every system is regular and no quotient has a zero
denominator) and there its answer's rows (those of
:func:`service.model.whole_car_outputs.outputs` for a no-lift state). The points that
are not plain go to the general batched path, which alone decides lift and refusals.

The loop over points is compiled by numba (its ``numpy`` error model: a quotient by
zero is an infinity, never an exception, and is ruled out by the plain test), without
fast-math, so every step is IEEE ``+ - * /`` in the written order: one point answers
the same bits alone as in a batch or a sweep.
"""

from __future__ import annotations

from typing import Any

import numba
import numpy as np

__all__ = ["MARGIN", "PARAMETERS", "ROWS", "SMALL", "plain_kernel", "plain_point"]

#: Loads and clearances within this share of the weight (of the travel) of a
#: condition's bound are left to the general path [-].
MARGIN = 1e-7
#: A system whose determinant is below this share of its rows' product of sizes is
#: left to the general path [-].
_REGULAR = 1e-9
#: A quotient's denominator below this share of its terms is of their rounding's size.
SMALL = 1e-9
#: A corner load counts as non-negative down to this share of the weight
#: (``whole_car.LOAD_TOLERANCE``), a lifted wheel as clear up to this share of the
#: travel (``whole_car.LENGTH_TOLERANCE``) [-].
_LOAD_TOLERANCE = 1e-9
_LENGTH_TOLERANCE = 1e-9
#: The parameters, one row each of the kernel's ``p`` (``whole_car._NAMES``' order).
PARAMETERS = ("a", "b", "h", "k1", "k2", "kc", "tf", "tr", "bar_f", "bar_r", "hr_f", "hr_r",
              "ct1", "ct2", "x1", "x2", "fx1", "fx2", "fy1", "fy2", "dw1", "dw2", "w", "ws")
#: The rows of an answer with the split (:func:`service.model.whole_car_outputs.keys`).
ROWS = 64
_NAN = np.nan

_inline = numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
_jit = numba.njit(cache=True, nogil=True, error_model="numpy")


@_inline
def _larger(x: float, y: float) -> float:
    """``max(x, y)`` as Python's: ``x`` unless ``y > x``."""
    return y if y > x else x


@_inline
def _percent(numerator: float, denominator: float) -> float:
    """``100 numerator/denominator``, NaN where the denominator is 0."""
    return 100.0 * numerator / denominator if denominator != 0 else _NAN


@_inline
def _shares(fx1: float, fx2: float, axle_f: float, axle_r: float, lateral: Any,
            x1: float, x2: float) -> Any:
    """``s_i = c_i/(N_axle + c_i)`` of the derivatives ``x1, x2``, and whether no
    denominator is 0."""
    lf, lr = fx1 * x1, fx2 * x2
    c0, c1, c2, c3 = lf + lateral[0], lf + lateral[1], lr + lateral[2], lr + lateral[3]
    d0, d1, d2, d3 = axle_f + c0, axle_f + c1, axle_r + c2, axle_r + c3
    return ((c0 / d0, c1 / d1, c2 / d2, c3 / d3),
            (d0 != 0) & (d1 != 0) & (d2 != 0) & (d3 != 0))


@_inline
def _kj_row(ki: Any, a: float, b: float, y: Any) -> Any:
    """A row of ``K J`` from the row ``ki`` of ``K``."""
    return (ki[0] + ki[1] + ki[2] + ki[3], b * (ki[2] + ki[3]) - a * (ki[0] + ki[1]),
            ki[0] * y[0] + ki[1] * y[1] + ki[2] * y[2] + ki[3] * y[3])


@_inline
def _column(nj: Any, c: int, a: float, b: float, y: Any) -> Any:
    """Column ``c`` of ``J^T nj``."""
    n0, n1, n2, n3 = nj[0][c], nj[1][c], nj[2][c], nj[3][c]
    return (n0 + n1 + n2 + n3, b * (n2 + n3) - a * (n0 + n1),
            y[0] * n0 + y[1] * n1 + y[2] * n2 + y[3] * n3)


@_inline
def _body_system(kj: Any, a: float, b: float, y: Any, s: Any, n0: Any, roll: float,
                 e: Any) -> Any:
    """``M`` (rows), ``r`` and ``(1 - s) K J`` of the shares ``s`` (``kj`` the rows of
    ``K J``; ``J_i = [1, -x_i, y_i]``, ``x = (a, a, -b, -b)``)."""
    f0, f1, f2, f3 = 1.0 - s[0], 1.0 - s[1], 1.0 - s[2], 1.0 - s[3]
    nj = ((f0 * kj[0][0], f0 * kj[0][1], f0 * kj[0][2]),
          (f1 * kj[1][0], f1 * kj[1][1], f1 * kj[1][2]),
          (f2 * kj[2][0], f2 * kj[2][1], f2 * kj[2][2]),
          (f3 * kj[3][0], f3 * kj[3][1], f3 * kj[3][2]))
    c0, c1, c2 = _column(nj, 0, a, b, y), _column(nj, 1, a, b, y), _column(nj, 2, a, b, y)
    m = ((c0[0], c1[0], c2[0]), (c0[1], c1[1], c2[1]), (c0[2], c1[2], c2[2] + roll))
    sn0, sn1, sn2, sn3 = s[0] * n0[0], s[1] * n0[1], s[2] * n0[2], s[3] * n0[3]
    r = (e[0] + (sn0 + sn1 + sn2 + sn3), e[1] + (b * (sn2 + sn3) - a * (sn0 + sn1)),
         e[2] + (y[0] * sn0 + y[1] * sn1 + y[2] * sn2 + y[3] * sn3))
    return m, r, nj


@_inline
def _cofactors(m: Any) -> Any:
    """The cofactors of the 3x3 ``m`` (rows; ``c[i][j]`` of ``m[i][j]``) and its
    determinant."""
    (m00, m01, m02), (m10, m11, m12), (m20, m21, m22) = m
    c = ((m11 * m22 - m12 * m21, m12 * m20 - m10 * m22, m10 * m21 - m11 * m20),
         (m02 * m21 - m01 * m22, m00 * m22 - m02 * m20, m01 * m20 - m00 * m21),
         (m01 * m12 - m02 * m11, m02 * m10 - m00 * m12, m00 * m11 - m01 * m10))
    return c, m00 * c[0][0] + m01 * c[0][1] + m02 * c[0][2]


@_inline
def _pitch_of(kj: Any, a: float, b: float, y: Any, s: Any, n0: Any, roll: float,
              e: Any) -> Any:
    """The no-lift state's pitch for the shares ``s`` (Cramer's rule for ``q_1``) and
    its system's determinant."""
    m, r, _ = _body_system(kj, a, b, y, s, n0, roll, e)
    c, det = _cofactors(m)
    return (c[0][1] * r[0] + c[1][1] * r[1] + c[2][1] * r[2]) / det, det


@_inline
def _lift(j: int, kcol: Any, kjj: Any, kdiag: float, n0j: float, s: Any, inv: Any,
          q: Any, jq: Any, loads: Any, nj: Any, a: float, b: float, y: Any,
          largest: float, reach: float, width: float, clear: float, low: float) -> Any:
    """Corner ``j``'s single-lift state: whether its system is regular (not of
    rounding's size, and not singular) and whether the state comes near holding."""
    cn = ((1.0 - s[0]) * kcol[0], (1.0 - s[1]) * kcol[1], (1.0 - s[2]) * kcol[2],
          (1.0 - s[3]) * kcol[3])
    v0 = cn[0] + cn[1] + cn[2] + cn[3]
    v1 = b * (cn[2] + cn[3]) - a * (cn[0] + cn[1])
    v2 = y[0] * cn[0] + y[1] * cn[1] + y[2] * cn[2] + y[3] * cn[3]
    (i00, i01, i02), (i10, i11, i12), (i20, i21, i22) = inv
    t0 = -(i00 * v0 + i01 * v1 + i02 * v2)
    t1 = -(i10 * v0 + i11 * v1 + i12 * v2)
    t2 = -(i20 * v0 + i21 * v1 + i22 * v2)
    along = kjj[0] * t0 + kjj[1] * t1 + kjj[2] * t2
    kappa = along + kdiag
    regular = (abs(kappa) > _REGULAR * (abs(along) + abs(kdiag))) & (kappa != 0)
    gamma = (-n0j - (kjj[0] * q[0] + kjj[1] * q[1] + kjj[2] * q[2])) / kappa
    # the wheel in the ground by more than the clearance allows at the largest
    # travel the state can have (|u_i| <= |J q0|_max + |gamma| |J_i t|): not near
    size = abs(gamma)
    bound = 2.0 * (largest + size * (abs(t0) + reach * abs(t1) + width * abs(t2))) + size
    beyond = -gamma > clear * bound
    u0 = jq[0] + gamma * (t0 - a * t1 + y[0] * t2)
    u1 = jq[1] + gamma * (t0 - a * t1 + y[1] * t2)
    u2 = jq[2] + gamma * (t0 - -b * t1 + y[2] * t2)
    u3 = jq[3] + gamma * (t0 - -b * t1 + y[3] * t2)
    g0, g1 = (gamma if j == 0 else 0.0), (gamma if j == 1 else 0.0)
    g2, g3 = (gamma if j == 2 else 0.0), (gamma if j == 3 else 0.0)
    scale = _larger(_larger(_larger(abs(u0) + abs(u0 + g0), abs(u1) + abs(u1 + g1)),
                            abs(u2) + abs(u2 + g2)), abs(u3) + abs(u3 + g3))
    near = (-gamma <= clear * scale) & (not beyond)
    near = near & ((j == 0) | (loads[0] + gamma * (nj[0][0] * t0 + nj[0][1] * t1
                                                   + nj[0][2] * t2 + cn[0]) >= low))
    near = near & ((j == 1) | (loads[1] + gamma * (nj[1][0] * t0 + nj[1][1] * t1
                                                   + nj[1][2] * t2 + cn[1]) >= low))
    near = near & ((j == 2) | (loads[2] + gamma * (nj[2][0] * t0 + nj[2][1] * t1
                                                   + nj[2][2] * t2 + cn[2]) >= low))
    near = near & ((j == 3) | (loads[3] + gamma * (nj[3][0] * t0 + nj[3][1] * t1
                                                   + nj[3][2] * t2 + cn[3]) >= low))
    return regular, near


@_inline
def _linkage(v: Any) -> Any:
    """The rows of the corner matrix's bars and front-rear coupling of the parameters
    ``v`` (:func:`service.model.whole_car_matrix.corner_matrix`, the same terms)."""
    kc, tf, tr, bar_f, bar_r = v[5], v[6], v[7], v[8], v[9]
    bf, br, kh = bar_f / (tf * tf), bar_r / (tr * tr), kc / 2.0
    zero = 0.0 * kh
    return ((bf, -bf, kh, zero), (-bf, bf, zero, kh), (kh, zero, br, -br),
            (zero, kh, -br, br))


@_inline
def _corner_matrix(v: Any, ic: Any, has_ic: bool) -> Any:
    """The corner matrix's rows of the parameters ``v`` and the interconnection ``ic``:
    the springs' rates on :func:`_linkage`'s diagonal."""
    kf, kr = v[3] / 2.0, v[4] / 2.0
    r0, r1, r2, r3 = _linkage(v)
    k0 = (kf + r0[0], r0[1], r0[2], r0[3])
    k1_ = (r1[0], kf + r1[1], r1[2], r1[3])
    k2_ = (r2[0], r2[1], kr + r2[2], r2[3])
    k3 = (r3[0], r3[1], r3[2], kr + r3[3])
    if has_ic:
        k0 = (k0[0] + ic[0], k0[1] + ic[1], k0[2] + ic[2], k0[3] + ic[3])
        k1_ = (k1_[0] + ic[4], k1_[1] + ic[5], k1_[2] + ic[6], k1_[3] + ic[7])
        k2_ = (k2_[0] + ic[8], k2_[1] + ic[9], k2_[2] + ic[10], k2_[3] + ic[11])
        k3 = (k3[0] + ic[12], k3[1] + ic[13], k3[2] + ic[14], k3[3] + ic[15])
    return k0, k1_, k2_, k3


@_inline
def _roll_of(k: Any, y: Any, ws: float, h1: float) -> Any:
    """The axles' roll stiffnesses of the corner matrix ``k`` (rows), their sum and the
    roll gradient's denominator ``K_phi - W_s h1``."""
    moments = (y[0] * (k[0][0] * y[0] + k[0][1] * y[1] + k[0][2] * y[2] + k[0][3] * y[3]),
               y[1] * (k[1][0] * y[0] + k[1][1] * y[1] + k[1][2] * y[2] + k[1][3] * y[3]),
               y[2] * (k[2][0] * y[0] + k[2][1] * y[1] + k[2][2] * y[2] + k[2][3] * y[3]),
               y[3] * (k[3][0] * y[0] + k[3][1] * y[1] + k[3][2] * y[2] + k[3][3] * y[3]))
    k_front, k_rear = moments[0] + moments[1], moments[2] + moments[3]
    k_roll = k_front + k_rear
    return k_front, k_rear, k_roll, k_roll - ws * h1


@_inline
def _state(v: Any, ic: Any, has_ic: bool, split: bool) -> Any:
    """A point's state from its parameters ``v`` (:data:`PARAMETERS`) and
    interconnection entries ``ic`` (row by row; used where ``has_ic``): whether it is
    plain, the body's bounce, pitch and roll, the split's five rows (zeros without
    ``split``) and the numbers the other rows are made of (:func:`_rows`)."""
    a, b, h, k1, k2, kc, tf, tr, bar_f, bar_r, hr_f, hr_r = v[:12]
    x1, x2, fx1, fx2, fy1, fy2, dw1, dw2, w, ws = v[14:]
    wheelbase = a + b
    y = (-(tf / 2.0), tf / 2.0, -(tr / 2.0), tr / 2.0)
    k = _corner_matrix(v, ic, has_ic)
    k0, k1_, k2_, k3 = k
    kj = (_kj_row(k0, a, b, y), _kj_row(k1_, a, b, y), _kj_row(k2_, a, b, y),
          _kj_row(k3, a, b, y))
    half = 2.0 * wheelbase
    n0 = (w * b / half, w * b / half, w * a / half, w * a / half)
    axle_f, axle_r = w * b / wheelbase + dw1, w * a / wheelbase + dw2
    h1 = h - (b * hr_f + a * hr_r) / wheelbase
    e = (dw1 + dw2, b * dw2 - a * dw1, -(fy1 + fy2) * h)
    ef, er = 2.0 * hr_f / tf, 2.0 * hr_r / tr
    lateral = (-fy1 * ef, fy1 * ef, -fy2 * er, fy2 * er)
    roll = -(ws * h1)
    s, plain = _shares(fx1, fx2, axle_f, axle_r, lateral, x1, x2)
    plain = plain & (tf * tf != 0) & (tr * tr != 0) & (tf != 0) & (tr != 0) & (
        wheelbase != 0) & (h != 0) & (w != 0)

    # the no-lift state
    m, r, nj = _body_system(kj, a, b, y, s, n0, roll, e)
    c, det = _cofactors(m)
    size = ((abs(m[0][0]) + abs(m[0][1]) + abs(m[0][2]))
            * (abs(m[1][0]) + abs(m[1][1]) + abs(m[1][2]))
            * (abs(m[2][0]) + abs(m[2][1]) + abs(m[2][2])))
    plain = plain & (abs(det) > _REGULAR * size)
    inv = 1.0 / det if det != 0 else 0.0
    i00, i01, i02 = c[0][0] * inv, c[1][0] * inv, c[2][0] * inv
    i10, i11, i12 = c[0][1] * inv, c[1][1] * inv, c[2][1] * inv
    i20, i21, i22 = c[0][2] * inv, c[1][2] * inv, c[2][2] * inv
    q0 = i00 * r[0] + i01 * r[1] + i02 * r[2]
    q1 = i10 * r[0] + i11 * r[1] + i12 * r[2]
    q2 = i20 * r[0] + i21 * r[1] + i22 * r[2]
    q = (q0, q1, q2)
    jq = (q0 - a * q1 + y[0] * q2, q0 - a * q1 + y[1] * q2, q0 + b * q1 + y[2] * q2,
          q0 + b * q1 + y[3] * q2)
    change = (nj[0][0] * q0 + nj[0][1] * q1 + nj[0][2] * q2 - s[0] * n0[0],
              nj[1][0] * q0 + nj[1][1] * q1 + nj[1][2] * q2 - s[1] * n0[1],
              nj[2][0] * q0 + nj[2][1] * q1 + nj[2][2] * q2 - s[2] * n0[2],
              nj[3][0] * q0 + nj[3][1] * q1 + nj[3][2] * q2 - s[3] * n0[3])
    loads = (n0[0] + change[0], n0[1] + change[1], n0[2] + change[2], n0[3] + change[3])
    floor = -_LOAD_TOLERANCE * w
    margin = MARGIN * abs(w)
    plain = plain & (loads[0] >= floor + margin) & (loads[1] >= floor + margin) & (
        loads[2] >= floor + margin) & (loads[3] >= floor + margin)
    low, clear = floor - margin, _LENGTH_TOLERANCE + MARGIN
    largest = _larger(_larger(abs(jq[0]), abs(jq[1])), _larger(abs(jq[2]), abs(jq[3])))
    reach = _larger(abs(a), abs(b))
    width = _larger(_larger(abs(y[0]), abs(y[1])), _larger(abs(y[2]), abs(y[3])))

    # each single-lift state: not near holding
    inverse = ((i00, i01, i02), (i10, i11, i12), (i20, i21, i22))
    regular, near = _lift(0, (k0[0], k1_[0], k2_[0], k3[0]), kj[0], k0[0], n0[0], s,
                          inverse, q, jq, loads, nj, a, b, y, largest, reach,
                          width, clear, low)
    plain = plain & regular & (not near)
    regular, near = _lift(1, (k0[1], k1_[1], k2_[1], k3[1]), kj[1], k1_[1], n0[1], s,
                          inverse, q, jq, loads, nj, a, b, y, largest, reach,
                          width, clear, low)
    plain = plain & regular & (not near)
    regular, near = _lift(2, (k0[2], k1_[2], k2_[2], k3[2]), kj[2], k2_[2], n0[2], s,
                          inverse, q, jq, loads, nj, a, b, y, largest, reach,
                          width, clear, low)
    plain = plain & regular & (not near)
    regular, near = _lift(3, (k0[3], k1_[3], k2_[3], k3[3]), kj[3], k3[3], n0[3], s,
                          inverse, q, jq, loads, nj, a, b, y, largest, reach,
                          width, clear, low)
    plain = plain & regular & (not near)
    total = (change[0] - change[1]) + (change[2] - change[3])     # likewise the LLTD's
    plain = plain & ((fy1 + fy2 == 0) | (abs(total) > SMALL * (
        abs(change[0] - change[1]) + abs(change[2] - change[3]))))
    k_front, k_rear, k_roll, denominator = _roll_of(k, y, ws, h1)
    plain = plain & (denominator != 0)
    th00 = theta1 = theta2 = effect1 = effect2 = 0.0
    if split:
        none = 0.0 * x1
        s00, ok00 = _shares(fx1, fx2, axle_f, axle_r, lateral, none, none)
        th00, d00 = _pitch_of(kj, a, b, y, s00, n0, roll, e)
        s10, ok10 = _shares(fx1, fx2, axle_f, axle_r, lateral, x1, none)
        th10, d10 = _pitch_of(kj, a, b, y, s10, n0, roll, e)
        s01, ok01 = _shares(fx1, fx2, axle_f, axle_r, lateral, none, x2)
        th01, d01 = _pitch_of(kj, a, b, y, s01, n0, roll, e)
        # theta0 of rounding's size: the effectiveness, a ratio of such numbers, is
        # the general path's to tell (a NaN of 0/0 or its rounding)
        plain = plain & (abs(th00) > SMALL * (abs(th10) + abs(th01) + abs(q1))) & (
            ok00 & ok10 & ok01 & (d00 != 0) & (d10 != 0) & (d01 != 0))
        theta1 = (th10 - th00 + q1 - th01) / 2.0
        theta2 = (th01 - th00 + q1 - th10) / 2.0
        effect1, effect2 = _percent(theta1, th00), _percent(theta2, th00)
    return (plain, q, (th00, theta1, theta2, effect1, effect2),
            (jq, change, loads, s, n0, kj, k_front, k_rear, k_roll, h1, denominator))


@_inline
def _rows(v: Any, state: Any) -> Any:
    """The other rows of a plain point (:func:`service.model.whole_car_outputs.outputs`
    of a no-lift state on rigid tyres: no tyre deflection, no stop force, no lift):
    the corners', the axles' and the car's but the body's motion."""
    w = v[22]
    q0, q1, q2 = state[1]
    jq, change, loads, s, n0, kj, k_front, k_rear, k_roll, h1, denominator = state[3]
    geometry = (s[0] * (n0[0] + kj[0][0] * q0 + kj[0][1] * q1 + kj[0][2] * q2),
                s[1] * (n0[1] + kj[1][0] * q0 + kj[1][1] * q1 + kj[1][2] * q2),
                s[2] * (n0[2] + kj[2][0] * q0 + kj[2][1] * q1 + kj[2][2] * q2),
                s[3] * (n0[3] + kj[3][0] * q0 + kj[3][1] * q1 + kj[3][2] * q2))
    tyre = (change[0] * 0.0, change[1] * 0.0, change[2] * 0.0, change[3] * 0.0)
    stop = (0.0 * jq[0], 0.0 * jq[1], 0.0 * jq[2], 0.0 * jq[3])
    lifted = 0.0 * w
    return _rows_of(v, jq, tyre, stop, change, loads, geometry,
                    (lifted, lifted, lifted, lifted), v[14], v[15],
                    state[1], (k_front, k_rear, k_roll, h1, denominator))


@_inline
def _rows_of(v: Any, d: Any, tyre: Any, stop: Any, change: Any, loads: Any, geometry: Any,
             lifted: Any, der1: float, der2: float, q: Any, roll: Any) -> Any:
    """The rows of :func:`service.model.whole_car_outputs.outputs` but the body's
    motion, of a state: its corners' deflections ``d``, tyre deflections, stop forces,
    load changes, loads, geometry forces and lift (1.0 or 0.0), the axles' derivatives,
    the body's ``q`` and the car's :func:`_roll_of` with ``h1``."""
    a, b, h, tf, tr, hr_f, hr_r = v[0], v[1], v[2], v[6], v[7], v[10], v[11]
    fx1, fx2, fy1, fy2, dw1, dw2, w = v[16:23]
    q0, q1 = q[0], q[1]
    k_front, k_rear, k_roll, h1, denominator = roll
    wheelbase = a + b
    fx, fy = fx1 + fx2, fy1 + fy2
    outer = 1.0 if fy >= 0 else -1.0
    ratio = wheelbase / h
    total_f = outer * (change[0] - change[1]) / 2.0
    total_r = outer * (change[2] - change[3]) / 2.0
    geometric_f = outer * (fy1 * hr_f / tf)
    geometric_r = outer * (fy2 * hr_r / tr)
    h_ra = h - h1
    corners = d + tyre + stop + change + loads + lifted
    axles = ((d[0] + d[1]) / 2.0, (d[2] + d[3]) / 2.0,
             (tyre[0] + tyre[1]) / 2.0, (tyre[2] + tyre[3]) / 2.0,
             stop[0] + stop[1], stop[2] + stop[3],
             change[0] + change[1], change[2] + change[3],
             loads[0] + loads[1], loads[2] + loads[3],
             geometry[0] + geometry[1] + dw1, geometry[2] + geometry[3] + dw2,
             der1 + 0.0 * total_f, der2 + 0.0 * total_r,
             _percent(ratio * fx1 * der1, fx), _percent(ratio * -fx2 * der2, fx),
             total_f, total_r, geometric_f, geometric_r,
             total_f - geometric_f, total_r - geometric_r, k_front, k_rear)
    car = (_percent(total_f, total_f + total_r) if fy != 0 else _NAN,
           k_roll, _percent(k_front, k_roll), h_ra, 100.0 * h_ra / h,
           w * h1 / denominator, _percent(q1, fx / w) / 100.0, _percent(q0, fx / w) / 100.0)
    return corners + axles + car


#: A car without an interconnection: its entries, never read.
_NO_IC = (0.0,) * 16


@_inline
def _answer(rows: Any, q: Any, split: Any) -> Any:
    """A point's :data:`ROWS` rows in the order of
    :func:`service.model.whole_car_outputs.keys`: the corners' and axles' of ``rows``
    (:func:`_rows_of`), the body's bounce, pitch and roll ``q``, the car's, the split's."""
    return rows[:48] + q + rows[48:] + split


@_inline
def _parameters_of(p: Any, i: int) -> Any:
    """Point ``i``'s parameters (column ``i`` of ``p``, :data:`PARAMETERS`' order)."""
    return (p[0, i], p[1, i], p[2, i], p[3, i], p[4, i], p[5, i], p[6, i], p[7, i], p[8, i],
            p[9, i], p[10, i], p[11, i], p[12, i], p[13, i], p[14, i], p[15, i], p[16, i],
            p[17, i], p[18, i], p[19, i], p[20, i], p[21, i], p[22, i], p[23, i])


@_jit
def _every(p: Any, ic: Any, has_ic: bool, split: bool, o: Any) -> None:
    """Every row of every point into ``o`` (:data:`ROWS` and the plain row)."""
    for i in range(p.shape[1]):
        v = _parameters_of(p, i)
        state = _state(v, (ic[0, i], ic[1, i], ic[2, i], ic[3, i], ic[4, i], ic[5, i],
                           ic[6, i], ic[7, i], ic[8, i], ic[9, i], ic[10, i], ic[11, i],
                           ic[12, i], ic[13, i], ic[14, i], ic[15, i]), has_ic, split)
        every = _answer(_rows(v, state), state[1], state[2])
        for r in range(ROWS):
            o[r, i] = every[r]
        o[ROWS, i] = 1.0 if state[0] else 0.0


@_jit
def plain_point(v: Any, ic: Any, has_ic: bool, split: bool) -> Any:
    """One point's rows as :func:`_every` writes them, :data:`ROWS` and the plain row
    last, of its parameters ``v`` and interconnection entries ``ic`` as tuples of
    floats: a request's point, passed and answered without arrays."""
    state = _state(v, ic, has_ic, split)
    return _answer(_rows(v, state), state[1], state[2]) + (1.0 if state[0] else 0.0,)


# The two kernels below read only the parameters and write four rows each, without
# branches: the compiler then runs them on several points at once (SIMD), which it
# cannot where a loop reads or writes more arrays than it checks for overlap.
@_jit
def _motion(p: Any, o: Any) -> None:
    """A car without an interconnection: the body's bounce, pitch and roll of every
    point into ``o``'s first three rows and the plain row (without the split's
    conditions) last."""
    for i in range(p.shape[1]):
        state = _state(_parameters_of(p, i), _NO_IC, False, False)
        o[0, i], o[1, i], o[2, i] = state[1]
        o[3, i] = 1.0 if state[0] else 0.0


@_jit
def _split(p: Any, o: Any) -> None:
    """A car without an interconnection: the split's theta0, theta1 and theta2 of
    every point into ``o``'s first three rows and the plain row last."""
    for i in range(p.shape[1]):
        state = _state(_parameters_of(p, i), _NO_IC, False, True)
        th = state[2]
        o[0, i], o[1, i], o[2, i] = th[0], th[1], th[2]
        o[3, i] = 1.0 if state[0] else 0.0


def plain_kernel(p: Any, ic: Any, split: bool, every: bool) -> Any:
    """The rows of every point of the parameters ``p`` (:data:`PARAMETERS` x points,
    C order) and the interconnection ``ic`` (None, or 16 x points: the matrices'
    entries row by row): an array of :data:`ROWS` rows (``every``, or with ``ic``;
    else the body's bounce, pitch and roll and, with ``split``, the split's five) and
    a last row, 1.0 where the point is plain, else 0.0 (its rows then meaningless)."""
    if every or ic is not None:
        o = np.empty((ROWS + 1, p.shape[1]))
        _every(p, p[:16] if ic is None else ic, ic is not None, split, o)
        return o
    motion = np.empty((4, p.shape[1]))
    _motion(p, motion)
    if not split:
        return motion
    theta = np.empty((4, p.shape[1]))
    _split(p, theta)
    th00, theta1, theta2 = theta[0], theta[1], theta[2]
    regular = th00 != 0
    with np.errstate(divide="ignore", invalid="ignore"):
        effect = [np.where(regular, 100.0 * part / np.where(regular, th00, 1.0), np.nan)
                  for part in (theta1, theta2)]
    return np.stack([motion[0], motion[1], motion[2], th00, theta1, theta2, *effect,
                     theta[3]])

