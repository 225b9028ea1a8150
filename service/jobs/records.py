"""Job records in SQL through SQLAlchemy 2: a SQLite file by default, PostgreSQL (psycopg
3) in deployment, so that every pod sees every job.

The database is the truth of what was asked and what is done; the executor's own
view (threads, the Dask scheduler) is the truth of what runs. The schema
(:mod:`.table`) is created on start (``create_all``: one table; a column added since
is added to an older table), on a SQLite file that is missing or empty too.

A database that cannot be read or written raises
:class:`~.store_faults.StoreUnavailable` (never the driver's error): the routes answer
it with a 503, a runner fails the job it was running. Its SQLite file is watched and
read read-only when it cannot be written (:mod:`.store_faults`); an owner's quotas
are checked in the transaction that adds a job (:mod:`.quotas`).
"""

from __future__ import annotations

import datetime as dt
import os
import sqlite3
import threading
import time
from typing import TYPE_CHECKING, Any, Unpack

from sqlalchemy import create_engine, delete, event, func, inspect, select, text, update
from sqlalchemy import exc as sql_errors
from sqlalchemy.engine import Engine
from sqlalchemy.orm import Session
from sqlalchemy.pool import QueuePool

from .quotas import Quotas, check
from .store_faults import SqliteFile, StoreUnavailable, _fault, _guarded, _reason, _sqlite_file
from .table import ACTIVE, ADDED, FINAL, STATUSES, Base, Job, JobFields, View, view_of

if TYPE_CHECKING:
    from sqlalchemy.engine.interfaces import DBAPIConnection
    from sqlalchemy.pool import ConnectionPoolEntry

__all__ = ["Store", "database_url", "rfc3339", "PROBE_SECONDS"]

#: Seconds a probe of the store (readiness, the SQLite file's identity) is reused.
PROBE_SECONDS = 1.0

def database_url(url: str | None, data_dir: str) -> str:
    """The SQLAlchemy URL: ``url`` (``postgresql://`` meaning psycopg 3), else a SQLite
    file in ``data_dir``."""
    if not url:
        return f"sqlite:///{data_dir.rstrip('/')}/jobs.sqlite"
    for prefix in ("postgresql://", "postgres://"):
        if url.startswith(prefix):
            return "postgresql+psycopg://" + url[len(prefix):]
    return url


def rfc3339(stamp: float | None) -> str | None:
    """A POSIX time as RFC 3339 in UTC (milliseconds), None for None."""
    if stamp is None:
        return None
    return dt.datetime.fromtimestamp(stamp, dt.UTC).isoformat(timespec="milliseconds").replace(
        "+00:00", "Z")


