"""Problem types (schemas/problem_types.py): every problem names its kind by a ``type``
of the one registry, and each type resolves to a page the service serves."""

from __future__ import annotations

import ast
import asyncio
import errno
import json
import pathlib
import re
import time
from typing import get_args

import httpx
import orjson
import pytest

from schemas.problem_types import _KINDS, BLANK, KINDS, PROBLEMS_PATH, Kind, kind_for, type_of
from service.api.admission import SMALL, Admission
from service.api.presets import preset_request
from service.connections import _problem
from service.evaluate.errors import MODEL_KINDS, ProblemError, model_kind
from service.jobs.problems import JobProblem, storage_problem
from service.model.errors import ModelInputError
from service.model.work import WorkLimitExceeded
from service.scope import OVER_CAPACITY
from tests.conftest import PROBLEM_TYPES, problem

ROOT = pathlib.Path(__file__).resolve().parents[2]
SERVICE = ROOT / "service"
OPENAPI = ROOT / "openapi" / "openapi.json"
JSON = {"content-type": "application/json"}


# ------------------------------------------------------------------ the registry itself

def test_the_registry_has_one_entry_per_kind_and_no_duplicates():
    names = [kind.name for kind in _KINDS]
    assert len(names) == len(set(names)) == len(KINDS)
    assert set(names) == set(get_args(Kind))
    assert len({kind.type for kind in _KINDS}) == len(_KINDS)
    assert len({kind.title for kind in _KINDS}) == len(_KINDS)
    for kind in _KINDS:
        assert re.fullmatch(r"[a-z]+(-[a-z]+)*", kind.name)
        assert kind.type == f"/problems/{kind.name}"
        assert 400 <= kind.status <= 599
        assert kind.title and kind.when.endswith(".") and kind.action.endswith(".")
    # a status has at most one default kind, the one a raiser that names none gets
    defaults = [kind.status for kind in _KINDS if kind.default]
    assert len(defaults) == len(set(defaults))


def test_a_status_with_no_kind_is_about_blank_and_a_named_kind_wins():
    assert type_of(418) == BLANK and kind_for(418) is None
    assert type_of(422) == "/problems/validation"
    assert type_of(422, "wheel-lift") == "/problems/wheel-lift"
    assert ProblemError(503, "x").kind == "over-budget"
    assert ProblemError(503, "x", kind="deadline").kind == "deadline"
    assert ProblemError(418, "x").kind is None


# --------------------------------------------------------------- an invariant over the code

#: The functions that build a problem, and the position of the status among their
#: positional arguments.
_BUILDERS = {"ProblemError": 0, "problem_response": 0, "JobProblem": 0, "_problem": 0,
             "_reject": 1}
#: Every function that takes a problem's kind (``kind=``).
_TAKERS = {*_BUILDERS, "invalid"}
#: Raised by the framework's routing, not by the service's code: the router's 405.
_FRAMEWORK = {405}


def _name(func: ast.expr) -> str:
    return func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", "")


def _strings(node: ast.AST) -> set[str]:
    return {n.value for n in ast.walk(node) if isinstance(n, ast.Constant)
            and isinstance(n.value, str)}


def _kinds_in_code() -> set[str]:
    """Every kind a problem of the service's code is built with: named (``kind=``, a
    parameter's default, the model's table) or its status' default."""
    used: set[str] = set()
    for path in SERVICE.rglob("*.py"):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.Call) and _name(node.func) in _TAKERS:
                named = [k for k in node.keywords if k.arg == "kind"]
                for keyword in named:
                    used |= _strings(keyword.value)
                position = _BUILDERS.get(_name(node.func), -1)
                if not named and 0 <= position < len(node.args):
                    status = node.args[position]
                    if isinstance(status, ast.Constant) and isinstance(status.value, int):
                        found = kind_for(status.value)
                        assert found is not None, f"{path}:{node.lineno}: no kind for it"
                        used.add(found.name)
            elif isinstance(node, ast.FunctionDef) and node.name in _TAKERS | {"model_kind"}:
                arguments = node.args.args + node.args.kwonlyargs
                defaults = [*node.args.defaults, *node.args.kw_defaults]
                for argument, default in zip(reversed(arguments), reversed(defaults)):
                    if argument.arg == "kind" and default is not None:
                        used |= _strings(default)
                if node.name == "model_kind":        # the model's refusals: the fallback
                    used |= _strings(node) & set(KINDS)
    used |= {kind for _, kind in MODEL_KINDS}
    used |= {kind.name for kind in _KINDS if kind.status in _FRAMEWORK and kind.default}
    return used


