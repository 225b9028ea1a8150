"""Job records in SQL through SQLAlchemy 2: a SQLite file by default, PostgreSQL (psycopg
3) in deployment, so that every pod sees every job.

The database is the truth of what was asked and what is done; the executor's own
view (threads, the Dask scheduler) is the truth of what runs. The schema is created
on start (``create_all``: one table, no migration yet).
"""

from __future__ import annotations

import datetime as dt
import time
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, TypedDict, Unpack

from sqlalchemy import (
    Float,
    Integer,
    String,
    Text,
    create_engine,
    delete,
    event,
    func,
    select,
    update,
)
from sqlalchemy.engine import Engine
from sqlalchemy.orm import DeclarativeBase, Mapped, Session, mapped_column

if TYPE_CHECKING:
    from sqlalchemy.engine.interfaces import DBAPIConnection
    from sqlalchemy.pool import ConnectionPoolEntry

__all__ = ["ACTIVE", "FINAL", "STATUSES", "Job", "JobFields", "Store", "database_url"]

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


class Store:
    """The job table: every read and write of a record, each in its own transaction."""

    def __init__(self, url: str) -> None:
        self.url = url
        sqlite = url.startswith("sqlite")
        options: dict[str, Any] = ({"connect_args": {"check_same_thread": False, "timeout": 30}}
                         if sqlite else {"pool_pre_ping": True})
        self.engine: Engine = create_engine(url, **options)
        if sqlite:
            event.listen(self.engine, "connect", _sqlite_pragmas)
        _Base.metadata.create_all(self.engine)

    def close(self) -> None:
        self.engine.dispose()

    def add(self, **fields: Unpack[JobFields]) -> View:
        now = time.time()
        job = Job(**{"status": "accepted", "message": "", "points_done": 0, "chunks_done": 0,
                     "created": now, "updated": now, "heartbeat": now, "attempts": 0,
                     **fields})
        with Session(self.engine) as session, session.begin():
            session.add(job)
            session.flush()
            return _view(job)

    def get(self, job_id: str, owner: str | None = None) -> View | None:
        with Session(self.engine) as session:
            job = session.get(Job, job_id)
            if job is None or (owner is not None and job.owner != owner):
                return None
            return _view(job)

    def owned(self, owner: str, status: str | None = None, limit: int = 100) -> list[View]:
        """The jobs of ``owner``, newest first."""
        query = select(Job).where(Job.owner == owner)
        if status is not None:
            query = query.where(Job.status == status)
        query = query.order_by(Job.created.desc(), Job.id.desc()).limit(limit)
        with Session(self.engine) as session:
            return [_view(job) for job in session.scalars(query)]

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

    def beat(self, runner: str) -> None:
        """The heartbeat of every active job ``runner`` holds."""
        with Session(self.engine) as session, session.begin():
            session.execute(update(Job).where(Job.runner == runner, Job.status.in_(ACTIVE))
                            .values(heartbeat=time.time()))

    def active(self) -> list[View]:
        with Session(self.engine) as session:
            return [_view(job) for job in session.scalars(
                select(Job).where(Job.status.in_(ACTIVE)).order_by(Job.created))]

    def claim(self, job_id: str, old_runner: str, new_runner: str) -> bool:
        """Take over an active job from ``old_runner`` (one claimant wins)."""
        with Session(self.engine) as session, session.begin():
            result = session.execute(
                update(Job).where(Job.id == job_id, Job.runner == old_runner,
                                  Job.status.in_(ACTIVE))
                .values(runner=new_runner, heartbeat=time.time(), updated=time.time()))
            return bool(result.rowcount)  # type: ignore[attr-defined]

    def counts(self) -> dict[str, int]:
        """How many jobs are in each status."""
        with Session(self.engine) as session:
            rows = session.execute(select(Job.status, func.count()).group_by(Job.status))
            found = {status: count for status, count in rows}
        return {status: found.get(status, 0) for status in STATUSES}

    def remove(self, job_id: str) -> None:
        with Session(self.engine) as session, session.begin():
            session.execute(delete(Job).where(Job.id == job_id))


def _sqlite_pragmas(connection: DBAPIConnection, _record: ConnectionPoolEntry) -> None:
    cursor = connection.cursor()
    cursor.execute("PRAGMA journal_mode=WAL")
    cursor.execute("PRAGMA synchronous=NORMAL")
    cursor.close()
