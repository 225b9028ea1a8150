"""The model's compiled loops (numba), loaded on first use.

:mod:`service.model.whole_car_kernel` (the whole car's plain case),
:mod:`service.model.whole_car_states` (the nonlinear whole car's, built on
:mod:`~service.model.whole_car_newton` and :mod:`~service.model.whole_car_stability`)
and :mod:`service.model.modal_product` (the whole car's ride rows) are compiled the
first time they run, into numba's cache beside their sources, and read from it after:
:func:`warm` does it at a server's start-up (and in the container's build), so that no
request waits for a compiler. Importing this module loads neither numba nor numpy.

Numba's cache is keyed by a function's own source file alone, so a loop that calls
into another module would be read from the cache after that module changed:
:func:`warm` first drops the cached loops of every module older than one it calls.
"""

from __future__ import annotations

from pathlib import Path

__all__ = ["warm"]

#: The modules whose compiled loops call into others' (by file name, without ``.py``).
_CALLS = {"whole_car_stability": ("whole_car_newton",),
          "whole_car_states": ("whole_car_kernel", "whole_car_newton", "whole_car_stability")}


def drop_stale(folder: Path = Path(__file__).parent) -> list[Path]:
    """Delete the cached loops of each module of :data:`_CALLS` that are older than a
    module it calls (numba compiles them again); the files deleted."""
    cache = folder / "__pycache__"
    dropped = []
    for module, calls in _CALLS.items():
        newest = max((folder / f"{name}.py").stat().st_mtime for name in (module, *calls))
        for path in [*cache.glob(f"{module}.*.nbi"), *cache.glob(f"{module}.*.nbc")]:
            try:
                if path.stat().st_mtime < newest:
                    path.unlink()
                    dropped.append(path)
            except OSError:          # gone, or a cache this process may only read
                continue
    return dropped


def warm() -> None:
    """Compile every loop (or read it from the cache)."""
    from .modal_product import warm as ride
    from .whole_car_point import warm as whole_car

    drop_stale()
    whole_car()
    ride()
