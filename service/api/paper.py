"""``GET /v1/paper/study`` and ``GET /v1/paper/figures/{n}``: the paper's results, corrected."""

from __future__ import annotations

from functools import lru_cache

from anyio import to_thread
from fastapi import APIRouter, Request
from starlette.responses import Response

from schemas import Study
from service.evaluate import paper as evaluated
from service.evaluate.errors import ProblemError, invalid

from .media import PNG, SVG, json_response, negotiate
from .openapi import IMAGES, operation_id, path_parameter, problems, returns

router = APIRouter(prefix="/v1/paper", tags=["paper"],
                   generate_unique_id_function=operation_id)

FIRST, LAST = 3, 16

#: Models the routes' documentation refers to (see openapi.py).
DOCUMENTED = (Study,)


@router.get("/study", summary="The paper's 90 cases, recomputed", responses=returns(Study))
async def paper_study() -> Response:
    """Both Table 1 systems at Fx = -9000 N, Table 2's ratios, derivatives -0.5, 0, 0.5."""
    return json_response(evaluated.paper_study())


@lru_cache(maxsize=2 * (LAST - FIRST + 1))
def _figure(number: int, fmt: str) -> bytes:
    from service.plots.figures import paper_figure

    return paper_figure(number, evaluated.paper_study()["cases"], fmt)


@router.get("/figures/{number}", summary="One of the paper's Figures 3-16, redrawn",
            response_class=Response,
            responses={**returns(None, media_types=IMAGES), **problems(404, 422)},
            openapi_extra=path_parameter("number", {"type": "integer"},
                                         f"Figure number, {FIRST} to {LAST}"))
async def paper_figure(request: Request) -> Response:
    """SVG, or PNG with `Accept: image/png`."""
    text = request.path_params["number"]
    # ASCII digits only: int() would also take " 5", "1_0" and other scripts' digits
    digits = text[1:] if text.startswith("-") else text
    if not (digits.isascii() and digits.isdigit()):
        raise invalid(["number"], f"'{text[:20]}' is not an integer", type="int_parsing",
                      where="path")
    # an integer of any length is a figure number, if not one the paper has
    number = int(text) if len(digits) <= 6 else None
    if number is None or not FIRST <= number <= LAST:
        shown = text if len(text) <= 20 else text[:20] + "..."
        raise ProblemError(404, f"the paper has Figures {FIRST} to {LAST}; no Figure {shown}")
    fmt = "png" if negotiate(request, (SVG, PNG)) == PNG else "svg"
    image = await to_thread.run_sync(_figure, number, fmt)
    return Response(image, media_type=PNG if fmt == "png" else SVG)
