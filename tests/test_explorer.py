"""The explorer page (GET /explorer), in-process and in a real browser.

The browser tests drive Debian's Chromium with Playwright (no browser download) against
a live ``python -m service``; every number the page shows is checked against the API's
own answer, fetched here with httpx, and the preset's against the contract's published
values (the README's example).
"""

from __future__ import annotations

import copy
import csv
import io
import json
import os
import re
import shutil
import struct
import zipfile
from pathlib import Path
from urllib.parse import urlsplit

import httpx
import pytest
from playwright.sync_api import expect

from service.api.explorer import WEB

from .conftest import running_service

ROOT = Path(__file__).resolve().parent.parent
BROWSER = shutil.which("chromium") or shutil.which("chromium-browser")
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--no-first-run", "--disable-sync"]
TIMEOUT_MS = 20_000


# ---------------------------------------------------------------- in-process


async def test_root_redirects_to_the_explorer(client):
    response = await client.get("/", follow_redirects=False)
    assert response.status_code == 307
    assert response.headers["location"] == "/explorer"


async def test_page_and_assets_are_served_with_a_same_origin_policy(client):
    page = await client.get("/explorer")
    assert page.status_code == 200
    assert page.headers["content-type"].startswith("text/html")
    policy = page.headers["content-security-policy"]
    directives = dict(part.strip().split(" ", 1) for part in policy.split(";"))
    assert directives["default-src"] == "'self'"
    sources = " ".join(directives.values()).split()
    assert set(sources) <= {"'self'", "'none'", "blob:"}, policy   # no outside origin
    # every asset the page names is served, from this origin
    names = re.findall(r'(?:src|href)="([^"]+)"', page.text)
    assert {"explorer/explorer.js", "explorer/explorer.css"} <= set(names)
    for name in names:
        assert not urlsplit(name).scheme and not name.startswith("//"), name
        if name.startswith("#"):
            continue
        asset = await client.get("/" + name)
        assert asset.status_code == 200, name
    script = await client.get("/explorer/explorer.js")
    assert script.headers["content-type"].startswith("text/javascript")
    assert script.headers["content-security-policy"] == policy


async def test_an_unknown_asset_is_a_problem_404(client):
    response = await client.get("/explorer/secrets.txt")
    assert response.status_code == 404
    assert response.headers["content-type"] == "application/problem+json"
    assert "secrets.txt" in response.json()["detail"]


async def test_the_page_is_not_part_of_the_api_description(client):
    paths = (await client.get("/openapi.json")).json()["paths"]
    assert not {"/", "/explorer", "/explorer/{name}"} & set(paths)


def test_no_file_of_the_page_names_another_origin():
    for path in WEB.iterdir():
        text = path.read_text()
        # the SVG namespace is a name, not a resource
        text = text.replace('"http://www.w3.org/2000/svg"', "")
        assert not re.search(r"https?://|//[a-z0-9.-]+\.[a-z]{2,}/", text, re.I), path.name


def test_the_wheel_ships_the_page(project_wheel):
    names = set(zipfile.ZipFile(project_wheel).namelist())
    for path in WEB.iterdir():
        assert f"service/web/{path.name}" in names, path.name


# ---------------------------------------------------------------- in Chromium

needs_browser = pytest.mark.skipif(
    BROWSER is None and os.environ.get("CI") != "true",
    reason="Chromium is not installed here (.ci/run installs it)")


@pytest.fixture(scope="module")
def browser():
    assert BROWSER, "Chromium is missing: CI must install Debian's chromium"
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        chromium = playwright.chromium.launch(executable_path=BROWSER, args=FLAGS)
        yield chromium
        chromium.close()


