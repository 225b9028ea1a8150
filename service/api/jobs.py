"""``/v1/jobs``: long studies run as jobs, and the ``Prefer: respond-async`` hook of the
study routes (:func:`respond_async`). Thin: the jobs themselves are :mod:`service.jobs`.

A job store that cannot be read or written is a 503 with ``Retry-After``
(:func:`_store`), and :func:`store_ready` tells ``/readyz``. A submission over one of
its key's quotas is a 429 naming the quota (:func:`_store` too); every operation that
offers ``Prefer: respond-async`` documents it (:func:`install`). A job past its
expiry is gone (404) even before the watch thread has deleted it.
"""

from __future__ import annotations

import asyncio
import contextlib
import math
import re
import time
from collections.abc import AsyncIterator, Iterator
from typing import TYPE_CHECKING, Any, NotRequired, TypedDict, TypeVar, TypeVarTuple

import orjson
from anyio import to_thread
from fastapi import APIRouter, FastAPI, Request
from pydantic import BaseModel
from starlette.responses import Response, StreamingResponse

from schemas import Problem
from schemas.jobs import JobList, JobStatus
from service.evaluate.errors import ProblemError, invalid

from .auth import OWNER
from .media import (
    CSV,
    JSON,
    NPZ,
    TimedStreamingResponse,
    acceptable,
    json_response,
    negotiate,
)
from .openapi import PROBLEM_MEDIA_TYPE, binary, operation_id, path_parameter, problems, ref

if TYPE_CHECKING:
    from collections.abc import Awaitable, Callable, Generator

    from prometheus_client.metrics_core import Metric
    from starlette.types import Receive, Scope, Send

    from service.jobs.manager import Manager
    from service.jobs.table import View

__all__ = ["router", "respond_async", "prefers_async", "install", "start", "stop",
           "store_ready", "PARQUET", "EVENT_SECONDS"]

router = APIRouter(prefix="/v1/jobs", tags=["jobs"], generate_unique_id_function=operation_id)

DOCUMENTED = (JobStatus, JobList)

PARQUET = "application/vnd.apache.parquet"
EVENT_STREAM = "text/event-stream"
#: Seconds between two progress events of a running job (the contract: at most 2).
EVENT_SECONDS = 1.0
#: A token of RFC 9110 (the name of a preference).
_TOKEN = re.compile(r"^[!#$%&'*+\-.^_`|~0-9A-Za-z]+$")
_STATUSES = ("accepted", "running", "successful", "failed", "dismissed")


# --- the hook of the study routes -------------------------------------------------------

def prefers_async(request: Request) -> bool:
    """Whether the request's ``Prefer`` headers (RFC 7240) ask for ``respond-async``.

    Other preferences are ignored, as RFC 7240 asks; a header that is not a list of
    preferences, or ``respond-async`` given a value, is a 400."""
    wanted = False
    for header in request.headers.getlist("prefer"):
        for part in header.split(","):
            part = part.strip()
            if not part:
                continue
            preference = part.split(";", 1)[0]
            name, equals, value = (s.strip() for s in preference.partition("="))
            if not _TOKEN.match(name):
                raise ProblemError(400, f"the Prefer header is not a list of preferences "
                                        f"(RFC 7240): {part[:64]!r}", kind="bad-header")
            if name.lower() == "respond-async":
                if equals:
                    raise ProblemError(400, "the preference respond-async takes no value",
                                       kind="bad-header")
                wanted = True
    return wanted


async def respond_async(request: Request, process_id: str, body: BaseModel) -> Response | None:
    """None without ``Prefer: respond-async``; else the job of ``body`` (validated as
    the synchronous route validates it, before the job exists): 201 with its status."""
    if not prefers_async(request):
        return None
    from service.jobs.processes import process

    manager = await _manager(request.app)
    settings = request.app.state.settings
    spec, points = await to_thread.run_sync(process(process_id).prepare_spec, body, settings)
    owner = request.scope.get(OWNER, "")
    job = await _store(manager.create, process_id, owner, spec, points, request.url.path)
    headers = {"Location": f"/v1/jobs/{job.id}", "Preference-Applied": "respond-async"}
    return Response(orjson.dumps(_status(job, manager)), status_code=201,
                    media_type="application/json", headers=headers)


# --- the manager of the app -------------------------------------------------------------

