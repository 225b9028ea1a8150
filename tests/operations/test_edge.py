"""The edge of every answer: security headers, HEAD on the probes, route labels of
paths outside the API's routes, strict path parameters, the access log's fields."""

from __future__ import annotations

import logging

import pytest

from service.logs import ACCESS_LOGGER


@pytest.mark.parametrize(("method", "path", "cache"), [
    ("GET", "/healthz", "no-store"),
    ("GET", "/metrics", "no-store"),
    ("GET", "/v1/presets", "public, max-age=3600"),
    ("GET", "/openapi.json", "public, max-age=3600"),
    ("GET", "/docs-assets/swagger-ui.css", "public, max-age=86400"),
    ("GET", "/docs", "no-cache"),
    ("GET", "/no/such/path", "no-store"),
    ("POST", "/v1/steady-state", "no-store"),          # a 415 here: errors too
])
async def test_every_answer_is_nosniff_with_a_cache_policy(client, method, path, cache):
    response = await client.request(method, path)
    assert response.headers["x-content-type-options"] == "nosniff"
    assert response.headers["cache-control"] == cache


async def test_fixed_data_is_private_behind_an_api_key(make_app):
    import httpx

    app = make_app(api_key="k" * 32)
    async with httpx.AsyncClient(transport=httpx.ASGITransport(app=app),
                                 base_url="http://testserver") as c:
        ok = await c.get("/v1/presets", headers={"Authorization": "Bearer " + "k" * 32})
        refused = await c.get("/v1/presets")
    assert ok.headers["cache-control"] == "private, max-age=3600"
    assert refused.status_code == 401 and refused.headers["cache-control"] == "no-store"
    assert refused.headers["x-content-type-options"] == "nosniff"


@pytest.mark.parametrize("page", ["/docs", "/redoc"])
async def test_the_docs_pages_allow_only_their_own_scripts(client, page):
    import base64
    import hashlib
    import re

    response = await client.get(page)
    policy = response.headers["content-security-policy"]
    assert "default-src 'none'" in policy and "frame-ancestors 'none'" in policy
    scripts = re.findall(r"<script>(.*?)</script>", response.text, re.DOTALL)
    assert scripts or page == "/redoc"          # Swagger UI starts from an inline script
    for script in scripts:
        digest = base64.b64encode(hashlib.sha256(script.encode()).digest()).decode()
        assert f"'sha256-{digest}'" in policy
    assert "unsafe-inline" not in policy.split("script-src", 1)[1].split(";", 1)[0]


@pytest.mark.parametrize("path", ["/healthz", "/readyz"])
async def test_the_probes_answer_head(client, path):
    get, head = await client.get(path), await client.head(path)
    assert head.status_code == get.status_code and head.content == b""


async def test_paths_outside_the_routes_are_labelled_by_what_they_are(client):
    await client.get("/openapi.json")
    await client.get("/docs-assets/swagger-ui.css")
    await client.get("/no/such/path")
    text = (await client.get("/metrics")).text
    assert 'route="/openapi.json",status="200"' in text
    assert 'route="/docs-assets/{path}",status="200"' in text
    assert 'route="unmatched",status="404"' in text


@pytest.mark.parametrize("text", ["%205", "5%20", "1_0", "%D9%A5", "+5", "-5", "5.0",
                                  "0x5", "%EF%BC%95", "1" * 40])
async def test_figure_numbers_are_ascii_digits_only(client, text):
    response = await client.get(f"/v1/paper/figures/{text}")
    assert response.status_code in (404, 422), response.status_code
    assert response.headers["content-type"] == "application/problem+json"


async def test_the_access_log_names_the_client_and_its_agent(client, caplog):
    with caplog.at_level(logging.INFO, logger=ACCESS_LOGGER):
        await client.get("/healthz", headers={"User-Agent": "probe/1.0"})
    (record,) = [r for r in caplog.records if r.name == ACCESS_LOGGER]
    assert record.fields["user_agent"] == "probe/1.0"
    assert record.fields["client"] == "127.0.0.1:123"      # httpx's ASGI transport
    assert record.fields["route"] == "/healthz" and record.fields["status"] == 200
