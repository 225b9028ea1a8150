"""What the job store and the results store are rid of: at start, results with no
record and successful records whose results are gone; while running, the jobs whose
retention has passed (record first, then results)."""

from __future__ import annotations

import logging
import re
from typing import TYPE_CHECKING

from .table import FINAL

if TYPE_CHECKING:
    from .records import Store
    from .results import Results

__all__ = ["clean_up_stores", "sweep_expired"]

log = logging.getLogger("service.jobs")

#: The name of a job's folder in the results store (its id).
_JOB_ID = re.compile(r"^[0-9a-f]{32}$")


def clean_up_stores(store: Store, results: Results) -> tuple[int, int]:
    """Delete the results that no record names and the records of successful jobs
    whose results are gone; one log line with both counts.

    The results are listed before the records are read: a job's record is written
    before its results, so a folder listed has its record in the later read."""
    fs, root = results.fs, results.root
    try:
        listed = fs.ls(root, detail=False)
    except FileNotFoundError:
        listed = []
    folders = {name.rstrip("/").rsplit("/", 1)[-1] for name in listed}
    folders = {name for name in folders if _JOB_ID.match(name)}
    known = store.kinds()
    orphans = sorted(folders - set(known))
    for job_id in orphans:
        results.delete(job_id)
    lost = 0
    for job_id, kind in store.kinds("successful").items():
        if (job_id not in folders or not results.exists(job_id, kind)) \
                and store.remove(job_id, only_if=("successful",)):
            results.delete(job_id)
            lost += 1
    log.info("jobs: start-up clean-up: %d results with no record deleted, %d records "
             "of successful jobs whose results were gone deleted", len(orphans), lost)
    return len(orphans), lost


def sweep_expired(store: Store, results: Results, before: float) -> int:
    """Delete the jobs that finished before ``before``: each record, then its results
    (a process that stops between the two leaves a folder that the next start cleans
    up); how many this call deleted. Several processes may sweep at once: the one
    whose delete removed the record deletes the results."""
    swept = 0
    for job_id in store.expired(before):
        if store.remove(job_id, only_if=FINAL):
            results.delete(job_id)
            swept += 1
    return swept
