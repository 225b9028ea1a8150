"""Quotas, fairness and retention of jobs, in process on a real SQLite file and a real
results folder: each quota's 429 and room again, two keys' jobs taken in turn, an
expired job leaving nothing behind, and their figures on /metrics."""

from __future__ import annotations

import asyncio
import datetime as dt
import os
import sqlite3
import time
import uuid
from concurrent.futures import ThreadPoolExecutor

import pytest

from service.jobs.queue import FairQueue
from service.jobs.quotas import QuotaExceeded, Quotas
from service.jobs.records import Store
from tests.conftest import problem

from .conftest import ASYNC, sweep_body, wait_final
from .live import postgres_server

KEYS = ["key-a", "key-b"]
#: The routes of the contract that run a job under ``Prefer: respond-async``.
STUDIES = ("/v1/sweeps", "/v1/samples", "/v1/sensitivity", "/v1/design",
           "/v1/steady-state/columns")


def _bearer(key: str) -> dict[str, str]:
    return {"Authorization": f"Bearer {key}"}


async def _submit(client, headers=None, points_per_axis: int = 3):
    return await client.post("/v1/sweeps", json=sweep_body(points_per_axis),
                             headers={**ASYNC, **(headers or {})})


async def _created(client, headers=None, points_per_axis: int = 3) -> str:
    response = await _submit(client, headers, points_per_axis)
    assert response.status_code == 201, response.text
    return response.headers["location"]


async def _until(condition, timeout: float = 20.0) -> None:
    deadline = time.monotonic() + timeout
    while not await condition():
        assert time.monotonic() < deadline, "condition not met in time"
        await asyncio.sleep(0.05)


def _folder_bytes(folder) -> int:
    """Bytes of every file under ``folder``, as the file system counts them."""
    return sum(os.path.getsize(os.path.join(root, name))
               for root, _, names in os.walk(folder) for name in names)


def _stamp(text: str) -> float:
    return dt.datetime.fromisoformat(text.replace("Z", "+00:00")).timestamp()


# --- quotas ---------------------------------------------------------------------------

async def test_active_jobs_over_the_quota_are_429_until_one_ends_or_is_dismissed(
        jobs_client, gate):
    async with jobs_client(job_max_active=2, job_runners=1) as client:
        first = await _created(client)
        second = await _created(client)
        over = await _submit(client)
        body = problem(over, 429)
        assert body["title"] == "Too Many Requests"
        assert body["detail"].startswith(
            "2 active jobs, the most a key may have (ATTITUDE_JOB_MAX_ACTIVE)")
        assert int(over.headers["retry-after"]) >= 1
        assert (await client.get("/v1/jobs")).json()["jobs"].__len__() == 2
        # dismissing one makes room for one
        assert (await client.delete(second)).json()["status"] == "dismissed"
        third = await _created(client)
        problem(await _submit(client), 429)
        # a job that ends makes room too
        gate.set()
        for location in (first, third):
            assert (await wait_final(client, location))["status"] == "successful"
        await _created(client)


async def test_stored_jobs_over_the_quota_are_429_until_one_is_dismissed(jobs_client):
    async with jobs_client(job_max_stored=2) as client:
        done = [await _created(client) for _ in range(2)]
        for location in done:
            assert (await wait_final(client, location))["status"] == "successful"
        over = await _submit(client)
        assert problem(over, 429)["detail"].startswith(
            "2 stored jobs, the most a key may have (ATTITUDE_JOB_MAX_STORED)")
        assert "retry-after" not in over.headers      # waiting frees nothing
        await client.delete(done[0])
        location = await _created(client)
        assert (await wait_final(client, location))["status"] == "successful"
        problem(await _submit(client), 429)


async def test_stored_bytes_over_the_quota_are_429_naming_the_bytes_on_disk(
        jobs_client, tmp_path):
    async with jobs_client(job_max_bytes=1000) as client:
        location = await _created(client, points_per_axis=20)
        assert (await wait_final(client, location))["status"] == "successful"
        on_disk = _folder_bytes(tmp_path / "results" / location.rsplit("/", 1)[-1])
        assert on_disk > 1000
        over = await _submit(client)
        assert problem(over, 429)["detail"].startswith(
            f"{on_disk} bytes of results stored, at or over the 1000 a key may have "
            "(ATTITUDE_JOB_MAX_BYTES)")
        await client.delete(location)
        await _created(client)


async def test_quotas_hold_per_key(jobs_client, gate):
    async with jobs_client(job_max_active=1, api_keys=KEYS) as client:
        await _created(client, _bearer("key-a"))
        problem(await _submit(client, _bearer("key-a")), 429)
        await _created(client, _bearer("key-b"))
        problem(await _submit(client, _bearer("key-b")), 429)


