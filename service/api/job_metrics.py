"""The jobs' figures on ``/metrics`` (:class:`Collector`, registered by
:func:`service.api.jobs.install`)."""

from __future__ import annotations

from collections.abc import Iterator
from typing import TYPE_CHECKING

from fastapi import FastAPI

from .job_status import STATUSES

if TYPE_CHECKING:
    from prometheus_client.metrics_core import Metric

    from service.jobs.manager import Manager

__all__ = ["Collector", "OWNER_BUCKETS"]

#: Upper bounds of the buckets of ``job_owner_jobs``: owners by their stored jobs.
OWNER_BUCKETS = (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000)


class Collector:
    """``jobs{status}``, ``job_bytes{status}``, ``job_owner_jobs`` (a histogram of the
    owners' stored jobs: how many owners have how many, never who),
    ``job_expired_total``, ``job_chunks_done_total``, ``job_points_per_second``,
    ``job_queue_length``, ``job_event_streams``."""

    def __init__(self, app: FastAPI) -> None:
        self.app = app

    def describe(self) -> list[Metric]:
        return []

    def collect(self) -> Iterator[Metric]:
        from prometheus_client.core import (
            CounterMetricFamily,
            GaugeMetricFamily,
            HistogramMetricFamily,
        )

        from service.jobs.store_faults import StoreUnavailable

        manager: Manager | None = self.app.state.jobs
        jobs = GaugeMetricFamily("jobs", "Jobs by status, in the database shared by the "
                                         "service's processes", labels=["status"])
        try:
            counts = (manager.store.counts() if manager is not None
                      else dict.fromkeys(STATUSES, 0))
        except StoreUnavailable:          # unknown while the store is away: not reported
            counts = {}
        for status, count in counts.items():
            jobs.add_metric([status], count)
        yield jobs
        stored = GaugeMetricFamily("job_bytes", "Bytes of job results stored, by status "
                                                "(written so far, for running jobs)",
                                   labels=["status"])
        owners = HistogramMetricFamily("job_owner_jobs", "Owners (API keys; without keys "
                                       "the one anonymous owner) by their stored jobs")
        try:
            sizes = (manager.store.bytes_by_status() if manager is not None
                     else dict.fromkeys(STATUSES, 0))
            per_owner = manager.store.jobs_per_owner() if manager is not None else []
        except StoreUnavailable:
            sizes, per_owner = {}, None
        for status, size in sizes.items():
            stored.add_metric([status], size)
        yield stored
        if per_owner is not None:
            buckets = [(str(float(bound)), sum(count <= bound for count in per_owner))
                       for bound in OWNER_BUCKETS]
            owners.add_metric([], [*buckets, ("+Inf", len(per_owner))], sum(per_owner))
        yield owners
        yield CounterMetricFamily("job_expired", "Expired jobs (records and results) deleted "
                                                 "by this process",
                                  value=manager.expired if manager else 0)
        yield CounterMetricFamily("job_chunks_done", "Job chunks computed and written by "
                                                     "this process",
                                  value=manager.chunks_done if manager else 0)
        yield GaugeMetricFamily("job_points_per_second", "Job points computed and written "
                                "per second by this process, over the last 10 s",
                                value=manager.points_per_second() if manager else 0.0)
        yield GaugeMetricFamily("job_queue_length", "Jobs accepted by this process and "
                                "waiting for a runner", value=manager.queue_length()
                                if manager else 0)
        yield GaugeMetricFamily("job_event_streams", "Event streams of active jobs open on "
                                "this process", value=self.app.state.event_streams.open)
