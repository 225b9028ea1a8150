"""Job records in SQL through SQLAlchemy 2: a SQLite file by default, PostgreSQL (psycopg
3) in deployment, so that every pod sees every job.

The database is the truth of what was asked and what is done; the executor's own
view (threads, the Dask scheduler) is the truth of what runs. The schema is created
on start (``create_all``: one table; a column added since is added to an older
table), on a SQLite file that is missing or empty too.

A database that cannot be read or written raises :class:`StoreUnavailable` (never
the driver's error): the routes answer it with a 503, a runner fails the job it was
running. A SQLite file opened at start is watched: deleted or truncated under the
service, the store is unavailable until the file is back. A SQLite file on a
read-only folder (WAL mode cannot open it there) is read through an immutable,
read-only connection: the records of finished jobs stay readable.
"""

from __future__ import annotations

import datetime as dt
import errno
import functools
import os
import sqlite3
import threading
import time
import urllib.parse
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Concatenate, ParamSpec, TypedDict, TypeVar, Unpack

from sqlalchemy import (
    BigInteger,
    Float,
    Integer,
    String,
    Text,
    create_engine,
    delete,
    event,
    func,
    inspect,
    select,
    text,
    update,
)
from sqlalchemy import exc as sql_errors
from sqlalchemy.engine import Engine, make_url
from sqlalchemy.orm import DeclarativeBase, Mapped, Session, mapped_column
from sqlalchemy.pool import NullPool, QueuePool

if TYPE_CHECKING:
    from sqlalchemy.engine.interfaces import DBAPIConnection
    from sqlalchemy.pool import ConnectionPoolEntry

__all__ = ["ACTIVE", "FINAL", "STATUSES", "Job", "JobFields", "Quotas", "QuotaExceeded",
           "Store", "StoreUnavailable", "database_url", "RETRY_SECONDS", "PROBE_SECONDS",
           "QUOTA_RETRY_SECONDS"]

#: Seconds a client is told to wait (``Retry-After``) while the store is unavailable.
RETRY_SECONDS = 5
#: Seconds a probe of the store (readiness, the SQLite file's identity) is reused.
PROBE_SECONDS = 1.0
#: Seconds a client over its quota of active jobs is told to wait (``Retry-After``).
QUOTA_RETRY_SECONDS = 10

#: The statuses of OGC API - Processes' statusInfo.
STATUSES = ("accepted", "running", "successful", "failed", "dismissed")
ACTIVE = ("accepted", "running")
FINAL = ("successful", "failed", "dismissed")


class _Base(DeclarativeBase):
    pass


class Job(_Base):
    """One job: what was asked (process, request), by whom, and how far it is."""

    __tablename__ = "jobs"

    id: Mapped[str] = mapped_column(String(32), primary_key=True)
    process_id: Mapped[str] = mapped_column(String(32))
    owner: Mapped[str] = mapped_column(String(64), index=True)
    status: Mapped[str] = mapped_column(String(16), index=True)
    message: Mapped[str] = mapped_column(Text, default="")
    request: Mapped[str] = mapped_column(Text)           # the validated request, JSON
    problem: Mapped[str | None] = mapped_column(Text, nullable=True)   # problem+json
    points_total: Mapped[int] = mapped_column(Integer)
    points_done: Mapped[int] = mapped_column(Integer, default=0)
    chunks_total: Mapped[int] = mapped_column(Integer)
    chunks_done: Mapped[int] = mapped_column(Integer, default=0)
    kind: Mapped[str] = mapped_column(String(16))        # "columns" or "document"
    created: Mapped[float] = mapped_column(Float, index=True)
    started: Mapped[float | None] = mapped_column(Float, nullable=True)
    finished: Mapped[float | None] = mapped_column(Float, nullable=True)
    updated: Mapped[float] = mapped_column(Float)
    runner: Mapped[str] = mapped_column(String(128), default="")     # host:pid:token
    heartbeat: Mapped[float] = mapped_column(Float)
    attempts: Mapped[int] = mapped_column(Integer, default=0)
    #: Bytes of its results on the results store (written so far, while it runs).
    stored_bytes: Mapped[int] = mapped_column(BigInteger, default=0, server_default="0")


#: Columns added to the table since it was first made: added to an older table on start.
_ADDED = {"stored_bytes": "BIGINT NOT NULL DEFAULT 0"}


@dataclass(frozen=True)
class View:
    """A record read out of its session."""

    id: str
    process_id: str
    owner: str
    status: str
    message: str
    request: str
    problem: str | None
    points_total: int
    points_done: int
    chunks_total: int
    chunks_done: int
    kind: str
    created: float
    started: float | None
    finished: float | None
    updated: float
    runner: str
    heartbeat: float
    attempts: int
    stored_bytes: int


_FIELDS = tuple(View.__dataclass_fields__)


