"""What a job may run: the registry of processes, one line each.

A process names, by dotted path (so that a Dask worker imports it by name, and the
registry imports no route), three functions of its synchronous route's module:

- ``prepare(body, limit) -> (spec, points)``: the request validated exactly as the
  synchronous route validates it (the same 422s, raised before any job exists),
  turned into a JSON-able ``spec`` and its size in points; ``limit`` is the setting
  named by the process (``job_max_points``), or with none the settings themselves;
- ``cut(spec, start, stop) -> piece``: what one chunk needs (a slice of a column
  request's rows, the grid's bounds of a sweep): it is what a worker is sent;
- ``chunk(piece)``: the chunk's answer, the very function the synchronous route runs
  on the whole (``cut(spec, 0, points)``): a dict of columns for a column study,
  the response document for a one-piece study;
- for a document study cut into chunks (a sample), ``finish(spec, answers)``: the
  response document from the chunks' answers, in order.

A study route added later is one :func:`register` line below.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from typing import Any

__all__ = ["Process", "PROCESSES", "register", "process", "run_chunk", "ChunkFailure"]


def _resolve(name: str) -> Any:
    module, attribute = name.split(":")
    return getattr(importlib.import_module(module), attribute)


@dataclass(frozen=True)
class Process:
    """A study a job can run."""

    id: str
    kind: str            # "columns": a {"size", "columns"} answer; "document": one JSON body
    prepare: str
    cut: str
    chunk: str
    #: A one-piece study is one chunk whatever its points.
    one_piece: bool = False
    #: The setting passed to ``prepare``; None: the settings.
    limit: str | None = "job_max_points"
    #: A document study in chunks: the function making its document of their answers.
    finish: str | None = None

    def prepare_spec(self, body, settings) -> tuple[dict, int]:
        return _resolve(self.prepare)(
            body, settings if self.limit is None else getattr(settings, self.limit))

    def cut_spec(self, spec: dict, start: int, stop: int) -> dict:
        return _resolve(self.cut)(spec, start, stop)

    def finish_document(self, spec: dict, answers: list) -> dict:
        assert self.finish is not None, f"{self.id} is answered by its one chunk"
        return _resolve(self.finish)(spec, answers)


PROCESSES: dict[str, Process] = {}


def register(process_id: str, kind: str, module: str, prepare: str, cut: str, chunk: str,
             one_piece: bool = False, limit: str | None = "job_max_points",
             finish: str | None = None) -> None:
    PROCESSES[process_id] = Process(process_id, kind, f"{module}:{prepare}", f"{module}:{cut}",
                                    f"{module}:{chunk}", one_piece, limit,
                                    None if finish is None else f"{module}:{finish}")


def process(process_id: str) -> Process:
    return PROCESSES[process_id]


register("sweeps", "columns", "service.api.sweeps", "sweep_spec", "sweep_cut", "sweep_chunk")
register("columns", "columns", "service.api.steady_state", "columns_spec", "columns_cut",
         "columns_chunk")
register("design", "document", "service.api.design", "design_spec", "design_cut",
         "design_chunk", one_piece=True, limit=None)
register("samples", "document", "service.api.samples", "samples_spec", "samples_cut",
         "samples_chunk", limit="samples_max_points", finish="samples_finish")
register("sensitivity", "document", "service.api.sensitivity", "sensitivity_spec",
         "sensitivity_cut", "sensitivity_chunk", one_piece=True,
         limit="sensitivity_max_evaluations")


@dataclass(frozen=True)
class ChunkFailure:
    """A chunk's problem (what the synchronous request would have answered), as plain
    data that crosses a process boundary."""

    status: int
    detail: str
    errors: list | None


def run_chunk(process_id: str, piece: dict):
    """One chunk of ``process_id``: its answer, or its :class:`ChunkFailure`. This is the
    function a Dask worker runs."""
    from service.api.problems import ProblemError

    try:
        return _resolve(PROCESSES[process_id].chunk)(piece)
    except ProblemError as exc:
        return ChunkFailure(exc.status, exc.detail, exc.errors)
