"""A JsonRoute's endpoint: one typed body and perhaps the request, answering a Response
(service/api/body.py). The route calls it with the validated body; FastAPI sees a
function of the request alone."""

from __future__ import annotations

import httpx
import pytest
from fastapi import APIRouter, FastAPI, Request
from starlette.responses import Response

from schemas import SteadyStateRequest
from service.api import problems
from service.api.body import JsonRoute
from service.api.presets import preset_request


async def takes_a_query(body: SteadyStateRequest, count: int) -> Response:
    return Response()


async def two_bodies(body: SteadyStateRequest, other: SteadyStateRequest) -> Response:
    return Response()


async def answers_a_dict(body: SteadyStateRequest) -> dict:
    return {}


def not_async(body: SteadyStateRequest) -> Response:
    return Response()


@pytest.mark.parametrize("endpoint", [takes_a_query, two_bodies, answers_a_dict, not_async],
                         ids=lambda endpoint: endpoint.__name__)
def test_an_endpoint_of_another_shape_is_refused_at_start(endpoint):
    router = APIRouter(route_class=JsonRoute)
    with pytest.raises(TypeError, match="a JsonRoute's endpoint"):
        router.post("/x")(endpoint)


async def test_the_endpoint_gets_the_validated_body_and_the_request():
    seen = []

    async def echo(body: SteadyStateRequest, request: Request) -> Response:
        """Echo."""
        seen.append((body, request.url.path))
        return Response(body.vehicle.model_dump_json(), media_type="application/json")

    router = APIRouter(route_class=JsonRoute)
    router.post("/echo")(echo)
    app = FastAPI(routes=router.routes)
    problems.install(app)
    request = preset_request("paper-conventional")
    async with httpx.AsyncClient(transport=httpx.ASGITransport(app=app),
                                 base_url="http://test") as client:
        answer = await client.post("/echo", json=request)
        refused = await client.post("/echo", content=b"{}",
                                    headers={"content-type": "text/plain"})
    assert answer.status_code == 200
    assert answer.json() == SteadyStateRequest.model_validate(request).vehicle.model_dump()
    assert refused.status_code == 415 and len(seen) == 1
    body, path = seen[0]
    assert isinstance(body, SteadyStateRequest) and path == "/echo"
    operation = app.openapi()["paths"]["/echo"]["post"]
    assert operation["operationId"] and operation["description"] == "Echo."
    assert operation["requestBody"]["content"]["application/json"]["schema"] == {
        "$ref": "#/components/schemas/SteadyStateRequest"}
    assert "parameters" not in operation           # the request is not a parameter