def test_every_kind_is_used_by_the_code_and_every_kind_used_is_registered():
    used = _kinds_in_code()
    assert used <= set(KINDS), used - set(KINDS)
    assert used == set(KINDS), f"registered but never raised: {set(KINDS) - used}"


def _model_messages() -> list[str]:
    """The message of every ModelInputError the model raises, its formatted parts as
    ``{}``."""
    messages = []
    for path in (SERVICE / "model").glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if (isinstance(node, ast.Call) and _name(node.func) == "ModelInputError"
                    and node.args):
                first = node.args[0]
                if isinstance(first, ast.Constant):
                    messages.append(str(first.value))
                elif isinstance(first, ast.JoinedStr):
                    messages.append("".join(part.value if isinstance(part, ast.Constant)
                                            else "{}" for part in first.values))
    return messages


def test_each_model_kind_tells_a_message_the_model_raises():
    messages = _model_messages()
    assert len(messages) > 30
    for pattern, kind in MODEL_KINDS:
        assert any(pattern.search(message) for message in messages), (pattern, kind)
    kinds = {model_kind(ModelInputError(message)) for message in messages}
    assert kinds == {kind for _, kind in MODEL_KINDS} | {"model-domain"}


# ---------------------------------------------------------- every kind, as it is answered

def _base():
    body = preset_request("paper-conventional")
    body["vehicle"].pop("mass", None)
    body["vehicle"].pop("pitch_inertia", None)
    body["vehicle"].pop("wheelbase", None)
    body["vehicle"].update(weight=15000.0, a=1.2, b=1.4, cg_height=0.6)
    body["suspension"]["front"].update(stiffness=40000.0, derivative=0.0)
    body["suspension"]["rear"].update(stiffness=40000.0, derivative=0.0)
    body["longitudinal"] = {"acceleration_g": -0.5, "front_fraction": 0.7}
    return body


def _changed(preset, path, value):
    body = preset_request(preset)
    node = body
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    return body


def _non_unique():
    body = _base()
    front = body["suspension"]["front"]
    front.pop("derivative")
    # net rate 40000 - Fx1 dD/dd = 40000 + 5250 (-10) < 0 somewhere
    front["derivative_curve"] = {"deflection": [-0.1, 0.1], "derivative": [1.0, -1.0]}
    return body


def _sweep(points):
    return {"base": preset_request("paper-conventional"),
            "axes": [{"parameter": "longitudinal.force_ratio", "start": 0.5, "stop": 2.0,
                      "num": points}]}


#: (kind, settings of the app, request: method, path, keyword arguments of httpx)
ANSWERED = [
    ("validation", {}, ("POST", "/v1/steady-state",
                        {"json": _changed("paper-conventional", ("vehicle", "a"), 0.0)})),
    # a c.g. 600 m high (millimetres typed as metres): the rear wheels lift
    ("wheel-lift", {}, ("POST", "/v1/steady-state",
                        {"json": _changed("paper-conventional", ("vehicle", "cg_height"),
                                          600.0)})),
    ("no-unique-equilibrium", {}, ("POST", "/v1/steady-state", {"json": _non_unique()})),
    ("overflow", {}, ("POST", "/v1/braking", {"json": {
        "vehicle": {"weight": 1e308, "a": 1e308, "b": 1e308, "cg_height": 1.0},
        "distribution": {"front_fraction": 0.7}}})),
    # K1 K2 = 1.6e9 < Kc^2: the suspension matrix is not positive definite
    ("model-domain", {}, ("POST", "/v1/steady-state",
                          {"json": _changed("paper-coupled",
                                            ("suspension", "coupling_stiffness"), 40000.0)})),
    ("work-limit", {"work_max_evaluations": 10},
     ("POST", "/v1/sweeps", {"json": _sweep(50)})),
    ("malformed-body", {}, ("POST", "/v1/steady-state",
                            {"content": b"{not json", "headers": JSON})),
    ("bad-header", {}, ("POST", "/v1/sweeps",
                        {"json": _sweep(3), "headers": {"Prefer": "@@@"}})),
    ("unauthorized", {"api_key": "secret"}, ("POST", "/v1/steady-state",
                                             {"json": preset_request("paper-conventional")})),
    ("not-found", {}, ("GET", "/v1/presets/nothing", {})),
    ("not-found", {}, ("GET", "/nowhere", {})),
    ("method-not-allowed", {}, ("GET", "/v1/steady-state", {})),
    ("too-large", {"max_body_bytes": 1000},
     ("POST", "/v1/steady-state", {"content": b" " * 2000, "headers": JSON})),
    ("too-large", {"batch_max_items": 1}, ("POST", "/v1/steady-state/batch", {"json": {
        "items": [preset_request("paper-conventional")] * 2}})),
    ("unsupported-media-type", {}, ("POST", "/v1/steady-state",
                                    {"content": b"{}", "headers": {"content-type": "text/plain"}})),
]


