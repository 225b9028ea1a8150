"""Structured logs: one JSON object per line on standard output, written by a
thread of their own: a request only queues its record (formatting and writing are
off its critical path)."""

from __future__ import annotations

import atexit
import logging
import logging.handlers
import queue
import sys
import threading
import time
from collections.abc import Mapping
from typing import TextIO, TypeAlias

import orjson

__all__ = ["JsonFormatter", "access_line", "configure_logging", "flush_logs", "log_access",
           "ACCESS_LOGGER"]

ACCESS_LOGGER = "service.access"

#: What the writer thread is given: a record, or an access-log entry (time, fields).
_Entry: TypeAlias = "logging.LogRecord | tuple[float, Mapping[str, object]]"


def _stamp(created: float, msecs: float) -> str:
    """The UTC time of a log line, to the millisecond: ``2026-01-31T12:00:00.123Z``."""
    return time.strftime("%Y-%m-%dT%H:%M:%S", time.gmtime(created)) + f".{int(msecs):03d}Z"


def access_line(created: float, fields: Mapping[str, object]) -> str:
    """An access-log line, as :class:`JsonFormatter` writes the record of
    :func:`log_access` (made straight from the entry: no record to build)."""
    return orjson.dumps({"time": _stamp(created, (created % 1) * 1000), "level": "info",
                         "logger": ACCESS_LOGGER, "message": "request", **fields},
                        default=str).decode()


class JsonFormatter(logging.Formatter):
    """``{"time", "level", "logger", "message", ...extra fields}`` as one JSON line."""

    def format(self, record: logging.LogRecord) -> str:
        entry = {"time": _stamp(record.created, record.msecs),
                 "level": record.levelname.lower(), "logger": record.name,
                 "message": record.getMessage()}
        fields = getattr(record, "fields", None)
        if fields:
            entry.update(fields)
        if record.exc_info:
            entry["exception"] = self.formatException(record.exc_info)
        return orjson.dumps(entry, default=str).decode()


class _Enqueue(logging.handlers.QueueHandler):
    """Queues the record itself: the JSON formatter, in the writing thread, reads its
    arguments, extra fields and exception."""

    def prepare(self, record: logging.LogRecord) -> logging.LogRecord:
        return record


class _Writer(threading.Thread):
    """Writes the queued records every :data:`WRITE_PERIOD` seconds, all that came in
    one write: waking once per period rather than once per record keeps it from
    contending with the event loop. An access-log entry, queued as (time, fields),
    becomes its line here (:func:`access_line`)."""

    def __init__(self, stream: TextIO) -> None:
        super().__init__(name="log-writer", daemon=True)
        self.records: queue.SimpleQueue[_Entry] = queue.SimpleQueue()
        self.stream = stream
        self.formatter = JsonFormatter()
        self.stopping = threading.Event()
        self.lock = threading.Lock()

    def run(self) -> None:
        while not self.stopping.wait(WRITE_PERIOD):
            self.drain()
        self.drain()

    def drain(self) -> None:
        """Write what is queued (from any thread)."""
        with self.lock:
            lines = []
            while True:
                try:
                    entry = self.records.get_nowait()
                except queue.Empty:
                    break
                try:
                    lines.append(access_line(*entry) if isinstance(entry, tuple)
                                 else self.formatter.format(entry))
                except Exception:           # a record that cannot be formatted is dropped
                    continue
            if lines:
                self.stream.write("\n".join(lines) + "\n")
                self.stream.flush()

    def stop(self) -> None:
        self.stopping.set()
        if self.is_alive():
            self.join()
        self.drain()


#: How often the writer thread writes what is queued [s].
WRITE_PERIOD = 0.05

_writer: _Writer | None = None


def log_access(fields: Mapping[str, object]) -> None:
    """One access-log line, queued as it is for the writing thread, which makes the
    record, formats and writes it: no logging machinery on the request's path."""
    if _writer is not None:
        _writer.records.put((time.time(), fields))
    else:
        logging.getLogger(ACCESS_LOGGER).info("request", extra={"fields": fields})


def _stop_writer() -> None:
    global _writer
    if _writer is not None:
        _writer.stop()          # writes what is queued
        _writer = None


def flush_logs() -> None:
    """Write every queued record now (before a process ends by a signal, which runs
    no exit handlers)."""
    if _writer is not None:
        _writer.drain()


def configure_logging(level: str = "info") -> None:
    """JSON lines on stdout for the service's and uvicorn's loggers, at ``level``,
    written by a thread of their own (stopped, queue written, at exit)."""
    global _writer
    _stop_writer()
    _writer = _Writer(sys.stdout)
    _writer.start()
    handler = _Enqueue(_writer.records)
    for name in ("", "uvicorn", "uvicorn.error"):
        logger = logging.getLogger(name)
        logger.handlers[:] = [handler]
        logger.propagate = name == ""
        logger.setLevel(level.upper())
    logging.getLogger("uvicorn.access").disabled = True  # the service logs each request


atexit.register(_stop_writer)