class Store(SqliteFile):
    """The job table: every read and write of a record, each in its own transaction."""

    def __init__(self, url: str) -> None:
        self.url = url
        self.path = _sqlite_file(url)
        self._identity: tuple[int, int] | None = None
        self._reader: Engine | None = None
        self._probe_lock = threading.Lock()
        self._probed: tuple[float, str | None] = (-PROBE_SECONDS, None)
        sqlite = url.startswith("sqlite")
        options: dict[str, Any] = ({"connect_args": {"check_same_thread": False, "timeout": 30}}
                         if sqlite else {"pool_pre_ping": True})
        if self.path is not None:
            # opened read-write, never created: a file deleted under the service is not
            # made again, empty, by the next connection
            options = {"creator": self._connect, "poolclass": QueuePool}
            url = "sqlite://"
        self.engine: Engine = create_engine(url, **options)
        if sqlite:
            event.listen(self.engine, "connect", _sqlite_pragmas)
        self._create()

    def _create(self) -> None:
        """The schema, on a new, empty or existing database; on a SQLite file that
        can only be read, nothing (its records are read read-only)."""
        try:
            if self.path is not None:
                sqlite3.connect(self.path).close()         # a missing file, made empty
            Base.metadata.create_all(self.engine)
            self._add_columns()
        except Exception as error:
            if not _fault(error):
                raise
            self.engine.dispose()
            reader = self._read_only()
            try:
                if reader is None:
                    raise error
                with reader.connect() as connection:
                    connection.execute(select(func.count()).select_from(Job)).scalar()
            except Exception:
                raise StoreUnavailable(f"the job store could not be opened: "
                                       f"{_reason(error)}") from error
        if self.path is not None:
            found = os.stat(self.path)
            self._identity = (found.st_dev, found.st_ino)

    def _add_columns(self) -> None:
        """The columns of :data:`~.table.ADDED` that an older table lacks (one statement each,
        valid in SQLite and PostgreSQL); a column another process added meanwhile is
        no error."""
        present = {column["name"] for column in inspect(self.engine).get_columns("jobs")}
        for name, declaration in ADDED.items():
            if name in present:
                continue
            try:
                with self.engine.begin() as connection:
                    connection.execute(text(f"ALTER TABLE jobs ADD COLUMN {name} {declaration}"))
            except sql_errors.DatabaseError:
                present = {column["name"] for column in inspect(self.engine).get_columns("jobs")}
                if name not in present:
                    raise

    def close(self) -> None:
        self.engine.dispose()
        if self._reader is not None:
            self._reader.dispose()

    def probe(self) -> str | None:
        """Why the store cannot be read and written now, None when it can; a probe is
        reused for :data:`PROBE_SECONDS`."""
        with self._probe_lock:
            stamp, problem = self._probed
            if time.monotonic() - stamp < PROBE_SECONDS:
                return problem
        try:
            self._write_probe()
            problem = None
        except StoreUnavailable as error:
            problem = error.detail
        with self._probe_lock:
            self._probed = (time.monotonic(), problem)
        return problem

    def probed(self) -> bool:
        """Whether :meth:`probe` answers from its last probe, without the database."""
        return time.monotonic() - self._probed[0] < PROBE_SECONDS

    @_guarded("written")
    def _write_probe(self) -> None:
        # an update of no row: it takes the write lock (a read-only database refuses
        # it) and needs the table, and changes nothing
        with Session(self.engine) as session, session.begin():
            session.execute(update(Job).where(Job.id == "").values(updated=Job.updated))

    @_guarded("written")
    def add(self, **fields: Unpack[JobFields]) -> View:
        now = time.time()
        job = Job(**{"status": "accepted", "message": "", "points_done": 0, "chunks_done": 0,
                     "created": now, "updated": now, "heartbeat": now, "attempts": 0,
                     **fields})
        with Session(self.engine) as session, session.begin():
            session.add(job)
            session.flush()
            return view_of(job)

    @_guarded("written")
    def add_within(self, quotas: Quotas, **fields: Unpack[JobFields]) -> View:
        """:meth:`add` a job unless its owner is at one of ``quotas``: then
        :class:`~.quotas.QuotaExceeded`. The owner's jobs are counted and the job added
        in one transaction that holds the owner's lock (SQLite: the database's write
        lock; PostgreSQL: an advisory lock on the owner), so that processes submitting
        at once cannot pass a quota together."""
        owner = fields["owner"]
        now = time.time()
        job = Job(**{"status": "accepted", "message": "", "points_done": 0, "chunks_done": 0,
                     "created": now, "updated": now, "heartbeat": now, "attempts": 0,
                     "stored_bytes": 0, **fields})
        with Session(self.engine) as session, session.begin():
            if self.engine.dialect.name == "postgresql":
                session.execute(select(func.pg_advisory_xact_lock(func.hashtext(owner))))
            else:        # a write first: the write lock, before anything is read
                session.execute(update(Job).where(Job.id == "").values(updated=Job.updated))
            active, stored, used = session.execute(
                select(func.count().filter(Job.status.in_(ACTIVE)), func.count(),
                       func.coalesce(func.sum(Job.stored_bytes), 0))
                .where(Job.owner == owner, Job.status != "dismissed")).one()
            check(quotas, int(active), int(stored), int(used))
            session.add(job)
            session.flush()
            return view_of(job)

    @_guarded("read")
    def get(self, job_id: str, owner: str | None = None) -> View | None:
        def read(session: Session) -> View | None:
            job = session.get(Job, job_id)
            if job is None or (owner is not None and job.owner != owner):
                return None
            return view_of(job)
        return self._reading(read)

    @_guarded("read")
    def status(self, job_id: str) -> str | None:
        """A job's status alone (None: no such job), without reading its request."""
        query = select(Job.status).where(Job.id == job_id)
        return self._reading(lambda session: session.execute(query).scalar_one_or_none())

    @_guarded("read")
    def owned(self, owner: str, status: str | None = None, limit: int = 100) -> list[View]:
        """The jobs of ``owner``, newest first."""
        query = select(Job).where(Job.owner == owner)
        if status is not None:
            query = query.where(Job.status == status)
        query = query.order_by(Job.created.desc(), Job.id.desc()).limit(limit)
        return self._reading(lambda session: [view_of(job) for job in session.scalars(query)])

    @_guarded("written")
    def change(self, job_id: str, only_if: tuple[str, ...] | None = None,
               holder: str | None = None, **fields: Unpack[JobFields]) -> bool:
        """Set ``fields`` of a job (``updated`` too); with ``only_if``, only while its
        status is one of those, with ``holder`` only while that runner holds it.
        Whether the record was changed."""
        query = update(Job).where(Job.id == job_id)
        if only_if is not None:
            query = query.where(Job.status.in_(only_if))
        if holder is not None:
            query = query.where(Job.runner == holder)
        with Session(self.engine) as session, session.begin():
            result = session.execute(query.values(updated=time.time(), **fields))
            return bool(result.rowcount)  # type: ignore[attr-defined]

    @_guarded("written")
    def beat(self, runner: str) -> None:
        """The heartbeat of every active job ``runner`` holds."""
        with Session(self.engine) as session, session.begin():
            session.execute(update(Job).where(Job.runner == runner, Job.status.in_(ACTIVE))
                            .values(heartbeat=time.time()))

    @_guarded("read")
    def active(self) -> list[View]:
        return self._reading(lambda session: [view_of(job) for job in session.scalars(
            select(Job).where(Job.status.in_(ACTIVE)).order_by(Job.created))])

    @_guarded("read")
    def kinds(self, status: str | None = None) -> dict[str, str]:
        """The kind of every job (in ``status``), by id."""
        query = select(Job.id, Job.kind)
        if status is not None:
            query = query.where(Job.status == status)
        return self._reading(lambda session: {job_id: kind for job_id, kind
                                              in session.execute(query)})

    @_guarded("written")
    def claim(self, job_id: str, old_runner: str, new_runner: str) -> bool:
        """Take over an active job from ``old_runner`` (one claimant wins)."""
        with Session(self.engine) as session, session.begin():
            result = session.execute(
                update(Job).where(Job.id == job_id, Job.runner == old_runner,
                                  Job.status.in_(ACTIVE))
                .values(runner=new_runner, heartbeat=time.time(), updated=time.time()))
            return bool(result.rowcount)  # type: ignore[attr-defined]

    @_guarded("read")
    def counts(self) -> dict[str, int]:
        """How many jobs are in each status."""
        def read(session: Session) -> dict[str, int]:
            rows = session.execute(select(Job.status, func.count()).group_by(Job.status))
            return {status: count for status, count in rows}
        found = self._reading(read)
        return {status: found.get(status, 0) for status in STATUSES}

    @_guarded("read")
    def bytes_by_status(self) -> dict[str, int]:
        """Bytes of results stored, by status (written so far, for running jobs)."""
        def read(session: Session) -> dict[str, int]:
            rows = session.execute(select(Job.status,
                                          func.coalesce(func.sum(Job.stored_bytes), 0))
                                   .group_by(Job.status))
            return {status: int(total) for status, total in rows}
        found = self._reading(read)
        return {status: found.get(status, 0) for status in STATUSES}

    @_guarded("read")
    def jobs_per_owner(self) -> list[int]:
        """How many jobs each owner has stored (not dismissed): one count per owner,
        never the owner."""
        query = select(func.count()).where(Job.status != "dismissed").group_by(Job.owner)
        return self._reading(lambda session: [int(count) for count in session.scalars(query)])

    @_guarded("read")
    def expired(self, before: float, limit: int = 1000) -> list[str]:
        """The finished jobs that finished before ``before``, oldest first."""
        query = (select(Job.id).where(Job.status.in_(FINAL), Job.finished < before)
                 .order_by(Job.finished).limit(limit))
        return self._reading(lambda session: list(session.scalars(query)))

    @_guarded("written")
    def remove(self, job_id: str, only_if: tuple[str, ...] | None = None) -> bool:
        """Delete a job's record (with ``only_if``, only while in one of those
        statuses); whether it was deleted."""
        query = delete(Job).where(Job.id == job_id)
        if only_if is not None:
            query = query.where(Job.status.in_(only_if))
        with Session(self.engine) as session, session.begin():
            return bool(session.execute(query).rowcount)  # type: ignore[attr-defined]


def _sqlite_pragmas(connection: DBAPIConnection, _record: ConnectionPoolEntry) -> None:
    cursor = connection.cursor()
    cursor.execute("PRAGMA journal_mode=WAL")
    cursor.execute("PRAGMA synchronous=NORMAL")
    cursor.close()
