"""Road input: ISO 8608 roughness, random profiles, bumps, potholes and tables.

Heights here are **up positive**, as a surveyor measures them. The half car's road
displacement is down positive (z down, SAE J670), ``r = -height``: the caller
changes the sign.

The ISO 8608 displacement power spectral density (PSD) is
``Gd(n) = Gd(n0) (n/n0)^-w``, ``n0 = 0.1 cycles/m``, one-sided, with the class
geometric means of Table 1 of [1]. A vehicle at speed V meets the spatial frequency
``n`` at the time frequency ``f = n V``, so the time PSD is ``G(f) = Gd(f/V)/V``.
Angular spatial frequency (``Omega0 = 1 rad/m``) gives values 16 times smaller for the
same road; this module uses cycles/m throughout.

References
----------
.. [1] ISO 8608:2016, Mechanical vibration -- Road surface profiles -- Reporting of
   measured data. Table 1 (classes), eq. (2) (fitted PSD), Annex (simulated profiles).
"""

from __future__ import annotations

import math
from typing import Any

from service.lazy import numpy as np

from .errors import ModelInputError

__all__ = ["REFERENCE_SPATIAL_FREQUENCY", "DEFAULT_WAVINESS", "ISO_8608_CLASSES",
           "ISO_8608_BAND", "class_roughness", "displacement_psd", "temporal_psd",
           "random_profile", "cosine_bump", "tabulated_profile", "check_speed",
           "check_table"]

#: Reference spatial frequency n0 of ISO 8608 [cycles/m].
REFERENCE_SPATIAL_FREQUENCY = 0.1

#: Waviness w of the ISO 8608 classes [-].
DEFAULT_WAVINESS = 2.0

#: Geometric mean Gd(n0) of each ISO 8608 class, A (best) to H [m^3] (Table 1 of [1]).
ISO_8608_CLASSES = {name: 16e-6 * 4.0**i for i, name in enumerate("ABCDEFGH")}

#: Spatial frequency range of ISO 8608's classification [cycles/m].
ISO_8608_BAND = (0.011, 2.83)


def class_roughness(name: str) -> float:
    """Gd(n0) of an ISO 8608 class [m^3].

    Raises :class:`ModelInputError` (``loc`` ``("road", "class")``) for a name that is
    not one of ``A`` to ``H``.
    """
    try:
        return ISO_8608_CLASSES[name]
    except (KeyError, TypeError):
        raise ModelInputError(f"unknown ISO 8608 road class {name!r}; one of A to H",
                              parameter="road.class") from None


def check_speed(speed: float) -> None:
    """Raise :class:`ModelInputError` unless the speed is finite and > 0 [m/s]."""
    if not (math.isfinite(speed) and speed > 0):
        raise ModelInputError("the road speed must be a finite number > 0 [m/s]",
                              parameter="road.speed")


def displacement_psd(n: Any, roughness: Any, waviness: Any = DEFAULT_WAVINESS) -> Any:
    """ISO 8608 displacement PSD ``Gd(n) = Gd(n0) (n/n0)^-w`` [m^3].

    Parameters
    ----------
    n : float or array
        Spatial frequency [cycles/m], > 0.
    roughness : float
        Gd(n0), the PSD at n0 = 0.1 cycles/m [m^3].
    waviness : float
        Exponent w [-] (2 for the ISO classes).
    """
    return roughness * (np.asarray(n, dtype=float) / REFERENCE_SPATIAL_FREQUENCY) ** -waviness


def temporal_psd(frequency: Any, speed: Any, roughness: Any,
                 waviness: Any = DEFAULT_WAVINESS) -> Any:
    """One-sided PSD of the road height met at speed V, ``G(f) = Gd(f/V)/V`` [m^2/Hz].

    Parameters
    ----------
    frequency : float or array
        Time frequency f [Hz], > 0.
    speed : float or array
        Vehicle speed V [m/s], > 0.
    roughness, waviness : float or array
        Gd(n0) [m^3] and w [-], as for :func:`displacement_psd` (arrays broadcast with
        ``frequency``).
    """
    return displacement_psd(np.asarray(frequency, dtype=float) / speed, roughness,
                            waviness) / speed