class Visit:
    """A browser page on the live service, every request outside its origin refused."""

    def __init__(self, browser, base: str, width: int = 1280, height: int = 800) -> None:
        self.base = base
        self.origin = "{0.scheme}://{0.netloc}".format(urlsplit(base))
        self.requested: list[str] = []
        self.refused: list[str] = []
        self.errors: list[str] = []
        self.context = browser.new_context(viewport={"width": width, "height": height},
                                           accept_downloads=True)
        self.context.route("**/*", self._route)
        self.page = self.context.new_page()
        self.page.set_default_timeout(TIMEOUT_MS)
        self.page.on("pageerror", lambda error: self.errors.append(str(error)))

    def _route(self, route) -> None:
        url = route.request.url
        self.requested.append(url)
        if url == self.origin or url.startswith(self.origin + "/"):
            route.continue_()
        else:
            self.refused.append(url)
            route.abort()

    def open(self, path: str = "/"):
        self.page.goto(self.base + path)
        self.wait_for_result()
        return self.page

    def wait_for_result(self, previous: str | None = None) -> float:
        """The page's bounce [m] once it shows one (other than ``previous``)."""
        self.page.wait_for_function(
            "([previous]) => { const v = document.getElementById('bounce').dataset.value;"
            " return v !== '' && v !== previous; }", arg=[previous or ""])
        return float(self.page.locator("#bounce").get_attribute("data-value"))

    def shown(self) -> dict:
        bounce = self.page.locator("#bounce")
        pitch = self.page.locator("#pitch")
        return {"bounce": float(bounce.get_attribute("data-value")),
                "bounce_text": bounce.inner_text(),
                "pitch_deg": float(pitch.get_attribute("data-value")),
                "pitch_text": pitch.inner_text()}

    def field(self, path: str):
        return self.page.locator(f'[data-path="{path}"]').first

    def close(self) -> None:
        self.context.close()


@pytest.fixture
def visit(browser, live_server):
    visits = []

    def make(**size):
        v = Visit(browser, live_server, **size)
        visits.append(v)
        return v

    yield make
    for v in visits:
        assert not v.errors, v.errors          # no script error on any page
        v.close()


def preset(base: str, name: str) -> dict:
    return httpx.get(f"{base}/v1/presets/{name}").json()["request"]


def steady(base: str, body: dict) -> httpx.Response:
    return httpx.post(base + "/v1/steady-state", json=body)


def assert_shows(shown: dict, answer: dict) -> None:
    assert shown["bounce"] == answer["bounce"]
    assert shown["pitch_deg"] == answer["pitch_deg"]
    assert shown["bounce_text"] == f"{answer['bounce'] * 1000:.3f}"
    assert shown["pitch_text"] == f"{answer['pitch_deg']:.4f}"


@needs_browser
def test_the_page_loads_with_no_request_leaving_the_origin(visit, live_server):
    v = visit()
    page = v.open("/")
    assert page.url == live_server + "/explorer"
    page.wait_for_function("() => document.getElementById('sweep-img').naturalWidth > 0")
    assert v.refused == []
    assert all(url.startswith(v.origin + "/") for url in v.requested)
    paths = {urlsplit(url).path for url in v.requested}
    assert {"/", "/explorer/explorer.js", "/openapi.json", "/v1/presets", "/v1/steady-state",
            "/v1/sweeps/plot"} <= paths


@needs_browser
def test_the_preset_bounce_and_pitch_are_the_apis(visit, live_server):
    v = visit()
    page = v.open()
    assert page.locator("#preset").input_value() == "paper-conventional"
    answer = steady(live_server, preset(live_server, "paper-conventional")).json()
    # the contract's published values for this preset (the README's example)
    assert answer["bounce"] == pytest.approx(0.031420, abs=5e-7)
    assert answer["pitch_deg"] == pytest.approx(-3.9303, abs=5e-5)
    assert_shows(v.shown(), answer)
    # the three components as bars, and the per-axle table with every axle output
    assert page.locator("#components rect").count() == len(answer["pitch_components"]) + 1
    for key, value in answer["front"].items():
        cell = page.locator(f'table.axles tr[data-key="{key}"] td[data-axle="front"]')
        assert cell.count() == 1, key
        if key == "deflection":                       # shown in mm
            assert float(cell.inner_text()) == pytest.approx(value * 1000, rel=5e-4)
    assert page.locator("#side-view").get_attribute("data-exaggeration")
    assert "×" in page.locator("#side-caption").inner_text()


@needs_browser
def test_editing_a_stiffness_by_keyboard_gives_the_apis_new_answer(visit, live_server):
    v = visit()
    page = v.open()
    before = v.shown()["bounce"]
    stiffness = page.locator("#f-suspension-front-stiffness")
    stiffness.focus()
    page.keyboard.press("Control+A")
    page.keyboard.type("50000")
    v.wait_for_result(previous=repr(before))
    body = preset(live_server, "paper-conventional")
    body["suspension"]["front"]["stiffness"] = 50000
    answer = steady(live_server, body).json()
    page.wait_for_function(
        "([want]) => document.getElementById('bounce').dataset.value === want",
        arg=[json.dumps(answer["bounce"])])
    assert_shows(v.shown(), answer)
    assert answer["bounce"] != before


