"""Where chunks run: threads of the service's own process, or a Dask distributed cluster.

Both hand back futures with ``done()``, ``result()`` and ``cancel()``. On Dask every
chunk is submitted with ``retries``: a worker that dies costs the chunks it held (the
scheduler computes them again elsewhere), never the job.
"""

from __future__ import annotations

import threading
from concurrent.futures import ThreadPoolExecutor

from service.model import work

__all__ = ["LocalExecutor", "DaskExecutor", "make_executor"]


class LocalExecutor:
    """Chunks on a pool of threads of this process (numpy releases the GIL in its loops)."""

    name = "local"

    def __init__(self, workers: int) -> None:
        self.workers = workers
        self.pool = ThreadPoolExecutor(workers, thread_name_prefix="job-chunk")

    def submit(self, function, *args, cancelled: threading.Event | None = None):
        """``function(*args)`` on a pool thread, under ``cancelled``: a dismissed job's
        running chunk stops at its next :func:`service.model.work.check` and frees its
        thread for the next job's chunks."""
        return self.pool.submit(_bounded, cancelled, function, *args)

    def close(self) -> None:
        self.pool.shutdown(wait=False, cancel_futures=True)


class DaskExecutor:
    """Chunks on a Dask distributed cluster (``Client.submit``, ``retries``)."""

    name = "dask"

    def __init__(self, address: str, retries: int) -> None:
        from distributed import Client

        self.client = Client(address, timeout=30, set_as_default=False)
        self.retries = retries

    @property
    def workers(self) -> int:
        threads = self.client.nthreads()
        return max(1, sum(threads.values()))

    def submit(self, function, *args, cancelled: threading.Event | None = None):
        """``function(*args)`` on a worker; ``cancelled`` does not reach it (the event
        lives in this process): a dismissed job's chunk runs to its end there."""
        return self.client.submit(function, *args, retries=self.retries, pure=False)

    def close(self) -> None:
        self.client.close()


def _bounded(cancelled: threading.Event | None, function, *args):
    with work.bounded(cancelled=cancelled):
        return function(*args)


def make_executor(scheduler: str | None, workers: int, retries: int):
    if scheduler:
        return DaskExecutor(scheduler, retries)
    return LocalExecutor(workers)
