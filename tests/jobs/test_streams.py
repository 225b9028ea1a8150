"""Event streams of jobs, capped, in process on a real SQLite file: the caps per job and
per key (429 ``stream-limit`` with Retry-After, room again once a stream closes), a stuck
job's stream ending at its timeout, a finishing job's with its final status, each
stream's memory, and the counts back to zero once every stream has closed; and, on
the real server over TCP, a client that leaves giving its place back.

httpx's in-process transport hands over an answer once it is complete, so the streams
that must stay open while others are asked for are read on the app's ASGI interface
directly, by :class:`_Stream`, a client that reads and leaves when told."""

from __future__ import annotations

import asyncio
import gc
import json
import time
import tracemalloc

import httpx
import orjson
import pytest

from service.api import job_events as events_module
from service.api.presets import preset_request
from tests.conftest import problem

from .conftest import ASYNC, sweep_body
from .live import service

KEYS = ["key-a", "key-b"]
OPENAPI_PATH = "/v1/jobs/{job_id}/events"


def _bearer(key: str) -> dict[str, str]:
    return {"Authorization": f"Bearer {key}"}


class _Stream:
    """A GET of ``path`` on ``app``'s ASGI interface, its answer read message by message;
    the client disconnects on :meth:`close`."""

    def __init__(self, app, path: str, headers: dict[str, str] | None = None) -> None:
        self.messages: asyncio.Queue = asyncio.Queue()
        self.leave = asyncio.Event()
        self.asked = False
        raw = [(b"host", b"testserver")] + [(k.lower().encode(), v.encode())
                                            for k, v in (headers or {}).items()]
        scope = {"type": "http", "asgi": {"version": "3.0"}, "http_version": "1.1",
                 "method": "GET", "scheme": "http", "path": path,
                 "raw_path": path.encode(), "query_string": b"", "root_path": "",
                 "headers": raw, "server": ("testserver", 80), "client": ("127.0.0.1", 50000)}
        self.task = asyncio.get_running_loop().create_task(app(scope, self.receive, self.send))

    async def receive(self) -> dict:
        if not self.asked:
            self.asked = True
            return {"type": "http.request", "body": b"", "more_body": False}
        await self.leave.wait()
        return {"type": "http.disconnect"}

    async def send(self, message: dict) -> None:
        await self.messages.put(message)

    async def opened(self) -> tuple[int, bytes]:
        """The status and the first part of the body (its first event)."""
        start = await asyncio.wait_for(self.messages.get(), 10)
        assert start["type"] == "http.response.start"
        body = await asyncio.wait_for(self.messages.get(), 10)
        return start["status"], body["body"]

    async def close(self) -> None:
        self.leave.set()
        await asyncio.wait_for(self.task, 10)


def _events(text: str) -> list[tuple[str, dict]]:
    """The (event, data) pairs of a text/event-stream body."""
    events = []
    for block in text.strip().split("\n\n"):
        fields = dict(line.split(": ", 1) for line in block.splitlines())
        events.append((fields["event"], orjson.loads(fields["data"])))
    return events


async def _created(client, headers=None, path="/v1/sweeps", body=None) -> str:
    response = await client.post(path, json=body or sweep_body(3),
                                 headers={**ASYNC, **(headers or {})})
    assert response.status_code == 201, response.text
    return response.headers["location"]


async def _open(app, location: str, headers=None) -> _Stream:
    stream = _Stream(app, location + "/events", headers)
    status, first = await stream.opened()
    assert status == 200 and first.startswith(b"event: progress\n"), first
    return stream


def _limited(response, words: str) -> dict:
    body = problem(response, 429)
    assert body["type"] == "/problems/stream-limit" and words in body["detail"], body
    assert int(response.headers["retry-after"]) >= 1
    return body


def _client(app) -> httpx.AsyncClient:
    return httpx.AsyncClient(transport=httpx.ASGITransport(app=app),
                             base_url="http://testserver")


