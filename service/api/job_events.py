"""``GET /v1/jobs/{job_id}/events``: a job's progress as server-sent events, and the
caps on the streams open (:class:`EventStreams`). Its route joins the routes of
:mod:`service.api.jobs`'s router, so that the document lists a job's operations in the
order of its life: status, events, results."""

from __future__ import annotations

import asyncio
from collections.abc import AsyncIterator
from typing import TYPE_CHECKING, Any

import orjson
from fastapi import APIRouter, Request
from starlette.responses import Response, StreamingResponse

from schemas import Problem
from service.evaluate.errors import ProblemError

from .auth import OWNER
from .job_status import EVENT_STREAM, StatusDocument, expired, status_document
from .job_store import JOB_ID, in_store, job_of
from .media import TimedStreamingResponse
from .openapi import PROBLEM_MEDIA_TYPE, operation_id, problems, ref

if TYPE_CHECKING:
    from collections.abc import Callable

    from starlette.types import Receive, Scope, Send

    from service.jobs.manager import Manager

__all__ = ["router", "EventStreams", "EVENT_SECONDS", "STREAM_RETRY_SECONDS"]

router = APIRouter(prefix="/v1/jobs", tags=["jobs"], generate_unique_id_function=operation_id)

#: Seconds between two progress events of a running job (the contract: at most 2).
EVENT_SECONDS = 1.0


def _event(name: str, body: StatusDocument) -> bytes:
    return b"event: " + name.encode() + b"\ndata: " + orjson.dumps(body) + b"\n\n"


#: Seconds a client over an event stream limit is asked to wait (streams end when
#: their client leaves or their job ends).
STREAM_RETRY_SECONDS = 10
_ACTIVE = ("accepted", "running")


class EventStreams:
    """The event streams of active jobs open in this process, counted per owner and per
    job, each under its cap. Taken and given back on the event loop alone, with no
    ``await`` between a count's check and its change, so no lock is needed; an owner or
    job whose count falls to zero is forgotten, so the counts hold only open streams."""

    def __init__(self, per_owner: int, per_job: int) -> None:
        self.per_owner = per_owner
        self.per_job = per_job
        self.owners: dict[str, int] = {}
        self.jobs: dict[str, int] = {}

    @property
    def open(self) -> int:
        return sum(self.jobs.values())

    def take(self, owner: str, job_id: str) -> Callable[[], None]:
        """A stream's place, or a 429 ``stream-limit``; the function that gives it back
        (it may be called more than once)."""
        if self.jobs.get(job_id, 0) >= self.per_job:
            raise _stream_limit(f"{self.per_job} event streams open on this job, the most one "
                                "job may have (ATTITUDE_JOB_EVENT_STREAMS_PER_JOB)")
        if self.owners.get(owner, 0) >= self.per_owner:
            raise _stream_limit(f"{self.per_owner} event streams open, the most a key may "
                                "have (ATTITUDE_JOB_EVENT_STREAMS_PER_KEY)")
        self.jobs[job_id] = self.jobs.get(job_id, 0) + 1
        self.owners[owner] = self.owners.get(owner, 0) + 1
        taken = True

        def give_back() -> None:
            nonlocal taken
            if taken:
                taken = False
                for counts, name in ((self.jobs, job_id), (self.owners, owner)):
                    counts[name] -= 1
                    if not counts[name]:
                        del counts[name]
        return give_back


def _stream_limit(detail: str) -> ProblemError:
    return ProblemError(429, detail + ": close one, or poll the job's status",
                        headers={"Retry-After": str(STREAM_RETRY_SECONDS)},
                        kind="stream-limit")


class _EventStream(TimedStreamingResponse):
    """An event stream that gives its place back however it ends: the events over,
    the client gone, a write timed out, or the stream cancelled before its first
    event (when its generator's own ``finally`` would never run)."""

    def __init__(self, events: AsyncIterator[bytes], give_back: Callable[[], None]) -> None:
        super().__init__(events, media_type=EVENT_STREAM, headers={"X-Accel-Buffering": "no"})
        self.give_back = give_back

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        try:
            await super().__call__(scope, receive, send)
        finally:
            self.give_back()
            await self.body_iterator.aclose()  # type: ignore[attr-defined]  # a generator


async def _current(manager: Manager, job_id: str, owner: str) -> StatusDocument | None:
    """The job's status document, or None when it is gone or its store is away; the
    record itself (which holds the job's request) is not kept."""
    try:
        job = await in_store(manager.store.get, job_id, owner)
    except ProblemError:      # the store is away: the stream ends, to be asked again
        return None
    return None if job is None or expired(job, manager) else status_document(job, manager)


async def _events(manager: Manager, job_id: str, owner: str, body: StatusDocument,
                  seconds: float, give_back: Callable[[], None]) -> AsyncIterator[bytes]:
    """Progress events of an active job until it ends or ``seconds`` have passed. A
    stream holds its job's id and one status document, never a record or results."""
    loop = asyncio.get_running_loop()
    deadline = loop.time() + seconds
    try:
        yield _event("progress", body)
        while True:
            await asyncio.sleep(max(0.0, min(EVENT_SECONDS, deadline - loop.time())))
            current = await _current(manager, job_id, owner)
            if current is None:
                return
            if current["status"] not in _ACTIVE:
                yield _event("status", current)
                return
            if loop.time() >= deadline:
                yield _event("timeout", current)
                return
            yield _event("progress", current)
    finally:
        give_back()


async def _once(body: StatusDocument) -> AsyncIterator[bytes]:
    yield _event("status", body)


_STREAM_LIMIT_RESPONSE: dict[int | str, dict[str, Any]] = {429: {
    "description": "Too many event streams open on the job "
                   "(ATTITUDE_JOB_EVENT_STREAMS_PER_JOB) or by the key "
                   "(ATTITUDE_JOB_EVENT_STREAMS_PER_KEY), named in the detail",
    "content": {PROBLEM_MEDIA_TYPE: {"schema": ref(Problem)}},
    "headers": {"Retry-After": {"description": "Seconds to wait before opening a stream "
                                               "again",
                                "schema": {"type": "integer", "minimum": 1}}}}}


@router.get("/{job_id}/events", summary="A job's progress as server-sent events",
            response_class=StreamingResponse,
            responses={200: {"description": "progress events, then the final status",
                             "content": {EVENT_STREAM: {"schema": {"type": "string"}}}},
                       **problems(404), **_STREAM_LIMIT_RESPONSE}, openapi_extra=JOB_ID)
async def job_events(request: Request) -> Response:
    """`event: progress` with the status at least every 2 s while the job is accepted
    or running, then `event: status` with its final status, and the stream ends; or,
    past `ATTITUDE_JOB_EVENT_STREAM_SECONDS`, `event: timeout` with its status.
    Streams of active jobs are capped per job and per key (429 `stream-limit`)."""
    manager, job = await job_of(request)
    body = status_document(job, manager)
    if job.status not in _ACTIVE:
        return TimedStreamingResponse(_once(body), media_type=EVENT_STREAM,
                                      headers={"X-Accel-Buffering": "no"})
    owner = request.scope.get(OWNER, "")
    streams: EventStreams = request.app.state.event_streams
    give_back = streams.take(owner, job.id)
    seconds = request.app.state.settings.job_event_stream_seconds
    return _EventStream(_events(manager, job.id, owner, body, seconds, give_back), give_back)
