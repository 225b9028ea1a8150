"""Serving with uvicorn: uvloop, httptools, the configured workers, a drain on SIGTERM.

On SIGTERM the server first drains: ``/readyz`` answers 503 for
``drain_seconds`` while requests are still served, so that a load balancer stops
sending new ones; then uvicorn's graceful shutdown lets in-flight requests finish
(at most ``graceful_shutdown_seconds``) and the process exits. A second signal, or
SIGINT (Ctrl-C), skips the drain.

With more than one worker, this process binds the socket, starts the workers
(each a draining server on the shared socket), passes SIGTERM and SIGINT on to them
and exits when they all have, with a non-zero status if any of them failed.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
import threading

import uvicorn

from service.logs import configure_logging
from service.settings import Settings

__all__ = ["DrainingServer", "serve"]

APP = "service.main:app"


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


def _worker(sockets) -> None:
    """One worker process: a draining server on the shared socket."""
    settings = Settings()
    configure_logging(settings.log_level)
    DrainingServer(config(settings), settings.drain_seconds).run(sockets=sockets)


def _serve_workers(settings: Settings) -> int:
    sockets = [config(settings).bind_socket()]
    context = multiprocessing.get_context("spawn")
    workers = [context.Process(target=_worker, args=(sockets,)) for _ in range(settings.workers)]
    for worker in workers:
        worker.start()

    def pass_on(sig, frame) -> None:
        for worker in workers:
            if worker.is_alive() and worker.pid is not None:
                os.kill(worker.pid, signal.SIGTERM)

    signal.signal(signal.SIGTERM, pass_on)
    signal.signal(signal.SIGINT, pass_on)
    for worker in workers:
        worker.join()
    return 0 if all(w.exitcode in (0, -signal.SIGTERM) for w in workers) else 1


def serve(settings: Settings | None = None) -> None:
    """Serve the API until stopped (what ``python -m service`` does)."""
    settings = settings or Settings()
    configure_logging(settings.log_level)
    if settings.workers > 1:
        raise SystemExit(_serve_workers(settings))
    DrainingServer(config(settings), settings.drain_seconds).run()
