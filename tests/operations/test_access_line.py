"""An access-log line written straight from its queued entry is the line the logging
machinery's record of it gives through the JSON formatter."""

from __future__ import annotations

import logging

import orjson
import pytest

from service.logs import ACCESS_LOGGER, JsonFormatter, access_line


@pytest.mark.parametrize("created", [1_700_000_000.0, 1_700_000_000.9996, 1_781_234_567.25])
def test_an_access_line_is_the_formatted_record(created):
    fields = {"method": "POST", "route": "/v1/steady-state", "path": "/v1/steady-state",
              "status": 200, "duration_ms": 1.234, "request_id": "abc",
              "client": "127.0.0.1:5000", "user_agent": None}
    record = logging.LogRecord(ACCESS_LOGGER, logging.INFO, __file__, 0, "request", None, None)
    record.created, record.msecs = created, (created % 1) * 1000
    record.fields = fields
    assert access_line(created, fields) == JsonFormatter().format(record)
    line = orjson.loads(access_line(created, fields))
    assert list(line)[:4] == ["time", "level", "logger", "message"]
    assert line["level"] == "info" and line["logger"] == ACCESS_LOGGER
    assert line["time"].endswith("Z") and len(line["time"]) == len("2023-11-14T22:13:20.000Z")
