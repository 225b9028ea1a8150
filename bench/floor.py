"""The framework floor: bare FastAPI routes that parse a body and answer fixed bytes.

Each route reads the body, parses it and answers; nothing else (no middleware, no
model, no physics). A single request gets fixed bytes of the size the service
answers. A batch or column request gets an answer of the same size and shape as the
service's, written anew by orjson on every request (a list of objects, or numpy
columns), since writing a large answer is work any route that returns one does.
Two kinds of parsing:

- ``/floor/raw/...``: JSON only (orjson), the absolute floor;
- ``/floor/typed/...``: into the same Pydantic request model the service validates
  against, the floor of any route that accepts a typed body in this framework.

The body limit is the service's default (8 MiB), a framework feature both use.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import orjson
from fastapi import FastAPI, Request
from starlette.responses import Response

from schemas import BatchRequest, SteadyStateRequest
from schemas.columns import ColumnsRequest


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

app = FastAPI(max_body_size=8 * 1024 * 1024)


@app.post("/floor/raw/steady-state")
async def raw_steady_state(request: Request) -> Response:
    orjson.loads(await request.body())
    return Response(FIXED_STEADY, media_type="application/json")


@app.post("/floor/typed/steady-state")
async def typed_steady_state(request: Request) -> Response:
    SteadyStateRequest.model_validate_json(await request.body())
    return Response(FIXED_STEADY, media_type="application/json")


@app.post("/floor/raw/batch")
async def raw_batch(request: Request) -> Response:
    orjson.loads(await request.body())
    return _write(ANSWERS["batch"])


@app.post("/floor/typed/batch")
async def typed_batch(request: Request) -> Response:
    BatchRequest.model_validate_json(await request.body())
    return _write(ANSWERS["batch"])


@app.post("/floor/typed/columns")
async def typed_columns(request: Request) -> Response:
    ColumnsRequest.model_validate_json(await request.body())
    return _write(ANSWERS["columns"])
