"""Admission control and bounded work: what a request costs, and where it runs.

Heavy routes estimate the memory their work holds (:func:`column_cost` and the other
estimators below, in bytes, from the sizes that drive it: grid points or rows,
answer columns and format, curve breakpoints, samples, the ride's own grid), then
run it with :func:`compute`::

    return await compute(request, cost, function, *args)

which holds ``cost`` bytes of the process's budget until the answer is sent, and
runs ``function`` under the request's deadline, evaluation cap and cancellation
(:mod:`service.model.work`): on the event loop when the estimate is at most
:data:`INLINE_BYTES` (work shorter than a trip to the threadpool), else there, with
the client's disconnect watched meanwhile so that work whose client left stops at
its next :func:`service.model.work.check`.

A request that does not fit in what is left of the budget waits, first come first
served, for at most ``admission_wait_seconds``, then gets a 503 problem+json with
``Retry-After``. A request of at most :data:`SMALL` bytes is admitted at once,
whatever is in flight: small work never waits behind big work. A request larger
than the whole budget waits until it can run alone.

The budget's default and the costs are measured (README, "Sizing the budget"):
``/metrics`` shows ``admission_bytes_in_flight``, ``admission_bytes_budget`` and
``admission_refusals_total``.
"""

from __future__ import annotations

import asyncio
import math
import threading
from collections import deque
from collections.abc import AsyncIterator, Callable
from contextlib import AbstractAsyncContextManager, asynccontextmanager
from typing import TYPE_CHECKING, Protocol, TypeVar, TypeVarTuple

from anyio import to_thread
from fastapi import Request
from pydantic import BaseModel
from starlette.types import Scope

from service.evaluate.columns import chunk_points, table_elements
from service.evaluate.errors import ProblemError
from service.model import work

from .media import CSV, NPZ

if TYPE_CHECKING:
    from prometheus_client import CollectorRegistry, Counter, Gauge

__all__ = ["Admission", "admit", "compute", "run_bounded", "defer_releases", "column_cost",
           "batch_cost", "response_cost", "ride_cost", "design_cost", "plot_cost",
           "table_elements", "base_elements", "SMALL", "INLINE_BYTES", "MiB"]

MiB = 2**20
#: Requests estimated at most this never wait for the budget (a steady state, a
#: small sweep).
SMALL = 4 * MiB
#: Work estimated at most this runs on the event loop: a 2 000-point linear sweep
#: or a single steady state with short curves, work too short to hand to a thread.
INLINE_BYTES = 512 * 1024

# The measured costs (README, "Sizing the budget"; scripts/measure_costs.py): the
# peak of the process tree over its idle size, per unit, rounded up.
#: Bytes per answer column and point, by format: the float64 column (8 B), its
#: temporaries and what the format holds at once (npz writes the whole archive in
#: memory, then copies it; CSV and long JSON are streamed block by block).
PER_COLUMN = {"application/json": 10, CSV: 17, NPZ: 18}
#: Bytes per point of a chunk for the model's working arrays (the parameters as
#: columns, the result before the outputs are picked).
PER_CHUNK_POINT = 600
#: Bytes per point of a chunk and per curve breakpoint (the vectorized
#: equilibrium's point-by-breakpoint arrays).
PER_BREAKPOINT = 120
#: Bytes per batch item: its parsed model and dumped dict (the answer's columns are
#: charged as a column request's).
PER_ITEM = 14_000
#: Bytes per time sample and series of a time response (the answer's arrays, the
#: integrator's dense output and the JSON text).
PER_SAMPLE_SERIES = 64
#: Bytes per point of a random road (its table, spectrum and phases, the heights
#: met by each wheel).
PER_ROAD_POINT = 128
#: Bytes per number of a request given as a JSON array (a column request's rows):
#: a Python float and its list slot, parsed and dumped.
PER_LIST_NUMBER = 40
#: Series of a time response: time, bounce, pitch, their accelerations and each
#: axle's deflections, wheels and tyre loads.
RESPONSE_SERIES = 21
#: Bytes per point of the ride's internal grid and per output series (complex
#: responses, PSD weights, the weighted power, the comfort weightings).
PER_RIDE_POINT_SERIES = 1_024
#: Bytes a plot holds while drawing, besides its data (matplotlib's figure and
#: renderer, the PNG buffer).
PLOT_BYTES = 48 * MiB
#: The bytes every heavy request is charged at least (its body, parsed).
FLOOR = 256 * 1024


