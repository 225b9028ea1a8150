"""Streamed JSON answers (service/api/media.py): the same JSON as written at once."""

from __future__ import annotations

import io
import json

import numpy as np
import orjson
import pytest

from service.api.presets import preset_request
from service.evaluate.tables import JSON_BLOCK_VALUES, json_blocks


@pytest.mark.parametrize("size", [0, 1, JSON_BLOCK_VALUES, JSON_BLOCK_VALUES + 1,
                                  pytest.param(3 * JSON_BLOCK_VALUES + 7,
                                               marks=pytest.mark.slow)])
def test_blocks_are_byte_for_byte_the_whole_answer(size):
    rng = np.random.default_rng(size)
    columns = {"a": rng.normal(size=size) * 10.0 ** rng.integers(-300, 300, size),
               "b": np.where(rng.random(size) < 0.05, np.nan, rng.random(size)),
               'odd "name"': np.arange(size, dtype=float)}
    whole = orjson.dumps({"size": size, "columns": columns}, option=orjson.OPT_SERIALIZE_NUMPY)
    assert b"".join(json_blocks(size, columns)) == whole
    # and the standard library reads the numbers back exactly, NaN as null
    parsed = json.loads(b"".join(json_blocks(size, columns)))
    assert parsed["size"] == size
    assert np.array_equal(np.array(parsed["columns"]["a"], dtype=float), columns["a"])
    b = np.array([np.nan if v is None else v for v in parsed["columns"]["b"]], dtype=float)
    assert np.array_equal(b, columns["b"], equal_nan=True)


@pytest.mark.slow  # a sweep of a million points
async def test_a_large_sweep_streams_json_holding_the_npz_numbers(client):
    body = {"base": preset_request("paper-coupled"), "axes": [
        {"parameter": "longitudinal.force_ratio", "start": 0.5, "stop": 2.0, "num": 300},
        {"parameter": "suspension.rear.derivative", "start": -0.5, "stop": 0.5,
         "num": 300}]}
    streamed = await client.post("/v1/sweeps", json=body)
    assert streamed.status_code == 200
    assert "content-length" not in streamed.headers          # written block by block
    answer = streamed.json()
    npz = await client.post("/v1/sweeps", json=body, headers={"accept": "application/x-npz"})
    with np.load(io.BytesIO(npz.content)) as archive:
        assert answer["size"] == 90_000 and set(answer["columns"]) == set(archive.files)
        for name in archive.files:
            values = np.array([np.nan if v is None else v for v in answer["columns"][name]],
                              dtype=float)
            assert np.array_equal(values, archive[name], equal_nan=True), name
