"""The paper's study: its 90 cases recomputed, with the assumptions they rest on."""

from __future__ import annotations

from functools import lru_cache
from typing import Any

from service.model.paper import STUDY_ASSUMPTIONS, study

__all__ = ["paper_study"]


@lru_cache(maxsize=1)
def paper_study() -> dict[str, Any]:
    """The ``/v1/paper/study`` answer (computed once: it depends on no request)."""
    return {"assumptions": STUDY_ASSUMPTIONS, "cases": study()}
