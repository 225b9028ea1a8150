"""One way to draw a set of curves to SVG or PNG bytes.

Every public drawing function holds :data:`DRAWING` (see :func:`drawing`): figures
are separate objects, but matplotlib shares state between them (the mathtext
parser, font caches), and that state is not thread-safe: two ride plots drawn at once
in the threadpool failed with a ``ParseException`` on ``10^{-4}``.
"""

from __future__ import annotations

import functools
import io
import threading
from collections.abc import Callable
from typing import TYPE_CHECKING, NamedTuple, ParamSpec, TypeVar

import matplotlib

matplotlib.use("Agg")
matplotlib.rcParams["svg.hashsalt"] = "suspension-attitude"  # stable ids in SVG output
matplotlib.rcParams["svg.fonttype"] = "none"  # text stays text: searchable and small

from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

if TYPE_CHECKING:
    import numpy.typing as npt
    from matplotlib.axes import Axes

__all__ = ["Curve", "DRAWING", "draw", "drawing", "new_figure", "save", "WIDTH_IN",
           "HEIGHT_IN", "DPI"]

WIDTH_IN, HEIGHT_IN, DPI = 7.0, 4.5, 100

#: Held while matplotlib draws: one figure at a time in the process (re-entrant, so
#: that a drawing function may call another).
DRAWING = threading.RLock()

_P = ParamSpec("_P")
_R = TypeVar("_R")


def drawing(function: Callable[_P, _R]) -> Callable[_P, _R]:
    """``function`` run holding :data:`DRAWING`."""

    @functools.wraps(function)
    def locked(*args: _P.args, **kwargs: _P.kwargs) -> _R:
        with DRAWING:
            return function(*args, **kwargs)

    return locked


class Curve(NamedTuple):
    """``(x, y, label)``: arrays and a legend label (or None)."""

    x: npt.ArrayLike
    y: npt.ArrayLike
    label: str | None = None


@drawing
def draw(curves: list[Curve], *, xlabel: str, ylabel: str, title: str, fmt: str = "svg",
         subtitle: str | None = None) -> bytes:
    """Draw ``curves`` with labelled axes, a legend (if labelled) and a title."""
    figure, (axes,) = new_figure()
    for x, y, label in curves:
        axes.plot(x, y, marker="o", markersize=3, label=label)
    axes.set_xlabel(xlabel)
    axes.set_ylabel(ylabel)
    axes.grid(True, alpha=0.3)
    axes.set_title(title, fontsize=11)
    if subtitle:
        figure.text(0.5, 0.005, subtitle, ha="center", va="bottom", fontsize=7, wrap=True)
    if any(label for _, _, label in curves):
        axes.legend(fontsize=8)
    figure.tight_layout(rect=(0, 0.05 if subtitle else 0, 1, 1))
    return save(figure, fmt)


def new_figure(rows: int = 1) -> tuple[Figure, list[Axes]]:
    """A figure of the standard size with ``rows`` stacked axes sharing x."""
    figure = Figure(figsize=(WIDTH_IN, HEIGHT_IN * (1 if rows == 1 else 1.4)), dpi=DPI)
    FigureCanvasAgg(figure)
    axes = figure.subplots(rows, 1, sharex=True, squeeze=False)[:, 0]
    return figure, list(axes)


def save(figure: Figure, fmt: str) -> bytes:
    """The figure as SVG (no timestamp, stable ids) or PNG bytes."""
    buffer = io.BytesIO()
    metadata = {"Date": None} if fmt == "svg" else {}
    figure.savefig(buffer, format=fmt, metadata=metadata)
    return buffer.getvalue()