async def _page_of(client, body) -> str:
    """The page ``body["type"]`` resolves to, against the request's URI (RFC 3986)."""
    url = httpx.URL(body["instance"]).join(body["type"]) if "instance" in body else body["type"]
    page = await client.get(str(url))
    assert page.status_code == 200
    assert page.headers["content-type"] == "text/html; charset=utf-8"
    return page.text


@pytest.mark.parametrize("kind,settings,call", ANSWERED,
                         ids=[f"{kind}-{call[1]}" for kind, _, call in ANSWERED])
async def test_each_problem_names_its_kind_and_its_page_answers(client_with, kind, settings,
                                                                call):
    method, path, options = call
    async with client_with(**settings) as client:
        response = await client.request(method, path, **options)
        body = problem(response, KINDS[kind].status)
        assert body["type"] == f"/problems/{kind}", body
        page = await _page_of(client, body)
    assert f"<h1>{KINDS[kind].title}</h1>" in page.replace("&#x27;", "'")


def _raising(exception: BaseException):
    async def route():
        raise exception
    return route


@pytest.mark.parametrize("kind,exception", [
    ("deadline", WorkLimitExceeded("deadline", 1.0, "the computation ran past 1 s")),
    ("work-limit", WorkLimitExceeded("evaluations", 10, "over 10 evaluations")),
    ("internal-error", RuntimeError("a fault")),
    ("over-budget", ProblemError(503, "the service is busy")),
])
async def test_the_handlers_name_the_kind_of_what_a_route_raises(make_app, client_for, kind,
                                                                  exception):
    app = make_app()
    app.add_api_route("/raising", _raising(exception))
    transport = httpx.ASGITransport(app=app, raise_app_exceptions=False)
    async with httpx.AsyncClient(transport=transport, base_url="http://testserver") as client:
        body = problem(await client.get("/raising"), KINDS[kind].status)
        assert body["type"] == f"/problems/{kind}"
        await _page_of(client, body)


async def test_the_admission_budget_refuses_as_over_budget():
    admission = Admission(SMALL + 1, 0.05)

    async def hold():
        async with admission.hold(SMALL + 1):
            await asyncio.sleep(0.3)

    holder = asyncio.create_task(hold())
    await asyncio.sleep(0.02)
    with pytest.raises(ProblemError) as info:
        async with admission.hold(SMALL + 1):
            pass
    await holder
    assert (info.value.status, info.value.kind) == (503, "over-budget")


async def test_a_connection_over_the_cap_is_too_many_connections(make_app):
    app = make_app()
    sent = []
    scope = {"type": "http", "method": "GET", "path": "/healthz", "headers": [],
             "query_string": b"", OVER_CAPACITY: True}

    async def receive():
        return {"type": "http.request", "body": b""}

    async def send(message):
        sent.append(message)

    await app.guarded(scope, receive, send)
    assert sent[0]["status"] == 503
    assert orjson.loads(sent[1]["body"])["type"] == "/problems/too-many-connections"


@pytest.mark.parametrize("status,kind", [(408, "request-timeout"), (431, "headers-too-large")])
def test_the_connection_limits_answer_their_kind(status, kind):
    head, _, body = _problem(status, "the limit").partition(b"\r\n\r\n")
    assert head.startswith(f"HTTP/1.1 {status} ".encode())
    assert b"content-type: application/problem+json" in head
    assert orjson.loads(body)["type"] == f"/problems/{kind}"


@pytest.mark.parametrize("code,status,kind", [(errno.ENOSPC, 507, "storage-full"),
                                              (errno.EDQUOT, 507, "storage-full"),
                                              (errno.EROFS, 503, "store-unavailable")])
def test_a_job_that_cannot_write_its_results_says_which(code, status, kind):
    body = storage_problem(OSError(code, "no")).body("/v1/jobs/x")
    assert (body["status"], body["type"]) == (status, f"/problems/{kind}")


