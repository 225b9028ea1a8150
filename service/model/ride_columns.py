"""The ride on a rough road of many designs at once: rms values and ISO 2631-1 comfort.

The same quantities as :func:`service.model.halfcar.ride` (its docstring has the
equations), for arrays of designs. Each design keeps its own integration grid
(:func:`service.model.halfcar.rms_grid`, within 0.5 % of the exact integral); the
grids are padded to one length by repeating their last frequency, which adds
trapezoids of zero width, so that the frequency responses of all designs at all their
frequencies are one batched linear solve, the damped poles of all designs one batched
eigen-solve, and the weightings one evaluation each.
"""

from __future__ import annotations

import math

from service.lazy import numpy as np

from .comfort import PITCH_FACTOR, weighting_response
from .errors import ModelInputError
from .halfcar import check_band, ride_system, rms_grid
from .params import STANDARD_GRAVITY
from .road import check_speed, temporal_psd

__all__ = ["RIDE_COLUMNS", "ride_columns"]

TWO_PI = 2.0 * math.pi

#: The columns, by their path in the ``/v1/ride`` answer (seats: ``comfort.seats.<name>.
#: total`` and ``.vertical``).
RIDE_COLUMNS = ("comfort.total", "comfort.vertical", "comfort.pitch",
                "rms.bounce_acceleration", "rms.pitch_acceleration",
                "rms.front_suspension_travel", "rms.rear_suspension_travel",
                "rms.front_tyre_load", "rms.rear_tyre_load", "rms.front_load_ratio",
                "rms.rear_load_ratio")


def _at(value, index: int, size: int):
    array = np.asarray(value)
    return array[index].item() if array.shape == (size,) else value


def _poles(systems) -> np.ndarray:
    """Damped poles of each system (rows), one batched eigen-solve."""
    m = np.stack([s.m for s in systems])
    c = np.stack([s.c for s in systems])
    k = np.stack([s.k for s in systems])
    n = m.shape[-1]
    m_inv = np.linalg.inv(m)
    state = np.zeros((len(systems), 2 * n, 2 * n))
    state[:, :n, n:] = np.eye(n)
    state[:, n:, :n] = -m_inv @ k
    state[:, n:, n:] = -m_inv @ c
    if not np.all(np.isfinite(state)):
        raise ModelInputError("the inputs make the ride's matrices overflow; use physical "
                              "values")
    return np.linalg.eigvals(state)