class JobFields(TypedDict, total=False):
    """Columns of a job to set (:meth:`Store.add`, :meth:`Store.change`)."""

    id: str
    process_id: str
    owner: str
    status: str
    message: str
    request: str
    problem: str | None
    points_total: int
    points_done: int
    chunks_total: int
    chunks_done: int
    kind: str
    created: float
    started: float | None
    finished: float | None
    updated: float
    runner: str
    heartbeat: float
    attempts: int
    stored_bytes: int


def _view(job: Job) -> View:
    return View(**{name: getattr(job, name) for name in _FIELDS})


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


@dataclass(frozen=True)
class Quotas:
    """The most one owner may have: active jobs, stored jobs (every job not dismissed)
    and bytes of results stored."""

    active: int
    stored: int
    bytes: int


class QuotaExceeded(Exception):
    """A submission over one of its owner's :class:`Quotas`: ``setting`` names it,
    ``detail`` says it with the numbers, ``retry_after`` is the seconds to wait when
    waiting helps (None when only deleting jobs does)."""

    def __init__(self, setting: str, detail: str, retry_after: int | None) -> None:
        super().__init__(detail)
        self.setting = setting
        self.detail = detail
        self.retry_after = retry_after


class StoreUnavailable(Exception):
    """The job database cannot be read or written; ``detail`` says what failed,
    ``full`` whether its disk is full."""

    def __init__(self, detail: str, full: bool = False) -> None:
        super().__init__(detail)
        self.detail = detail
        self.full = full


#: SQLite's result code of a full disk (SQLITE_FULL).
_SQLITE_FULL = 13


def _fault(error: BaseException) -> bool:
    """Whether ``error`` is the database's fault (away, broken, read-only, its file
    gone), not a bug of the caller (an integrity error)."""
    if isinstance(error, sql_errors.IntegrityError):
        return False
    return isinstance(error, (sql_errors.DatabaseError, sql_errors.InterfaceError,
                              sql_errors.TimeoutError, sqlite3.Error, OSError))


def _full(error: BaseException) -> bool:
    cause = getattr(error, "orig", None) or error
    return (getattr(cause, "sqlite_errorcode", None) == _SQLITE_FULL
            or getattr(cause, "errno", None) == errno.ENOSPC)


def _reason(error: BaseException) -> str:
    cause = getattr(error, "orig", None) or error
    words = str(cause).strip().splitlines()
    return words[0] if words else type(cause).__name__


_P = ParamSpec("_P")
_R = TypeVar("_R")


def _guarded(doing: str) -> Callable[[Callable[Concatenate[Store, _P], _R]],
                                     Callable[Concatenate[Store, _P], _R]]:
    """A store method whose database faults raise :class:`StoreUnavailable` saying
    that the store could not be ``doing`` ("read", "written")."""
    def wrap(method: Callable[Concatenate[Store, _P], _R]) -> Callable[Concatenate[Store, _P], _R]:
        def guarded(self: Store, /, *args: _P.args, **kwargs: _P.kwargs) -> _R:
            self._watch(doing)
            try:
                return method(self, *args, **kwargs)
            except Exception as error:
                if not _fault(error):
                    raise
                self.engine.dispose()     # the next operation opens the database afresh
                raise StoreUnavailable(f"the job store could not be {doing}: "
                                       f"{_reason(error)}{self._folder_read_only()}",
                                       _full(error)) from error
        functools.update_wrapper(guarded, method)
        return guarded
    return wrap


def _sqlite_file(url: str) -> str | None:
    """The path of the SQLite file of ``url``; None for another database, an in-memory
    one or a URL with options (opened as given)."""
    parsed = make_url(url)
    if parsed.get_backend_name() != "sqlite" or parsed.query:
        return None
    if not parsed.database or parsed.database == ":memory:":
        return None
    return os.path.abspath(parsed.database)


