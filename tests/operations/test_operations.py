"""Probes, metrics, request ids, the access log, the API key and CORS."""

from __future__ import annotations

import json
import logging
import re

import pytest

from service.api.presets import preset_request


async def test_healthz_and_readyz_before_start_up(client):
    assert (await client.get("/healthz")).json() == {"status": "ok"}
    response = await client.get("/readyz")          # no lifespan has run: not ready
    assert response.status_code == 503


async def test_readyz_after_start_up(make_app, client_for):
    app = make_app()
    async with app.router.lifespan_context(app), client_for(app) as c:
        assert (await c.get("/readyz")).status_code == 200
    assert app.state.ready is False                 # shut down


async def test_metrics_count_requests_per_route_template(client):
    await client.post("/v1/steady-state", json=preset_request("paper-conventional"))
    await client.get("/v1/presets/paper-coupled")
    await client.get("/v1/presets/nothing")
    await client.get("/no/such/path")
    response = await client.get("/metrics")
    assert response.status_code == 200
    assert response.headers["content-type"].startswith("text/plain")
    text = response.text
    assert 'http_requests_total{method="POST",route="/v1/steady-state",status="200"} 1.0' in text
    assert 'route="/v1/presets/{preset_id}",status="200"' in text
    assert 'route="/v1/presets/{preset_id}",status="404"' in text
    assert 'route="unmatched",status="404"' in text
    assert re.search(r'http_request_duration_seconds_bucket\{le="0.005",method="POST",'
                     r'route="/v1/steady-state"\} \d', text)


async def test_request_id_is_echoed_or_generated(client):
    given = await client.get("/healthz", headers={"X-Request-ID": "abc-123"})
    assert given.headers["x-request-id"] == "abc-123"
    generated = await client.get("/healthz")
    assert re.fullmatch(r"[0-9a-f]{16}", generated.headers["x-request-id"])
    odd = await client.get("/healthz", headers={"X-Request-ID": "x" * 500})
    assert odd.headers["x-request-id"] != "x" * 500
    problem = await client.get("/nowhere", headers={"X-Request-ID": "r-1"})
    assert problem.headers["x-request-id"] == "r-1"


async def test_one_structured_access_log_line_per_request(client, caplog):
    caplog.set_level(logging.INFO, logger="service.access")
    await client.post("/v1/steady-state", json=preset_request("paper-coupled"),
                      headers={"X-Request-ID": "log-1"})
    records = [r for r in caplog.records if r.name == "service.access"]
    assert len(records) == 1
    fields = records[0].fields
    assert fields["method"] == "POST" and fields["route"] == "/v1/steady-state"
    assert fields["status"] == 200 and fields["request_id"] == "log-1"
    assert fields["duration_ms"] > 0
    from service.logs import JsonFormatter
    line = json.loads(JsonFormatter().format(records[0]))
    assert line["request_id"] == "log-1" and line["level"] == "info"


async def test_api_key_guards_the_api_but_not_probes_or_docs(make_app, client_for):
    app = make_app(api_key="s3cret")
    async with client_for(app) as c:
        body = preset_request("paper-conventional")
        missing = await c.post("/v1/steady-state", json=body)
        assert missing.status_code == 401
        assert missing.headers["content-type"] == "application/problem+json"
        assert missing.headers["www-authenticate"] == "Bearer"
        wrong = await c.post("/v1/steady-state", json=body,
                             headers={"Authorization": "Bearer nope"})
        assert wrong.status_code == 401
        right = await c.post("/v1/steady-state", json=body,
                             headers={"Authorization": "Bearer s3cret"})
        assert right.status_code == 200
        for path in ("/healthz", "/readyz", "/metrics", "/docs", "/redoc", "/openapi.json"):
            assert (await c.get(path)).status_code in (200, 503), path


async def test_cors_is_off_unless_configured(make_app, client_for):
    preflight = {"Origin": "https://tools.example", "Access-Control-Request-Method": "POST"}
    async with client_for(make_app()) as c:
        response = await c.get("/healthz", headers={"Origin": "https://tools.example"})
        assert "access-control-allow-origin" not in response.headers
    async with client_for(make_app(cors_origins=["https://tools.example"])) as c:
        response = await c.options("/v1/steady-state", headers=preflight)
        assert response.headers["access-control-allow-origin"] == "https://tools.example"


@pytest.mark.parametrize("path", ["/docs", "/redoc"])
async def test_docs_pages_load_nothing_from_outside(client, path):
    response = await client.get(path)
    assert response.status_code == 200
    sources = re.findall(r'(?:src|href)=["\']([^"\']+)', response.text)
    assert sources and all(s.startswith("/") for s in sources), sources
    for source in sources:
        asset = await client.get(source)
        assert asset.status_code == 200, source


async def test_readyz_stays_503_once_draining_even_if_start_up_ends_after(make_app, client_for):
    app = make_app()
    app.state.draining = True                       # SIGTERM came during start-up
    async with app.router.lifespan_context(app), client_for(app) as c:
        assert (await c.get("/readyz")).status_code == 503
        assert (await c.get("/healthz")).status_code == 200


async def test_preflight_gets_cors_headers_with_an_api_key_set(client_with):
    """A browser's preflight carries no credentials: CORS answers it before the key check,
    and a 401 to a cross-origin call carries CORS headers too, so the page can read it."""
    origin = "https://tools.example"
    async with client_with(api_key="s3cret", cors_origins=[origin]) as c:
        preflight = await c.options("/v1/steady-state", headers={
            "Origin": origin, "Access-Control-Request-Method": "POST",
            "Access-Control-Request-Headers": "authorization, content-type"})
        denied = await c.post("/v1/steady-state", json={}, headers={"Origin": origin})
    assert preflight.status_code == 200
    assert preflight.headers["access-control-allow-origin"] == origin
    assert denied.status_code == 401
    assert denied.headers["access-control-allow-origin"] == origin
