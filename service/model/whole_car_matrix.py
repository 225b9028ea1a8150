"""The whole car's stiffness: corners, the corner matrix, roll stiffness and its checks.

Corners FL, FR, RL, RR sit at ``x = (a, a, -b, -b)``, ``y = (-tf/2, tf/2, -tr/2, tr/2)``
(SAE: y right, z down); the body's coordinates are ``q = (Z, theta, phi)`` (roll
positive right side down) and a corner moves by ``u = J q``, ``J_i = [1, -x_i, y_i]``
(MODEL_NOTES.md section 7). The corner stiffness matrix ``K`` [N/m] holds the springs
(half the axle's rate per corner), the anti-roll bars ``Kb/t^2 [[1, -1], [-1, 1]]``
on each axle's pair, the coupling ``Kc/2`` between same-side corners and the
interconnection. Every function broadcasts over the points of a sweep: the matrices
are ``(..., 4, 4)`` and ``(..., 4, 3)``.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

from service.lazy import numpy as np

from .errors import ModelInputError, first_true_index
from .params import STANDARD_GRAVITY

if TYPE_CHECKING:
    from .params import Vehicle
    from .values import FloatArray, Value

__all__ = ["CORNERS", "PATTERNS", "SYMMETRY_TOLERANCE", "corner_positions", "corner_matrix",
           "flat_chunk", "vehicle_corner_matrix", "body_jacobian", "roll_stiffnesses",
           "sprung_weight",
           "roll_axis_height", "positive_definite", "check_whole_car"]

#: The corners in the order of every corner array: FL, FR, RL, RR.
CORNERS = ("front_left", "front_right", "rear_left", "rear_right")
#: The corner deflection patterns of API.md (FL FR RL RR), by the motion they name.
PATTERNS = {"heave": (1.0, 1.0, 1.0, 1.0), "pitch": (1.0, 1.0, -1.0, -1.0),
            "roll": (-1.0, 1.0, -1.0, 1.0), "warp": (1.0, -1.0, -1.0, 1.0)}
#: Relative asymmetry ``max|K - K^T|/max|K|`` above which an interconnection is refused.
SYMMETRY_TOLERANCE = 1e-9
#: Smallest leading minor of a unit-diagonal matrix that counts as positive definite.
_MINOR_TOLERANCE = 1e-12


def corner_positions(a: Value, b: Value, front_track: Value,
                     rear_track: Value) -> tuple[FloatArray, FloatArray]:
    """``(x, y)`` [m] of the corners FL FR RL RR, each ``(..., 4)``."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    half_f = np.asarray(front_track, dtype=float) / 2.0
    half_r = np.asarray(rear_track, dtype=float) / 2.0
    x = np.stack(np.broadcast_arrays(a, a, -b, -b), axis=-1)
    y = np.stack(np.broadcast_arrays(-half_f, half_f, -half_r, half_r), axis=-1)
    return x, y


def body_jacobian(x: FloatArray, y: FloatArray) -> FloatArray:
    """``J`` (``(..., 4, 3)``): the rows ``[1, -x_i, y_i]`` of ``u = J q``."""
    x, y = np.broadcast_arrays(x, y)
    return np.stack([np.ones_like(x), -x, y], axis=-1)


