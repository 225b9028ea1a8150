"""``GET /problems`` and ``GET /problems/{kind}``: what each problem's ``type`` names.

Every problem+json's ``type`` is ``/problems/<kind>`` (the registry:
:mod:`schemas.problem_types`); these routes make each one resolve, to a short HTML
page for a person, and the whole registry as JSON for a program. The pages are built
once, from the registry, and are the same on every request. Like the docs, they are
open without an API key: a client that follows a problem's ``type`` needs no key.
"""

from __future__ import annotations

from html import escape

import orjson
from fastapi import APIRouter, Request
from starlette.responses import Response

from schemas.problem_types import KINDS, PROBLEMS_PATH, ProblemKind
from schemas.problems import ProblemTypes
from service.evaluate.errors import ProblemError

from .openapi import operation_id, path_parameter, problems, returns

router = APIRouter(prefix=PROBLEMS_PATH, tags=["problems"],
                   generate_unique_id_function=operation_id)

#: Models the routes' documentation refers to (see openapi.py).
DOCUMENTED = (ProblemTypes,)

#: The pages load nothing: no script, style sheet, image or frame.
CSP = "default-src 'none'; frame-ancestors 'none'; base-uri 'none'; form-action 'none'"
_HTML = "text/html; charset=utf-8"


def _page(kind: ProblemKind) -> bytes:
    """The page of ``kind``: its title and status, when it happens, what to do."""
    # links relative to the page, so that they hold wherever the service is mounted
    return f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{escape(kind.title)} ({kind.status}): Suspension Attitude Service</title>
</head>
<body>
<main>
<h1>{escape(kind.title)}</h1>
<p>Problem type <code>{escape(kind.type)}</code>, answered with HTTP status
{kind.status} as <code>application/problem+json</code> (RFC 9457).</p>
<h2>When it happens</h2>
<p>{escape(kind.when)}</p>
<h2>What to do</h2>
<p>{escape(kind.action)}</p>
<p>The problem's <code>detail</code> says what went wrong in the request at hand; its
<code>errors</code>, when present, locate each input (<code>loc</code>).</p>
<p><a href="../problems">Every kind of problem</a> (JSON) ·
<a href="../docs">the API's documentation</a></p>
</main>
</body>
</html>
""".encode()


_PAGES = {name: _page(kind) for name, kind in KINDS.items()}
_REGISTRY = orjson.dumps({"problems": [kind.as_json() for kind in KINDS.values()]})
_HEADERS = {"Content-Security-Policy": CSP}


@router.get("", summary="Every kind of problem", responses=returns(ProblemTypes))
async def list_problem_types() -> Response:
    """The problem types the service answers: for each, its `type` URI, status, title,
    when it happens and what to do."""
    return Response(_REGISTRY, media_type="application/json")


@router.get("/{kind}", summary="The page of one kind of problem", response_class=Response,
            responses={200: {"description": "The kind's page",
                             "content": {"text/html": {"schema": {"type": "string"}}}},
                       **problems(404)},
            openapi_extra=path_parameter("kind", {"type": "string", "enum": list(KINDS)},
                                         "The kind: the last segment of a problem's `type`"))
async def problem_type_page(request: Request) -> Response:
    """A short HTML page that says when the problem happens and what to do: the page a
    problem's `type` resolves to."""
    kind = request.path_params["kind"]
    page = _PAGES.get(kind)
    if page is None:
        raise ProblemError(404, f"no kind of problem {kind[:64]!r}; the kinds are listed "
                                f"at {PROBLEMS_PATH}")
    return Response(page, media_type=_HTML, headers=_HEADERS)
