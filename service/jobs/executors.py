"""Where chunks run: threads of the service's own process, or a Dask distributed cluster.

Both hand back futures with ``done()``, ``result()`` and ``cancel()``. On Dask every
chunk is submitted with ``retries``: a worker that dies costs the chunks it held (the
scheduler computes them again elsewhere), never the job.
"""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

__all__ = ["LocalExecutor", "DaskExecutor", "make_executor"]


class LocalExecutor:
    """Chunks on a pool of threads of this process (numpy releases the GIL in its loops)."""

    name = "local"

    def __init__(self, workers: int) -> None:
        self.workers = workers
        self.pool = ThreadPoolExecutor(workers, thread_name_prefix="job-chunk")

    def submit(self, function, *args):
        return self.pool.submit(function, *args)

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

    def submit(self, function, *args):
        return self.client.submit(function, *args, retries=self.retries, pure=False)

    def close(self) -> None:
        self.client.close()


def make_executor(scheduler: str | None, workers: int, retries: int):
    if scheduler:
        return DaskExecutor(scheduler, retries)
    return LocalExecutor(workers)