@needs_browser
def test_an_invalid_value_shows_the_services_message_beside_the_field(visit, live_server):
    v = visit()
    page = v.open()
    body = preset(live_server, "paper-conventional")
    body["suspension"]["front"]["stiffness"] = -5
    problem = steady(live_server, body)
    assert problem.status_code == 422
    message = problem.json()["errors"][0]["msg"]
    assert problem.json()["errors"][0]["loc"] == ["body", "suspension", "front", "stiffness"]

    page.locator("#f-suspension-front-stiffness").fill("-5")
    error = v.field("suspension.front.stiffness").locator(":scope > .error")
    error.get_by_text(message).first.wait_for()
    # the sweep panel's request fails on the same field: the message is shown once
    page.wait_for_function("() => !document.getElementById('sweep-problem').hidden")
    assert error.inner_text() == message
    assert page.locator("#f-suspension-front-stiffness").get_attribute("aria-invalid") == "true"
    assert page.locator("#problem").is_visible()
    # only that field carries a message
    assert page.locator(".has-error").count() == 1
    page.locator("#f-suspension-front-stiffness").fill("42000")
    page.locator("#problem").wait_for(state="hidden")
    page.locator("#sweep-problem").wait_for(state="hidden")
    assert page.locator(".has-error").count() == 0


@needs_browser
def test_the_coupled_preset_loads(visit, live_server):
    v = visit()
    page = v.open()
    before = v.shown()["bounce"]
    page.locator("#preset").select_option("paper-coupled")
    v.wait_for_result(previous=repr(before))
    answer = steady(live_server, preset(live_server, "paper-coupled")).json()
    page.wait_for_function(
        "([want]) => document.getElementById('bounce').dataset.value === want",
        arg=[json.dumps(answer["bounce"])])
    assert_shows(v.shown(), answer)
    assert page.locator("#f-suspension-coupling_stiffness").input_value() == "16000"


@needs_browser
def test_a_sweep_is_plotted_and_its_csv_holds_the_apis_columns(visit, live_server):
    v = visit()
    page = v.open()
    page.wait_for_function("() => document.getElementById('sweep-img').naturalWidth > 0")
    with page.expect_response("**/v1/sweeps/plot") as plotted:
        page.locator("#sweep-y").select_option("bounce")
    assert plotted.value.status == 200
    assert plotted.value.headers["content-type"].startswith("image/svg+xml")
    expect(page.locator("#sweep-img")).to_have_attribute("alt", re.compile("^bounce against"))
    page.wait_for_function("() => document.getElementById('sweep-img').naturalWidth > 0")

    with page.expect_request("**/v1/sweeps") as sent, page.expect_download() as download:
        page.locator("#sweep-csv").click()
    body = sent.value.post_data_json
    assert sent.value.headers["accept"] == "text/csv"
    rows = list(csv.reader(io.StringIO(Path(download.value.path()).read_text())))
    columns = httpx.post(live_server + "/v1/sweeps", json=body).json()["columns"]
    assert rows[0] == list(columns)
    assert len(rows) - 1 == len(columns["bounce"]) == 21 * 3
    for i, name in enumerate(rows[0]):
        assert [float(row[i]) for row in rows[1:]] == pytest.approx(columns[name], rel=1e-12)
    assert {"longitudinal.force_ratio", "suspension.rear.derivative"} <= set(rows[0])


@needs_browser
def test_a_bad_sweep_axis_shows_the_services_message_beside_that_control(visit, live_server):
    v = visit()
    page = v.open()
    page.wait_for_function("() => document.getElementById('sweep-img').naturalWidth > 0")
    with page.expect_request("**/v1/sweeps/plot") as sent:
        page.locator("#sweep-num").fill("0")
    problem = httpx.post(live_server + "/v1/sweeps/plot", json=sent.value.post_data_json)
    assert problem.status_code == 422
    error = problem.json()["errors"][0]
    assert error["loc"] == ["body", "axes", 0, "num"]
    slot = page.locator('#sweep-form [data-path="axes.0.num"] > .error')
    slot.get_by_text(error["msg"]).wait_for()
    assert page.locator("#sweep-img").get_attribute("class") == "stale"


@needs_browser
def test_a_service_with_an_api_key_asks_for_it(browser):
    with running_service(api_key="s3cret") as base:
        v = Visit(browser, base)
        try:
            v.page.goto(base + "/explorer")
            v.page.locator("#api-key").wait_for()
            assert "API key" in v.page.locator("#status").inner_text()
            v.page.locator("#api-key").fill("s3cret")
            v.page.locator("#api-key").press("Enter")
            v.wait_for_result()
            headers = {"Authorization": "Bearer s3cret"}
            body = httpx.get(base + "/v1/presets/paper-conventional",
                             headers=headers).json()["request"]
            answer = httpx.post(base + "/v1/steady-state", json=body, headers=headers).json()
            assert_shows(v.shown(), answer)
            assert v.refused == [] and not v.errors
        finally:
            v.close()


