"""What a Dask worker loads before its first chunk: ``dask worker --preload
service.jobs.preload``.

Every registered process's module (the evaluation modules its functions live in) and
numpy, which the service otherwise loads on first use: a worker's first chunk then
waits for no import, and two threads of one worker never load numpy at once (Python
3.11's lazy loading is not thread-safe). The scipy modules the chunks use (samples'
and sensitivity's ``qmc``, design's optimisers, comfort's filters) are loaded too.
"""

from __future__ import annotations

import importlib

from service.jobs.processes import PROCESSES
from service.lazy import numpy as np

__all__ = ["MODULES"]

#: The modules loaded: each process's (its functions live in one module, see
#: ``processes.register``), then scipy's that chunks import on first use.
MODULES = sorted({process.chunk.__module__ for process in PROCESSES.values()}) + [
    "scipy.stats", "scipy.optimize", "scipy.signal"]

for _module in MODULES:
    importlib.import_module(_module)
np.ndarray  # noqa: B018 -- numpy loaded now, before any thread uses it
