"""Serving with uvicorn: uvloop, httptools, the configured workers, a drain on SIGTERM.

On SIGTERM the server first drains: ``/readyz`` answers 503 for
``drain_seconds`` while requests are still served, so that a load balancer stops
sending new ones; then uvicorn's graceful shutdown lets in-flight requests finish
(at most ``graceful_shutdown_seconds``) and the process exits. A second signal, or
SIGINT (Ctrl-C), skips the drain.
"""

from __future__ import annotations

import signal
import threading

import uvicorn
from uvicorn.supervisors import Multiprocess

from service.logs import configure_logging
from service.settings import Settings

__all__ = ["DrainingServer", "serve"]

APP = "service.main:app"


def _mark_draining() -> None:
    import service.main

    service.main.app.state.ready = False


class DrainingServer(uvicorn.Server):
    """A uvicorn server that drains for ``drain_seconds`` on the first SIGTERM."""

    def __init__(self, config: uvicorn.Config, drain_seconds: float) -> None:
        super().__init__(config)
        self.drain_seconds = drain_seconds
        self.draining = False

    def handle_exit(self, sig, frame) -> None:
        if sig == signal.SIGTERM and self.drain_seconds > 0 and not self.draining:
            self.draining = True
            _mark_draining()
            timer = threading.Timer(self.drain_seconds, super().handle_exit, (sig, frame))
            timer.daemon = True
            timer.start()
            return
        super().handle_exit(sig, frame)


def config(settings: Settings) -> uvicorn.Config:
    return uvicorn.Config(
        APP, host=settings.host, port=settings.port, workers=settings.workers,
        loop="uvloop", http="httptools", lifespan="on", log_config=None,
        access_log=False, log_level=settings.log_level.lower(),
        timeout_keep_alive=settings.keep_alive_seconds,
        timeout_graceful_shutdown=settings.graceful_shutdown_seconds,
    )


def serve(settings: Settings | None = None) -> None:
    """Serve the API until stopped (what ``python -m service`` does)."""
    settings = settings or Settings()
    configure_logging(settings.log_level)
    cfg = config(settings)
    server = DrainingServer(cfg, settings.drain_seconds)
    if settings.workers > 1:
        Multiprocess(cfg, target=server.run, sockets=[cfg.bind_socket()]).run()
    else:
        server.run()