def ride_columns(parameters: dict, size: int, *, speed, roughness, waviness, band,
                 seats: dict | None = None) -> dict:
    """Rms values and comfort of ``size`` designs on ISO 8608 roads.

    Parameters
    ----------
    parameters : dict
        The keyword parameters of :func:`service.model.halfcar.ride_system`, each a
        float or an array of ``size`` (one per design).
    size : int
        Number of designs.
    speed, roughness, waviness : float or array
        V [m/s], Gd(n0) [m^3], w [-], per design or for all.
    band : tuple of float
        ``(low, high)`` [Hz].
    seats : dict, optional
        Seat name -> x forward of the c.g. [m] (float or array).

    Returns
    -------
    dict
        Each of :data:`RIDE_COLUMNS` (and ``comfort.seats.<name>.total`` and
        ``.vertical``) as an array of ``size``; NaN for the tyre entries of the 2-DOF
        body.

    Raises
    ------
    ModelInputError
        As :func:`service.model.halfcar.ride` does, with ``index`` the first bad design.
    """
    seats = seats or {}
    check_band(*band)
    speeds = np.broadcast_to(np.asarray(speed, dtype=float), (size,))
    roughs = np.broadcast_to(np.asarray(roughness, dtype=float), (size,))
    wavy = np.broadcast_to(np.asarray(waviness, dtype=float), (size,))
    systems = []
    for i in range(size):
        try:
            check_speed(float(speeds[i]))
            if not (math.isfinite(roughs[i]) and roughs[i] > 0):
                raise ModelInputError("the road roughness Gd(n0) must be > 0 [m^3]",
                                      parameter="road.roughness")
            point = {name: _at(value, i, size) for name, value in parameters.items()}
            for side in ("front", "rear"):
                if not point.get(f"{side}_damping", 0.0) > 0:
                    raise ModelInputError("the ride on a rough road needs suspension damping "
                                          "> 0 on both axles", parameter=f"{side}.damping")
            systems.append(ride_system(**point))
        except ModelInputError as exc:
            exc.index = i
            raise
    poles = _poles(systems)
    bad = np.flatnonzero(~np.all(poles.real < -1e-9 * np.abs(poles), axis=1))
    if bad.size:
        raise ModelInputError("the ride on a rough road needs damping: a mode of the car is "
                              "undamped, so its response to the road is unbounded",
                              index=int(bad[0]))
    grids = [rms_grid(s, float(speeds[i]), band, poles[i]) for i, s in enumerate(systems)]
    width = max(len(g) for g in grids)
    f = np.stack([np.pad(g, (0, width - len(g)), mode="edge") for g in grids])   # (N, G)
    w = TWO_PI * f
    iw = 1j * w
    m = np.stack([s.m for s in systems])[:, None]
    c = np.stack([s.c for s in systems])[:, None]
    k = np.stack([s.k for s in systems])[:, None]
    kr = np.stack([s.kr for s in systems])[:, None]
    cr = np.stack([s.cr for s in systems])[:, None]
    wheelbase = np.array([s.wheelbase for s in systems])
    delay = (wheelbase / speeds)[:, None]
    road = -np.stack([np.ones_like(iw), np.exp(-iw * delay)], axis=-1)            # (N, G, 2)
    dynamic = k - (w**2)[..., None, None] * m + iw[..., None, None] * c
    forcing = (kr + iw[..., None, None] * cr) @ road[..., None]
    q = np.linalg.solve(dynamic, forcing)[..., 0]                                 # (N, G, n)
    acceleration = -(w**2)[..., None] * q[..., :2]
    travel = (q @ np.stack([s.travel.T for s in systems])
              + road @ np.stack([s.travel_road.T for s in systems]).astype(complex))
    psd = temporal_psd(f, speeds[:, None], roughs[:, None], wavy[:, None])
    wk2 = np.abs(weighting_response("Wk", f)) ** 2
    we2 = np.abs(weighting_response("We", f)) ** 2

    def rms(values, weight2=None):
        power = np.abs(values) ** 2 * psd
        if weight2 is not None:
            power = power * weight2
        return np.sqrt(np.trapezoid(power, f, axis=-1))

    out = {"rms.bounce_acceleration": rms(acceleration[..., 0]),
           "rms.pitch_acceleration": rms(acceleration[..., 1]),
           "rms.front_suspension_travel": rms(travel[..., 0]),
           "rms.rear_suspension_travel": rms(travel[..., 1])}
    mass = np.array([s.mass for s in systems])
    static = {"front": mass * STANDARD_GRAVITY * np.array([s.b for s in systems]) / wheelbase,
              "rear": mass * STANDARD_GRAVITY * np.array([s.a for s in systems]) / wheelbase}
    four = systems[0].model == "4-dof"
    for index, side in enumerate(("front", "rear")):
        if four:
            kt = np.array([s.tyre_stiffness[index] for s in systems])[:, None]
            ct = np.array([s.tyre_damping[index] for s in systems])[:, None]
            load = rms((kt + iw * ct) * (q[..., 2 + index] - road[..., index]))
            out[f"rms.{side}_tyre_load"] = load
            out[f"rms.{side}_load_ratio"] = load / static[side]
        else:
            out[f"rms.{side}_tyre_load"] = np.full(size, np.nan)
            out[f"rms.{side}_load_ratio"] = np.full(size, np.nan)
    vertical = rms(acceleration[..., 0], wk2)
    pitch = rms(acceleration[..., 1], we2)
    out.update({"comfort.vertical": vertical, "comfort.pitch": pitch,
                "comfort.total": np.hypot(vertical, PITCH_FACTOR * pitch)})
    for name, x in seats.items():
        x = np.broadcast_to(np.asarray(x, dtype=float), (size,))[:, None]
        seat_vertical = rms(acceleration[..., 0] - x * acceleration[..., 1], wk2)
        out[f"comfort.seats.{name}.vertical"] = seat_vertical
        out[f"comfort.seats.{name}.total"] = np.hypot(seat_vertical, PITCH_FACTOR * pitch)
    finite = [v for key, v in out.items() if "tyre" not in key and "load_ratio" not in key]
    finite += [out[k] for k in ("rms.front_tyre_load", "rms.rear_tyre_load") if four]
    for values in finite:
        index = np.flatnonzero(~np.isfinite(values))
        if index.size:
            raise ModelInputError("the inputs are of a magnitude that makes the ride overflow "
                                  "to non-finite numbers; use physical values",
                                  index=int(index[0]))
    return out
