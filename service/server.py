"""Serving: gunicorn's arbiter over uvicorn workers (uvloop, the guarded httptools
protocol of :mod:`service.connections`), with a drain on SIGTERM.

gunicorn binds the socket, starts ``workers`` worker processes (uvicorn-worker's
worker class, here with a draining server), replaces a worker that dies, and
restarts a worker after ``max_requests`` (+ up to ``max_requests_jitter``) requests
when that setting is on. One worker goes through gunicorn too: a worker killed
(say by the kernel's out-of-memory killer, which picks the largest process) is
replaced without the container restarting, and there is one code path to test.

On SIGTERM gunicorn passes the signal to every worker. Each first drains:
``/readyz`` answers 503 for ``drain_seconds`` while requests are still served, so
that a load balancer stops sending new ones; then uvicorn's graceful shutdown lets
in-flight requests finish (at most ``graceful_shutdown_seconds``) and the worker
exits; gunicorn waits for them (``graceful_timeout`` covers both) and exits 0.
SIGINT (Ctrl-C) does the same: gunicorn's own SIGINT is a quick shutdown by SIGQUIT,
which uvicorn's worker does not act on, so the worker would be killed at the
graceful timeout instead of draining.
"""

from __future__ import annotations

import logging
import math
import resource
import signal
import sys
import threading
from typing import TYPE_CHECKING, Any

import uvicorn
from gunicorn.app.base import BaseApplication
from gunicorn.arbiter import Arbiter
from uvicorn_worker import UvicornWorker

from service import connections
from service.logs import configure_logging, flush_logs
from service.settings import Settings

if TYPE_CHECKING:
    import socket
    from types import FrameType

    from fastapi import FastAPI

__all__ = ["DrainingServer", "Worker", "gunicorn_options", "serve"]

#: Spare file descriptors a worker keeps beyond its connection cap (files, pipes).
SPARE_DESCRIPTORS = 64


def _mark_draining() -> None:
    import service.main

    # a flag of its own: a SIGTERM may come while start-up is still to set ``ready``
    service.main.app.state.draining = True


class DrainingServer(uvicorn.Server):
    """A uvicorn server that drains for ``drain_seconds`` on the first SIGTERM."""

    def __init__(self, config: uvicorn.Config, drain_seconds: float) -> None:
        super().__init__(config)
        self.drain_seconds = drain_seconds
        self.draining = False
        self._drain: threading.Timer | None = None

    def handle_exit(self, sig: int, frame: FrameType | None) -> None:
        if sig == signal.SIGTERM and self.draining and self._drain is not None \
                and self._drain.is_alive():
            # Ctrl-C reaches the whole process group: this worker drains on its SIGINT,
            # and the SIGTERM gunicorn's master then forwards is the same request
            return
        if sig in (signal.SIGTERM, signal.SIGINT) and self.drain_seconds > 0 and not self.draining:
            self.draining = True
            _mark_draining()
            timer = threading.Timer(self.drain_seconds, super().handle_exit, (sig, frame))
            timer.daemon = True
            timer.start()
            self._drain = timer
            return
        super().handle_exit(sig, frame)

    async def _serve(self, sockets: list[socket.socket] | None = None) -> None:
        try:
            await super()._serve(sockets)
        finally:
            # uvicorn then re-raises the signal that stopped it: no exit handlers run
            flush_logs()


def _raise_descriptor_limit(wanted: int) -> int:
    """Raise the soft limit of open files towards ``wanted`` (within the hard limit);
    the soft limit in force."""
    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    target = wanted if hard == resource.RLIM_INFINITY else min(wanted, hard)
    if target > soft:
        resource.setrlimit(resource.RLIMIT_NOFILE, (target, hard))
        soft = target
    return soft


