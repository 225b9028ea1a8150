"""numpy, loaded on first use rather than at import (stdlib ``importlib.util.LazyLoader``).

The scalar path of a single request needs no numpy until its first array; loading
numpy when the service's modules are imported would add about a sixth to start-up
(see bench/). ``from service.lazy import numpy as np`` gives a module that loads
itself the first time one of its attributes is used. Plotting and scipy, which load
on first use too, import numpy normally; by then it is the same module.
"""

from __future__ import annotations

import importlib.util
import sys
from types import ModuleType

__all__ = ["lazy_module", "numpy"]


def lazy_module(name: str) -> ModuleType:
    """``name`` as a module that executes on first attribute access (or as loaded)."""
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.find_spec(name)
    loader = importlib.util.LazyLoader(spec.loader)
    spec.loader = loader
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    loader.exec_module(module)
    return module


numpy = lazy_module("numpy")