#: The 429 of a submission over its key's quotas, as an operation's ``responses``.
QUOTA_RESPONSE: dict[int | str, dict[str, Any]] = {429: {
    "description": "Over one of the key's job quotas (Prefer: respond-async): "
                   "ATTITUDE_JOB_MAX_ACTIVE, ATTITUDE_JOB_MAX_STORED or "
                   "ATTITUDE_JOB_MAX_BYTES, named in the detail",
    "content": {PROBLEM_MEDIA_TYPE: {"schema": ref(Problem)}},
    "headers": {"Retry-After": {
        "description": "Seconds to wait before submitting again (sent for the quota of "
                       "active jobs, which ending jobs free; the others need jobs "
                       "dismissed)", "schema": {"type": "integer", "minimum": 1}}}}}


def install(app: FastAPI) -> None:
    """The app's jobs: made on start-up or on first use; their figures on /metrics; the
    429 of the quotas in the document of every operation that runs a job under
    ``Prefer: respond-async`` (its description says so, or it is a byte form of one
    that does)."""
    from fastapi.routing import APIRoute

    app.state.jobs = None
    app.state.jobs_lock = asyncio.Lock()
    settings = app.state.settings
    app.state.event_streams = EventStreams(settings.job_event_streams_per_key,
                                           settings.job_event_streams_per_job)
    app.state.metrics.on_registry(lambda registry: registry.register(_Collector(app)))
    routes = [route for route in app.routes if isinstance(route, APIRoute)]
    studies = {route.path for route in routes if "respond-async" in (route.description or "")}
    # a study's byte forms (/csv, /npz, /parquet) run the same job under the preference
    forms = {f"{path}/{form}" for path in studies for form in ("csv", "npz", "parquet")}
    for route in routes:
        if route.path in studies | forms and "POST" in (route.methods or ()):
            route.responses.update(QUOTA_RESPONSE)


async def _manager(app: FastAPI) -> Manager:
    if app.state.jobs is None:
        async with app.state.jobs_lock:
            if app.state.jobs is None:
                from service.jobs.manager import Manager

                manager = await _store(Manager, app.state.settings)
                await to_thread.run_sync(manager.start)
                app.state.jobs = manager
    jobs: Manager = app.state.jobs
    return jobs


def _unavailable(detail: str) -> ProblemError:
    from service.jobs.store_faults import RETRY_SECONDS

    return ProblemError(503, detail, headers={"Retry-After": str(RETRY_SECONDS)},
                        kind="store-unavailable")


_T = TypeVar("_T")
_Ts = TypeVarTuple("_Ts")


async def _store(function: Callable[[*_Ts], _T], *args: *_Ts) -> _T:
    """``function(*args)`` off the event loop; a job store that cannot be read or
    written is a 503 that says so, with ``Retry-After``."""
    from service.jobs.quotas import QuotaExceeded
    from service.jobs.store_faults import StoreUnavailable

    try:
        return await to_thread.run_sync(function, *args)
    except StoreUnavailable as error:
        raise _unavailable(error.detail) from None
    except QuotaExceeded as error:
        headers = ({"Retry-After": str(error.retry_after)} if error.retry_after is not None
                   else None)
        raise ProblemError(429, error.detail, headers=headers, kind="job-quota") from None


async def store_ready(app: FastAPI) -> bool:
    """Whether the job store can be read and written (a probe reused for a second:
    :meth:`service.jobs.records.Store.probe`). While the jobs start, ready; when they
    could not start, they are started again, at most once a probe's time."""
    from service.jobs.records import PROBE_SECONDS

    manager = app.state.jobs
    if manager is None:
        starting = getattr(app.state, "jobs_starting", None)
        if starting is None or not starting.done() or (
                not starting.cancelled() and starting.exception() is None):
            return True
        now = asyncio.get_running_loop().time()
        if now - getattr(app.state, "jobs_retried", -PROBE_SECONDS) < PROBE_SECONDS:
            return False
        app.state.jobs_retried = now
        try:
            manager = await _manager(app)
        except Exception:
            return False
    store = manager.store
    problem = store.probe() if store.probed() else await to_thread.run_sync(store.probe)
    return problem is None


async def start(app: FastAPI) -> None:
    """Start the manager beside the server's start-up, not in its way: it imports the
    database and Parquet libraries and takes over the jobs of a process that died. A
    job request in the meantime waits for it."""
    app.state.jobs_starting = asyncio.get_running_loop().create_task(_manager(app))


async def stop(app: FastAPI) -> None:
    starting = getattr(app.state, "jobs_starting", None)
    if starting is not None:
        with contextlib.suppress(Exception):
            await starting
    if app.state.jobs is not None:
        await to_thread.run_sync(app.state.jobs.stop)
        app.state.jobs = None