T = TypeVar("T")
Ts = TypeVarTuple("Ts")


class Study(Protocol):
    """A study request: a base request (a pydantic model) varied by the study."""

    @property
    def base(self) -> BaseModel: ...


def base_elements(body: Study) -> int:
    """:func:`table_elements` of a study request's ``base`` (a pydantic model)."""
    return table_elements(body.base.model_dump())


def column_cost(points: int, columns: int, breakpoints: int, media_type: str) -> int:
    """Bytes held by a column evaluation of ``points`` (grid points, rows) answering
    ``columns`` columns in ``media_type``, with ``breakpoints`` curve breakpoints in
    the request: the answer per point and column, the model's arrays per point of one
    chunk."""
    chunk = min(points, chunk_points(breakpoints))
    per_column = PER_COLUMN.get(media_type, max(PER_COLUMN.values()))
    return (FLOOR + points * columns * per_column
            + chunk * (PER_CHUNK_POINT + breakpoints * PER_BREAKPOINT))


def batch_cost(items: int, columns: int, breakpoints: int) -> int:
    """Bytes held by a batch of ``items`` with ``breakpoints`` in its largest item."""
    return items * PER_ITEM + column_cost(items, columns, breakpoints, "application/json")


def response_cost(samples: int, road_samples: int, breakpoints: int) -> int:
    """Bytes held by a time response of ``samples`` samples on a road of
    ``road_samples`` points, with ``breakpoints`` curve breakpoints."""
    return (FLOOR + samples * RESPONSE_SERIES * PER_SAMPLE_SERIES
            + road_samples * PER_ROAD_POINT + breakpoints * PER_BREAKPOINT)


def ride_cost(grid: int, frequencies: int, seats: int) -> int:
    """Bytes held by a ride: its internal rms grid and its answered frequency grid,
    each with the body, suspension and tyre series and one per seat."""
    series = 6 + seats
    return FLOOR + (grid + frequencies) * series * PER_RIDE_POINT_SERIES


def design_cost(batch_points: int, breakpoints: int) -> int:
    """Bytes held by a design search evaluating at most ``batch_points`` points at
    once."""
    return column_cost(batch_points, 8, breakpoints, "application/json")


def plot_cost(points: int, breakpoints: int) -> int:
    """Bytes held by a sweep plot of ``points`` points."""
    return PLOT_BYTES + column_cost(points, 4, breakpoints, "application/json")


#: Scope key: releases to run once the response has been sent (a streamed answer
#: keeps its arrays until its last block is written).
_DEFERRED = "attitude.admission_releases"


def defer_releases(scope: Scope) -> list[Callable[[], None]]:
    """The list of releases to run once the response to the HTTP request ``scope`` has
    been sent (or failed), not when its route returns: the edge
    (:class:`service.api.telemetry.Telemetry`) runs them after the whole exchange."""
    releases: list[Callable[[], None]] = []
    scope[_DEFERRED] = releases
    return releases


