"""The framework floor: routes that parse a body and answer, and do nothing else.

Three floors, the first two with the same routes:

- ``app``: the service's own application (``create_app()``: the same middleware,
  telemetry, error handlers and body limit), with each floor route placed right
  after the service route it stands beside, so that routing costs both the same.
  This isolates what a route itself costs: the benchmark's targets use it.
- ``bare``: a bare FastAPI app with only these routes (and the same body limit),
  the floor of the framework, reported for information;
- ``starlette``: a bare Starlette app, no middleware, whose routes parse the body with
  orjson and answer the same bytes: the floor of any route served by this stack
  (uvicorn, Starlette routing, one endpoint), the bare route the benchmark's
  single-request and batch targets are set against.

Each route reads the body, parses it and answers. A single request gets fixed bytes
of the size the service answers. A batch or column request gets an answer of the
same size and shape as the service's, written anew by orjson on every request (a
list of objects, or numpy columns), since writing a large answer is work any route
that returns one does. Three kinds of parsing:

- ``fastapi``: the framework's own way, a body parameter typed with the request
  model (FastAPI decodes the JSON and validates it): the floor of an idiomatic
  route, and the one the benchmark's targets are set against;
- ``typed``: ``model_validate_json`` on the raw bytes, as the service itself does;
- ``raw``: orjson only, no validation at all.
"""

from __future__ import annotations

import os
import warnings
from pathlib import Path

import numpy as np
import orjson
from fastapi import APIRouter, FastAPI, Request
from starlette.applications import Starlette
from starlette.responses import Response
from starlette.routing import Route

from schemas import BatchRequest, SteadyStateRequest
from schemas.columns import ColumnsRequest
from service.main import create_app


def _padded(size: int) -> bytes:
    """A JSON object of exactly ``size`` bytes."""
    skeleton = b'{"pad":""}'
    return b'{"pad":"' + b"x" * max(0, size - len(skeleton)) + b'"}'


def _answers() -> dict:
    """The service's answers for the benchmark's bodies, from ``FLOOR_ANSWERS``."""
    path = os.environ.get("FLOOR_ANSWERS")
    if not path:
        return {"steady": 600, "batch": {"results": []}, "columns": {"size": 0, "columns": {}}}
    answers = orjson.loads(Path(path).read_bytes())
    answers["columns"]["columns"] = {k: np.asarray(v, dtype=float)
                                     for k, v in answers["columns"]["columns"].items()}
    return answers


ANSWERS = _answers()
FIXED_STEADY = _padded(ANSWERS["steady"])


def _write(answer) -> Response:
    return Response(orjson.dumps(answer, option=orjson.OPT_SERIALIZE_NUMPY),
                    media_type="application/json")

# FastAPI's body-parameter fields trip a pydantic notice about their alias; it is
# FastAPI's own business and changes nothing here.
warnings.filterwarnings("ignore", message="The 'alias' attribute")

floor = APIRouter(prefix="/floor")


@floor.post("/raw/steady-state")
async def raw_steady_state(request: Request) -> Response:
    orjson.loads(await request.body())
    return Response(FIXED_STEADY, media_type="application/json")


@floor.post("/typed/steady-state")
async def typed_steady_state(request: Request) -> Response:
    SteadyStateRequest.model_validate_json(await request.body())
    return Response(FIXED_STEADY, media_type="application/json")


@floor.post("/fastapi/steady-state")
async def fastapi_steady_state(body: SteadyStateRequest) -> Response:
    return Response(FIXED_STEADY, media_type="application/json")


@floor.post("/fastapi/batch")
async def fastapi_batch(body: BatchRequest) -> Response:
    return _write(ANSWERS["batch"])


@floor.post("/fastapi/columns")
async def fastapi_columns(body: ColumnsRequest) -> Response:
    return _write(ANSWERS["columns"])


@floor.post("/raw/batch")
async def raw_batch(request: Request) -> Response:
    orjson.loads(await request.body())
    return _write(ANSWERS["batch"])


@floor.post("/typed/batch")
async def typed_batch(request: Request) -> Response:
    BatchRequest.model_validate_json(await request.body())
    return _write(ANSWERS["batch"])


@floor.post("/typed/columns")
async def typed_columns(request: Request) -> Response:
    ColumnsRequest.model_validate_json(await request.body())
    return _write(ANSWERS["columns"])


#: Each floor route goes right after the service route of the same kind.
BESIDE = {"/v1/steady-state": ("/floor/fastapi/steady-state", "/floor/raw/steady-state",
                                "/floor/typed/steady-state"),
          "/v1/steady-state/batch": ("/floor/fastapi/batch", "/floor/raw/batch",
                                     "/floor/typed/batch"),
          "/v1/steady-state/columns": ("/floor/fastapi/columns", "/floor/typed/columns")}


def _in_service_app() -> FastAPI:
    service = create_app()
    by_path = {route.path: route for route in floor.routes}
    routes = []
    for route in service.router.routes:
        routes.append(route)
        routes.extend(by_path[p] for p in BESIDE.get(getattr(route, "path", None), ()))
    service.router.routes[:] = routes
    return service


app = _in_service_app()
bare = FastAPI(max_body_size=8 * 1024 * 1024)
bare.router.routes.extend(floor.routes)
starlette = Starlette(routes=[Route("/floor/raw/steady-state", raw_steady_state, methods=["POST"]),
                              Route("/floor/raw/batch", raw_batch, methods=["POST"])])
