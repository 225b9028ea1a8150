"""Bounded, cancellable work: the one object a long computation checks.

A computation that may run long (an integration, a sweep in chunks, a batch, a design
search) calls :func:`check` at its natural steps: in an integrator's right-hand side,
between the chunks of a column evaluation. The caller that starts the work sets its
bounds with :func:`bounded` (a deadline, a cap on evaluations, a cancellation flag);
with none set, :func:`check` only counts.

The bounds travel in a :class:`contextvars.ContextVar`, so that the physics needs no
extra argument on every function and knows nothing of who asked for the work (an HTTP
request whose client may leave, a job that may be dismissed). ``anyio.to_thread`` and
``asyncio.to_thread`` copy the context into the worker thread, so a bound set around
the call reaches the thread.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import dataclass, field

__all__ = ["Work", "WorkCancelled", "WorkLimitExceeded", "bounded", "check", "current"]


class WorkCancelled(Exception):
    """The work was stopped by its caller (the client left, the job was dismissed)."""


class WorkLimitExceeded(Exception):
    """The work ran past its deadline or its evaluation cap.

    ``limit`` is ``"deadline"`` or ``"evaluations"``; ``value`` the bound that was
    passed (seconds, or a count).
    """

    def __init__(self, limit: str, value: float, message: str) -> None:
        super().__init__(message)
        self.limit = limit
        self.value = value


@dataclass
class Work:
    """The bounds of one piece of work and what it has used so far.

    deadline : float or None
        ``time.monotonic()`` past which :meth:`check` raises [s].
    max_evaluations : int or None
        Cap on the evaluations counted by :meth:`check` (right-hand side calls,
        events, points).
    cancelled : threading.Event or None
        Set by the caller to stop the work; :meth:`check` then raises
        :class:`WorkCancelled`.
    """

    deadline: float | None = None
    max_evaluations: int | None = None
    cancelled: threading.Event | None = None
    evaluations: int = field(default=0)
    seconds: float = field(default=0.0)

    def check(self, evaluations: int = 1) -> None:
        """Count ``evaluations`` and raise if a bound is passed."""
        self.evaluations += evaluations
        if self.cancelled is not None and self.cancelled.is_set():
            raise WorkCancelled("the work was cancelled")
        if self.max_evaluations is not None and self.evaluations > self.max_evaluations:
            raise WorkLimitExceeded(
                "evaluations", self.max_evaluations,
                f"the computation needs more than {self.max_evaluations} evaluations")
        if self.deadline is not None and time.monotonic() > self.deadline:
            raise WorkLimitExceeded(
                "deadline", self.seconds,
                f"the computation takes longer than its limit of {self.seconds:g} s")


_CURRENT: ContextVar[Work | None] = ContextVar("attitude_work", default=None)


def current() -> Work:
    """The work being done in this context (an unbounded one when none was set)."""
    work = _CURRENT.get()
    if work is None:
        work = Work()
        _CURRENT.set(work)
    return work


def check(evaluations: int = 1) -> None:
    """Count ``evaluations`` against the current work's bounds; raise past them."""
    work = _CURRENT.get()
    if work is not None:
        work.check(evaluations)


@contextmanager
def bounded(seconds: float | None = None, max_evaluations: int | None = None,
            cancelled: threading.Event | None = None) -> Iterator[Work]:
    """Run the body of the ``with`` under new bounds (``seconds`` from now)."""
    deadline = None if seconds is None else time.monotonic() + seconds
    work = Work(deadline=deadline, max_evaluations=max_evaluations, cancelled=cancelled,
                seconds=seconds or 0.0)
    token = _CURRENT.set(work)
    try:
        yield work
    finally:
        _CURRENT.reset(token)