@needs_browser
def test_the_time_response_and_modes_panels_show_the_apis_numbers(visit, live_server):
    v = visit()
    page = v.open()
    with page.expect_request(lambda r: r.url.endswith("/v1/response")
                             and r.headers.get("accept") == "application/json") as sent:
        page.locator("#response-panel > summary").click()
    page.wait_for_function("() => document.getElementById('response-img').naturalWidth > 0")
    answer = httpx.post(live_server + "/v1/response", json=sent.value.post_data_json).json()
    cell = page.locator('table[data-key="steady_state"] tr[data-key="bounce"] td').first
    assert float(cell.inner_text()) == pytest.approx(answer["steady_state"]["bounce"] * 1000,
                                                     rel=5e-4)

    with page.expect_request("**/v1/modes") as sent:
        page.locator("#modes-panel > summary").click()
    modes = httpx.post(live_server + "/v1/modes", json=sent.value.post_data_json).json()
    table = page.locator('table[data-key="modes"]')
    table.wait_for()
    header = [th.inner_text() for th in table.locator("tr").first.locator("th").all()]
    column = next(i for i, h in enumerate(header) if h.startswith("natural_frequency"))
    for row, mode in zip(table.locator("tr").all()[1:], modes["modes"], strict=True):
        cells = row.locator("td").all()
        assert cells[header.index("name")].inner_text() == mode["name"]
        assert float(cells[column].inner_text()) == pytest.approx(mode["natural_frequency"],
                                                                  rel=5e-4)


@needs_browser
def test_every_control_has_a_label(visit):
    v = visit()
    page = v.open()
    ids = page.locator("main input, main select, main textarea").evaluate_all(
        "nodes => nodes.map(n => n.id)")
    assert ids and all(ids)
    for name in ids:
        assert page.locator(f'label[for="{name}"]').count() == 1, name
    assert "[N/m]" in page.locator('label[for="f-suspension-front-stiffness"]').inner_text()


@needs_browser
def test_a_narrow_window_needs_no_sideways_scrolling(visit):
    v = visit(width=400, height=800)
    page = v.open()
    assert page.evaluate("() => document.documentElement.scrollWidth") <= 400


@needs_browser
def test_a_screenshot_at_1280_by_800(visit, tmp_path):
    v = visit()
    page = v.open()
    page.wait_for_function("() => document.getElementById('sweep-img').naturalWidth > 0")
    path = tmp_path / "explorer.png"
    page.screenshot(path=path)
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert struct.unpack(">II", data[16:24]) == (1280, 800)


# ---------------------------------------------------------------- tomorrow's schema


def future_schema(doc: dict) -> dict:
    """The OpenAPI document in the shape v1.1 will give it: ``suspension`` a union
    discriminated by ``type``, optional fields without ``"default": null``, a reference
    wrapped in ``allOf``, and new per-axle fields (a number and an optional object)."""
    doc = copy.deepcopy(doc)
    schemas = doc["components"]["schemas"]

    def strip(node):
        if isinstance(node, dict):
            if node.get("default", 0) is None:
                del node["default"]
            for value in node.values():
                strip(value)
        elif isinstance(node, list):
            for value in node:
                strip(value)
    strip(doc)

    axle = schemas["Axle"]["properties"]
    axle["tyre_stiffness"] = {"anyOf": [{"type": "number", "exclusiveMinimum": 0},
                                        {"type": "null"}],
                              "description": "Tyre vertical stiffness Kt, in series [N/m]"}
    axle["bump_stop"] = {"anyOf": [{"$ref": "#/components/schemas/Stop"}, {"type": "null"}],
                         "description": "Bump stop"}
    schemas["Stop"] = {"type": "object", "required": ["clearance", "stiffness"],
                       "properties": {"clearance": {"type": "number", "minimum": 0,
                                                    "description": "Clearance [m]"},
                                      "stiffness": {"type": "number", "exclusiveMinimum": 0,
                                                    "description": "Stop rate [N/m]"}}}
    if "Suspension" in schemas:    # a document from before the discriminated union
        old = schemas.pop("Suspension")
        common = {k: v for k, v in old["properties"].items()
                  if k not in ("type", "coupling_stiffness")}
        schemas["ConventionalSuspension"] = {
            "type": "object", "required": ["type", "front", "rear"],
            "properties": {"type": {"const": "conventional", "type": "string"}, **common}}
        schemas["CoupledSuspension"] = {
            "type": "object", "required": ["type", "front", "rear", "coupling_stiffness"],
            "properties": {"type": {"const": "coupled", "type": "string"}, **common,
                           "coupling_stiffness": old["properties"]["coupling_stiffness"]}}
        union = {"oneOf": [{"$ref": "#/components/schemas/ConventionalSuspension"},
                           {"$ref": "#/components/schemas/CoupledSuspension"}],
                 "discriminator": {"propertyName": "type", "mapping": {
                     "conventional": "#/components/schemas/ConventionalSuspension",
                     "coupled": "#/components/schemas/CoupledSuspension"}}}
        text = json.dumps(doc).replace('{"$ref": "#/components/schemas/Suspension"}',
                                       json.dumps(union))
        doc = json.loads(text)
    request = doc["components"]["schemas"]["SteadyStateRequest"]["properties"]
    request["vehicle"] = {"allOf": [request["vehicle"]], "description": "The vehicle"}
    return doc


