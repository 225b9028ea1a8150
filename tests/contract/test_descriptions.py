"""Every text of the OpenAPI document a reader sees is CommonMark, never reStructuredText.

Redoc, Swagger UI and the explorer's help render descriptions as CommonMark: the
reStructuredText forms below reach them as raw markup (two backticks around code, a
``:role:`` before a name, a ``.. directive::`` line, a link written ``text <url>`_``).
"""

from __future__ import annotations

import json
import pathlib
import re
from collections.abc import Iterator

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]

#: The keys whose string values are prose the renderers show.
TEXT_KEYS = ("description", "summary", "title")

#: reStructuredText markup that CommonMark shows as it is written.
RST_FORMS = {
    "double-backtick literal": re.compile(r"``"),
    "role": re.compile(r"(?<![\w`]):[a-z]+(?::[a-z]+)?:`"),
    "directive": re.compile(r"(?m)^\s*\.\. [\w-]+::"),
    "link": re.compile(r"`[^`]+<[^>]+>`_{1,2}"),
    "link target": re.compile(r"(?m)^\s*\.\. _[^:]+:"),
}

#: Two tight multiplication signs on a line, which CommonMark reads as emphasis
#: (``Kt*t + Ct*t`` shows "t + Ct" in italics): such a formula goes in a code span.
TIGHT_STARS = re.compile(r"\S\*\S[^*\n]*\S\*\S")
CODE_SPAN = re.compile(r"(`+)[^`].*?\1", re.S)


def texts(node: object, where: str = "#") -> Iterator[tuple[str, str]]:
    """Each prose string under ``node`` with its JSON pointer."""
    if isinstance(node, dict):
        for key, value in node.items():
            here = f"{where}/{key}"
            if key in TEXT_KEYS and isinstance(value, str):
                yield here, value
            else:
                yield from texts(value, here)
    elif isinstance(node, list):
        for index, value in enumerate(node):
            yield from texts(value, f"{where}/{index}")


def rst_markup(text: str) -> list[str]:
    """The names of the reStructuredText forms found in ``text``."""
    forms = [name for name, form in RST_FORMS.items() if form.search(text)]
    if TIGHT_STARS.search(CODE_SPAN.sub("", text)):
        forms.append("stars read as emphasis")
    return forms


@pytest.mark.parametrize(("text", "forms"), [
    ("Add ``Prefer: respond-async``.", ["double-backtick literal"]),
    ("See :func:`run` and :py:class:`Job`.", ["role"]),
    ("Intro.\n\n.. note::\n   Careful.", ["directive"]),
    ("Read `the guide <https://example.org/guide>`_ first.", ["link"]),
    (".. _guide: https://example.org", ["link target"]),
    ("Add `Prefer: respond-async`; see [the guide](https://example.org) and *this*.", []),
    ("Ratio 1:2, at 12:30, `a:b`, times like 3 s: fine.", []),
    ("A list:\n\n- one `x`\n- two", []),
    ("Tyre load Kt*t + Ct*t' [N]", ["stars read as emphasis"]),
    ("Tyre load `Kt*t + Ct*t'`; theta1/theta0*100; a *stressed* word.", []),
])
def test_the_check_tells_rst_from_commonmark(text, forms):
    assert rst_markup(text) == forms


def test_every_text_of_the_document_is_commonmark():
    doc = json.loads((ROOT / "openapi" / "openapi.json").read_text())
    found = [(where, rst_markup(text)) for where, text in texts(doc)]
    offending = [(where, forms) for where, forms in found if forms]
    assert len(found) > 500  # the walk reached the operations and the schemas
    assert not offending, offending
