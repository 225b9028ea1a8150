"""Admission control: a per-process budget of points in flight.

Heavy routes hold their points (sweep grid points, batch items, column rows, time
samples) while they compute: ``async with admit(request, points): ...``. A request
that does not fit in what is left of the budget waits, first come first served, for
at most ``admission_wait_seconds``, then gets a 503 problem+json with
``Retry-After``. A request at or below :data:`SMALL` points is admitted at once,
whatever is in flight: small work never waits behind big work. A request larger
than the whole budget waits until it can run alone.

The budget's default is sized for the Deployment's memory limit (README, "Sizing
the budget"). ``/metrics`` shows ``admission_points_in_flight``,
``admission_points_budget`` and ``admission_refusals_total``.
"""

from __future__ import annotations

import asyncio
import math
from collections import deque
from contextlib import asynccontextmanager

from fastapi import Request
from prometheus_client import CollectorRegistry, Counter, Gauge

from .problems import ProblemError

__all__ = ["Admission", "admit", "release_after_response", "SMALL", "ITEM_POINTS"]

#: Requests of at most this many points never wait (a steady state, a small sweep).
SMALL = 20_000
#: Points one batch item counts for: measured, a batch item costs about 10 kB in
#: flight (parsed model, dumped dict, its answer), a grid point about 200 B.
ITEM_POINTS = 50
#: Scope key: releases to run once the response has been sent (a streamed answer
#: keeps its arrays until its last block is written).
_DEFERRED = "attitude.admission_releases"


def release_after_response(app):
    """ASGI wrapper: the points a request held are released once ``app`` has sent the
    whole response (or failed), not when the route returns."""

    async def wrapped(scope, receive, send) -> None:
        if scope["type"] != "http":
            await app(scope, receive, send)
            return
        releases: list = []
        scope[_DEFERRED] = releases
        try:
            await app(scope, receive, send)
        finally:
            for release in releases:
                release()

    return wrapped


class Admission:
    """The points budget of one process (one event loop)."""

    def __init__(self, budget: int, wait_seconds: float,
                 registry: CollectorRegistry | None = None) -> None:
        self.budget = budget
        self.wait_seconds = wait_seconds
        self.in_use = 0
        self._waiters: deque[tuple[int, asyncio.Future]] = deque()
        self._gauge = Gauge("admission_points_in_flight", "Points of the requests being "
                            "computed", registry=registry)
        Gauge("admission_points_budget", "Points allowed in flight in this process",
              registry=registry).set(budget)
        self._refusals = Counter("admission_refusals", "Requests refused (503) after "
                                 "waiting for the points budget", registry=registry)

    def _fits(self, cost: int) -> bool:
        return self.in_use + cost <= self.budget

    def _take(self, cost: int) -> None:
        self.in_use += cost
        self._gauge.set(self.in_use)

    def _release(self, cost: int) -> None:
        self.in_use -= cost
        self._gauge.set(self.in_use)
        while self._waiters and self._fits(self._waiters[0][0]):
            waiting, future = self._waiters.popleft()
            if not future.done():
                self._take(waiting)
                future.set_result(None)

    @asynccontextmanager
    async def hold(self, points: int, scope: dict | None = None):
        """Hold ``points`` of the budget for the body of the ``async with`` (and, with
        the ``scope`` of a request under :func:`release_after_response`, until its
        response is sent)."""
        cost = min(max(int(points), 0), self.budget)
        if cost > SMALL and (self._waiters or not self._fits(cost)):
            await self._wait(cost, points)
        else:
            self._take(cost)
        try:
            yield
        finally:
            deferred = scope.get(_DEFERRED) if scope is not None else None
            if deferred is not None:
                deferred.append(lambda: self._release(cost))
            else:
                self._release(cost)

    async def _wait(self, cost: int, points: int) -> None:
        future = asyncio.get_running_loop().create_future()
        entry = (cost, future)
        self._waiters.append(entry)
        try:
            await asyncio.wait_for(asyncio.shield(future), self.wait_seconds)
        except TimeoutError:
            if future.done():           # admitted just as the wait ran out
                return
            future.cancel()
            self._waiters.remove(entry)
            self._release(0)            # those behind it may fit now
            self._refusals.inc()
            retry = max(1, math.ceil(self.wait_seconds))
            raise ProblemError(503, f"the service is busy: {points} points wait for "
                                    f"{self.in_use} of {self.budget} in flight; retry "
                                    f"in {retry} s", headers={"Retry-After": str(retry)}
                               ) from None
        except BaseException:           # the client went away while waiting
            if future.done() and not future.cancelled():
                self._release(cost)
            else:
                future.cancel()
                if entry in self._waiters:
                    self._waiters.remove(entry)
            raise


def admit(request: Request, points: int):
    """``async with admit(request, points):`` hold ``points`` of the process's budget
    (the one of ``request.app``) while computing."""
    return request.app.state.admission.hold(points, request.scope)