class Store:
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

    def _connect(self) -> sqlite3.Connection:
        assert self.path is not None
        return sqlite3.connect(f"file:{urllib.parse.quote(self.path)}?mode=rw", uri=True,
                               check_same_thread=False, timeout=30)

    def _create(self) -> None:
        """The schema, on a new, empty or existing database; on a SQLite file that
        can only be read, nothing (its records are read read-only)."""
        try:
            if self.path is not None:
                sqlite3.connect(self.path).close()         # a missing file, made empty
            _Base.metadata.create_all(self.engine)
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
        """The columns of :data:`_ADDED` that an older table lacks (one statement each,
        valid in SQLite and PostgreSQL); a column another process added meanwhile is
        no error."""
        present = {column["name"] for column in inspect(self.engine).get_columns("jobs")}
        for name, declaration in _ADDED.items():
            if name in present:
                continue
            try:
                with self.engine.begin() as connection:
                    connection.execute(text(f"ALTER TABLE jobs ADD COLUMN {name} {declaration}"))
            except sql_errors.DatabaseError:
                present = {column["name"] for column in inspect(self.engine).get_columns("jobs")}
                if name not in present:
                    raise

    def _read_only(self) -> Engine | None:
        """An engine that reads the SQLite file without writing anything (not even
        the WAL's shared memory): for a file on a read-only folder."""
        if self.path is None or not os.path.exists(self.path):
            return None
        if self._reader is None:
            path = self.path
            self._reader = create_engine(
                "sqlite://", poolclass=NullPool,
                creator=lambda: sqlite3.connect(
                    f"file:{urllib.parse.quote(path)}?mode=ro&immutable=1", uri=True,
                    check_same_thread=False))
        return self._reader

    def _watch(self, doing: str) -> None:
        """For a SQLite file: unavailable while the file opened is gone or empty; a
        file put back in its place is opened afresh."""
        if self._identity is None or self.path is None:
            return
        try:
            found = os.stat(self.path)
        except FileNotFoundError:
            self.engine.dispose()
            raise StoreUnavailable(f"the job store could not be {doing}: its database file "
                                   f"{self.path} is gone") from None
        if found.st_size == 0:
            self.engine.dispose()
            raise StoreUnavailable(f"the job store could not be {doing}: its database file "
                                   f"{self.path} is empty")
        if (found.st_dev, found.st_ino) != self._identity:
            self.engine.dispose()
            self._identity = (found.st_dev, found.st_ino)

    def _folder_read_only(self) -> str:
        """Words saying that the SQLite file's folder is on a read-only file system or
        not writable, if it is."""
        if self.path is None:
            return ""
        folder = os.path.dirname(self.path)
        try:
            read_only = (os.statvfs(folder).f_flag & os.ST_RDONLY
                         or not os.access(folder, os.W_OK))
        except OSError:
            return ""
        return f" (its folder {folder} is read-only)" if read_only else ""

    def _reading(self, read: Callable[[Session], _R]) -> _R:
        """``read`` in a session; on a database that cannot be opened for writing,
        in a read-only session of its file."""
        try:
            with Session(self.engine) as session:
                return read(session)
        except Exception as error:
            reader = self._read_only() if _fault(error) else None
            if reader is None:
                raise
            try:
                with Session(reader) as session:
                    return read(session)
            except Exception:
                raise error from None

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
            return _view(job)

    @_guarded("written")
    def add_within(self, quotas: Quotas, **fields: Unpack[JobFields]) -> View:
        """:meth:`add` a job unless its owner is at one of ``quotas``: then
        :class:`QuotaExceeded`. The owner's jobs are counted and the job added in one
        transaction that holds the owner's lock (SQLite: the database's write lock;
        PostgreSQL: an advisory lock on the owner), so that processes submitting at
        once cannot pass a quota together."""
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
            _check(quotas, int(active), int(stored), int(used))
            session.add(job)
            session.flush()
            return _view(job)

    @_guarded("read")
    def get(self, job_id: str, owner: str | None = None) -> View | None:
        def read(session: Session) -> View | None:
            job = session.get(Job, job_id)
            if job is None or (owner is not None and job.owner != owner):
                return None
            return _view(job)
        return self._reading(read)

    @_guarded("read")
    def owned(self, owner: str, status: str | None = None, limit: int = 100) -> list[View]:
        """The jobs of ``owner``, newest first."""
        query = select(Job).where(Job.owner == owner)
        if status is not None:
            query = query.where(Job.status == status)
        query = query.order_by(Job.created.desc(), Job.id.desc()).limit(limit)
        return self._reading(lambda session: [_view(job) for job in session.scalars(query)])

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
        return self._reading(lambda session: [_view(job) for job in session.scalars(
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


def _check(quotas: Quotas, active: int, stored: int, used: int) -> None:
    """:class:`QuotaExceeded` for the first of ``quotas`` an owner with these jobs is at."""
    if active >= quotas.active:
        raise QuotaExceeded("ATTITUDE_JOB_MAX_ACTIVE",
                            f"{active} active jobs, the most a key may have "
                            f"(ATTITUDE_JOB_MAX_ACTIVE): submit again once one has ended or "
                            f"been dismissed", QUOTA_RETRY_SECONDS)
    if stored >= quotas.stored:
        raise QuotaExceeded("ATTITUDE_JOB_MAX_STORED",
                            f"{stored} stored jobs, the most a key may have "
                            f"(ATTITUDE_JOB_MAX_STORED): dismiss (DELETE) jobs to make room",
                            None)
    if used >= quotas.bytes:
        raise QuotaExceeded("ATTITUDE_JOB_MAX_BYTES",
                            f"{used} bytes of results stored, at or over the {quotas.bytes} "
                            f"a key may have (ATTITUDE_JOB_MAX_BYTES): dismiss (DELETE) jobs "
                            f"to make room", None)


def _sqlite_pragmas(connection: DBAPIConnection, _record: ConnectionPoolEntry) -> None:
    cursor = connection.cursor()
    cursor.execute("PRAGMA journal_mode=WAL")
    cursor.execute("PRAGMA synchronous=NORMAL")
    cursor.close()
