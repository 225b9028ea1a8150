"""The table encoders: output columns (float arrays by name) as JSON blocks, CSV, numpy's
``.npz`` and Parquet.

The same bytes whether a table is encoded whole (a synchronous answer) or block by block
from a job's results (:mod:`service.jobs.results`): a block's text does not depend on
where it starts. Content negotiation and the responses are the routes'
(:mod:`service.api.media`).
"""

from __future__ import annotations

import io
from collections.abc import Iterator
from typing import TYPE_CHECKING, Any, TypeAlias

import orjson

from service.lazy import numpy as np

if TYPE_CHECKING:
    import pyarrow as pa

__all__ = ["Columns", "CSV_BLOCK_VALUES", "JSON_BLOCK_VALUES", "PARQUET_OPTIONS", "json_blocks",
           "csv_blocks", "npz_bytes", "arrow_table", "parquet_bytes"]

#: A table: one float array per column, by name (a dotted output path, a parameter).
Columns: TypeAlias = "dict[str, np.ndarray]"


#: Numbers written per CSV block (as many rows as hold them): large blocks cost more
#: in fresh memory than they save, and each is written holding the GIL, which the
#: event loop then waits for.
CSV_BLOCK_VALUES = 65_536


def _csv_rows(table: np.ndarray) -> bytes:
    """The rows of a 2-D float array as CSV lines, empty where NaN.

    orjson writes the rows as one 2-D JSON array, ``[[..],[..]]``; numpy then turns
    each ``],[`` into a line break on the bytes: no Python loop per row.
    """
    text = orjson.dumps(np.ascontiguousarray(table), option=orjson.OPT_SERIALIZE_NUMPY)
    data = np.frombuffer(text, dtype=np.uint8)[2:-1].copy()   # 'a,b],[c,d]'
    ends = np.flatnonzero(data == ord("]"))                   # one per row
    data[ends] = ord("\n")
    keep = np.ones(data.size, dtype=bool)
    keep[ends[:-1, None] + (1, 2)] = False                    # the ',[' after each row
    rows = data[keep].tobytes()
    if np.isnan(table).any():
        rows = rows.replace(b"null", b"")
    return rows


#: Numbers written per block of a streamed JSON array.
JSON_BLOCK_VALUES = 65_536


def json_blocks(size: int, columns: Columns) -> Iterator[bytes]:
    """``{"size", "columns"}`` as JSON, block by block: the same bytes as
    one ``orjson.dumps`` of the document writes, never more than JSON_BLOCK_VALUES numbers
    of text at a time (NaN as null)."""
    yield b'{"size":' + orjson.dumps(size) + b',"columns":{'
    for index, (name, values) in enumerate(columns.items()):
        array = np.ascontiguousarray(values)
        yield (b"," if index else b"") + orjson.dumps(name) + b":["
        for start in range(0, array.size, JSON_BLOCK_VALUES):
            text = orjson.dumps(array[start:start + JSON_BLOCK_VALUES],
                                option=orjson.OPT_SERIALIZE_NUMPY)
            yield (b"," if start else b"") + text[1:-1]
        yield b"]"
    yield b"}}"


def csv_blocks(columns: Columns) -> Iterator[bytes]:
    """Columns as CSV, block by block: the header row, then the rows that hold up to
    CSV_BLOCK_VALUES numbers at a time. Shortest round-trip floats, empty where NaN."""
    yield ",".join(columns).encode() + b"\n"
    size = len(next(iter(columns.values()))) if columns else 0
    arrays = [np.asarray(v, dtype=float) for v in columns.values()]
    rows = max(1, CSV_BLOCK_VALUES // max(len(arrays), 1))
    for start in range(0, size, rows):
        yield _csv_rows(np.column_stack([a[start:start + rows] for a in arrays]))


def npz_bytes(columns: Columns) -> bytes:
    """Columns as an uncompressed numpy ``.npz`` archive, one float64 array each."""
    buffer = io.BytesIO()
    arrays: dict[str, Any] = {name: np.asarray(v, dtype=float) for name, v in columns.items()}
    np.savez(buffer, **arrays)
    return buffer.getvalue()


#: How every Parquet answer is written (a job's results too): snappy, and no dictionary
#: pages: float columns of distinct values never fill a dictionary, and building one
#: only slows the writing.
PARQUET_OPTIONS = {"compression": "snappy", "use_dictionary": False}


def arrow_table(columns: Columns) -> pa.Table:
    """Columns as a pyarrow table, one float64 column each, NaN (JSON's null) as null: what
    every Parquet answer holds, a job's results too."""
    import pyarrow as pa

    return pa.table({name: pa.array(np.asarray(v, dtype=float), from_pandas=True)
                     for name, v in columns.items()})


def parquet_bytes(columns: Columns) -> bytes:
    """Columns as an Apache Parquet file (pyarrow), one float64 column each, NaN as null."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    table = arrow_table(columns)
    sink = pa.BufferOutputStream()
    pq.write_table(table, sink, **PARQUET_OPTIONS)
    data: bytes = sink.getvalue().to_pybytes()
    return data