#: Upper bounds of the buckets of ``job_owner_jobs``: owners by their stored jobs.
OWNER_BUCKETS = (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000)


class _Collector:
    """``jobs{status}``, ``job_bytes{status}``, ``job_owner_jobs`` (a histogram of the
    owners' stored jobs: how many owners have how many, never who),
    ``job_expired_total``, ``job_chunks_done_total``, ``job_points_per_second``,
    ``job_queue_length``, ``job_event_streams``."""

    def __init__(self, app: FastAPI) -> None:
        self.app = app

    def describe(self) -> list[Metric]:
        return []

    def collect(self) -> Iterator[Metric]:
        from prometheus_client.core import (
            CounterMetricFamily,
            GaugeMetricFamily,
            HistogramMetricFamily,
        )

        from service.jobs.store_faults import StoreUnavailable

        manager: Manager | None = self.app.state.jobs
        jobs = GaugeMetricFamily("jobs", "Jobs by status, in the database shared by the "
                                         "service's processes", labels=["status"])
        try:
            counts = (manager.store.counts() if manager is not None
                      else dict.fromkeys(_STATUSES, 0))
        except StoreUnavailable:          # unknown while the store is away: not reported
            counts = {}
        for status, count in counts.items():
            jobs.add_metric([status], count)
        yield jobs
        stored = GaugeMetricFamily("job_bytes", "Bytes of job results stored, by status "
                                                "(written so far, for running jobs)",
                                   labels=["status"])
        owners = HistogramMetricFamily("job_owner_jobs", "Owners (API keys; without keys "
                                       "the one anonymous owner) by their stored jobs")
        try:
            sizes = (manager.store.bytes_by_status() if manager is not None
                     else dict.fromkeys(_STATUSES, 0))
            per_owner = manager.store.jobs_per_owner() if manager is not None else []
        except StoreUnavailable:
            sizes, per_owner = {}, None
        for status, size in sizes.items():
            stored.add_metric([status], size)
        yield stored
        if per_owner is not None:
            buckets = [(str(float(bound)), sum(count <= bound for count in per_owner))
                       for bound in OWNER_BUCKETS]
            owners.add_metric([], [*buckets, ("+Inf", len(per_owner))], sum(per_owner))
        yield owners
        yield CounterMetricFamily("job_expired", "Expired jobs (records and results) deleted "
                                                 "by this process",
                                  value=manager.expired if manager else 0)
        yield CounterMetricFamily("job_chunks_done", "Job chunks computed and written by "
                                                     "this process",
                                  value=manager.chunks_done if manager else 0)
        yield GaugeMetricFamily("job_points_per_second", "Job points computed and written "
                                "per second by this process, over the last 10 s",
                                value=manager.points_per_second() if manager else 0.0)
        yield GaugeMetricFamily("job_queue_length", "Jobs accepted by this process and "
                                "waiting for a runner", value=manager.queue_length()
                                if manager else 0)
        yield GaugeMetricFamily("job_event_streams", "Event streams of active jobs open on "
                                "this process", value=self.app.state.event_streams.open)


# --- status documents -------------------------------------------------------------------

class _Link(TypedDict):
    href: str
    rel: str
    type: str
    title: NotRequired[str]


class _Count(TypedDict):
    done: int
    total: int


class _Status(TypedDict):
    """A job's status document (:class:`schemas.jobs.JobStatus`)."""

    jobID: str
    processID: str
    type: str
    status: str
    message: str
    progress: int
    points: _Count
    chunks: _Count
    created: str | None
    started: str | None
    finished: str | None
    updated: str | None
    links: list[_Link]
    expires: NotRequired[str | None]
    problem: NotRequired[dict[str, Any]]


_RESULT_TYPES = {"columns": (JSON, CSV, NPZ, PARQUET), "document": (JSON,)}
#: The path segment of each byte form's own results operation.
_RESULT_FORMS = {CSV: "csv", NPZ: "npz", PARQUET: "parquet"}


