"""What the OpenAPI document says of jobs is what the service answers: the 201 of
every study route under ``Prefer: respond-async``, and the job routes' errors."""

from __future__ import annotations

from schemas.jobs import JobStatus
from service.api.presets import preset_request
from tests.conftest import problem

from .conftest import ASYNC, sweep_body, wait_final

#: The study routes of the contract ("Long studies as jobs").
STUDIES = ("/v1/sweeps", "/v1/samples", "/v1/sensitivity", "/v1/design",
           "/v1/steady-state/columns")


def _body(doc: dict, path: str) -> dict:
    """The route's first documented example, or a small column request."""
    if path == "/v1/steady-state/columns":
        body = preset_request("paper-conventional")
        body["longitudinal"]["force_ratio"] = [0.5, 1.0, 1.5]
        return body
    content = doc["paths"][path]["post"]["requestBody"]["content"]["application/json"]
    return next(iter(content["examples"].values()))["value"]


async def test_every_study_route_answers_a_job_under_prefer(jobs_client):
    """Each study route answers 201 with the job's status, its Location and the
    preference applied; the document keeps one 200 per operation (a 201 there would make
    every generated client's answer a union of the study's answer and a job status), so
    the 201 is stated in the routes' descriptions, not as a response."""
    async with jobs_client() as client:
        doc = (await client.get("/openapi.json")).json()
        for path in STUDIES:
            assert "201" not in doc["paths"][path]["post"]["responses"], path
            assert "respond-async" in doc["paths"][path]["post"]["description"], path
            response = await client.post(path, json=_body(doc, path), headers=ASYNC)
            assert response.status_code == 201, (path, response.text)
            assert response.headers["preference-applied"] == "respond-async"
            status = JobStatus.model_validate(response.json())
            assert response.headers["location"] == f"/v1/jobs/{status.jobID}"
            assert (await wait_final(client, response.headers["location"]))["status"] == (
                "successful")
        assert "JobStatus" in doc["components"]["schemas"]


async def test_the_job_routes_document_the_errors_they_answer(jobs_client):
    async with jobs_client(job_chunk_points=7) as client:
        doc = (await client.get("/openapi.json")).json()
        results = doc["paths"]["/v1/jobs/{job_id}/results"]["get"]["responses"]
        status_doc = doc["paths"]["/v1/jobs/{job_id}"]
        created = await client.post("/v1/sweeps", json=sweep_body(40), headers=ASYNC)
        location = created.headers["location"]
        seen = set()
        early = await client.get(location + "/results")
        if early.status_code == 409:                 # the job may finish first
            seen.add(problem(early, 409)["status"])
        await client.delete(location)
        seen.add(problem(await client.get(location + "/results"), 409)["status"])
        other = await client.post("/v1/sweeps", json=sweep_body(3), headers=ASYNC)
        other_location = other.headers["location"]
        await wait_final(client, other_location)
        seen.add(problem(await client.get(other_location + "/results",
                                          headers={"Accept": "text/html"}), 406)["status"])
        seen.add(problem(await client.get("/v1/jobs/no-such-job/results"), 404)["status"])
        assert {str(status) for status in seen} <= set(results)
        assert seen == {404, 406, 409}
        for operation in ("get", "delete"):
            assert "404" in status_doc[operation]["responses"]
        problem(await client.get("/v1/jobs/no-such-job"), 404)
        problem(await client.delete("/v1/jobs/no-such-job"), 404)
