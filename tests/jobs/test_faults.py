"""Faults end jobs, never runners: real file systems that fill or refuse writes, a
SQLite file truncated or deleted under the service (no mock of the file system or
the database).

A full file system is a small tmpfs (mounted here when the tests run as root); a
read-only folder is a read-only bind mount of it over itself as root (root ignores
file modes), its modes taken away otherwise.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import os
import shutil
import sqlite3
import subprocess
import time
import uuid

import pytest

from service.api import jobs as jobs_api
from tests.conftest import problem

from .conftest import ASYNC, sweep_body, wait_final
from .live import postgres_server

ROOT = os.geteuid() == 0
STORE_FAILED = "the job store could not be "
RESULTS_FAILED = "the results store could not be written: "


def _mount(*args: str) -> bool:
    return subprocess.run(["mount", *args], capture_output=True).returncode == 0


@pytest.fixture
def small_fs(tmp_path):
    """A 1 MiB tmpfs: a file system that fills."""
    if not ROOT:
        pytest.skip("a file system that fills is a tmpfs, which only root may mount")
    path = tmp_path / "small"
    path.mkdir()
    if not _mount("-t", "tmpfs", "-o", "size=1m", "tmpfs", str(path)):
        pytest.skip("mounting a tmpfs is not allowed here")
    yield path
    subprocess.run(["umount", "-l", str(path)], check=True)


@contextlib.contextmanager
def read_only(path):
    """``path`` (a folder) read-only while inside, for root too."""
    if ROOT:
        if not _mount("--bind", str(path), str(path)):
            pytest.skip("bind mounts are not allowed here")
        try:
            assert _mount("-o", "remount,bind,ro", str(path))
            yield
        finally:
            subprocess.run(["umount", "-l", str(path)], check=True)
    else:
        modes = {}
        for folder, _, files in os.walk(path):
            for name in [folder, *(os.path.join(folder, f) for f in files)]:
                modes[name] = os.stat(name).st_mode
                os.chmod(name, modes[name] & ~0o222)
        try:
            yield
        finally:
            for name, mode in modes.items():
                os.chmod(name, mode)


def _leftovers(folder) -> list[str]:
    """Every file under ``folder`` (partial or not)."""
    return [os.path.join(where, name) for where, _, names in os.walk(folder) for name in names]


def _runners_alive(app) -> bool:
    manager = app.state.jobs
    return bool(manager.threads) and all(thread.is_alive() for thread in manager.threads)


async def _submit(client, points_per_axis=3, **body):
    response = await client.post("/v1/sweeps", json={**sweep_body(points_per_axis), **body},
                                 headers=ASYNC)
    assert response.status_code == 201, response.text
    return response.headers["location"]


async def _small_job_succeeds(client) -> dict:
    status = await wait_final(client, await _submit(client))
    assert status["status"] == "successful", status
    return status


def _unavailable(response) -> dict:
    body = problem(response, 503)
    assert int(response.headers["retry-after"]) > 0
    assert body["detail"].startswith(STORE_FAILED), body
    assert body["type"] == "/problems/store-unavailable"
    return body


async def _readiness(client, expected: int, timeout: float = 5.0) -> None:
    """``/readyz`` answers ``expected`` within ``timeout`` (its probe is reused for a
    second)."""
    deadline = time.monotonic() + timeout
    while (status := (await client.get("/readyz")).status_code) != expected:
        assert time.monotonic() < deadline, f"/readyz stays {status}, not {expected}"
        await asyncio.sleep(0.1)


def _checkpoint(path) -> None:
    """Everything of the WAL written into the database file itself, as SQLite does by
    itself every thousand pages: what a truncation then takes away is the data."""
    with contextlib.closing(sqlite3.connect(path)) as connection:
        connection.execute("PRAGMA wal_checkpoint(TRUNCATE)")


def _backup(path, to) -> None:
    with contextlib.closing(sqlite3.connect(path)) as source, \
            contextlib.closing(sqlite3.connect(to)) as copy:
        source.backup(copy)


@pytest.mark.parametrize("on_it", ["results", "data"])
async def test_a_full_results_store_fails_the_job_and_the_runner_goes_on(jobs_app, small_fs,
                                                                         on_it):
    # the results alone on the small file system, or the whole data folder (the
    # records' database beside them)
    where = ({"results_url": str(small_fs)} if on_it == "results"
             else {"data_dir": str(small_fs), "results_url": str(small_fs / "results")})
    app = jobs_app(**where, job_runners=1, job_chunk_points=10_000)
    results = small_fs if on_it == "results" else small_fs / "results"
    async with app.router.lifespan_context(app), _client(app) as client:
        # 90 000 points of every output: tens of MiB of Parquet, in chunks of 10 000
        status = await wait_final(client, await _submit(client, 300))
        assert status["status"] == "failed", status
        assert status["problem"]["status"] == 507
        assert status["problem"]["type"] == "/problems/storage-full"
        # whichever write met the full disk first: the results' or the record's
        assert status["problem"]["detail"] in (
            RESULTS_FAILED + "No space left on device",
            STORE_FAILED + "written: database or disk is full")
        if on_it == "results":
            assert status["problem"]["detail"].startswith(RESULTS_FAILED)
        assert status["message"] == "failed: " + status["problem"]["detail"]
        failed = problem(await client.get(f"/v1/jobs/{status['jobID']}/results"), 409)
        assert status["problem"]["detail"] in failed["detail"]
        assert _leftovers(results) == []              # closed and removed: the space is back
        assert shutil.disk_usage(small_fs).used < 256 * 1024
        assert _runners_alive(app)
        ok = await _small_job_succeeds(client)        # the one runner takes the next job
        assert _leftovers(results) == [str(results / ok["jobID"] / "results.parquet")]
        assert (await client.get("/readyz")).status_code == 200


async def test_a_read_only_results_folder_fails_new_jobs_and_serves_finished_ones(jobs_app,
                                                                                  tmp_path):
    results = tmp_path / "results"
    app = jobs_app(results_url=str(results), job_runners=1)
    async with _client(app) as client:
        done = await _small_job_succeeds(client)
        answer = await client.get(f"/v1/jobs/{done['jobID']}/results", headers={
            "Accept": "text/csv"})
        assert answer.status_code == 200
        with read_only(results):
            status = await wait_final(client, await _submit(client))
            assert status["status"] == "failed", status
            assert status["problem"]["status"] == 503
            assert status["problem"]["type"] == "/problems/store-unavailable"
            reason = ("Read-only file system" if ROOT else "Permission denied")
            assert status["problem"]["detail"] == RESULTS_FAILED + reason
            again = await client.get(f"/v1/jobs/{done['jobID']}/results", headers={
                "Accept": "text/csv"})
            assert again.status_code == 200 and again.content == answer.content
            assert _runners_alive(app)
        await _small_job_succeeds(client)
        assert not [name for name in _leftovers(results) if name.endswith(".partial")]


async def test_a_read_only_data_folder_serves_finished_jobs_and_answers_503(jobs_app, tmp_path):
    data = tmp_path / "data"
    first = jobs_app(data_dir=str(data))
    async with _client(first) as client:
        done = await _small_job_succeeds(client)
        path = f"/v1/jobs/{done['jobID']}"
        csv = (await client.get(path + "/results", headers={"Accept": "text/csv"})).content
    await jobs_api.stop(first)
    with read_only(data):
        app = jobs_app(data_dir=str(data), job_runners=1)
        async with app.router.lifespan_context(app), _client(app) as client:
            status = await client.get(path)
            assert status.status_code == 200 and status.json() == done
            listed = await client.get("/v1/jobs")
            assert listed.status_code == 200 and listed.json()["jobs"] == [done]
            results = await client.get(path + "/results", headers={"Accept": "text/csv"})
            assert results.status_code == 200 and results.content == csv
            refused = _unavailable(await client.post("/v1/sweeps", json=sweep_body(3),
                                                     headers=ASYNC))
            assert refused["detail"].startswith(STORE_FAILED + "written: ")
            assert "read-only" in refused["detail"]
            _unavailable(await client.delete(path))
            await _readiness(client, 503)
            assert _runners_alive(app)
    async with app.router.lifespan_context(app), _client(app) as client:
        await _readiness(client, 200)
        await _small_job_succeeds(client)
        assert (await client.get(path)).json() == done


async def test_a_truncated_database_answers_503_and_a_restart_cleans_up(jobs_app, tmp_path,
                                                                         caplog):
    app = jobs_app(job_runners=1)
    database = tmp_path / "jobs.sqlite"
    async with app.router.lifespan_context(app), _client(app) as client:
        done = await _small_job_succeeds(client)
        await _readiness(client, 200)
        _checkpoint(database)
        os.truncate(database, 0)
        _unavailable(await client.get(f"/v1/jobs/{done['jobID']}"))
        _unavailable(await client.get("/v1/jobs"))
        _unavailable(await client.post("/v1/sweeps", json=sweep_body(3), headers=ASYNC))
        await _readiness(client, 503)
        assert (await client.post("/v1/sweeps", json=sweep_body(3))).status_code == 200
        assert _runners_alive(app)
    # a restart makes the schema again on the empty file, and deletes the results
    # that no record names any more
    caplog.set_level(logging.INFO, logger="service.jobs")
    again = jobs_app(job_runners=1)
    async with again.router.lifespan_context(again), _client(again) as client:
        await _readiness(client, 200)
        problem(await client.get(f"/v1/jobs/{done['jobID']}"), 404)
        assert not (tmp_path / "results" / done["jobID"]).exists()
        lines = [r.getMessage() for r in caplog.records if "clean-up" in r.getMessage()]
        assert lines == ["jobs: start-up clean-up: 1 results with no record deleted, 0 "
                         "records of successful jobs whose results were gone deleted"]
        await _small_job_succeeds(client)


async def test_a_database_deleted_under_a_running_job(jobs_app, tmp_path):
    # the job cannot record its progress: it fails; its failure cannot be recorded
    # either, until the file is back: then it is, by the watch thread
    app = jobs_app(job_runners=1, job_chunk_points=2_000, job_chunks_in_flight=1)
    database = tmp_path / "jobs.sqlite"
    async with app.router.lifespan_context(app), _client(app) as client:
        location = await _submit(client, 1000, outputs=["bounce"])     # 10^6 points
        deadline = time.monotonic() + 30
        while (status := (await client.get(location)).json())["points"]["done"] == 0:
            assert status["status"] in ("accepted", "running") and time.monotonic() < deadline
            await asyncio.sleep(0.02)
        _backup(database, tmp_path / "backup.sqlite")
        for name in ("jobs.sqlite", "jobs.sqlite-wal", "jobs.sqlite-shm"):
            with contextlib.suppress(FileNotFoundError):
                os.remove(tmp_path / name)
        gone = _unavailable(await client.get(location))
        assert gone["detail"].endswith(f"its database file {database} is gone")
        _unavailable(await client.post("/v1/sweeps", json=sweep_body(3), headers=ASYNC))
        await _readiness(client, 503)
        deadline = time.monotonic() + 10
        while app.state.jobs.cancels:                    # the job's runner let it go
            assert time.monotonic() < deadline, "the job still runs without its store"
            await asyncio.sleep(0.05)
        assert _runners_alive(app)
        assert _leftovers(tmp_path / "results") == []
        os.replace(tmp_path / "backup.sqlite", database)
        await _readiness(client, 200)
        status = await wait_final(client, location, timeout=10)
        assert status["status"] == "failed", status
        assert status["problem"]["status"] == 503
        assert status["problem"]["type"] == "/problems/store-unavailable"
        assert status["problem"]["detail"] == (f"{STORE_FAILED}written: its database file "
                                               f"{database} is gone")
        await _small_job_succeeds(client)


async def test_start_up_deletes_stray_results_and_records_without_results(jobs_app, tmp_path,
                                                                          caplog):
    first = jobs_app()
    async with _client(first) as client:
        kept = await _small_job_succeeds(client)
        lost = await _small_job_succeeds(client)
    await jobs_api.stop(first)
    results = tmp_path / "results"
    shutil.rmtree(results / lost["jobID"])
    stray = results / uuid.uuid4().hex
    stray.mkdir()
    (stray / "results.parquet.partial").write_bytes(b"PAR1")
    other = results / "not-a-job"          # not a job's folder: left alone
    other.mkdir()
    caplog.set_level(logging.INFO, logger="service.jobs")
    app = jobs_app()
    async with _client(app) as client:
        assert (await client.get(f"/v1/jobs/{kept['jobID']}")).json() == kept
        problem(await client.get(f"/v1/jobs/{lost['jobID']}"), 404)
        lines = [r.getMessage() for r in caplog.records if "clean-up" in r.getMessage()]
        assert lines == ["jobs: start-up clean-up: 1 results with no record deleted, 1 "
                         "records of successful jobs whose results were gone deleted"]
    assert sorted(os.listdir(results)) == sorted([kept["jobID"], "not-a-job"])


async def test_a_store_that_cannot_open_at_start_up_is_503_until_it_can(jobs_app, tmp_path):
    # an empty database file on a read-only folder: no schema can be made, nothing read
    data = tmp_path / "data"
    data.mkdir()
    (data / "jobs.sqlite").write_bytes(b"")
    (data / "results").mkdir()
    app = jobs_app(data_dir=str(data), job_runners=1)
    with contextlib.ExitStack() as fault:
        fault.enter_context(read_only(data))
        async with app.router.lifespan_context(app), _client(app) as client:
            refused = _unavailable(await client.get("/v1/jobs"))
            assert refused["detail"].startswith(STORE_FAILED + "opened: ")
            _unavailable(await client.post("/v1/sweeps", json=sweep_body(3), headers=ASYNC))
            await _readiness(client, 503)
            assert (await client.get("/healthz")).status_code == 200
            fault.close()                        # the folder writable again
            await _readiness(client, 200)        # the jobs start once the store opens
            await _small_job_succeeds(client)


@pytest.mark.slow  # a PostgreSQL server of its own
async def test_a_postgresql_store_that_goes_away_is_503_until_it_comes_back(jobs_app):
    with postgres_server() as server:
        app = jobs_app(database_url=server.url, job_runners=1)
        async with app.router.lifespan_context(app), _client(app) as client:
            done = await _small_job_succeeds(client)
            path = f"/v1/jobs/{done['jobID']}"
            await _readiness(client, 200)
            server.stop()
            away = _unavailable(await client.get(path))
            assert away["detail"].startswith(STORE_FAILED + "read: ")
            assert "127.0.0.1" in away["detail"]
            _unavailable(await client.post("/v1/sweeps", json=sweep_body(3), headers=ASYNC))
            await _readiness(client, 503)
            assert _runners_alive(app)
            server.start()
            await _readiness(client, 200, timeout=10)
            assert (await client.get(path)).json() == done
            await _small_job_succeeds(client)


def _client(app):
    import httpx

    return httpx.AsyncClient(transport=httpx.ASGITransport(app=app),
                             base_url="http://testserver")
