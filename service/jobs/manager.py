"""A job's life: created (accepted), queued, run chunk by chunk (running), finished
(successful or failed) or stopped (dismissed); taken over when its process died.

One :class:`Manager` per service process. Its runner threads take queued jobs and
submit their chunks to the executor, at most ``job_chunks_in_flight`` at a time, and
write each chunk's answer, in order, as it comes: a row group of the Parquet file.
The record says how far the job is after every chunk; results are complete (the file
renamed to its name) before the status says successful.

A watch thread, every :data:`BEAT` seconds: the heartbeat of the jobs this process
holds; a job dismissed elsewhere (another pod) is stopped here; a job whose process
died is taken over. A job is taken over when its runner's heartbeat is older than
``job_stale_seconds``, or at once when its runner was a process of this host that is
gone (a restart on the same data directory), or when it was let go by a process that
stopped (runner empty). Taking over runs it again from its first chunk (chunks are
deterministic), at most :data:`MAX_ATTEMPTS` times; then it is failed with a message.

Faults end jobs, never runners: a results store that cannot be written (a full disk,
a read-only folder, a bucket away) or a job store that cannot be written fails the job
running with a problem that says what failed, and its partial files are closed and
removed; the runner takes the next job. A failure that the store cannot record is
logged and recorded by the watch thread once the store answers again; a job that
could not be read to start is queued again then. At start, results with no record
and successful records whose results are gone are deleted, and counted in the log.

Quotas, fairness, retention: a submission over one of its owner's quotas (active
jobs, stored jobs, bytes of results) is refused (:class:`~.quotas.QuotaExceeded`)
in the transaction that would add it. The runners take the queued jobs round-robin
across owners (:class:`~.queue.FairQueue`): one key's queue never holds back another's job.
Each process runs the jobs it accepted or took over, so the round is per process; a
flood sent to one process does not reach the others' queues. A finished job expires
``job_retention_seconds`` after it finished: the watch thread deletes its record,
then its results (a folder whose record is gone is cleaned up at the next start;
:mod:`.cleanup`).
"""

from __future__ import annotations

import collections
import logging
import os
import socket
import threading
import time
import uuid
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import orjson

from .chunks import chunk_ranges
from .cleanup import clean_up_stores, sweep_expired
from .executors import make_executor
from .problems import JobFailed, JobProblem, storing
from .processes import ChunkFailure, Process, process, run_chunk
from .queue import FairQueue
from .quotas import Quotas
from .records import Store, database_url
from .results import Results
from .sink import Sink
from .store_faults import StoreUnavailable
from .table import ACTIVE, FINAL, View
from .waiting import Cancelled, answer_of

if TYPE_CHECKING:
    from service.settings import Settings

    from .executors import ChunkFuture

__all__ = ["Manager", "BEAT", "MAX_ATTEMPTS", "SWEEP_SECONDS", "job_steps"]

log = logging.getLogger("service.jobs")

#: Seconds between heartbeats and checks of the watch thread.
BEAT = 0.5
#: Times a job is run before a process that keeps dying fails it.
MAX_ATTEMPTS = 3
#: Seconds over which the points-per-second figure is averaged.
RATE_WINDOW = 10.0
#: Most seconds between two sweeps of expired jobs (less with a short retention).
SWEEP_SECONDS = 10.0
#: A running job's message.
RUNNING = "running"


def job_steps(proc: Process[Any, Any, Any, Any], points: int,
              chunk_points: int) -> list[tuple[int, int]]:
    """The chunks of a job, in order, as ``(start, stop)``: a one-piece study's piece
    (its evaluated points come with its document), else the chunks of its points."""
    if proc.one_piece:
        return [(0, points)]
    return list(chunk_ranges(points, chunk_points))


class _Dismissed(Exception):
    pass


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


