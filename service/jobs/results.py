"""A job's results under ``ATTITUDE_RESULTS_URL`` (any fsspec URL; a folder by default).

A column study's results are one Parquet file, one row group per chunk, written as
the chunks come (pyarrow): no process ever holds the whole answer. Every other format
is streamed from it, a row group (or one column of one) at a time, as the synchronous
route writes it: JSON ``{"size", "columns"}`` and CSV byte for byte (the same encoders
of :mod:`service.evaluate.tables`, whose blocks do not depend on where a block starts),
``.npz`` through a temporary file. A study answered by one document (a design) is
that document's JSON.

The file is written under a temporary name and renamed when complete, so that a
results file that exists is whole.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
import zipfile
from collections.abc import Generator
from types import ModuleType
from typing import TYPE_CHECKING, Any

import fsspec
import orjson

from service.evaluate.tables import JSON_BLOCK_VALUES, PARQUET_OPTIONS, arrow_table, csv_blocks
from service.lazy import numpy as np

if TYPE_CHECKING:
    import pyarrow as pa
    import pyarrow.parquet as pq


def _arrow() -> tuple[ModuleType, ModuleType]:
    """pyarrow and its Parquet module, imported on first use: a service that runs no
    job does not hold their memory, a large share of a worker's."""
    import pyarrow
    import pyarrow.parquet

    return pyarrow, pyarrow.parquet

__all__ = ["Results", "ColumnWriter", "PARQUET_NAME", "DOCUMENT_NAME"]

PARQUET_NAME = "results.parquet"
DOCUMENT_NAME = "results.json"
#: Bytes per block of a streamed file.
FILE_BLOCK = 1 << 20


class ColumnWriter:
    """Chunks of columns appended as row groups of one Parquet file."""

    def __init__(self, fs: fsspec.AbstractFileSystem, path: str) -> None:
        self.fs, self.path, self.partial = fs, path, path + ".partial"
        self._file: Any = None
        self._writer: Any = None
        self.rows = 0

    def write(self, columns: dict[str, np.ndarray]) -> None:
        pq = _arrow()[1]
        table = arrow_table(columns)
        if self._writer is None:
            self._file = self.fs.open(self.partial, "wb")
            self._writer = pq.ParquetWriter(self._file, table.schema, **PARQUET_OPTIONS)
        self._writer.write_table(table, row_group_size=max(1, table.num_rows))
        self.rows += table.num_rows

    @property
    def bytes(self) -> int:
        """Bytes of the file written so far."""
        return int(self._file.tell()) if self._file is not None else 0

    def close(self) -> None:
        """Finish the file and give it its name."""
        if self._writer is not None:
            self._writer.close()
            self._file.close()
            self.fs.mv(self.partial, self.path)

    def abort(self) -> None:
        """Close what is open (each on its own: a full disk fails the writer's close,
        and the file must close still) and remove the partial file."""
        with contextlib.suppress(Exception):
            if self._writer is not None:
                self._writer.close()
        with contextlib.suppress(Exception):
            if self._file is not None:
                self._file.close()
        with contextlib.suppress(FileNotFoundError, OSError):
            self.fs.rm(self.partial)