async def test_the_streams_of_one_job_are_capped(jobs_app, gate):
    app = jobs_app(job_event_streams_per_job=2, job_event_streams_per_key=10)
    async with _client(app) as client:
        location = await _created(client)
        streams = [await _open(app, location) for _ in range(2)]
        assert app.state.event_streams.open == 2
        _limited(await client.get(location + "/events"),
                 "2 event streams open on this job, the most one job may have "
                 "(ATTITUDE_JOB_EVENT_STREAMS_PER_JOB)")
        # another job of the same owner has its own two
        other = await _created(client)
        streams.append(await _open(app, other))
        await streams.pop(0).close()
        streams.append(await _open(app, location))       # room again once one closed
        _limited(await client.get(location + "/events"), "ATTITUDE_JOB_EVENT_STREAMS_PER_JOB")
        assert 'job_event_streams 3.0' in (await client.get("/metrics")).text
        for stream in streams:
            await stream.close()
        assert app.state.event_streams.open == 0
        assert app.state.event_streams.jobs == {} and app.state.event_streams.owners == {}


async def test_the_streams_of_one_key_are_capped(jobs_app, gate):
    app = jobs_app(job_event_streams_per_key=3, job_event_streams_per_job=2, api_keys=KEYS)
    alpha, beta = _bearer("key-a"), _bearer("key-b")
    async with _client(app) as client:
        first, second = [await _created(client, alpha) for _ in range(2)]
        theirs = await _created(client, beta)
        streams = [await _open(app, first, alpha), await _open(app, first, alpha),
                   await _open(app, second, alpha)]
        _limited(await client.get(second + "/events", headers=alpha),
                 "3 event streams open, the most a key may have "
                 "(ATTITUDE_JOB_EVENT_STREAMS_PER_KEY)")
        # another key is not held back by the first one's streams
        streams.append(await _open(app, theirs, beta))
        await streams.pop(0).close()
        streams.append(await _open(app, second, alpha))
        assert sorted(app.state.event_streams.owners.values()) == [1, 3]   # owners: key digests
        for stream in streams:
            await stream.close()
        assert app.state.event_streams.open == 0
        assert app.state.event_streams.jobs == {} and app.state.event_streams.owners == {}


async def test_a_finished_jobs_stream_takes_no_place(jobs_app):
    app = jobs_app(job_event_streams_per_job=1)
    async with _client(app) as client:
        location = await _created(client)
        for _ in range(100):
            if (await client.get(location)).json()["status"] == "successful":
                break
            await asyncio.sleep(0.05)
        # twice at once, over the cap of one: a finished job's stream ends at once
        answers = await asyncio.gather(*(client.get(location + "/events") for _ in range(2)))
        for answer in answers:
            assert answer.status_code == 200
            assert [name for name, _ in _events(answer.text)] == ["status"]
        assert app.state.event_streams.open == 0


async def test_a_stuck_jobs_stream_ends_at_its_timeout(jobs_app, gate):
    app = jobs_app(job_event_stream_seconds=0.3)
    async with _client(app) as client:
        location = await _created(client)
        answer = await asyncio.wait_for(client.get(location + "/events"), 10)
        assert answer.status_code == 200
        events = _events(answer.text)
        assert [name for name, _ in events] == ["progress", "timeout"]
        assert events[-1][1]["status"] in ("accepted", "running")
        assert events[-1][1]["jobID"] == location.rsplit("/", 1)[1]
        assert app.state.event_streams.open == 0


async def test_a_finishing_jobs_stream_ends_with_its_final_status(jobs_app, gate):
    app = jobs_app()
    async with _client(app) as client:
        location = await _created(client)
        reading = asyncio.ensure_future(client.get(location + "/events"))
        for _ in range(1000):
            if app.state.event_streams.open == 1:
                break
            await asyncio.sleep(0.01)
        assert app.state.event_streams.open == 1
        gate.set()
        answer = await asyncio.wait_for(reading, 20)
        events = _events(answer.text)
        assert events[0][0] == "progress" and events[0][1]["status"] in ("accepted", "running")
        assert {name for name, _ in events[:-1]} == {"progress"}
        assert events[-1][0] == "status" and events[-1][1]["status"] == "successful"
        assert events[-1][1]["progress"] == 100
        assert app.state.event_streams.open == 0