def random_profile(length: float, spacing: float, roughness: float,
                   waviness: float = DEFAULT_WAVINESS, seed: int = 0,
                   band: tuple[float, float] = ISO_8608_BAND) -> tuple[Any, Any]:
    """A random road of the given roughness, as a table of heights [m] along the track.

    A sum of cosines ``h(x) = sum A_k cos(2 pi n_k x + phi_k)`` with ``n_k = k dn`` in
    ``band``, ``dn = 1/(N spacing)``, amplitudes ``A_k = sqrt(2 Gd(n_k) dn)`` and phases
    uniform on [0, 2 pi) from ``numpy.random.default_rng(seed)``: the annex method of
    [1], evaluated by one inverse real FFT. The profile is periodic with period
    ``N spacing`` >= ``max(length, 1/band[0])``; its PSD equals Gd at each ``n_k``.

    Parameters
    ----------
    length : float
        Track length to cover from distance 0 [m], > 0.
    spacing : float
        Distance between points [m], > 0; Nyquist ``1/(2 spacing)`` caps the band.
    roughness, waviness : float
        Gd(n0) [m^3] and w [-].
    seed : int
        Seed of the phases: the same seed gives the same road.
    band : tuple of float
        Lowest and highest spatial frequency [cycles/m].

    Returns
    -------
    tuple of numpy.ndarray
        ``(distance, height)`` [m], distance from 0 to at least ``length``.
    """
    period = max(float(length), 1.0 / band[0])
    count = int(math.ceil(period / spacing))
    count += count % 2                       # even: the Nyquist bin is bin count/2
    dn = 1.0 / (count * spacing)
    k = np.arange(count // 2 + 1)
    n = k * dn
    inside = (n >= band[0]) & (n <= band[1]) & (k > 0) & (k < count // 2)
    rng = np.random.default_rng(seed)
    phases = rng.uniform(0.0, 2.0 * math.pi, size=k.size)
    amplitudes = np.zeros(k.size)
    amplitudes[inside] = np.sqrt(2.0 * displacement_psd(n[inside], roughness, waviness) * dn)
    # irfft(X)[j] = (1/N) (X_0 + 2 Re sum_k X_k e^{2 pi i k j/N}): X_k = (N/2) A_k e^{i phi_k}
    height = np.fft.irfft(0.5 * count * amplitudes * np.exp(1j * phases), n=count)
    points = int(math.ceil(length / spacing)) + 1
    index = np.arange(points)
    return index * spacing, height[index % count]


def cosine_bump(distance: Any, start: float, length: float, height: float) -> Any:
    """A cosine bump (or a pothole when ``height < 0``) [m], 0 outside it.

    ``height (1 - cos(2 pi (x - start)/length))/2`` for ``start <= x <= start + length``.

    Parameters
    ----------
    distance : float or array
        Distance along the track x [m].
    start, length : float
        Where the bump begins [m] and its length [m], > 0.
    height : float
        Peak height [m], up positive.
    """
    x = np.asarray(distance, dtype=float) - start
    inside = (x >= 0.0) & (x <= length)
    return np.where(inside, 0.5 * height * (1.0 - np.cos(2.0 * math.pi * x / length)), 0.0)


def check_table(distance: Any, height: Any, parameter: str = "road.profile") -> None:
    """Raise :class:`ModelInputError` unless a profile table is usable.

    At least 2 points, finite, distances strictly increasing, as many heights.
    """
    distance = np.asarray(distance, dtype=float)
    height = np.asarray(height, dtype=float)
    if distance.ndim != 1 or distance.size < 2:
        raise ModelInputError("a road profile needs at least 2 points",
                              parameter=f"{parameter}.distance")
    if height.shape != distance.shape:
        raise ModelInputError("a road profile needs one height per distance",
                              parameter=f"{parameter}.height")
    if not np.all(np.isfinite(distance)) or not np.all(np.diff(distance) > 0):
        raise ModelInputError("the profile's distances must be finite and strictly increasing",
                              parameter=f"{parameter}.distance")
    if not np.all(np.isfinite(height)):
        raise ModelInputError("the profile's heights must be finite",
                              parameter=f"{parameter}.height")


def tabulated_profile(distance: Any, table_distance: Any, table_height: Any) -> Any:
    """Height of a tabulated road [m]: linear between points, 0 outside the table.

    Parameters
    ----------
    distance : float or array
        Where to evaluate [m].
    table_distance : array
        Table distances [m], strictly increasing (see :func:`check_table`).
    table_height : array
        Heights at those distances [m], up positive.
    """
    return np.interp(distance, table_distance, table_height, left=0.0, right=0.0)
