"""The column encoders: CSV and .npz round-trip the numbers exactly."""

from __future__ import annotations

import csv
import io

import numpy as np
import pytest

from service.evaluate.tables import CSV_BLOCK_VALUES, csv_blocks, npz_bytes


@pytest.mark.slow  # blocks of CSV_BLOCK_ROWS rows, several of them
def test_csv_round_trips_across_blocks_with_nan_as_empty():
    rng = np.random.default_rng(7)
    size = 2 * (CSV_BLOCK_VALUES // 2) + 11     # two columns: three blocks
    a = rng.normal(size=size) * 10.0 ** rng.integers(-12, 12, size)
    b = np.where(rng.random(size) < 0.01, np.nan, rng.random(size))
    rows = list(csv.reader(io.StringIO(b"".join(csv_blocks({"a": a, "b": b})).decode())))
    assert rows[0] == ["a", "b"] and len(rows) == size + 1
    parsed_a = np.array([float(r[0]) for r in rows[1:]])
    parsed_b = np.array([float(r[1]) if r[1] else np.nan for r in rows[1:]])
    assert np.array_equal(parsed_a, a)
    assert np.array_equal(parsed_b, b, equal_nan=True)


def test_npz_round_trips():
    columns = {"front.deflection": np.linspace(0, 1, 5), "pitch": np.arange(5.0)}
    with np.load(io.BytesIO(npz_bytes(columns))) as archive:
        assert set(archive.files) == set(columns)
        for name, values in columns.items():
            assert np.array_equal(archive[name], values)