@needs_browser
def test_the_form_follows_a_changed_schema_with_no_edit(visit, live_server):
    doc = future_schema(httpx.get(live_server + "/openapi.json").json())
    v = visit()
    v.page.route("**/openapi.json", lambda route: route.fulfill(
        status=200, content_type="application/json", body=json.dumps(doc)))
    page = v.open()
    # the union: a choice by `type`, opened on the preset's conventional suspension
    choice = page.locator("#f-suspension-choice")
    assert choice.locator("option").all_inner_texts() == ["conventional", "coupled"]
    assert choice.locator("option:checked").inner_text() == "conventional"
    assert v.field("suspension.coupling_stiffness").count() == 0
    assert_shows(v.shown(), steady(live_server, preset(live_server, "paper-conventional")).json())
    # the new fields, with their units; the optional object starts switched off
    assert "[N/m]" in page.locator('label[for="f-suspension-rear-tyre_stiffness"]').inner_text()
    assert not page.locator("#f-suspension-front-bump_stop-on").is_checked()
    page.locator("#f-suspension-front-bump_stop-on").check()
    assert v.field("suspension.front.bump_stop.clearance").count() == 1
    page.locator("#f-suspension-front-bump_stop-on").uncheck()
    assert v.field("suspension.front.bump_stop.clearance").count() == 0

    # a value the service refuses in the new field: its 422 lands beside that field
    body = preset(live_server, "paper-conventional")
    body["suspension"]["rear"]["tyre_stiffness"] = -5
    message = steady(live_server, body).json()["errors"][0]["msg"]
    page.locator("#f-suspension-rear-tyre_stiffness").fill("-5")
    v.field("suspension.rear.tyre_stiffness").locator(":scope > .error").get_by_text(
        message).first.wait_for()
    page.locator("#f-suspension-rear-tyre_stiffness").fill("")
    page.locator("#problem").wait_for(state="hidden")

    # switching the variant keeps the axles and asks for the coupling
    choice.select_option("coupled")
    assert v.field("suspension.coupling_stiffness").count() == 1
    assert page.locator("#f-suspension-front-stiffness").input_value() == "42000"
    # the coupled preset selects its variant
    before = v.shown()["bounce"]
    page.locator("#preset").select_option("paper-coupled")
    v.wait_for_result(previous=repr(before))
    answer = steady(live_server, preset(live_server, "paper-coupled")).json()
    page.wait_for_function(
        "([want]) => document.getElementById('bounce').dataset.value === want",
        arg=[json.dumps(answer["bounce"])])
    assert choice.locator("option:checked").inner_text() == "coupled"

    # a union's errors name the variant's tag in `loc`: the message still finds the field
    problem = {"type": "about:blank", "title": "Unprocessable Entity", "status": 422,
               "detail": "suspension.coupled.front.stiffness: Input should be greater than 0",
               "errors": [{"loc": ["body", "suspension", "coupled", "front", "stiffness"],
                           "msg": "Input should be greater than 0", "type": "greater_than"}]}
    page.route("**/v1/steady-state", lambda route: route.fulfill(
        status=422, content_type="application/problem+json", body=json.dumps(problem)))
    page.locator("#f-suspension-front-stiffness").fill("-1")
    v.field("suspension.front.stiffness").locator(":scope > .error").get_by_text(
        "Input should be greater than 0").first.wait_for()
