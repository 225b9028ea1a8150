"""The log writer thread (service/logs.py): every record written, as JSON lines."""

from __future__ import annotations

import io
import json
import logging

from service.logs import ACCESS_LOGGER, _Enqueue, _Writer


def test_queued_records_and_access_entries_are_written_as_json_lines():
    stream = io.StringIO()
    writer = _Writer(stream)
    writer.start()
    logger = logging.getLogger("test.writer")
    logger.handlers[:] = [_Enqueue(writer.records)]
    logger.propagate = False
    logger.setLevel("INFO")
    try:
        for i in range(500):
            writer.records.put((1_700_000_000.25, {"status": 200, "n": i}))
        try:
            raise ValueError("boom")
        except ValueError:
            logger.exception("failed %s", "here")
    finally:
        writer.stop()
        logger.handlers[:] = []
    lines = [json.loads(line) for line in stream.getvalue().splitlines()]
    access = [line for line in lines if line["logger"] == ACCESS_LOGGER]
    assert [line["n"] for line in access] == list(range(500))        # in order, none lost
    assert access[0]["time"] == "2023-11-14T22:13:20.250Z" and access[0]["status"] == 200
    (error,) = [line for line in lines if line["logger"] == "test.writer"]
    assert error["message"] == "failed here" and "ValueError: boom" in error["exception"]
