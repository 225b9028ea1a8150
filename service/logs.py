"""Structured logs: one JSON object per line on standard output, written by a
thread of their own: a request only queues its record (formatting and writing are
off its critical path)."""

from __future__ import annotations

import atexit
import logging
import logging.handlers
import queue
import sys
import time

import orjson

__all__ = ["JsonFormatter", "configure_logging", "ACCESS_LOGGER"]

ACCESS_LOGGER = "service.access"


class JsonFormatter(logging.Formatter):
    """``{"time", "level", "logger", "message", ...extra fields}`` as one JSON line."""

    def format(self, record: logging.LogRecord) -> str:
        entry = {"time": time.strftime("%Y-%m-%dT%H:%M:%S", time.gmtime(record.created))
                 + f".{int(record.msecs):03d}Z",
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


_listener: logging.handlers.QueueListener | None = None


def _stop_listener() -> None:
    global _listener
    if _listener is not None:
        _listener.stop()          # writes what is queued
        _listener = None


def flush_logs() -> None:
    """Write every queued record now (before a process ends by a signal, which runs
    no exit handlers)."""
    if _listener is not None:
        _listener.stop()
        _listener.start()


def configure_logging(level: str = "info") -> None:
    """JSON lines on stdout for the service's and uvicorn's loggers, at ``level``,
    written by a listener thread (stopped, queue flushed, at exit)."""
    global _listener
    _stop_listener()
    output = logging.StreamHandler(sys.stdout)
    output.setFormatter(JsonFormatter())
    records: queue.SimpleQueue = queue.SimpleQueue()
    _listener = logging.handlers.QueueListener(records, output)
    _listener.start()
    handler = _Enqueue(records)
    for name in ("", "uvicorn", "uvicorn.error"):
        logger = logging.getLogger(name)
        logger.handlers[:] = [handler]
        logger.propagate = name == ""
        logger.setLevel(level.upper())
    logging.getLogger("uvicorn.access").disabled = True  # the service logs each request


atexit.register(_stop_listener)