class Manager:
    """The jobs of one service process: records, results, executor, runner threads."""

    def __init__(self, settings: Settings) -> None:
        self.settings = settings
        data_dir = os.path.abspath(settings.data_dir)
        os.makedirs(data_dir, exist_ok=True)
        self.store = Store(database_url(settings.database_url, data_dir))
        self.results = Results(settings.results_url or os.path.join(data_dir, "results"))
        self.host = socket.gethostname()
        self.runner = f"{self.host}:{os.getpid()}:{uuid.uuid4().hex[:8]}"
        self.executor = make_executor(settings.dask_scheduler, settings.job_workers,
                                      settings.job_retries)
        self.queue = FairQueue()
        self.wake = threading.Condition()
        self.cancels: dict[str, threading.Event] = {}
        self.stopping = threading.Event()
        self.threads: list[threading.Thread] = []
        self.chunks_done = 0
        #: Jobs this process deleted as expired.
        self.expired = 0
        self.quotas = Quotas(settings.job_max_active, settings.job_max_stored,
                             settings.job_max_bytes)
        self._rate: collections.deque[tuple[float, int]] = collections.deque()
        self._lock = threading.Lock()
        #: Failures the store could not record: job id -> (problem, instance).
        self._unrecorded: dict[str, tuple[JobProblem, str | None]] = {}
        #: Jobs that could not be read to start (id -> owner): queued again once the
        #: store answers.
        self._parked: dict[str, str] = {}
        self._store_fault: str | None = None
        self.started = False

    # --- life of the manager ---------------------------------------------------------

    def start(self) -> None:
        if self.started:
            return
        self.started = True
        try:
            self.clean_up()
            self.take_over()
        except StoreUnavailable as error:     # the watch thread takes over once it answers
            log.warning("jobs: start-up: %s", error.detail)
        for index in range(self.settings.job_runners):
            self._thread(self._run_loop, f"job-runner-{index}")
        self._thread(self._watch_loop, "job-watch")

    def _thread(self, target: Callable[[], None], name: str) -> None:
        thread = threading.Thread(target=target, name=name, daemon=True)
        thread.start()
        self.threads.append(thread)

    def stop(self) -> None:
        """Stop running; the jobs held are let go (runner emptied) for the next process."""
        self.stopping.set()
        for event in list(self.cancels.values()):
            event.set()
        with self.wake:
            self.wake.notify_all()
        for thread in self.threads:
            thread.join(timeout=5)
        try:
            for job in self.store.active():
                if job.runner == self.runner:
                    self.store.change(job.id, only_if=ACTIVE, holder=self.runner,
                                      status="accepted", runner="",
                                      message="waiting: the service that ran it stopped")
        except StoreUnavailable as error:     # the next process takes them over
            log.warning("jobs: stopping: %s", error.detail)
        self.executor.close()
        self.store.close()

    # --- jobs ------------------------------------------------------------------------

    def create(self, process_id: str, owner: str, spec: dict[str, Any], points: int,
               instance: str, point_cost: float = 1.0) -> View:
        """A job of ``points`` points, each costing ``point_cost`` (relative to a point of
        a request without curves): its chunks hold fewer points as they cost more."""
        proc = process(process_id)
        chunks = len(job_steps(proc, points, self.chunk_points(point_cost)))
        job = self.store.add_within(
            self.quotas, id=uuid.uuid4().hex, process_id=process_id, owner=owner,
            request=orjson.dumps({"spec": spec, "instance": instance,
                                  "point_cost": point_cost}).decode(),
            points_total=points, chunks_total=chunks, kind=proc.kind, runner=self.runner,
            message="accepted: waiting to run")
        self._enqueue(job.id, owner)
        return job

    def chunk_points(self, point_cost: float) -> int:
        """Points of a chunk of points costing ``point_cost`` each: every chunk costs
        about ``job_chunk_points`` points of a request without curves, so that a job of
        expensive points moves as often as a cheap one."""
        return max(1, int(self.settings.job_chunk_points / max(point_cost, 1.0)))

    def dismiss(self, job_id: str) -> None:
        """Stop a job and delete its results; a job dismissed already stays as it is
        (its expiry too)."""
        self.store.change(job_id, only_if=("accepted", "running", "successful", "failed"),
                          status="dismissed", finished=time.time(), stored_bytes=0,
                          message="dismissed: stopped and its results deleted")
        event = self.cancels.get(job_id)
        if event is not None:
            event.set()
        self.results.delete(job_id)

    def instance(self, job: View) -> str:
        instance: str = orjson.loads(job.request)["instance"]
        return instance

    def expires(self, job: View) -> float | None:
        """When a finished job expires (POSIX time); None while it is active."""
        if job.status not in FINAL or job.finished is None:
            return None
        return job.finished + self.settings.job_retention_seconds

    def _enqueue(self, job_id: str, owner: str) -> None:
        with self.wake:
            self.cancels.setdefault(job_id, threading.Event())
            self.queue.append(job_id, owner)
            self.wake.notify()

    def queue_length(self) -> int:
        with self.wake:
            return len(self.queue)

    def points_per_second(self) -> float:
        now = time.monotonic()
        with self._lock:
            while self._rate and self._rate[0][0] < now - RATE_WINDOW:
                self._rate.popleft()
            return sum(points for _, points in self._rate) / RATE_WINDOW

    # --- cleaning up -----------------------------------------------------------------

    def clean_up(self) -> tuple[int, int]:
        """The start-up clean-up of both stores (:func:`~.cleanup.clean_up_stores`)."""
        return clean_up_stores(self.store, self.results)

    # --- taking over -----------------------------------------------------------------

    def _orphaned(self, job: View, now: float) -> bool:
        if job.runner == self.runner:
            return False
        if not job.runner:
            return True
        host, _, rest = job.runner.partition(":")
        pid = rest.partition(":")[0]
        if host == self.host and pid.isdigit() and (int(pid) == os.getpid()
                                                    or not _alive(int(pid))):
            return True
        return now - job.heartbeat > self.settings.job_stale_seconds

    def take_over(self) -> None:
        """Claim the active jobs whose process died: run again, or failed after
        MAX_ATTEMPTS."""
        now = time.time()
        for job in self.store.active():
            if not self._orphaned(job, now) or not self.store.claim(job.id, job.runner,
                                                                    self.runner):
                continue
            self.results.delete(job.id)
            if job.status == "running" and job.attempts + 1 >= MAX_ATTEMPTS:
                problem = JobProblem(500, f"the job's process stopped {job.attempts + 1} "
                                          "times while running it", kind="job-process-lost")
                self._fail(job.id, problem, self.instance(job))
                continue
            attempts = job.attempts + (job.status == "running")
            self.store.change(job.id, only_if=ACTIVE, status="accepted", points_done=0,
                              chunks_done=0, progress=0.0, attempts=attempts, started=None,
                              message="resumed: the process that ran it stopped; run again "
                                      "from its first chunk" if job.status == "running"
                                      else "accepted: waiting to run")
            log.warning("job %s taken over from %s", job.id, job.runner or "(none)")
            self._enqueue(job.id, job.owner)

    def sweep(self) -> int:
        """Delete the jobs expired (:func:`~.cleanup.sweep_expired`); how many this
        call deleted."""
        swept = sweep_expired(self.store, self.results,
                              time.time() - self.settings.job_retention_seconds)
        if swept:
            with self._lock:
                self.expired += swept
            log.info("jobs: %d expired jobs deleted, records and results", swept)
        return swept

    def _watch_loop(self) -> None:
        last_take_over = last_sweep = time.monotonic()
        every = max(BEAT, min(SWEEP_SECONDS, self.settings.job_retention_seconds / 2))
        while not self.stopping.wait(BEAT):
            try:
                self.store.beat(self.runner)
                if self._store_fault is not None:
                    log.warning("jobs: the job store answers again")
                    self._store_fault = None
                self._record_failures()
                for job_id, event in list(self.cancels.items()):
                    if self.store.status(job_id) not in ACTIVE:     # gone, or ended
                        event.set()
                        self.cancels.pop(job_id, None)
                if time.monotonic() - last_take_over > min(5.0, self.settings.job_stale_seconds):
                    last_take_over = time.monotonic()
                    self.take_over()
                if time.monotonic() - last_sweep >= every:
                    last_sweep = time.monotonic()
                    self.sweep()
            except StoreUnavailable as error:   # away for a while: try again next beat
                if error.detail != self._store_fault:
                    log.warning("jobs: %s", error.detail)
                self._store_fault = error.detail
            except Exception:
                log.exception("jobs: watch failed")

    def _record_failures(self) -> None:
        """Record the failures the store could not, and queue again the jobs that
        could not be read to start."""
        with self._lock:
            unrecorded, self._unrecorded = self._unrecorded, {}
            parked, self._parked = self._parked, {}
        try:
            while unrecorded:
                job_id, (problem, instance) = next(iter(unrecorded.items()))
                self._record_failure(job_id, problem, instance)
                del unrecorded[job_id]
        finally:
            with self._lock:
                self._unrecorded = {**unrecorded, **self._unrecorded}
        for job_id, owner in parked.items():
            self._enqueue(job_id, owner)

    # --- running ---------------------------------------------------------------------

    def _run_loop(self) -> None:
        while not self.stopping.is_set():
            with self.wake:
                while not self.queue and not self.stopping.is_set():
                    self.wake.wait(1.0)
                if self.stopping.is_set():
                    return
                job_id, owner = self.queue.popleft()
            try:
                self._run(job_id, owner)
            except Exception:     # a runner outlives whatever one job meets
                log.exception("job %s failed unexpectedly", job_id)
                self._fail(job_id, JobProblem(500, "internal error"), None)

    def _fail(self, job_id: str, problem: JobProblem, instance: str | None) -> None:
        """Delete the job's results and record it failed; a store that cannot record
        it is logged, and the watch thread records it once the store answers."""
        try:
            self.results.delete(job_id)
        except Exception:
            log.exception("job %s: its results could not be deleted", job_id)
        try:
            self._record_failure(job_id, problem, instance)
        except StoreUnavailable as error:
            log.error("job %s failed (%s); the store could not record it, recorded once "
                      "it answers: %s", job_id, problem.detail, error.detail)
            with self._lock:
                self._unrecorded[job_id] = (problem, instance)

    def _record_failure(self, job_id: str, problem: JobProblem, instance: str | None) -> None:
        self.store.change(job_id, only_if=ACTIVE, status="failed", finished=time.time(),
                          stored_bytes=0,
                          problem=orjson.dumps(problem.body(instance)).decode(),
                          message=f"failed: {problem.detail}")

    def _result(self, job_id: str, future: ChunkFuture[Any], cancel: threading.Event) -> Any:
        """A chunk's answer (:func:`~.waiting.answer_of`), the job's message saying
        whether the executor has anything to run it on."""
        def say(message: str | None) -> None:
            self.store.change(job_id, only_if=("running",), holder=self.runner,
                              message=message if message is not None else RUNNING)

        try:
            return answer_of(future, cancel, self.stopping, self.executor.stalled, say,
                             job_id)
        except Cancelled:
            raise _Dismissed from None

    def _park(self, job_id: str, owner: str, error: StoreUnavailable) -> None:
        log.warning("job %s waits for the job store: %s", job_id, error.detail)
        self.cancels.pop(job_id, None)
        with self._lock:
            self._parked[job_id] = owner

    def _run(self, job_id: str, owner: str) -> None:
        try:
            job = self.store.get(job_id)
        except StoreUnavailable as error:
            self._park(job_id, owner, error)
            return
        cancel = self.cancels.setdefault(job_id, threading.Event())
        if job is None or job.status not in ACTIVE or job.runner != self.runner:
            self.cancels.pop(job_id, None)
            return
        proc = process(job.process_id)
        stored = orjson.loads(job.request)
        spec, instance = stored["spec"], stored["instance"]
        point_cost = float(stored.get("point_cost", 1.0))     # older records: none
        # the chunks as this process cuts them: a record made by an older version or
        # under other settings counted its own
        steps = job_steps(proc, job.points_total, self.chunk_points(point_cost))
        try:
            if not self.store.change(job_id, only_if=ACTIVE, holder=self.runner,
                                     status="running", started=time.time(), message=RUNNING,
                                     chunks_total=len(steps)):
                self.cancels.pop(job_id, None)
                return
        except StoreUnavailable as error:
            self._park(job_id, owner, error)
            return
        costs = [point_cost * proc.chunk_cost(start, stop, job.points_total)
                 for start, stop in steps]
        total_cost, done_cost = sum(costs), 0.0
        window = max(1, self.settings.job_chunks_in_flight)
        sink: Sink | None = None
        # a chunk's answer: its columns, its document, or a ChunkFailure
        pending: collections.deque[tuple[int, ChunkFuture[Any]]] = collections.deque()
        submitted = done_points = done_chunks = 0
        try:
            sink = Sink(proc, self.results, job_id)
            while pending or submitted < len(steps):
                while submitted < len(steps) and len(pending) < window:
                    start, stop = steps[submitted]
                    future = self.executor.submit(run_chunk, proc.id,
                                                  proc.cut_spec(spec, start, stop),
                                                  cancelled=cancel)
                    pending.append((submitted, future))
                    submitted += 1
                index, future = pending[0]
                answer: Any = self._result(job_id, future, cancel)
                pending.popleft()
                start, stop = steps[index]
                if isinstance(answer, ChunkFailure):
                    raise JobFailed(JobProblem(answer.status, answer.detail, answer.errors,
                                             answer.kind))
                sink.take(answer)
                del answer
                done_points += stop - start
                done_chunks += 1
                done_cost += costs[index]
                with self._lock:
                    self.chunks_done += 1
                    self._rate.append((time.monotonic(), stop - start))
                if not self.store.change(job_id, only_if=("running",), holder=self.runner,
                                         points_done=done_points, chunks_done=done_chunks,
                                         progress=done_cost / total_cost,
                                         stored_bytes=sink.bytes):
                    raise _Dismissed
            sink.finish(spec, job.points_total)
            stored = storing(self.results.stored_bytes, job_id)
            self.store.change(job_id, only_if=("running",), holder=self.runner,
                              status="successful", finished=time.time(), stored_bytes=stored,
                              progress=1.0, message="successful: results ready")
        except _Dismissed:
            for _, future in pending:
                future.cancel()
            if sink is not None:
                sink.abort()
            if not self.stopping.is_set():
                self.results.delete(job_id)
        except Exception as error:
            for _, future in pending:
                future.cancel()
            if sink is not None:
                sink.abort()
            if isinstance(error, JobFailed | StoreUnavailable):
                problem = (error.problem if isinstance(error, JobFailed)
                           else JobProblem(507 if error.full else 503, error.detail,
                                           kind="storage-full" if error.full
                                           else "store-unavailable"))
                if problem.status >= 500:
                    log.warning("job %s failed: %s", job_id, problem.detail)
            else:
                log.exception("job %s failed unexpectedly", job_id)
                problem = JobProblem(500, "internal error")
            self._fail(job_id, problem, instance)
        finally:
            self.cancels.pop(job_id, None)