def _race(stores: list[Store], owner: str, attempts: int) -> int:
    """Submissions from threads of several stores at once: how many were added."""
    def submit(index: int) -> bool:
        try:
            stores[index % len(stores)].add_within(
                Quotas(active=3, stored=100, bytes=1 << 40), id=uuid.uuid4().hex,
                process_id="sweeps", owner=owner, request="{}", points_total=1,
                chunks_total=1, kind="columns", runner="test")
        except QuotaExceeded:
            return False
        return True

    with ThreadPoolExecutor(8) as pool:
        return sum(pool.map(submit, range(attempts)))


def test_processes_submitting_at_once_cannot_pass_a_quota_together(tmp_path):
    url = f"sqlite:///{tmp_path}/jobs.sqlite"
    stores = [Store(url), Store(url)]
    try:
        assert _race(stores, "owner", 16) == 3
        assert _race(stores, "other", 16) == 3
    finally:
        for store in stores:
            store.close()


@pytest.mark.slow  # a PostgreSQL server of its own
def test_processes_cannot_pass_a_quota_together_on_postgresql():
    with postgres_server() as server:
        stores = [Store(server.url.replace("postgresql://", "postgresql+psycopg://"))
                  for _ in range(2)]
        try:
            assert _race(stores, "owner", 16) == 3
        finally:
            for store in stores:
                store.close()


def test_an_older_table_gains_the_bytes_column(tmp_path):
    path = tmp_path / "jobs.sqlite"
    Store(f"sqlite:///{path}").close()
    with sqlite3.connect(path) as connection:
        connection.execute("ALTER TABLE jobs DROP COLUMN stored_bytes")
    store = Store(f"sqlite:///{path}")
    try:
        job = store.add(id="a" * 32, process_id="sweeps", owner="", request="{}",
                        points_total=1, chunks_total=1, kind="columns", runner="test")
        assert job.stored_bytes == 0
    finally:
        store.close()
    with sqlite3.connect(path) as connection:
        columns = [row[1] for row in connection.execute("PRAGMA table_info(jobs)")]
    assert "stored_bytes" in columns


# --- fairness -------------------------------------------------------------------------

def test_the_queue_takes_the_owner_served_least_recently():
    queue = FairQueue()
    for index in range(4):
        queue.append(f"a{index}", "a")
    assert queue.popleft() == ("a0", "a")
    queue.append("b0", "b")
    queue.append("c0", "c")
    queue.append("b1", "b")
    order = [queue.popleft()[0] for _ in range(len(queue))]
    assert order == ["b0", "c0", "a1", "b1", "a2", "a3"]
    with pytest.raises(IndexError):
        queue.popleft()


async def test_one_keys_queue_does_not_hold_back_another_keys_job(jobs_app, gate):
    import httpx

    app = jobs_app(job_runners=1, job_max_active=10, api_keys=KEYS)
    async with httpx.AsyncClient(transport=httpx.ASGITransport(app=app),
                                 base_url="http://testserver") as client:
        a_first = await _created(client, _bearer("key-a"))
        # the runner holds key a's first job (its chunk waits): the rest queue
        await _until(lambda: _status_is(client, a_first, "running", "key-a"))
        a_queued = [await _created(client, _bearer("key-a")) for _ in range(3)]
        b_job = await _created(client, _bearer("key-b"))
        gate.set()
        for location, key in [(a_first, "key-a"), *((q, "key-a") for q in a_queued),
                              (b_job, "key-b")]:
            final = await wait_final(client, location, headers=_bearer(key))
            assert final["status"] == "successful"
        store = app.state.jobs.store
        started = {location: store.get(location.rsplit("/", 1)[-1]).started
                   for location in [a_first, *a_queued, b_job]}
        # first come, first served would run key b's job last; in turns it is next
        order = sorted(started, key=started.__getitem__)
        assert order == [a_first, b_job, *a_queued]
        assert store.get(b_job.rsplit("/", 1)[-1]).finished <= started[a_queued[0]]


async def test_a_flood_from_one_key_meets_its_quota_and_the_other_key_runs_next(jobs_app,
                                                                                gate):
    import httpx

    app = jobs_app(job_max_active=4, api_keys=KEYS)     # two runners
    # the lifespan, as a server starts: its start-up loads numpy before requests come
    async with app.router.lifespan_context(app), httpx.AsyncClient(
            transport=httpx.ASGITransport(app=app), base_url="http://testserver") as client:
        flood = await asyncio.gather(*(_submit(client, _bearer("key-a")) for _ in range(20)))
        accepted = [r.headers["location"] for r in flood if r.status_code == 201]
        refused = [problem(r, 429) for r in flood if r.status_code != 201]
        assert len(accepted) == 4 and len(refused) == 16
        assert all(body["detail"].startswith("4 active jobs") for body in refused)
        b_job = await _created(client, _bearer("key-b"))
        gate.set()
        for location in accepted:
            await wait_final(client, location, headers=_bearer("key-a"))
        assert (await wait_final(client, b_job, headers=_bearer("key-b")))["status"] == (
            "successful")
        store = app.state.jobs.store
        started = sorted((store.get(location.rsplit("/", 1)[-1]).started, location)
                         for location in [*accepted, b_job])
        # two of key a's jobs were taken first, then key b's and a's third on the two
        # runners as they came free (which one records its start first varies); first
        # come, first served would run b's last, after a's fourth
        assert b_job in {location for _, location in started[2:4]}