def _status(job: View, manager: Manager) -> _Status:
    from service.jobs.records import rfc3339

    base = f"/v1/jobs/{job.id}"
    done = job.points_total if job.status == "successful" else job.points_done
    progress = 100 if job.status == "successful" else (
        math.floor(100 * done / job.points_total) if job.points_total else 0)
    links: list[_Link] = [{"href": base, "rel": "self", "type": JSON, "title": "This status"},
             {"href": base + "/events", "rel": "monitor", "type": EVENT_STREAM,
              "title": "Progress events"}]
    for index, media_type in enumerate(_RESULT_TYPES[job.kind]):
        suffix = "" if index == 0 else "/" + _RESULT_FORMS[media_type]
        links.append({"href": base + "/results" + suffix,
                      "rel": "results" if index == 0 else "alternate",
                      "type": media_type, "title": "The results"})
    body: _Status = {"jobID": job.id, "processID": job.process_id, "type": "process",
            "status": job.status, "message": job.message, "progress": min(progress, 100),
            "points": {"done": done, "total": job.points_total},
            "chunks": {"done": job.chunks_total if job.status == "successful"
                       else job.chunks_done, "total": job.chunks_total},
            "created": rfc3339(job.created), "started": rfc3339(job.started),
            "finished": rfc3339(job.finished), "updated": rfc3339(job.updated),
            "links": links}
    expires = manager.expires(job)
    if expires is not None:
        body["expires"] = rfc3339(expires)
    if job.problem:
        body["problem"] = orjson.loads(job.problem)
    return body


async def _job(request: Request) -> tuple[Manager, View]:
    manager = await _manager(request.app)
    job_id = request.path_params["job_id"]
    job = await _store(manager.store.get, job_id, request.scope.get(OWNER, ""))
    if job is None or _expired(job, manager):
        raise ProblemError(404, f"no job {job_id[:64]!r}")
    return manager, job


def _expired(job: View, manager: Manager) -> bool:
    """Whether the job is past its expiry (to be deleted at the next sweep)."""
    expires = manager.expires(job)
    return expires is not None and expires <= time.time()


_JOB_ID = path_parameter("job_id", {"type": "string"}, "The job's id")
_STATUS_RESPONSE: dict[int | str, dict[str, Any]] = {200: {"description": "The job's status",
                          "content": {"application/json": {"schema": ref(JobStatus)}}}}


@router.get("", summary="The caller's jobs, newest first",
            responses={200: {"description": "The jobs", "content": {
                "application/json": {"schema": ref(JobList)}}}, **problems(422)},
            openapi_extra={"parameters": [
                {"name": "status", "in": "query", "required": False,
                 "schema": {"type": "string", "enum": list(_STATUSES)},
                 "description": "Only jobs in this status"},
                {"name": "limit", "in": "query", "required": False,
                 "schema": {"type": "integer", "minimum": 1, "maximum": 1000, "default": 100},
                 "description": "Most jobs listed"}]})
async def list_jobs(request: Request) -> Response:
    """The jobs made with the caller's key (`?status=`, `?limit=`)."""
    status = request.query_params.get("status")
    if status is not None and status not in _STATUSES:
        raise invalid(["status"], f"status must be one of {', '.join(_STATUSES)}",
                      where="query")
    text = request.query_params.get("limit", "100")
    if not text.isdigit() or not 1 <= int(text) <= 1000:
        raise invalid(["limit"], "limit must be an integer from 1 to 1000", where="query")
    manager = await _manager(request.app)
    jobs = await _store(manager.store.owned, request.scope.get(OWNER, ""), status, int(text))
    return json_response({"jobs": [_status(job, manager) for job in jobs
                                   if not _expired(job, manager)],
                          "links": [{"href": "/v1/jobs", "rel": "self", "type": JSON}]})


@router.get("/{job_id}", summary="A job's status", responses={**_STATUS_RESPONSE,
                                                                **problems(404)},
            openapi_extra=_JOB_ID)
async def job_status(request: Request) -> Response:
    """Status, progress, times and links of a job (OGC API - Processes statusInfo)."""
    manager, job = await _job(request)
    return json_response(_status(job, manager))


def _event(name: str, body: _Status) -> bytes:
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


async def _current(manager: Manager, job_id: str, owner: str) -> _Status | None:
    """The job's status document, or None when it is gone or its store is away; the
    record itself (which holds the job's request) is not kept."""
    try:
        job = await _store(manager.store.get, job_id, owner)
    except ProblemError:      # the store is away: the stream ends, to be asked again
        return None
    return None if job is None or _expired(job, manager) else _status(job, manager)


async def _events(manager: Manager, job_id: str, owner: str, body: _Status,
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


async def _once(body: _Status) -> AsyncIterator[bytes]:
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
                       **problems(404), **_STREAM_LIMIT_RESPONSE}, openapi_extra=_JOB_ID)
