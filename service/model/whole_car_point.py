"""The plain cases of the whole car, without the batched systems.

:func:`plain_rows` answers the rows of :func:`service.model.whole_car._chunk` where
a linear car on rigid tyres is plain (:mod:`service.model.whole_car_kernel`: the
no-lift state holds and no single-lift state comes near holding) and says where it
is, and :func:`point_rows` those of one point, in floats; :func:`newton_rows` does
the same for a car with tyres, spring curves, stops or derivative curves
(:mod:`service.model.whole_car_states`). The other points (a lift too near to tell, a
refusal, a singular system, a ratio of rounding-size numbers) are the general batched
path's, which alone decides them: the fast paths can only agree with it.

One point and a chunk of a sweep go through compiled loops of the same inlined steps
(IEEE arithmetic in the written order), so a point answers the same bits alone as in
a sweep or a batch. The kernel is compiled (or read
from numba's cache) on first use: :func:`warm` does it at a server's start-up.
"""

from __future__ import annotations

import functools
from typing import Any

from service.lazy import numpy as np

from .whole_car_outputs import SPLIT_KEYS, keys

__all__ = ["newton_rows", "plain_rows", "point_rows", "warm"]

#: The rows of an answer without the split's five.
_UNSPLIT_ROWS = len(keys(False))
#: The rows of the body's bounce, pitch and roll and of the split, and where the
#: kernel's compact answer holds them (in this order).
_COMPACT = {keys(True).index(key): at for at, key in enumerate(
    ("bounce", "pitch", "roll", *SPLIT_KEYS))}
_BODY = frozenset(_COMPACT)
#: The rows of the body's bounce, pitch and roll, and the rows of a state's ``x``
#: (``q, d``) that hold them.
_MOTION = {keys(True).index(key): at for at, key in enumerate(("bounce", "pitch", "roll"))}
#: The interconnection entries of a car without one.
_NO_IC = (0.0,) * 16


def _interconnection(interconnection: Any, size: int) -> Any:
    """The kernel's interconnection entries (16 x points), or None."""
    if interconnection is None:
        return None
    matrices = np.asarray(interconnection, dtype=float)
    if matrices.ndim == 2:
        return np.repeat(matrices.reshape(16, 1), size, axis=1)
    return np.ascontiguousarray(matrices.reshape(size, 16).T)


def _inputs(p: dict[str, Any], interconnection: Any, size: int = 1) -> tuple[Any, Any]:
    """The kernels' parameters (rows of ``PARAMETERS``) and interconnection entries of
    a chunk of at least ``size`` points: ``p`` floats and flat arrays of one size."""
    from .whole_car_kernel import PARAMETERS

    size = max(size, max(np.size(p[name]) for name in PARAMETERS),
               len(interconnection) if np.ndim(interconnection) == 3 else 1)
    parameters = np.empty((len(PARAMETERS), size))
    for row, name in zip(parameters, PARAMETERS):
        row[...] = p[name]
    return parameters, _interconnection(interconnection, size)


@functools.cache
def _kernels() -> tuple[Any, Any]:
    """The kernel's loops for a chunk and for a point (numba: loaded on first use)."""
    from .whole_car_kernel import plain_kernel, plain_point

    return plain_kernel, plain_point


def point_rows(values: list[float], interconnection: Any, split: bool
               ) -> tuple[bool, tuple[float, ...]]:
    """Whether one point of a linear car on rigid tyres is plain, and its rows there
    (the order of :func:`service.model.whole_car_outputs.keys`, the plain row last;
    meaningless elsewhere): ``values`` its parameters (floats, in the order of
    :data:`~service.model.whole_car_kernel.PARAMETERS`), ``interconnection`` a (4, 4)
    array or None. The rows are those of :func:`plain_rows`, the same bits."""
    entries = (_NO_IC if interconnection is None
               else tuple(np.asarray(interconnection, dtype=float).ravel().tolist()))
    point = _kernels()[1](tuple(values), entries, interconnection is not None, split)
    return point[-1] == 1.0, point


def plain_rows(p: dict[str, Any], interconnection: Any, split: bool,
               rows_of: list[int] | None, out: Any) -> tuple[Any, Any]:
    """Where the answer of a chunk of a linear car on rigid tyres is plain (a bool
    array) and its rows there (meaningless elsewhere), written into ``out`` (keys x
    points, the order of :func:`service.model.whole_car_outputs.keys`; ``rows_of`` the
    rows of the keys it holds, None all) and answered as ``out``; ``p`` the parameters
    of :mod:`service.model.whole_car` (floats and flat arrays of one size) and
    ``interconnection`` a (4, 4) array, a (m, 4, 4) one or None."""
    count = _UNSPLIT_ROWS + (len(SPLIT_KEYS) if split else 0)
    parameters, matrices = _inputs(p, interconnection)
    kept = list(range(count)) if rows_of is None else rows_of
    every = matrices is not None or not _BODY.issuperset(kept)
    rows = _kernels()[0](parameters, matrices, split, every)
    plain = rows[-1] == 1.0
    for target, key in enumerate(kept):
        out[target] = rows[key if every else _COMPACT[key]]
    return plain, out


def newton_rows(p: dict[str, Any], interconnection: Any, parts: Any, split: bool,
                rows_of: list[int] | None, out: Any) -> Any:
    """Write the rows of the plain points of a nonlinear car's chunk
    (:mod:`service.model.whole_car_states`) into ``out`` (as :func:`plain_rows`; ``p``
    with the springs' static rates, ``parts`` the chunk's flat
    :class:`~service.model.whole_car_nonlinear.Corners`) and answer the indices of
    the other points, the batched path's."""
    from .whole_car_states import given_rows, newton_states

    count = _UNSPLIT_ROWS + (len(SPLIT_KEYS) if split else 0)
    kept = list(range(count)) if rows_of is None else rows_of
    motion = set(kept) <= _MOTION.keys()
    parameters, matrices = _inputs(p, interconnection, out.shape[1])
    states = newton_states(parameters, matrices, parts, split, motion)
    if states is None:
        return np.arange(parameters.shape[1])
    if motion:                               # the body's motion alone: the state's own
        for target, key in enumerate(kept):
            out[target] = states["x"][_MOTION[key]]
    else:
        out[...] = given_rows(parameters, matrices, states["x"], states["change"],
                              states["stop"], states["geometry"], states["derivatives"],
                              states["lifted"], states["pitches"], kept)
    return np.flatnonzero(~states["plain"])


def warm() -> None:
    """Compile the kernels (or read them from the cache)."""
    from .geometry import Constant
    from .springs import Linear, Stop, WithStops
    from .whole_car_kernel import PARAMETERS
    from .whole_car_nonlinear import Corners

    p = {name: 1.0 for name in PARAMETERS}
    for split in (False, True):
        point_rows([1.0] * len(PARAMETERS), None, split)
        plain_rows(p, None, split, [keys(False).index("pitch")], np.empty((1, 1)))
    spring = WithStops(Linear(1.0), Stop(1.0, 1.0), Stop(1.0, 1.0))
    newton_rows(p, None, Corners((spring, spring), (Constant(0.0), Constant(0.0))), True,
                None, np.empty((len(keys(True)), 1)))
