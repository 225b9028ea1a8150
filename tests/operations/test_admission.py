"""The points budget (service/api/admission.py), on an event loop of its own."""

from __future__ import annotations

import asyncio

import pytest
from prometheus_client import CollectorRegistry

from service.api.admission import SMALL, Admission
from service.evaluate.errors import ProblemError

BIG = SMALL + 1


def budget(points: int, wait: float = 5.0) -> tuple[Admission, CollectorRegistry]:
    registry = CollectorRegistry()
    return Admission(points, wait, registry=registry), registry


async def hold_for(admission: Admission, points: int, seconds: float, log: list, name: str):
    async with admission.hold(points):
        log.append(("start", name))
        await asyncio.sleep(seconds)
        log.append(("end", name))


async def test_work_over_the_budget_waits_for_room_first_come_first_served():
    admission, registry = budget(3 * BIG)
    log: list = []
    tasks = [asyncio.create_task(hold_for(admission, 2 * BIG, 0.1, log, "a")),
             asyncio.create_task(hold_for(admission, 2 * BIG, 0.1, log, "b")),
             asyncio.create_task(hold_for(admission, BIG, 0.1, log, "c"))]
    await asyncio.sleep(0.05)
    # a holds 2 of 3; b waits; c would fit, but comes after b: it waits too
    assert log == [("start", "a")]
    assert admission.in_use == 2 * BIG
    assert registry.get_sample_value("admission_bytes_in_flight") == 2 * BIG
    await asyncio.gather(*tasks)
    assert log[:4] == [("start", "a"), ("end", "a"), ("start", "b"), ("start", "c")]
    assert admission.in_use == 0
    assert registry.get_sample_value("admission_refusals_total") == 0


async def test_small_work_never_waits_behind_big_work():
    admission, _ = budget(2 * BIG)
    log: list = []
    big = [asyncio.create_task(hold_for(admission, 2 * BIG, 0.3, log, f"big{i}"))
           for i in range(2)]
    await asyncio.sleep(0.05)
    loop = asyncio.get_running_loop()
    start = loop.time()
    async with admission.hold(SMALL):
        waited = loop.time() - start
    assert waited < 0.01 and ("end", "big0") not in log
    await asyncio.gather(*big)


async def test_a_wait_past_the_limit_is_a_503_with_retry_after_and_counted():
    admission, registry = budget(BIG, wait=0.1)
    log: list = []
    holder = asyncio.create_task(hold_for(admission, BIG, 0.5, log, "holder"))
    await asyncio.sleep(0.02)
    with pytest.raises(ProblemError) as info:
        async with admission.hold(BIG):
            pass
    assert info.value.status == 503 and info.value.headers == {"Retry-After": "1"}
    assert registry.get_sample_value("admission_refusals_total") == 1
    await holder
    assert admission.in_use == 0 and not admission._waiters


async def test_work_larger_than_the_budget_runs_alone():
    admission, _ = budget(BIG)
    log: list = []
    await asyncio.gather(hold_for(admission, 10 * BIG, 0.05, log, "huge"),
                         hold_for(admission, BIG, 0.05, log, "next"))
    assert log == [("start", "huge"), ("end", "huge"), ("start", "next"), ("end", "next")]


async def test_a_waiter_that_goes_away_leaves_the_budget_whole():
    admission, _ = budget(BIG)
    log: list = []
    holder = asyncio.create_task(hold_for(admission, BIG, 0.2, log, "holder"))
    await asyncio.sleep(0.02)
    waiter = asyncio.create_task(hold_for(admission, BIG, 0.01, log, "waiter"))
    await asyncio.sleep(0.02)
    waiter.cancel()
    await holder
    with pytest.raises(asyncio.CancelledError):
        await waiter
    assert admission.in_use == 0 and not admission._waiters
    async with admission.hold(BIG):
        assert admission.in_use == BIG


async def test_the_metrics_show_the_budget(make_app):
    import httpx

    app = make_app(memory_in_flight_mib=123)
    async with httpx.AsyncClient(transport=httpx.ASGITransport(app=app),
                                 base_url="http://testserver") as client:
        text = (await client.get("/metrics")).text
    values = dict(line.rsplit(" ", 1) for line in text.splitlines()
                  if line.startswith("admission_"))
    assert float(values["admission_bytes_budget"]) == 123 * 2**20
    assert float(values["admission_bytes_in_flight"]) == 0
    assert float(values["admission_refusals_total"]) == 0
