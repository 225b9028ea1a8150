"""The job store's faults: a database that cannot be read or written raises
:class:`StoreUnavailable` (never the driver's error), with the reason in words.

A SQLite file opened at start is watched (:class:`SqliteFile`): deleted or truncated
under the service, the store is unavailable until the file is back. A SQLite file on a
read-only folder (WAL mode cannot open it there) is read through an immutable,
read-only connection: the records of finished jobs stay readable.
"""

from __future__ import annotations

import errno
import functools
import os
import sqlite3
import urllib.parse
from collections.abc import Callable
from typing import Concatenate, ParamSpec, TypeVar

from sqlalchemy import create_engine
from sqlalchemy import exc as sql_errors
from sqlalchemy.engine import Engine, make_url
from sqlalchemy.orm import Session
from sqlalchemy.pool import NullPool

__all__ = ["RETRY_SECONDS", "SqliteFile", "StoreUnavailable"]

#: Seconds a client is told to wait (``Retry-After``) while the store is unavailable.
RETRY_SECONDS = 5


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


def _sqlite_file(url: str) -> str | None:
    """The path of the SQLite file of ``url``; None for another database, an in-memory
    one or a URL with options (opened as given)."""
    parsed = make_url(url)
    if parsed.get_backend_name() != "sqlite" or parsed.query:
        return None
    if not parsed.database or parsed.database == ":memory:":
        return None
    return os.path.abspath(parsed.database)


_R = TypeVar("_R")


class SqliteFile:
    """A store's SQLite file (``path``; None for another database): opened read-write
    and never created, watched while the service runs, read read-only when it cannot
    be written."""

    path: str | None
    engine: Engine
    #: The file opened (device, inode); None until it is, or for another database.
    _identity: tuple[int, int] | None
    _reader: Engine | None

    def _connect(self) -> sqlite3.Connection:
        assert self.path is not None
        return sqlite3.connect(f"file:{urllib.parse.quote(self.path)}?mode=rw", uri=True,
                               check_same_thread=False, timeout=30)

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


_P = ParamSpec("_P")
_S = TypeVar("_S", bound=SqliteFile)


def _guarded(doing: str) -> Callable[[Callable[Concatenate[_S, _P], _R]],
                                     Callable[Concatenate[_S, _P], _R]]:
    """A store method whose database faults raise :class:`StoreUnavailable` saying
    that the store could not be ``doing`` ("read", "written")."""
    def wrap(method: Callable[Concatenate[_S, _P], _R]) -> Callable[Concatenate[_S, _P], _R]:
        def guarded(self: _S, /, *args: _P.args, **kwargs: _P.kwargs) -> _R:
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
