"""The app's job manager, made on first use, and its store called off the event loop: a
store that cannot be read or written is a 503 with ``Retry-After``, a submission over
one of its key's quotas a 429 naming the quota (:func:`in_store`)."""

from __future__ import annotations

from typing import TYPE_CHECKING, TypeVar, TypeVarTuple

from anyio import to_thread
from fastapi import FastAPI, Request

from service.evaluate.errors import ProblemError

from .auth import OWNER
from .job_status import expired
from .openapi import path_parameter

if TYPE_CHECKING:
    from collections.abc import Callable

    from service.jobs.manager import Manager
    from service.jobs.table import View

__all__ = ["manager_of", "in_store", "job_of", "JOB_ID"]

#: The path parameter of the operations on one job.
JOB_ID = path_parameter("job_id", {"type": "string"}, "The job's id")


async def manager_of(app: FastAPI) -> Manager:
    if app.state.jobs is None:
        async with app.state.jobs_lock:
            if app.state.jobs is None:
                from service.jobs.manager import Manager

                manager = await in_store(Manager, app.state.settings)
                await to_thread.run_sync(manager.start)
                app.state.jobs = manager
    jobs: Manager = app.state.jobs
    return jobs


def _unavailable(detail: str) -> ProblemError:
    from service.jobs.store_faults import RETRY_SECONDS

    return ProblemError(503, detail, headers={"Retry-After": str(RETRY_SECONDS)},
                        kind="store-unavailable")


_T = TypeVar("_T")
_Ts = TypeVarTuple("_Ts")


async def in_store(function: Callable[[*_Ts], _T], *args: *_Ts) -> _T:
    """``function(*args)`` off the event loop; a job store that cannot be read or
    written is a 503 that says so, with ``Retry-After``."""
    from service.jobs.quotas import QuotaExceeded
    from service.jobs.store_faults import StoreUnavailable

    try:
        return await to_thread.run_sync(function, *args)
    except StoreUnavailable as error:
        raise _unavailable(error.detail) from None
    except QuotaExceeded as error:
        headers = ({"Retry-After": str(error.retry_after)} if error.retry_after is not None
                   else None)
        raise ProblemError(429, error.detail, headers=headers, kind="job-quota") from None


async def job_of(request: Request) -> tuple[Manager, View]:
    manager = await manager_of(request.app)
    job_id = request.path_params["job_id"]
    job = await in_store(manager.store.get, job_id, request.scope.get(OWNER, ""))
    if job is None or expired(job, manager):
        raise ProblemError(404, f"no job {job_id[:64]!r}")
    return manager, job