async def _status_is(client, location, status, key) -> bool:
    return (await client.get(location, headers=_bearer(key))).json()["status"] == status


# --- retention ------------------------------------------------------------------------

async def test_an_expired_job_leaves_no_record_and_no_results(jobs_client, tmp_path):
    async with jobs_client(job_retention_seconds=2.0) as client:
        location = await _created(client)
        status = await wait_final(client, location)
        assert status["status"] == "successful"
        assert _stamp(status["expires"]) - _stamp(status["finished"]) == pytest.approx(2.0,
                                                                                      abs=2e-3)
        job_id = status["jobID"]
        folder = tmp_path / "results" / job_id
        assert folder.is_dir() and _folder_bytes(folder) > 0
        await _until(lambda: _gone(client, location), timeout=10)
        problem(await client.get(location + "/results"), 404)
        assert (await client.get("/v1/jobs")).json()["jobs"] == []

        async def swept() -> bool:
            with sqlite3.connect(tmp_path / "jobs.sqlite") as connection:
                count = connection.execute("SELECT count(*) FROM jobs WHERE id = ?",
                                           (job_id,)).fetchone()[0]
            return count == 0 and not folder.exists()

        await _until(swept, timeout=10)
        metrics = (await client.get("/metrics")).text
        assert _sample(metrics, "job_expired_total") == 1


async def _gone(client, location) -> bool:
    return (await client.get(location)).status_code == 404


async def test_active_jobs_have_no_expiry_and_a_dismissed_one_has(jobs_client, gate):
    async with jobs_client(job_retention_seconds=3600.0) as client:
        location = await _created(client)
        active = (await client.get(location)).json()
        assert active["status"] in ("accepted", "running") and "expires" not in active
        dismissed = (await client.delete(location)).json()
        assert _stamp(dismissed["expires"]) - _stamp(dismissed["finished"]) == (
            pytest.approx(3600.0, abs=2e-3))
        await asyncio.sleep(0.01)
        again = (await client.delete(location)).json()     # dismissed already: as it was
        assert (again["finished"], again["expires"]) == (dismissed["finished"],
                                                         dismissed["expires"])


# --- metrics and the document ---------------------------------------------------------

def _sample(metrics: str, name: str) -> float:
    for line in metrics.splitlines():
        if line.startswith(name + " "):
            return float(line.rsplit(" ", 1)[1])
    raise AssertionError(f"no {name} in /metrics")


async def test_metrics_count_bytes_per_status_and_owners_by_their_jobs(jobs_client,
                                                                        tmp_path):
    from service.api.auth import owner_of

    async with jobs_client(api_keys=KEYS) as client:
        locations = [await _created(client, _bearer(key))
                     for key in ("key-a", "key-a", "key-b")]
        for location, key in zip(locations, ("key-a", "key-a", "key-b"), strict=True):
            final = await wait_final(client, location, headers=_bearer(key))
            assert final["status"] == "successful"
        await client.delete(locations[1], headers=_bearer("key-a"))
        metrics = (await client.get("/metrics")).text
        on_disk = _folder_bytes(tmp_path / "results")
        assert on_disk > 0
        assert _sample(metrics, 'job_bytes{status="successful"}') == on_disk
        assert _sample(metrics, 'job_bytes{status="dismissed"}') == 0
        # two owners, one job stored each (the dismissed one counts for none)
        assert _sample(metrics, 'job_owner_jobs_bucket{le="1.0"}') == 2
        assert _sample(metrics, "job_owner_jobs_count") == 2
        assert _sample(metrics, "job_owner_jobs_sum") == 2
        assert _sample(metrics, "job_expired_total") == 0
        for key in KEYS:
            assert owner_of(key) not in metrics and key not in metrics


async def test_the_study_routes_document_the_quotas_429(jobs_client):
    async with jobs_client() as client:
        doc = (await client.get("/openapi.json")).json()
    for path in STUDIES:
        responses = doc["paths"][path]["post"]["responses"]
        assert "429" in responses, path
        assert "Retry-After" in responses["429"]["headers"]
        assert "ATTITUDE_JOB_MAX_ACTIVE" in responses["429"]["description"]
    assert "429" not in doc["paths"]["/v1/sweeps/plot"]["post"]["responses"]
    assert "expires" in doc["components"]["schemas"]["JobStatus"]["properties"]


async def test_a_study_routes_byte_form_answers_the_quotas_429_it_documents(jobs_client,
                                                                             gate):
    async with jobs_client(job_max_active=1) as client:
        doc = (await client.get("/openapi.json")).json()
        assert "429" in doc["paths"]["/v1/sweeps/csv"]["post"]["responses"]
        created = await client.post("/v1/sweeps/csv", json=sweep_body(3), headers=ASYNC)
        assert created.status_code == 201, created.text
        problem(await client.post("/v1/sweeps/csv", json=sweep_body(3), headers=ASYNC), 429)
