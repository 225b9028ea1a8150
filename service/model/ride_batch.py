"""The ride of many designs at once: :func:`service.model.ride.ride`'s rms values and
ISO 2631-1 comfort vectorised across designs and frequencies.

Each design keeps its own rms grid (:func:`service.model.ride.checked_grid`, which also
checks its inputs as :func:`~service.model.ride.ride` does); the grids are padded to one
length by repeating their last frequency (a zero-width trapezoid adds nothing) and the
designs' equations ``(K - w^2 M + i w C) q = (Kr + i w Cr) r``, stacked as
``(designs, frequencies, n, n)``, are solved in one :func:`numpy.linalg.solve`. The
responses, road PSDs, weightings and trapezoidal integrals are those of
:func:`~service.model.ride.ride`, over the stacked arrays.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from service.lazy import numpy as np

from .comfort import PITCH_FACTOR, weighting_response
from .errors import ModelInputError
from .ride import checked_grid, static_loads
from .road import temporal_psd
from .systems import SUSPENSION, TYRES, LinearSystem, axle_positions

if TYPE_CHECKING:

    from .params import FloatArray

__all__ = ["ride_many", "RMS_NAMES", "MAX_CHUNK_POINTS"]

TWO_PI = 2.0 * math.pi

#: The rms values of :func:`service.model.ride.ride`, in its order.
RMS_NAMES = ("bounce_acceleration", "pitch_acceleration", "front_suspension_travel",
             "rear_suspension_travel", "front_tyre_load", "rear_tyre_load")

#: Frequency points (designs times grid points) solved in one stacked call: bounds the
#: memory of one chunk to some tens of MB for the 4-DOF car.
MAX_CHUNK_POINTS = 100_000


def ride_many(systems: Sequence[LinearSystem], inputs: Sequence[dict[str, Any]]
              ) -> dict[str, Any]:
    """Rms values and comfort of each design, as :func:`service.model.ride.ride` gives
    them for one.

    Parameters
    ----------
    systems : sequence of LinearSystem
        One system per design, all of one model (the 2-DOF body or the 4-DOF half car).
    inputs : sequence of dict
        Per design, the keyword inputs of :func:`~service.model.ride.ride` other than
        ``frequency``: ``speed``, ``roughness``, ``waviness``, ``band``, ``seats``
        (the same seat names for every design).

    Returns
    -------
    dict
        ``rms`` and ``comfort`` as :func:`~service.model.ride.ride` has them (without
        the reactions), each number an array over the designs; the 4-DOF-only entries
        None for the 2-DOF body.

    Raises
    ------
    ModelInputError
        As :func:`~service.model.ride.ride` for the first design it refuses, with
        ``index`` that design's position.
    """
    size = len(systems)
    if size == 0 or len(inputs) != size:
        raise ValueError("ride_many needs one set of inputs per system, at least one")
    models = {s.model for s in systems}
    if len(models) != 1:
        raise ModelInputError("the designs of one ride batch must be one model (unsprung "
                              "masses on both axles for all, or for none)",
                              parameter="front.unsprung_mass")
    seat_names = tuple(inputs[0].get("seats") or {})
    grids = []
    for index, (system, given) in enumerate(zip(systems, inputs, strict=True)):
        if tuple(given.get("seats") or {}) != seat_names:
            raise ValueError("every design of a ride batch has the same seats")
        try:
            grids.append(checked_grid(system, speed=given["speed"],
                                      roughness=given["roughness"],
                                      waviness=given["waviness"], band=given["band"],
                                      seats=given.get("seats")))
        except ModelInputError as exc:
            exc.index = index
            raise
    four = systems[0].element(TYRES) is not None
    out: dict[str, Any] = {name: np.empty(size) for name in _names(four, seat_names)}
    start = 0
    while start < size:
        stop, longest = start, 0
        while stop < size:
            longest_next = max(longest, grids[stop].size)
            if stop > start and longest_next * (stop + 1 - start) > MAX_CHUNK_POINTS:
                break
            longest, stop = longest_next, stop + 1
        part = _chunk(systems[start:stop], inputs[start:stop], grids[start:stop], longest,
                      four, seat_names)
        for name, values in part.items():
            out[name][start:stop] = values
        start = stop
    for values in out.values():
        if not np.all(np.isfinite(values)):
            index = int(np.flatnonzero(~np.isfinite(values))[0])
            raise ModelInputError("the inputs are of a magnitude that makes the ride "
                                  "overflow to non-finite numbers; use physical values",
                                  index=index)
    return _tree(out, four, seat_names)


def _names(four: bool, seats: tuple[str, ...]) -> list[str]:
    names = [n for n in RMS_NAMES if four or "tyre" not in n]
    if four:
        names += ["front_load_ratio", "rear_load_ratio"]
    names += ["vertical", "pitch", "total"]
    names += [f"seat:{s}:{f}" for s in seats for f in ("vertical", "total")]
    return names


def _tree(out: dict[str, Any], four: bool, seats: tuple[str, ...]) -> dict[str, Any]:
    rms: dict[str, Any] = {n: out.get(n) for n in RMS_NAMES}
    for side in ("front", "rear"):
        rms[f"{side}_load_ratio"] = out.get(f"{side}_load_ratio")
    return {"rms": rms, "comfort": {
        "vertical": out["vertical"], "pitch": out["pitch"], "total": out["total"],
        "seats": {s: {"vertical": out[f"seat:{s}:vertical"], "total": out[f"seat:{s}:total"]}
                  for s in seats}}}


def _stack(systems: Sequence[LinearSystem], what: str) -> FloatArray:
    stacked: FloatArray = np.stack([getattr(s, what) for s in systems])
    return stacked


def _chunk(systems: Sequence[LinearSystem], inputs: Sequence[dict[str, Any]],
           grids: Sequence[FloatArray], length: int, four: bool,
           seats: tuple[str, ...]) -> dict[str, Any]:
    """The outputs of some designs, their grids padded to ``length``."""
    f = np.stack([np.concatenate([g, np.full(length - g.size, g[-1])]) for g in grids])
    w = TWO_PI * f                                                     # (N, F)
    iw = 1j * w
    speed = np.array([float(g["speed"]) for g in inputs])
    positions = np.array([axle_positions(s) for s in systems])         # (N, 2)
    delay = positions.sum(axis=1) / speed
    road = -np.stack([np.ones_like(iw), np.exp(-iw * delay[:, None])], axis=-1)  # (N, F, 2)
    m, k, c = (_stack(systems, name)[:, None] for name in ("mass", "stiffness", "damping"))
    kr, cr = (_stack(systems, name)[:, None] for name in ("input_stiffness", "input_damping"))
    dynamic = k - (w**2)[..., None, None] * m + iw[..., None, None] * c
    forcing = (kr + iw[..., None, None] * cr) @ road[..., None]
    q = np.linalg.solve(dynamic, forcing)[..., 0]                     # (N, F, n)
    acceleration = -(w**2)[..., None] * q[..., :2]
    psd = temporal_psd(f, speed[:, None],
                       np.array([float(g["roughness"]) for g in inputs])[:, None],
                       np.array([float(g["waviness"]) for g in inputs])[:, None])

    def rms(values: Any, weight: Any = None) -> Any:
        power = np.abs(values) ** 2 * psd
        if weight is not None:
            power = power * np.abs(weight) ** 2
        return np.sqrt(np.trapezoid(power, f, axis=-1))

    suspensions = [s.element(SUSPENSION) for s in systems]
    g = np.stack([e.travel for e in suspensions if e is not None])      # (N, 2, n)
    h = np.stack([e.travel_input for e in suspensions if e is not None])
    travel = q @ g.transpose(0, 2, 1) + road @ h.transpose(0, 2, 1)       # e = G q + H r
    out: dict[str, Any] = {"bounce_acceleration": rms(acceleration[..., 0]),
                           "pitch_acceleration": rms(acceleration[..., 1]),
                           "front_suspension_travel": rms(travel[..., 0]),
                           "rear_suspension_travel": rms(travel[..., 1])}
    if four:
        tyres = [s.element(TYRES) for s in systems]
        gt = np.stack([e.travel for e in tyres if e is not None])
        ht = np.stack([e.travel_input for e in tyres if e is not None])
        kt = np.stack([np.diag(e.stiffness) for e in tyres if e is not None])   # (N, 2)
        ct = np.stack([np.diag(e.damping) for e in tyres if e is not None])
        tyre = q @ gt.transpose(0, 2, 1) + road @ ht.transpose(0, 2, 1)
        static = np.array([static_loads(s) for s in systems])              # (N, 2)
        for i, side in enumerate(("front", "rear")):
            load = rms((kt[:, i, None] + iw * ct[:, i, None]) * tyre[..., i])
            out[f"{side}_tyre_load"] = load
            out[f"{side}_load_ratio"] = load / static[:, i]
    wk, we = weighting_response("Wk", f), weighting_response("We", f)
    vertical, pitch = rms(acceleration[..., 0], wk), rms(acceleration[..., 1], we)
    out.update(vertical=vertical, pitch=pitch,
               total=np.sqrt(vertical**2 + (PITCH_FACTOR * pitch) ** 2))
    for name in seats:
        x = np.array([float(g["seats"][name]) for g in inputs])[:, None]
        seat = rms(acceleration[..., 0] - x * acceleration[..., 1], wk)
        out[f"seat:{name}:vertical"] = seat
        out[f"seat:{name}:total"] = np.sqrt(seat**2 + (PITCH_FACTOR * pitch) ** 2)
    return out