def corner_matrix(front_stiffness: Value, rear_stiffness: Value, front_track: Value,
                  rear_track: Value, front_bar: Value = 0.0, rear_bar: Value = 0.0,
                  coupling: Value = 0.0, interconnection: Any = None) -> FloatArray:
    """The corner stiffness matrix ``K`` [N/m], ``(..., 4, 4)``, of axle rates K1, K2
    [N/m], tracks [m], bars Kb [N m/rad], the coupling Kc [N/m] and an interconnection
    (``(..., 4, 4)`` [N/m] or None)."""
    kf = np.asarray(front_stiffness, dtype=float) / 2.0
    kr = np.asarray(rear_stiffness, dtype=float) / 2.0
    bf = np.asarray(front_bar, dtype=float) / np.square(np.asarray(front_track, dtype=float))
    br = np.asarray(rear_bar, dtype=float) / np.square(np.asarray(rear_track, dtype=float))
    kc = np.asarray(coupling, dtype=float) / 2.0
    shape = np.broadcast_shapes(kf.shape, kr.shape, bf.shape, br.shape, kc.shape,
                                () if interconnection is None
                                else np.shape(interconnection)[:-2])
    k = np.zeros((*shape, 4, 4))
    k[..., 0, 0] = k[..., 1, 1] = kf + bf
    k[..., 2, 2] = k[..., 3, 3] = kr + br
    k[..., 0, 1] = k[..., 1, 0] = -bf
    k[..., 2, 3] = k[..., 3, 2] = -br
    k[..., 0, 2] = k[..., 2, 0] = k[..., 1, 3] = k[..., 3, 1] = kc
    if interconnection is not None:
        k += np.asarray(interconnection, dtype=float)
    return k


def vehicle_corner_matrix(vehicle: Vehicle, *, interconnection: bool = True,
                          coupling: bool = True) -> FloatArray:
    """:func:`corner_matrix` of a whole car at its springs' static rates (the
    interconnection and the coupling left out when asked)."""
    front, rear = vehicle.front, vehicle.rear
    assert front.track is not None and rear.track is not None, "a whole car has tracks"
    return corner_matrix(front.spring.static_rate, rear.spring.static_rate, front.track,
                         rear.track, front.anti_roll_bar, rear.anti_roll_bar,
                         vehicle.coupling_stiffness if coupling else 0.0,
                         vehicle.interconnection if interconnection else None)


def roll_stiffnesses(k: FloatArray, y: FloatArray) -> tuple[FloatArray, FloatArray]:
    """The axles' roll stiffness [N m/rad] in a pure roll of the body: the moments
    ``sum_i y_i (K y)_i`` over each axle's corners (``K t^2/4 + Kb`` for springs and a
    bar; the coupling's and the interconnection's roll moments where each acts)."""
    moments = y * np.einsum("...ij,...j->...i", k, y)
    return moments[..., 0] + moments[..., 1], moments[..., 2] + moments[..., 3]


def sprung_weight(vehicle: Vehicle) -> Value:
    """The body's weight [N]: the mass less the axles' unsprung masses given, times g."""
    mass = vehicle.body.mass
    assert mass is not None, "the whole car needs the mass"
    front, rear = vehicle.front.unsprung_mass, vehicle.rear.unsprung_mass
    if front is not None:
        mass = mass - front
    if rear is not None:
        mass = mass - rear
    return mass * STANDARD_GRAVITY


def roll_axis_height(vehicle: Vehicle) -> Value:
    """``h_ra = (b h_rf + a h_rr)/L`` [m], the roll axis' height under the c.g."""
    body = vehicle.body
    return ((body.b * vehicle.front.roll_centre_height
             + body.a * vehicle.rear.roll_centre_height) / body.wheelbase)


def positive_definite(matrix: FloatArray) -> Any:
    """Whether each symmetric matrix of a stack is positive definite: a positive
    diagonal and, scaled to a unit diagonal, positive leading minors (Sylvester)."""
    diagonal = np.diagonal(matrix, axis1=-2, axis2=-1)
    positive = np.all(diagonal > 0, axis=-1)
    scale = 1.0 / np.sqrt(np.where(diagonal > 0, diagonal, 1.0))
    unit = matrix * scale[..., :, None] * scale[..., None, :]
    for size in range(2, matrix.shape[-1] + 1):
        with np.errstate(all="ignore"):
            minor = np.linalg.det(unit[..., :size, :size])
        positive = positive & (minor > _MINOR_TOLERANCE)
    return positive


def _point(value: Any, shape: tuple[int, ...], index: int, trailing: int = 0) -> Any:
    """The point ``index`` (flat) of a parameter broadcast to ``shape``, its last
    ``trailing`` axes (a matrix's) kept."""
    array = np.asarray(value, dtype=float)
    inner = array.shape[array.ndim - trailing:] if trailing else ()
    full = np.broadcast_to(array, (*shape, *inner))
    return full.reshape(-1, *inner)[index] if shape else full