async def job_events(request: Request) -> Response:
    """`event: progress` with the status at least every 2 s while the job is accepted
    or running, then `event: status` with its final status, and the stream ends; or,
    past `ATTITUDE_JOB_EVENT_STREAM_SECONDS`, `event: timeout` with its status.
    Streams of active jobs are capped per job and per key (429 `stream-limit`)."""
    manager, job = await _job(request)
    body = _status(job, manager)
    if job.status not in _ACTIVE:
        return TimedStreamingResponse(_once(body), media_type=EVENT_STREAM,
                                      headers={"X-Accel-Buffering": "no"})
    owner = request.scope.get(OWNER, "")
    streams: EventStreams = request.app.state.event_streams
    give_back = streams.take(owner, job.id)
    seconds = request.app.state.settings.job_event_stream_seconds
    return _EventStream(_events(manager, job.id, owner, body, seconds, give_back), give_back)


def _result_type(request: Request, kind: str) -> str:
    """The results' media type the Accept header prefers among the job's (JSON first);
    406 when it admits none of them."""
    offered = _RESULT_TYPES[kind]
    chosen = negotiate(request, offered)
    if not acceptable(request, chosen):
        raise ProblemError(406, f"this job's results are {', '.join(offered)}")
    return chosen


@router.get("/{job_id}/results", summary="A successful job's results",
            responses={200: {"description": "The synchronous request's JSON answer",
                             "content": {JSON: {"schema": {"type": "object"}}}},
                       **problems(404, 406, 409)}, openapi_extra=_JOB_ID)
async def job_results(request: Request) -> Response:
    """The JSON answer the synchronous request gives, byte for byte; 409 until
    successful. `/results/csv`, `/results/npz` and `/results/parquet` give a column
    job's results as CSV (the synchronous request's, byte for byte), `.npz` or Parquet
    (one row group per chunk), as does this operation with that `Accept`."""
    manager, job = await _job(request)
    return await _results(manager, job, _result_type(request, job.kind))


def _byte_results(media_type: str, name: str) -> Callable[[Request], Awaitable[Response]]:
    async def results(request: Request) -> Response:
        manager, job = await _job(request)
        if media_type not in _RESULT_TYPES[job.kind]:
            raise ProblemError(406, f"this job's results are {', '.join(_RESULT_TYPES[job.kind])}")
        return await _results(manager, job, media_type)

    results.__name__ = f"job_results_{name}"
    results.__doc__ = f"A successful column job's results as {name.upper()}; 409 until successful."
    content = {media_type: ({"schema": {"type": "string"}} if media_type == CSV
                            else binary(media_type))}
    return router.get(f"/{{job_id}}/results/{name}",
                      summary=f"A successful column job's results, as {name}",
                      response_class=Response,
                      responses={200: {"description": "The results", "content": content},
                                 **problems(404, 406, 409)}, openapi_extra=_JOB_ID)(results)


job_results_csv = _byte_results(CSV, "csv")
job_results_npz = _byte_results(NPZ, "npz")
job_results_parquet = _byte_results(PARQUET, "parquet")


async def _results(manager: Manager, job: View, media_type: str) -> Response:
    if job.status != "successful":
        why = {"failed": "the job failed: " + job.message.removeprefix("failed: "),
               "dismissed": "the job was dismissed and its results deleted"}
        raise ProblemError(409, why.get(job.status, f"the job is {job.status}: its results "
                                                    "are not ready"))
    results = manager.results
    if job.kind == "document":
        return Response(await to_thread.run_sync(results.document, job.id), media_type=JSON)
    blocks = {JSON: results.json_blocks, CSV: results.csv_blocks, NPZ: results.npz_blocks,
              PARQUET: results.parquet_blocks}[media_type](job.id)
    disposition = _RESULT_FORMS.get(media_type)
    headers = ({"Content-Disposition": f'attachment; filename="{job.id}.{disposition}"'}
               if disposition else None)
    return TimedStreamingResponse(_threaded(blocks), media_type=media_type, headers=headers)


async def _threaded(blocks: Generator[bytes, None, None]) -> AsyncIterator[bytes]:
    """Blocks of a generator that reads files, each made off the event loop."""
    try:   # None: the generator is exhausted (it yields bytes alone)
        while (block := await to_thread.run_sync(next, blocks, None)) is not None:
            yield block
    finally:
        blocks.close()


@router.delete("/{job_id}", summary="Stop a job and delete its results",
               responses={**_STATUS_RESPONSE, **problems(404)}, openapi_extra=_JOB_ID)
async def dismiss_job(request: Request) -> Response:
    """A running job stops within 2 s; its results are deleted; status `dismissed`."""
    manager, job = await _job(request)
    await _store(manager.dismiss, job.id)
    dismissed = await _store(manager.store.get, job.id)
    assert dismissed is not None, "a dismissed job keeps its record"
    return json_response(_status(dismissed, manager))