class Admission:
    """The memory budget of one process (one event loop) [B]."""

    def __init__(self, budget: int, wait_seconds: float,
                 registry: CollectorRegistry | None = None) -> None:
        self.budget = budget
        self.wait_seconds = wait_seconds
        self.in_use = 0
        self._waiters: deque[tuple[int, asyncio.Future[None]]] = deque()
        self._gauge: Gauge | None = None
        self._refusals: Counter | None = None
        if registry is not None:
            self.register(registry)

    def register(self, registry: CollectorRegistry) -> None:
        """Its metrics in ``registry``: bytes in flight and budget, refusals."""
        from prometheus_client import Counter, Gauge

        self._gauge = Gauge("admission_bytes_in_flight", "Estimated bytes of the requests "
                            "being computed or sent", registry=registry)
        self._gauge.set(self.in_use)
        Gauge("admission_bytes_budget", "Estimated bytes allowed in flight in this process",
              registry=registry).set(self.budget)
        self._refusals = Counter("admission_refusals", "Requests refused (503) after "
                                 "waiting for the budget", registry=registry)

    def _fits(self, cost: int) -> bool:
        return self.in_use + cost <= self.budget

    def _take(self, cost: int) -> None:
        self.in_use += cost
        if self._gauge is not None:
            self._gauge.set(self.in_use)

    def _release(self, cost: int) -> None:
        self.in_use -= cost
        if self._gauge is not None:
            self._gauge.set(self.in_use)
        while self._waiters and self._fits(self._waiters[0][0]):
            waiting, future = self._waiters.popleft()
            if not future.done():
                self._take(waiting)
                future.set_result(None)

    @asynccontextmanager
    async def hold(self, cost: int, scope: Scope | None = None) -> AsyncIterator[None]:
        """Hold ``cost`` bytes of the budget for the body of the ``async with`` (and,
        with the ``scope`` of a request under :func:`defer_releases`, until its
        response is sent)."""
        held = min(max(int(cost), 0), self.budget)
        if held > SMALL and (self._waiters or not self._fits(held)):
            await self._wait(held, cost)
        else:
            self._take(held)
        try:
            yield
        finally:
            deferred = scope.get(_DEFERRED) if scope is not None else None
            if deferred is not None:
                deferred.append(lambda: self._release(held))
            else:
                self._release(held)

    async def _wait(self, held: int, cost: int) -> None:
        future = asyncio.get_running_loop().create_future()
        entry = (held, future)
        self._waiters.append(entry)
        try:
            await asyncio.wait_for(asyncio.shield(future), self.wait_seconds)
        except TimeoutError:
            if future.done():           # admitted just as the wait ran out
                return
            future.cancel()
            self._waiters.remove(entry)
            self._release(0)            # those behind it may fit now
            if self._refusals is not None:
                self._refusals.inc()
            retry = max(1, math.ceil(self.wait_seconds))
            raise ProblemError(
                503, f"the service is busy: this request needs about {_mib(cost)} of "
                     f"memory, {_mib(self.in_use)} of {_mib(self.budget)} are in use; "
                     f"retry in {retry} s", headers={"Retry-After": str(retry)}) from None
        except BaseException:           # the client went away while waiting
            if future.done() and not future.cancelled():
                self._release(held)
            else:
                future.cancel()
                if entry in self._waiters:
                    self._waiters.remove(entry)
            raise


def _mib(size: int) -> str:
    return f"{math.ceil(size / MiB)} MiB"


def admit(request: Request, cost: int) -> AbstractAsyncContextManager[None]:
    """``async with admit(request, cost):`` hold ``cost`` bytes of the process's
    budget (the one of ``request.app``) while computing and sending."""
    admission: Admission = request.app.state.admission
    return admission.hold(cost, request.scope)


async def _watch_disconnect(request: Request, cancelled: threading.Event) -> None:
    """Set ``cancelled`` when the client of ``request`` goes away (its body has been
    read: what ``receive`` gives now is the disconnect)."""
    while True:
        message = await request.receive()
        if message["type"] == "http.disconnect":
            cancelled.set()
            return


async def run_bounded(request: Request, function: Callable[[*Ts], T], *args: *Ts,
                      inline: bool = False) -> T:
    """``function(*args)`` under the request's deadline and evaluation cap, stopped
    (:class:`service.model.work.WorkCancelled`) once its client has gone; on the event
    loop if ``inline``, else in the threadpool."""
    settings = request.app.state.settings
    cancelled = threading.Event()

    def bounded() -> T:
        with work.bounded(seconds=settings.request_deadline_seconds,
                          max_evaluations=settings.work_max_evaluations,
                          cancelled=cancelled):
            return function(*args)

    if inline:
        return bounded()
    watcher = asyncio.ensure_future(_watch_disconnect(request, cancelled))
    try:
        return await to_thread.run_sync(bounded)
    finally:
        watcher.cancel()


async def compute(request: Request, cost: int, function: Callable[[*Ts], T], *args: *Ts) -> T:
    """``function(*args)`` holding ``cost`` bytes of the budget until the answer is
    sent, bounded, where its cost says (see the module's description)."""
    async with admit(request, cost):
        return await run_bounded(request, function, *args, inline=cost <= INLINE_BYTES)