class Results:
    """The results store: one folder per job."""

    def __init__(self, url: str) -> None:
        self.fs, self.root = fsspec.core.url_to_fs(url)
        self.root = self.root.rstrip("/")
        self.fs.makedirs(self.root, exist_ok=True)

    def _path(self, job_id: str, name: str) -> str:
        return f"{self.root}/{job_id}/{name}"

    def writer(self, job_id: str) -> ColumnWriter:
        self.fs.makedirs(f"{self.root}/{job_id}", exist_ok=True)
        return ColumnWriter(self.fs, self._path(job_id, PARQUET_NAME))

    def write_document(self, job_id: str, body: bytes) -> None:
        self.fs.makedirs(f"{self.root}/{job_id}", exist_ok=True)
        partial = self._path(job_id, DOCUMENT_NAME) + ".partial"
        with self.fs.open(partial, "wb") as file:
            file.write(body)
        self.fs.mv(partial, self._path(job_id, DOCUMENT_NAME))

    def delete(self, job_id: str) -> None:
        with contextlib.suppress(FileNotFoundError, OSError):
            self.fs.rm(f"{self.root}/{job_id}", recursive=True)

    def stored_bytes(self, job_id: str) -> int:
        """Bytes of a job's results on the store (every file of its folder)."""
        try:
            return int(self.fs.du(f"{self.root}/{job_id}", total=True))
        except FileNotFoundError:
            return 0

    def exists(self, job_id: str, kind: str) -> bool:
        name = PARQUET_NAME if kind == "columns" else DOCUMENT_NAME
        return bool(self.fs.exists(self._path(job_id, name)))

    # --- reading ---------------------------------------------------------------------

    def _parquet(self, job_id: str) -> pq.ParquetFile:
        return _arrow()[1].ParquetFile(self.fs.open(self._path(job_id, PARQUET_NAME), "rb"))

    def size(self, job_id: str) -> int:
        with contextlib.closing(self._parquet(job_id)) as parquet:
            return int(parquet.metadata.num_rows)

    def table(self, job_id: str) -> pa.Table:
        """The whole table (for tests and small results)."""
        with contextlib.closing(self._parquet(job_id)) as parquet:
            return parquet.read()

    def document(self, job_id: str) -> bytes:
        with self.fs.open(self._path(job_id, DOCUMENT_NAME), "rb") as file:
            body: bytes = file.read()
        return body

    def json_blocks(self, job_id: str) -> Generator[bytes, None, None]:
        """``{"size", "columns"}``: one column at a time, one row group of it at a time."""
        with contextlib.closing(self._parquet(job_id)) as parquet:
            size = parquet.metadata.num_rows
            yield b'{"size":' + orjson.dumps(size) + b',"columns":{'
            for index, name in enumerate(parquet.schema_arrow.names):
                yield (b"," if index else b"") + orjson.dumps(name) + b":["
                first = True
                for group in range(parquet.num_row_groups):
                    array = _column(parquet, group, name)
                    for start in range(0, array.size, JSON_BLOCK_VALUES):
                        text = orjson.dumps(array[start:start + JSON_BLOCK_VALUES],
                                            option=orjson.OPT_SERIALIZE_NUMPY)
                        yield (b"" if first else b",") + text[1:-1]
                        first = False
                yield b"]"
            yield b"}}"

    def csv_blocks(self, job_id: str) -> Generator[bytes, None, None]:
        """The header, then each row group's rows (the synchronous CSV encoder)."""
        with contextlib.closing(self._parquet(job_id)) as parquet:
            names = parquet.schema_arrow.names
            yield ",".join(names).encode() + b"\n"
            for group in range(parquet.num_row_groups):
                table = parquet.read_row_group(group)
                blocks = csv_blocks({name: table.column(name).to_numpy() for name in names})
                next(blocks)                                         # its header
                del table
                yield from blocks

    def npz_blocks(self, job_id: str) -> Generator[bytes, None, None]:
        """An uncompressed ``.npz`` (one float64 ``.npy`` per column, as ``numpy.savez``
        writes), built column by column in a temporary file, then streamed."""
        handle, temporary = tempfile.mkstemp(suffix=".npz")
        os.close(handle)
        try:
            with contextlib.closing(self._parquet(job_id)) as parquet, \
                    zipfile.ZipFile(temporary, "w", compression=zipfile.ZIP_STORED,
                                    allowZip64=True) as archive:
                size = parquet.metadata.num_rows
                for name in parquet.schema_arrow.names:
                    with archive.open(name + ".npy", "w", force_zip64=True) as entry:
                        np.lib.format.write_array_header_1_0(
                            entry, {"descr": "<f8", "fortran_order": False, "shape": (size,)})
                        for group in range(parquet.num_row_groups):
                            entry.write(np.ascontiguousarray(
                                _column(parquet, group, name), dtype="<f8").tobytes())
            with open(temporary, "rb") as file:
                while block := file.read(FILE_BLOCK):
                    yield block
        finally:
            os.unlink(temporary)

    def parquet_blocks(self, job_id: str) -> Generator[bytes, None, None]:
        with self.fs.open(self._path(job_id, PARQUET_NAME), "rb") as file:
            while block := file.read(FILE_BLOCK):
                yield block


def _column(parquet: pq.ParquetFile, group: int, name: str) -> np.ndarray:
    column: np.ndarray = parquet.read_row_group(group, columns=[name]).column(0).to_numpy()
    return column
