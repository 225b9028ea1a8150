"""``POST /v1/ride/plot``, ``/v1/braking/plot`` and ``/v1/response/plot``: the JSON
operations' answers drawn, SVG by default or PNG by ``Accept``.

Each takes the body of its JSON operation and computes what that operation does; an
image is an operation of its own so that no 200 of the document mixes JSON with
images (a generated client reads one way per operation). The v1 forms, ``Accept:
image/*`` on the JSON operations themselves, answer images too, undocumented, so that
v1 callers keep working.
"""

from __future__ import annotations

from fastapi import APIRouter, Request
from starlette.responses import Response

from schemas import TimeResponseRequest
from schemas.braking import BrakingRequest
from schemas.ride import RideRequest

from . import braking, dynamics, ride
from .body import JsonRoute
from .media import PNG, SVG, negotiate
from .openapi import IMAGES, described_examples, examples, operation_id, problems, returns

router = APIRouter(prefix="/v1", route_class=JsonRoute, generate_unique_id_function=operation_id)

_ERRORS = problems(400, 413, 415, 422)


def _format(request: Request) -> str:
    return "png" if negotiate(request, (SVG, PNG)) == PNG else "svg"


@router.post("/ride/plot", tags=["ride"], summary="The ride's transmissibilities drawn",
             response_class=Response, responses={**returns(None, media_types=IMAGES), **_ERRORS},
             openapi_extra=described_examples(ride.EXAMPLES))
async def ride_plot(body: RideRequest, request: Request) -> Response:
    """The body of `POST /v1/ride`; its transmissibilities drawn, SVG or PNG."""
    return await ride.answer(request, body, _format(request))


@router.post("/braking/plot", tags=["braking"],
             summary="The brake balance's adhesion utilisation drawn against UN ECE R13",
             response_class=Response, responses={**returns(None, media_types=IMAGES), **_ERRORS},
             openapi_extra=described_examples({  # a plot draws one vehicle
                 name: example for name, example in braking.EXAMPLES.items()
                 if "states" not in example["value"]}))
async def braking_plot(body: BrakingRequest, request: Request) -> Response:
    """The body of `POST /v1/braking`; each axle's adhesion utilisation against the
    regulation's bounds, SVG or PNG."""
    return await braking.answer(request, body, _format(request))


@router.post("/response/plot", tags=["dynamics"], summary="The time response's bounce and "
             "pitch drawn", response_class=Response,
             responses={**returns(None, media_types=IMAGES), **_ERRORS},
             openapi_extra=examples(dynamics.RESPONSE_EXAMPLES))
async def time_response_plot(body: TimeResponseRequest, request: Request) -> Response:
    """The body of `POST /v1/response`; bounce and pitch against time with their
    steady states, SVG or PNG."""
    return await dynamics.answer(request, body, _format(request))
