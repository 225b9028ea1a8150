"""numpy, loaded on first use rather than at import (stdlib ``importlib.util.LazyLoader``).

Importing the service's modules (for a tool, a test, a generated document) then
loads no numpy, the largest part of the import (bench/ measures it). ``from service.lazy
import numpy as np`` gives a module that loads itself the first time one of its
attributes is used. The server loads it in its start-up, before it reports ready
(Python 3.11's lazy loading is not safe against two threads using the module first
at once). Plotting and scipy import numpy normally; by then it is the same module.
"""

from __future__ import annotations

import importlib.util
import sys
from types import ModuleType
from typing import TYPE_CHECKING

__all__ = ["lazy_module", "numpy"]


def lazy_module(name: str) -> ModuleType:
    """``name`` as a module that executes on first attribute access (or as loaded)."""
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.find_spec(name)
    if spec is None or spec.loader is None:
        raise ModuleNotFoundError(name)
    loader = importlib.util.LazyLoader(spec.loader)
    spec.loader = loader
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    loader.exec_module(module)
    return module


if TYPE_CHECKING:
    import numpy
else:
    numpy = lazy_module("numpy")