async def test_a_stream_holds_no_copy_of_its_jobs_request(jobs_app, gate, monkeypatch):
    """A job whose request is about a megabyte (100 000 rows): its record holds the
    request, and a stream that kept the record would cost that much; open streams cost
    kilobytes each, measured by tracemalloc between two polls (put far apart, so that
    no poll's passing read of the record falls inside the measurement)."""
    monkeypatch.setattr(events_module, "EVENT_SECONDS", 60.0)
    request = preset_request("paper-conventional")
    request["longitudinal"]["force_ratio"] = [0.5 + 1e-6 * i for i in range(100_000)]
    size = len(json.dumps(request))
    assert size > 800_000
    app = jobs_app(job_event_streams_per_job=8, job_event_streams_per_key=8)
    async with _client(app) as client:
        location = await _created(client, path="/v1/steady-state/columns", body=request)
        # the runner reads the request too: measured once it waits at the gate
        assert await asyncio.to_thread(gate.entered.wait, 10)
        await (await _open(app, location)).close()          # the first use's imports
        gc.collect()
        tracemalloc.start()
        try:
            before = tracemalloc.take_snapshot()
            streams = [await _open(app, location) for _ in range(4)]
            gc.collect()
            held = sum(stat.size_diff for stat in
                       tracemalloc.take_snapshot().compare_to(before, "filename"))
        finally:
            tracemalloc.stop()
        for stream in streams:
            await stream.close()
    assert held / 4 < size / 8, (held, size)


async def test_the_limit_is_in_the_document(jobs_app):
    async with _client(jobs_app()) as client:
        doc = (await client.get("/openapi.json")).json()
        response = doc["paths"][OPENAPI_PATH]["get"]["responses"]["429"]
        assert "ATTITUDE_JOB_EVENT_STREAMS_PER_JOB" in response["description"]
        assert "Retry-After" in response["headers"]
        page = await client.get("/problems/stream-limit")
        assert page.status_code == 200 and "Too many event streams open" in page.text


def _open_streams(client: httpx.Client) -> float:
    for line in client.get("/metrics").text.splitlines():
        if line.startswith("job_event_streams "):
            return float(line.split()[1])
    raise AssertionError("no job_event_streams")


@pytest.mark.slow
def test_a_client_that_leaves_gives_its_place_back(tmp_path):
    """Over TCP, on the real server: a client that closes its connection mid-stream
    frees its place (the server learns of it by its next write, within a second)."""
    with service(data_dir=tmp_path, job_chunk_points=20_000, job_chunks_in_flight=1,
                 job_event_streams_per_job=1) as live, \
            httpx.Client(base_url=live.url, timeout=30) as client:
        response = client.post("/v1/sweeps", json=sweep_body(3000, outputs=["bounce"]),
                               headers=ASYNC)                        # 9 M points: seconds
        assert response.status_code == 201, response.text
        location = response.headers["location"]
        with httpx.Client(base_url=live.url, timeout=30) as leaving, \
                leaving.stream("GET", location + "/events") as stream:
            lines = stream.iter_lines()    # kept: httpx closes a stream whose lines are let go
            assert next(lines).startswith("event: progress")
            _limited(client.get(location + "/events"), "ATTITUDE_JOB_EVENT_STREAMS_PER_JOB")
            assert _open_streams(client) == 1
        deadline = time.monotonic() + 5
        while _open_streams(client) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert _open_streams(client) == 0
        with client.stream("GET", location + "/events") as again:
            assert again.status_code == 200          # room again for the job
            lines = again.iter_lines()
            assert next(lines).startswith("event: progress")
        client.delete(location)