def configure_limits(settings: Settings) -> None:
    """Put the connection limits of ``settings`` in force in this process.

    The connection cap is kept below the open-file limit, so that a new connection is
    always accepted and answered (503) rather than reset by the kernel.
    """
    limits = connections.LIMITS
    soft = _raise_descriptor_limit(settings.max_connections + SPARE_DESCRIPTORS)
    limits.max_connections = min(settings.max_connections, soft - SPARE_DESCRIPTORS)
    limits.max_head_bytes = settings.max_head_bytes
    limits.head_timeout = settings.head_timeout_seconds
    limits.body_timeout = settings.body_timeout_seconds


# uvicorn-worker and gunicorn ship no types: their classes are Any, which strict mypy
# does not let a class subclass
class Worker(UvicornWorker):  # type: ignore[misc]
    """uvicorn-worker's worker, serving with :class:`DrainingServer`, uvloop and the
    guarded protocol, logging JSON lines."""

    CONFIG_KWARGS = {"loop": "uvloop", "http": connections.GuardedHttpToolsProtocol,
                     "lifespan": "on", "access_log": False}

    # gunicorn's worker arguments, passed on as they come (gunicorn ships no types)
    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.settings = Settings()
        self.config.timeout_graceful_shutdown = self.settings.graceful_shutdown_seconds

    async def _serve(self) -> None:
        configure_logging(self.settings.log_level)
        configure_limits(self.settings)
        self.config.app = self.wsgi
        connections.LIMITS.on_reject = self.wsgi.state.metrics.connection_closed
        server = DrainingServer(self.config, self.settings.drain_seconds)
        self._install_sigquit_handler()
        await server.serve(sockets=self.sockets)
        if not server.started:
            raise SystemExit(Arbiter.WORKER_BOOT_ERROR)


def _bind(host: str, port: int) -> str:
    return f"[{host}]:{port}" if ":" in host else f"{host}:{port}"


def gunicorn_options(settings: Settings) -> dict[str, object]:
    """gunicorn's settings for ``settings``."""
    return {
        "bind": [_bind(settings.host, settings.port)],
        "workers": settings.workers,
        "worker_class": f"{__name__}.Worker",
        "keepalive": settings.keep_alive_seconds,
        # a worker whose event loop is blocked this long is killed and replaced
        "timeout": settings.worker_timeout_seconds,
        "graceful_timeout": (math.ceil(settings.drain_seconds)
                             + settings.graceful_shutdown_seconds + 2),
        "max_requests": settings.max_requests,
        "max_requests_jitter": settings.max_requests_jitter,
        "loglevel": settings.log_level.lower(),
        "accesslog": None,                    # the service writes its own JSON access log
        "errorlog": "-",
        "proc_name": "suspension-attitude",
    }


class DrainingArbiter(Arbiter):  # type: ignore[misc]  # see Worker
    """gunicorn's arbiter with SIGINT handled as SIGTERM: the workers drain."""

    def handle_int(self) -> None:
        self.handle_term()


class Application(BaseApplication):  # type: ignore[misc]  # see Worker
    """gunicorn, configured from :class:`Settings` rather than its command line."""

    def __init__(self, settings: Settings) -> None:
        self.settings = settings
        super().__init__()

    def load_config(self) -> None:
        for key, value in gunicorn_options(self.settings).items():
            self.cfg.set(key, value)
        if "control_socket_disable" in self.cfg.settings:
            # gunicorn >= 24's control socket lives in $HOME, which the container lacks
            self.cfg.set("control_socket_disable", True)

    def load(self) -> FastAPI:
        from service.main import app

        return app

    def run(self) -> None:
        try:
            DrainingArbiter(self).run()
        except RuntimeError as exc:
            print(f"\nError: {exc}\n", file=sys.stderr)
            sys.stderr.flush()
            sys.exit(1)


def serve(settings: Settings | None = None) -> None:
    """Serve the API until stopped (what ``python -m service`` does)."""
    settings = settings or Settings()
    configure_logging(settings.log_level)
    logging.getLogger(__name__).info(
        "serving", extra={"fields": {"workers": settings.workers, "port": settings.port}})
    Application(settings).run()
