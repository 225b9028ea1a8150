"""The examples of README.md and docs/*.md: found, run against a service and compared.

The convention the documents follow:

- an example is a fenced ``sh`` block that calls the service with curl at
  ``http://127.0.0.1:8000`` (or ``localhost:8000``);
- the fenced ``json`` block right after it, if any, is what it prints: every number
  rounded to the digits shown (``11192.3`` stands for anything in [11192.25, 11192.35]),
  and an object holding ``"...": "..."`` lists only some of its fields;
- a command that writes ``docs/figures/NAME.svg`` draws that figure.

The examples of one document run in order, in one working directory, so that one may
write a file the next reads. ``tests/project/test_docs.py`` runs them all against a live service;
``scripts/render_figures.py`` runs the drawing ones to draw the figures again.
"""

from __future__ import annotations

import dataclasses
import decimal
import json
import pathlib
import re
import subprocess
import xml.etree.ElementTree as ET

ROOT = pathlib.Path(__file__).resolve().parent.parent
DOCUMENTS = ("README.md", *sorted(p.relative_to(ROOT).as_posix()
                                  for p in (ROOT / "docs").glob("*.md")))
SERVICE = re.compile(r"(?:https?://)?(?:127\.0\.0\.1|localhost):8000")
FIGURE = re.compile(r">\s*(docs/figures/[\w.-]+\.svg)")
_FENCE = re.compile(r"^```(\w*)\s*$")
ELISION = "..."


@dataclasses.dataclass(frozen=True)
class Example:
    document: str
    line: int            # of the opening fence, 1-based
    command: str
    answer: str | None   # the json block that follows, verbatim
    figure: str | None   # the docs/figures/*.svg it writes

    @property
    def name(self) -> str:
        return f"{self.document}:{self.line}"


def blocks(text: str) -> list[tuple[int, str, str]]:
    """``(line, language, body)`` of every fenced block of a Markdown text."""
    found, lines, i = [], text.splitlines(), 0
    while i < len(lines):
        opening = _FENCE.match(lines[i])
        if opening is None:
            i += 1
            continue
        end = next(j for j in range(i + 1, len(lines)) if lines[j].rstrip() == "```")
        found.append((i + 1, opening.group(1), "\n".join(lines[i + 1:end])))
        i = end + 1
    return found


def examples(document: str) -> list[Example]:
    """The examples of one document (a path relative to the repository), in order."""
    found = blocks((ROOT / document).read_text())
    result = []
    for k, (line, language, body) in enumerate(found):
        if language != "sh" or "curl" not in body or not SERVICE.search(body):
            continue
        after = found[k + 1] if k + 1 < len(found) else None
        answer = after[2] if after is not None and after[1] == "json" else None
        figure = FIGURE.search(body)
        result.append(Example(document, line, body, answer, figure and figure.group(1)))
    return result


def every_example() -> list[Example]:
    return [example for document in DOCUMENTS for example in examples(document)]


def run(example: Example, base_url: str, cwd: pathlib.Path, timeout: float = 120) -> str:
    """What the example prints when its service is ``base_url``, run in ``cwd``."""
    command = SERVICE.sub(base_url, example.command)
    done = subprocess.run(["bash", "-euo", "pipefail", "-c", command], cwd=cwd,
                          capture_output=True, text=True, timeout=timeout)
    if done.returncode != 0:
        raise AssertionError(f"{example.name} exited {done.returncode}: {done.stderr}")
    return done.stdout


class Printed(str):
    """A number as the document prints it: its digits tell its precision."""

    def tolerance(self) -> float:
        exponent = decimal.Decimal(self).as_tuple().exponent
        assert isinstance(exponent, int)
        return 0.5 * 10.0 ** exponent


def printed(text: str):
    """A json block with its numbers kept as printed."""
    return json.loads(text, parse_float=Printed, parse_int=Printed)


def numbers(value) -> int:
    """How many numbers a printed answer holds."""
    if isinstance(value, Printed):
        return 1
    if isinstance(value, dict):
        return sum(numbers(v) for k, v in value.items() if k != ELISION)
    if isinstance(value, list):
        return sum(numbers(v) for v in value)
    return 0


def differences(shown, actual, where: str = "") -> list[str]:
    """Where ``actual`` (parsed JSON) is not what ``shown`` (``printed``) prints."""
    if isinstance(shown, Printed):
        if isinstance(actual, bool) or not isinstance(actual, int | float):
            return [f"{where}: {actual!r} is not a number ({shown})"]
        if abs(actual - float(shown)) > shown.tolerance() * (1 + 1e-9):
            return [f"{where}: {actual!r} is not {shown}"]
        return []
    if isinstance(shown, dict):
        if not isinstance(actual, dict):
            return [f"{where}: {actual!r} is not an object"]
        out = []
        if ELISION not in shown and set(actual) != set(shown):
            out.append(f"{where}: fields {sorted(actual)}, shown {sorted(shown)}")
        for key, value in shown.items():
            if key == ELISION:
                continue
            if key not in actual:
                out.append(f"{where}.{key}: missing")
            else:
                out.extend(differences(value, actual[key], f"{where}.{key}"))
        return out
    if isinstance(shown, list):
        if not isinstance(actual, list) or len(actual) != len(shown):
            return [f"{where}: {actual!r} is not a list of {len(shown)}"]
        return [d for i, (s, a) in enumerate(zip(shown, actual))
                for d in differences(s, a, f"{where}[{i}]")]
    return [] if shown == actual else [f"{where}: {actual!r} is not {shown!r}"]


_SVG = "{http://www.w3.org/2000/svg}"
_NUMBER = re.compile(r"-?\d+(?:\.\d+)?(?:e[-+]?\d+)?")


def drawing(svg: bytes) -> dict[str, list]:
    """What an SVG figure of the service shows, without what depends on the renderer's
    version: its texts in order, and the coordinates of every path and line it draws."""
    root = ET.fromstring(svg)
    texts = [" ".join("".join(node.itertext()).split()) for node in root.iter(f"{_SVG}text")]
    paths = [[float(x) for x in _NUMBER.findall(node.get("d", ""))]
             for node in root.iter(f"{_SVG}path") if node.get("d")]
    return {"texts": texts, "paths": paths}


def drawing_differences(committed: bytes, drawn: bytes, tolerance: float = 0.05) -> list[str]:
    """How a figure drawn now differs from the committed one (``tolerance`` in SVG points,
    a tenth of a pixel at the size drawn)."""
    old, new = drawing(committed), drawing(drawn)
    out = [f"text {i}: {a!r} is now {b!r}" for i, (a, b) in
           enumerate(zip(old["texts"], new["texts"])) if a != b]
    if len(old["texts"]) != len(new["texts"]):
        out.append(f"{len(old['texts'])} texts, now {len(new['texts'])}")
    if len(old["paths"]) != len(new["paths"]):
        out.append(f"{len(old['paths'])} paths, now {len(new['paths'])}")
    for i, (a, b) in enumerate(zip(old["paths"], new["paths"])):
        if len(a) != len(b) or any(abs(x - y) > tolerance for x, y in zip(a, b)):
            out.append(f"path {i} moved")
    return out