def _weakest(matrix: FloatArray, basis: FloatArray, names: tuple[str, ...]) -> str:
    """The motion (of ``names``, the columns of ``basis``) that dominates the
    eigenvector of the smallest eigenvalue of one matrix."""
    transformed = basis.T @ matrix @ basis
    _, vectors = np.linalg.eigh(transformed)
    return names[int(np.argmax(np.abs(vectors[:, 0])))]


def check_whole_car(vehicle: Vehicle) -> None:
    """Raise :class:`ModelInputError` unless the whole car has one static attitude.

    The tracks must be positive (``"front.track"``, ``"rear.track"``); the
    interconnection must be symmetric (``parameter="interconnection"``); the corner
    matrix ``K`` (springs, bars, coupling, interconnection) and the body's matrix
    ``J^T K J - W h1 e3 e3^T`` (less the c.g. shift of roll, ``W`` the sprung weight,
    ``h1 = h - h_ra``; no weight known: none) must be positive definite. The message
    names the motion without stiffness: bounce, pitch or roll of the body (the
    coordinates scaled to the corners' travel, ``theta L/2``, ``phi t/2``), or heave,
    pitch, roll or warp of the corners (:data:`PATTERNS`); the parameter is the one the
    fault can be told from: the interconnection (the car is sound without it), the
    coupling (likewise), a spring of no positive rate, a negative bar, else the front
    bar (roll short of the c.g. shift) or the interconnection.
    """
    body, front, rear = vehicle.body, vehicle.front, vehicle.rear
    assert front.track is not None and rear.track is not None, "a whole car has tracks"
    if _clearly_sound(vehicle):
        return
    for name, track in (("front", front.track), ("rear", rear.track)):
        index = first_true_index(~(np.asarray(track) > 0))
        if index is not None:
            raise ModelInputError("a track must be positive", parameter=f"{name}.track",
                                  index=index)
    ic = vehicle.interconnection
    if ic is not None:
        ic = np.asarray(ic, dtype=float)
        asymmetry = np.max(np.abs(ic - np.swapaxes(ic, -1, -2)), axis=(-2, -1))
        size = np.max(np.abs(ic), axis=(-2, -1))
        index = first_true_index(~(asymmetry <= SYMMETRY_TOLERANCE * size))
        if index is not None:
            raise ModelInputError("the interconnection's corner matrix must be symmetric "
                                  "(Maxwell reciprocity)", parameter="interconnection",
                                  index=index)
    k = vehicle_corner_matrix(vehicle)
    x, y = corner_positions(body.a, body.b, front.track, rear.track)
    jac = body_jacobian(x, y)
    shift = 0.0 if body.mass is None else sprung_weight(vehicle) * (
        body.cg_height - roll_axis_height(vehicle))
    stiffness = np.einsum("...ki,...kl,...lj->...ij", jac, k, jac)
    stiffness[..., 2, 2] -= shift
    corners_ok, body_ok = positive_definite(k), positive_definite(stiffness)
    shape = np.broadcast_shapes(corners_ok.shape, body_ok.shape)
    corners_ok, body_ok = np.broadcast_to(corners_ok, shape), np.broadcast_to(body_ok, shape)
    index = first_true_index(~(corners_ok & body_ok))
    if index is None:
        return
    at = np.unravel_index(index, shape) if shape else ()
    if not corners_ok[at]:
        basis = np.asarray(list(PATTERNS.values())).T / 2.0
        motion = _weakest(_point(k, shape, index, 2), basis, tuple(PATTERNS))
        what = f"the corners' {motion}"
    else:
        track = (_point(front.track, shape, index) + _point(rear.track, shape, index)) / 2.0
        basis = np.diag([1.0, 2.0 / float(_point(body.wheelbase, shape, index)),
                         2.0 / float(track)])
        motion = _weakest(_point(stiffness, shape, index, 2), basis, ("bounce", "pitch", "roll"))
        what = f"the body's {motion}"
    raise ModelInputError(
        f"the whole car's stiffness is not positive definite: {what} has no stiffness "
        "(springs, bars, coupling and interconnection, less the c.g. shift W*h1 in roll)",
        parameter=_cause(vehicle, shape, index, shift), index=index)


