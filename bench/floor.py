"""The framework floor: bare FastAPI routes that parse a body and answer fixed bytes.

Each route reads the body, parses it and returns a fixed JSON document of the size
the service answers for the benchmark's body; nothing else (no middleware, no model,
no physics). Two kinds of parsing:

- ``/floor/raw/...``: JSON only (orjson), the absolute floor;
- ``/floor/typed/...``: into the same Pydantic request model the service validates
  against, the floor of any route that accepts a typed body in this framework.

The body limit is the service's default (8 MiB), a framework feature both use.
"""

from __future__ import annotations

import os

import orjson
from fastapi import FastAPI, Request
from starlette.responses import Response

from schemas import BatchRequest, SteadyStateRequest
from schemas.columns import ColumnsRequest


def _padded(size: int) -> bytes:
    """A JSON object of exactly ``size`` bytes."""
    skeleton = b'{"pad":""}'
    return b'{"pad":"' + b"x" * max(0, size - len(skeleton)) + b'"}'


SIZES = orjson.loads(os.environ.get("FLOOR_SIZES", '{"steady": 600, "batch": 6000000, '
                                                   '"columns": 3000000}'))
FIXED = {name: _padded(size) for name, size in SIZES.items()}

app = FastAPI(max_body_size=8 * 1024 * 1024)


@app.post("/floor/raw/steady-state")
async def raw_steady_state(request: Request) -> Response:
    orjson.loads(await request.body())
    return Response(FIXED["steady"], media_type="application/json")


@app.post("/floor/typed/steady-state")
async def typed_steady_state(request: Request) -> Response:
    SteadyStateRequest.model_validate_json(await request.body())
    return Response(FIXED["steady"], media_type="application/json")


@app.post("/floor/raw/batch")
async def raw_batch(request: Request) -> Response:
    orjson.loads(await request.body())
    return Response(FIXED["batch"], media_type="application/json")


@app.post("/floor/typed/batch")
async def typed_batch(request: Request) -> Response:
    BatchRequest.model_validate_json(await request.body())
    return Response(FIXED["batch"], media_type="application/json")


@app.post("/floor/typed/columns")
async def typed_columns(request: Request) -> Response:
    ColumnsRequest.model_validate_json(await request.body())
    return Response(FIXED["columns"], media_type="application/json")
