"""The edge is one pure ASGI layer: the request id, the security headers and the
admission's releases in one wrapped ``send``, in the order the separate layers gave
them; FastAPI's OpenTelemetry instrumentation is off unless asked for."""

from __future__ import annotations

from service.api.telemetry import Telemetry


def test_the_edge_wraps_the_app_directly(make_app):
    app = make_app()
    assert isinstance(app.edge, Telemetry)
    assert app.edge.app == app.guarded          # no layer between the edge and the app


async def test_the_headers_come_in_the_order_of_the_layers(client):
    response = await client.get("/healthz", headers={"X-Request-ID": "abc-123"})
    names = [name.lower() for name, _ in response.headers.raw]
    # the route's own headers, then the security headers, then the request id
    assert names[-3:] == [b"x-content-type-options", b"cache-control", b"x-request-id"]
    assert response.headers["x-request-id"] == "abc-123"


async def test_a_routes_own_cache_control_is_kept_once(client):
    response = await client.get("/docs")
    assert response.headers.get_list("cache-control") == ["no-cache"]


async def test_the_held_bytes_are_released_after_the_answer(make_app):
    import orjson

    app = make_app()
    admission = app.state.admission
    body = orjson.dumps({
        "base": {"vehicle": {"weight": 15000, "a": 1.2, "b": 1.4, "cg_height": 0.6},
                 "suspension": {"type": "conventional",
                                "front": {"stiffness": 42000, "derivative": -0.5},
                                "rear": {"stiffness": 60000, "derivative": 0.5}},
                 "longitudinal": {"acceleration_g": -0.6, "force_ratio": 1.5}},
        "axes": [{"parameter": "longitudinal.force_ratio", "start": 1, "stop": 2,
                  "num": 200000}]})
    held_while_sending, sent = [], []

    async def receive():
        if not sent:
            sent.append(True)
            return {"type": "http.request", "body": body, "more_body": False}
        return {"type": "http.disconnect"}

    async def send(message):
        if message["type"] == "http.response.body":
            held_while_sending.append(admission.in_use)

    scope = {"type": "http", "asgi": {"version": "3.0"}, "http_version": "1.1",
             "method": "POST", "scheme": "http", "path": "/v1/sweeps",
             "raw_path": b"/v1/sweeps", "query_string": b"", "root_path": "",
             "client": ("127.0.0.1", 1), "server": ("127.0.0.1", 80),
             "headers": [(b"content-type", b"application/json"),
                         (b"content-length", str(len(body)).encode())]}
    await app(scope, receive, send)
    assert held_while_sending and min(held_while_sending) > 0   # held while it is sent
    assert admission.in_use == 0                        # and released after it


def test_fastapi_opentelemetry_is_off_unless_asked(make_app):
    off, on = make_app(), make_app(opentelemetry=True)
    assert not any(off._telemetry[k] for k in ("tracing", "metrics", "logs"))
    assert all(on._telemetry[k] for k in ("tracing", "metrics", "logs"))