def _clearly_sound(vehicle: Vehicle) -> bool:
    """Whether one point (floats) passes :func:`check_whole_car` by a wide margin, in
    plain floats (every leading minor of the unit-diagonal matrices above
    ``_CLEAR_MINOR``, every asymmetry under a tenth of the tolerance); any doubt is
    left to the check itself, which alone refuses."""
    body, front, rear = vehicle.body, vehicle.front, vehicle.rear
    a, b, tf, tr = body.a, body.b, front.track, rear.track
    k1, k2 = front.spring.static_rate, rear.spring.static_rate
    bar_f, bar_r, kc = front.anti_roll_bar, rear.anti_roll_bar, vehicle.coupling_stiffness
    # floats only (each parameter the check reads, exactly of type float)
    if not (type(a) is float and type(b) is float and type(body.cg_height) is float
            and type(tf) is float and type(tr) is float and type(k1) is float
            and type(k2) is float and type(bar_f) is float and type(bar_r) is float
            and type(kc) is float and type(front.roll_centre_height) is float
            and type(rear.roll_centre_height) is float) or body.mass is None:
        return False
    if not (tf > 0 and tr > 0):
        return False
    ic = vehicle.interconnection
    if ic is None and kc == 0.0:
        return _clearly_sound_uncoupled(vehicle, a, b, tf, tr, k1, k2, bar_f, bar_r)
    if ic is not None:
        ic = np.asarray(ic, dtype=float)
        if ic.shape != (4, 4):
            return False
        ic = ic.tolist()
        size = max(abs(v) for row in ic for v in row)
        if any(abs(ic[i][j] - ic[j][i]) > 0.1 * SYMMETRY_TOLERANCE * size
               for i in range(4) for j in range(4)):
            return False
    k = _corner_entries(k1, k2, tf, tr, bar_f, bar_r, kc, ic)
    y = [-(tf / 2.0), tf / 2.0, -(tr / 2.0), tr / 2.0]
    kj = _corner_rows(k, a, b, y)
    stiffness = [[kj[0][c] + kj[1][c] + kj[2][c] + kj[3][c] for c in range(3)],
                 [b * (kj[2][c] + kj[3][c]) - a * (kj[0][c] + kj[1][c]) for c in range(3)],
                 [y[0] * kj[0][c] + y[1] * kj[1][c] + y[2] * kj[2][c] + y[3] * kj[3][c]
                  for c in range(3)]]
    stiffness[2][2] -= _roll_shift(vehicle)
    return _clearly_definite(k) and _clearly_definite(stiffness)


def _roll_shift(vehicle: Vehicle) -> float:
    """The c.g. shift of roll ``W h1`` [N m/rad] of one point whose numbers are floats
    (:func:`_clearly_sound` has seen to it), as :func:`check_whole_car` takes it off
    the body's roll stiffness: the sprung weight (:func:`sprung_weight`) times the
    c.g.'s height over the roll axis (:func:`roll_axis_height`, the same operations in
    the same order, written out: a call fewer on every request)."""
    body, front, rear = vehicle.body, vehicle.front, vehicle.rear
    height = ((body.b * front.roll_centre_height + body.a * rear.roll_centre_height)
              / (body.a + body.b))
    return float(sprung_weight(vehicle)) * (float(body.cg_height) - float(height))


#: The leading minor of a unit-diagonal matrix above which :func:`_clearly_sound`
#: needs no check: far above ``_MINOR_TOLERANCE`` and any rounding of the minors.
_CLEAR_MINOR = 1e-6