def test_a_job_problem_keeps_its_kind_and_defaults_to_its_status():
    assert JobProblem(500, "x", kind="job-process-lost").body(None)["type"] == \
        "/problems/job-process-lost"
    assert JobProblem(500, "x").body(None)["type"] == "/problems/internal-error"


@pytest.fixture
def jobs_client(make_app, tmp_path):
    apps = []

    def make(**settings):
        app = make_app(data_dir=str(tmp_path), **settings)
        apps.append(app)
        return httpx.AsyncClient(transport=httpx.ASGITransport(app=app),
                                 base_url="http://testserver")
    yield make
    for app in apps:
        if app.state.jobs is not None:
            app.state.jobs.stop()


async def _final(client, location: str) -> dict:
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        status = (await client.get(location)).json()
        if status["status"] in ("successful", "failed", "dismissed"):
            return status
        await asyncio.sleep(0.05)
    raise AssertionError("the job did not end")


async def test_a_failed_job_carries_its_kind_and_its_results_are_a_conflict(jobs_client):
    # a coupling stiffness past sqrt(K1 K2) at the last point: the model refuses it
    body = {"base": preset_request("paper-coupled"),
            "axes": [{"parameter": "suspension.coupling_stiffness",
                      "values": [0.0, 10000.0, 45000.0]}]}
    async with jobs_client(job_chunk_points=1) as client:
        sync = problem(await client.post("/v1/sweeps", json=body), 422)
        assert sync["type"] == "/problems/model-domain"
        created = await client.post("/v1/sweeps", json=body,
                                    headers={"Prefer": "respond-async"})
        assert created.status_code == 201, created.text
        location = created.headers["location"]
        status = await _final(client, location)
        assert status["status"] == "failed"
        assert status["problem"] == sync
        conflict = problem(await client.get(location + "/results"), 409)
        assert conflict["type"] == "/problems/job-conflict"
        refused = problem(await client.get(location + "/results",
                                           headers={"Accept": "image/png"}), 406)
        assert refused["type"] == "/problems/not-acceptable"
        for answer in (conflict, refused):
            await _page_of(client, answer)


# ---------------------------------------------------------------- the pages and OpenAPI

async def test_every_kind_has_its_page_and_the_registry_is_served(client):
    registry = (await client.get(PROBLEMS_PATH)).json()["problems"]
    assert [entry["kind"] for entry in registry] == list(KINDS)
    for entry in registry:
        kind = KINDS[entry["kind"]]
        assert entry == {"type": kind.type, "kind": kind.name, "title": kind.title,
                         "status": kind.status, "when": kind.when, "action": kind.action}
        page = await client.get(entry["type"])
        assert page.status_code == 200
        assert page.headers["content-type"] == "text/html; charset=utf-8"
        assert "default-src 'none'" in page.headers["content-security-policy"]
        assert f"{kind.status}" in page.text and "<h2>What to do</h2>" in page.text
    unknown = problem(await client.get(PROBLEMS_PATH + "/no-such-kind"), 404)
    assert unknown["type"] == "/problems/not-found"


async def test_the_pages_are_open_without_the_api_key(client_with):
    async with client_with(api_key="secret") as client:
        assert (await client.get("/problems/wheel-lift")).status_code == 200
        assert (await client.get("/problems")).status_code == 200


def test_openapi_lists_the_pages_and_the_kinds():
    doc = json.loads(OPENAPI.read_text())
    listing = doc["paths"][PROBLEMS_PATH]["get"]
    assert listing["responses"]["200"]["content"]["application/json"]["schema"] == {
        "$ref": "#/components/schemas/ProblemTypes"}
    page = doc["paths"][PROBLEMS_PATH + "/{kind}"]["get"]
    assert "text/html" in page["responses"]["200"]["content"]
    assert "404" in page["responses"]
    (parameter,) = page["parameters"]
    assert parameter["name"] == "kind" and parameter["schema"]["enum"] == list(KINDS)
    description = doc["components"]["schemas"]["Problem"]["properties"]["type"]["description"]
    for name, kind in KINDS.items():
        assert f"{name} ({kind.status})" in description
    assert set(PROBLEM_TYPES) == {f"{PROBLEMS_PATH}/{name}" for name in KINDS}


def test_the_operations_page_lists_every_kind():
    text = (ROOT / "docs" / "operations.md").read_text()
    for kind in KINDS.values():
        assert f"| `{kind.type}` | {kind.status} | {kind.title} |" in text, kind.name