def _clearly_sound_uncoupled(vehicle: Vehicle, a: float, b: float, tf: float, tr: float,
                             k1: float, k2: float, bar_f: float, bar_r: float) -> bool:
    """:func:`_clearly_sound` of a car without coupling or interconnection, its
    matrices' minors in closed form (the same tests, a few operations instead of the
    matrices).

    Without coupling or interconnection ``K`` is block diagonal, one block
    ``[[kf + bf, -bf], [-bf, kf + bf]]`` per axle (``kf = K1/2``, ``bf = Kb/t^2``):
    scaled to a unit diagonal (``r = bf/(kf + bf)``) its leading minors are ``1``,
    ``1 - rf^2``, ``1 - rf^2`` and ``(1 - rf^2)(1 - rr^2)``, what
    :func:`_clearly_definite` computes of ``K`` by cofactors. Each axle's pair moves
    alike in bounce and pitch (``(1, 1)``, which ``K`` maps to ``kf (1, 1)``) and
    oppositely in roll (``(-1, 1)``, to ``(kf + 2 bf)(-1, 1)``), so the body's matrix is
    ``[[K1 + K2, b K2 - a K1, 0], [b K2 - a K1, a^2 K1 + b^2 K2, 0], [0, 0, K_phi - s]]``
    with ``K_phi = K1 tf^2/4 + Kbf + K2 tr^2/4 + Kbr`` and ``s`` the c.g. shift: its
    scaled minors are ``1``, ``m = K1 K2 L^2/((K1 + K2)(a^2 K1 + b^2 K2))`` and ``m``
    again. Every test here is one of :func:`_clearly_definite`'s on those matrices, and
    the roll's diagonal must also stand clear of its own rounding (``K_phi - s`` over
    ``_CLEAR_MINOR K_phi``), so that the zeros beside it, rounding in the full check's
    products, cannot matter: what passes here passes the full check.
    """
    bf, br = bar_f / (tf * tf), bar_r / (tr * tr)
    df, dr = k1 / 2.0 + bf, k2 / 2.0 + br
    if not (df > 0 and dr > 0):
        return False
    rf, rr = bf / df, br / dr
    minor_f, minor_r = 1.0 - rf * rf, 1.0 - rr * rr
    if not (minor_f > _CLEAR_MINOR and minor_f * minor_r > _CLEAR_MINOR):
        return False
    bounce, pitch = k1 + k2, a * a * k1 + b * b * k2
    if not (bounce > 0 and pitch > 0
            and k1 * k2 * (a + b) ** 2 > _CLEAR_MINOR * bounce * pitch):
        return False
    roll = k1 * tf * tf / 4.0 + bar_f + k2 * tr * tr / 4.0 + bar_r
    return bool(roll - _roll_shift(vehicle) > _CLEAR_MINOR * abs(roll))


def _clearly_definite(m: list[list[float]]) -> bool:
    """Whether a 3x3 or 4x4 matrix has a positive diagonal and, scaled to a unit
    diagonal, every leading minor above ``_CLEAR_MINOR`` (a minor of the scaled matrix
    is the minor over the product of its diagonal; the minors by their cofactors)."""
    if not all(m[i][i] > 0 for i in range(len(m))):
        return False
    (a00, a01, a02, *_), (a10, a11, a12, *_), (a20, a21, a22, *_) = m[:3]
    scale = a00 * a11
    if not a00 * a11 - a01 * a10 > _CLEAR_MINOR * scale:
        return False
    scale *= a22
    if not (a00 * (a11 * a22 - a12 * a21) + a01 * (a12 * a20 - a10 * a22)
            + a02 * (a10 * a21 - a11 * a20)) > _CLEAR_MINOR * scale:
        return False
    if len(m) == 3:
        return True
    a03, a13, a23 = m[0][3], m[1][3], m[2][3]
    a30, a31, a32, a33 = m[3]
    s0, s1, s2 = a00 * a11 - a10 * a01, a00 * a12 - a10 * a02, a00 * a13 - a10 * a03
    s3, s4, s5 = a01 * a12 - a11 * a02, a01 * a13 - a11 * a03, a02 * a13 - a12 * a03
    c5, c4, c3 = a22 * a33 - a32 * a23, a21 * a33 - a31 * a23, a21 * a32 - a31 * a22
    c2, c1, c0 = a20 * a33 - a30 * a23, a20 * a32 - a30 * a22, a20 * a31 - a30 * a21
    det = s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0
    return bool(det > _CLEAR_MINOR * scale * a33)


def _cause(vehicle: Vehicle, shape: tuple[int, ...], index: int, shift: Value) -> str:
    """The parameter a stiffness that is not positive definite can be told from."""
    body, front, rear = vehicle.body, vehicle.front, vehicle.rear
    assert front.track is not None and rear.track is not None

    def sound(*, interconnection: bool, coupling: bool) -> bool:
        k = _point(vehicle_corner_matrix(vehicle, interconnection=interconnection,
                                         coupling=coupling), shape, index, 2)
        x, y = corner_positions(*(_point(v, shape, index) for v in (
            body.a, body.b, front.track, rear.track)))
        jac = body_jacobian(x, y)
        stiffness = jac.T @ k @ jac
        stiffness[2, 2] -= float(_point(shift, shape, index))
        return bool(positive_definite(k) and positive_definite(stiffness))

    if vehicle.interconnection is not None and sound(interconnection=False, coupling=True):
        return "interconnection"
    coupled = np.any(np.asarray(vehicle.coupling_stiffness) != 0)
    if coupled and sound(interconnection=False, coupling=False):
        return "coupling_stiffness"
    for name, axle in (("front", front), ("rear", rear)):
        if not float(_point(axle.spring.static_rate, shape, index)) > 0:
            return f"{name}.spring"
    for name, axle in (("front", front), ("rear", rear)):
        if float(_point(axle.anti_roll_bar, shape, index)) < 0:
            return f"{name}.anti_roll_bar"
    return "interconnection" if vehicle.interconnection is not None else "front.anti_roll_bar"


def flat_chunk(value: FloatArray, start: int, stop: int) -> FloatArray:
    """``value.flat[start:stop]`` (C order) as a flat array, copied from whole rows
    of the leading axes rather than by numpy's element-by-element flat iterator: a
    sweep's parameters are broadcast arrays, cut into chunks of its points."""
    if stop <= start:
        return np.empty(0)
    if value.ndim <= 1:
        return value.reshape(-1)[start:stop]
    inner = math.prod(value.shape[1:])
    first, last = start // inner, (stop - 1) // inner
    offset = first * inner
    if first == last:
        return flat_chunk(value[first], start - offset, stop - offset)
    if last - first > 1 or inner <= stop - start:       # a copy of at most 3x the chunk
        return value[first:last + 1].reshape(-1)[start - offset:stop - offset]
    return np.concatenate([flat_chunk(value[first], start - offset, inner),
                           flat_chunk(value[last], 0, stop - last * inner)])


def _corner_entries(k1: Any, k2: Any, tf: Any, tr: Any, bar_f: Any, bar_r: Any, kc: Any,
                     interconnection: list[list[Any]] | None) -> list[list[Any]]:
    """The entries of the corner matrix ``K`` of one car's floats (:func:`corner_matrix`'s
    terms, without its arrays)."""
    kf, kr = k1 / 2.0, k2 / 2.0
    bf, br, kc = bar_f / (tf * tf), bar_r / (tr * tr), kc / 2.0
    zero = 0.0 * kc
    k = [[kf + bf, -bf, kc, zero], [-bf, kf + bf, zero, kc],
         [kc, zero, kr + br, -br], [zero, kc, -br, kr + br]]
    if interconnection is not None:
        k = [[k[i][j] + interconnection[i][j] for j in range(4)] for i in range(4)]
    return k


def _corner_rows(k: list[list[Any]], a: Any, b: Any, y: list[Any]) -> list[tuple[Any, Any, Any]]:
    """The rows of ``K J``."""
    return [(ki[0] + ki[1] + ki[2] + ki[3], b * (ki[2] + ki[3]) - a * (ki[0] + ki[1]),
             ki[0] * y[0] + ki[1] * y[1] + ki[2] * y[2] + ki[3] * y[3]) for ki in k]
