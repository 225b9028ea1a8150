"""Reading JSON request bodies, once, with the work of a bad body bounded.

Routes declare their body as a typed parameter (a pydantic model) of their endpoint;
:class:`JsonRoute` documents it, reads and validates it: a JSON content type (415
otherwise), a non-empty body, then :func:`validate_json` on the raw bytes (pydantic's
JSON parser reads ``NaN``, ``Infinity`` and ``1e400`` as numbers, so that the schema's
finiteness rule reports them with their location), and calls the endpoint with the
validated model: every body is validated once.

Pydantic reports every error of a body: ``{"items": [0, 0, ...]}`` of 8 MB holds
4 M of them, which take seconds and gigabytes to build. :func:`validate_json`
decides how many errors to look for while it parses, before validating the whole:

1. a body with more colons than MAX_KEYS per opening brace is refused before it is
   parsed; then it is parsed (orjson) and an object with more than :data:`MAX_KEYS`
   keys is refused, located (no object of the API has more than a handful of fields;
   each key of such an object would be an error of its own);
2. a pruned copy, each array cut to its first :data:`KEEP` elements, is validated:
   most bad bodies show their errors there, located as in the whole body;
3. if the pruned copy is valid, the elements cut away are validated window by
   window (windows doubling in length), each array in the frame of the pruned body,
   until :data:`MAX_ERRORS` errors are found or the arrays are exhausted;
4. only a body whose every array element is valid is validated whole.

At most :data:`MAX_ERRORS` errors are reported, with the count found; when the
search stopped early the count is a lower bound and the problem says so. The
bound does not depend on the route: :func:`validate_json` takes raw bytes and a
model, and :mod:`service.api.problems` caps the errors it renders.
"""

from __future__ import annotations

import inspect
import json
import typing
from collections.abc import Awaitable, Callable, Coroutine
from typing import Any, TypeAlias, TypeVar, cast

import orjson
from anyio import to_thread
from fastapi import Request
from fastapi.datastructures import DefaultPlaceholder
from fastapi.exceptions import RequestValidationError
from fastapi.routing import APIRoute
from fastapi.utils import deep_dict_update
from pydantic import BaseModel, ValidationError
from starlette.responses import Response
from starlette.types import ASGIApp, Receive, Scope, Send

from schemas.columns import UNION_TAGS
from service.evaluate.errors import ProblemError, invalid

from .openapi import json_body, model_returns
from .problems import MAX_ERRORS

__all__ = ["validate_json", "JsonRoute", "off_loop_if_large", "MAX_KEYS", "KEEP", "SMALL_BODY"]

M = TypeVar("M", bound=BaseModel)
T = TypeVar("T")
D = TypeVar("D")

#: A parsed JSON document.
Json: TypeAlias = dict[str, "Json"] | list["Json"] | str | int | float | bool | None
#: Where a node is in a document: keys and indices from its root.
Path: TypeAlias = tuple[str | int, ...]
#: An error's location as pydantic gives it (without the leading "body").
Loc: TypeAlias = list[str | int]
#: A document's serialiser, for pydantic's JSON validation.
Dumps: TypeAlias = Callable[[Json], bytes]
#: The arrays cut from a pruned document: each one's path and elements.
Cut: TypeAlias = list[tuple[Path, list[Json]]]

#: Most keys of one JSON object; no request model comes near (a test checks).
MAX_KEYS = 64
#: Elements of each array kept in the pruned copy (and the first window's length).
KEEP = 100
#: Elements cut from a valid pruned body up to which the whole is validated at once:
#: their errors are bounded by them (a batch's item limit), the windows are not needed.
DIRECT_ELEMENTS = 10_000
#: Bodies up to this size are validated directly: they hold few errors at most [B].
SMALL_BODY = 16 * 1024
#: Bodies over this size are validated off the event loop [B].
THREAD_BODY = 256 * 1024
#: Scope key: the size of the request's body as read by a JsonRoute [B].
BODY_BYTES = "attitude.body_bytes"


def _is_json(headers: list[tuple[bytes, bytes]]) -> bool:
    """Whether the raw ASGI headers declare a JSON body (``application/json``, ``+json``)."""
    for name, value in headers:
        if name == b"content-type":
            media = value.split(b";", 1)[0].strip().lower()
            return media == b"application/json" or (media.startswith(b"application/")
                                                    and media.endswith(b"+json"))
    return False


class _Found(Exception):
    """Errors found: at most MAX_ERRORS of them, with their count."""

    def __init__(self, errors: list[dict[str, Any]], count: int, complete: bool) -> None:
        self.errors, self.count, self.complete = errors, count, complete


class _BoundedErrors(RequestValidationError):
    """A body's first errors, with how many were found (``error_count``) and whether
    the search for them was complete: what the problem handler reports."""

    def __init__(self, errors: list[dict[str, Any]], count: int, complete: bool) -> None:
        super().__init__(errors)
        self.error_count, self.complete = count, complete


def _errors(exc: ValidationError, remap: Callable[[Loc], Loc] | None = None,
            keep: Callable[[Loc], bool] | None = None) -> tuple[list[dict[str, Any]], int]:
    """The first MAX_ERRORS errors of ``exc`` (those whose location ``keep`` accepts,
    if given), located from "body", and how many there are; an input kept only where
    the problem names it (a short string not among a choice's values)."""
    out: list[dict[str, Any]] = []
    count = 0
    for error in exc.errors(include_url=False):
        loc = [p for p in error["loc"] if p not in UNION_TAGS]   # as the handler does
        loc = remap(loc) if remap else loc
        if keep is not None and not keep(loc):
            continue
        count += 1
        if len(out) == MAX_ERRORS:
            continue
        item: dict[str, Any] = {**error, "loc": ("body", *loc)}
        given = item.pop("input", None)
        if item["type"] == "literal_error" and isinstance(given, str) and len(given) <= 64:
            item["input"] = given
        out.append(item)
    return out, count


def _prune(node: Json, path: Path, cut: Cut) -> Json:
    """``node`` with every array cut to its first KEEP elements; the arrays cut, as
    (path, array), in ``cut``. Refuses an object with more than MAX_KEYS keys."""
    if isinstance(node, dict):
        if len(node) > MAX_KEYS:
            raise invalid(path, f"an object with {len(node)} keys; no object of this API "
                                f"has more than {MAX_KEYS}", type="too_many_keys")
        return {key: _prune(value, (*path, key), cut) for key, value in node.items()}
    if isinstance(node, list):
        if len(node) > KEEP:
            cut.append((path, node))
            node = node[:KEEP]
        return [_prune(item, (*path, i), cut) for i, item in enumerate(node)]
    return node


def _replace(tree: Json, path: Path, value: Json) -> Json:
    """A copy of ``tree`` with the node at ``path`` replaced (containers on the way
    copied shallowly); ``path`` is one :func:`_prune` found, a key for each object on
    the way and an index for each array."""
    if not path:
        return value
    head, rest = path[0], path[1:]
    if isinstance(tree, dict):
        mapping = dict(tree)
        mapping[cast(str, head)] = _replace(tree[cast(str, head)], rest, value)
        return mapping
    array = list(cast(list[Json], tree))
    array[cast(int, head)] = _replace(array[cast(int, head)], rest, value)
    return array


def _check(model: type[M], doc: D, dumps: Callable[[D], bytes]) -> M:
    """``doc`` validated as ``model``; raises :class:`_Found` with its errors."""
    try:
        return model.model_validate_json(dumps(doc))
    except ValidationError as exc:
        errors, count = _errors(exc)
        raise _Found(errors, count, True) from None


def _look(model: type[M], doc: Json, dumps: Dumps, remap: Callable[[Loc], Loc] | None,
          keep: Callable[[Loc], bool]) -> M | None:
    """``doc`` validated as ``model``; raises :class:`_Found` with the errors whose
    location ``keep`` accepts; None if it accepts none of them."""
    try:
        return model.model_validate_json(dumps(doc))
    except ValidationError as exc:
        errors, count = _errors(exc, remap, keep)
        if errors:
            raise _Found(errors, count, True) from None
        return None


def _not_above(cut: Cut) -> Callable[[Loc], bool]:
    """Whether an error's location is off every cut array and its containers: the
    errors of a pruned body that the cut cannot have caused (a rule between paired
    arrays, a curve's point (0, 0), sees only what was kept)."""
    paths = [path for path, _ in cut]

    def keep(loc: Loc) -> bool:
        here = tuple(loc)
        return not any(path[:len(here)] == here for path in paths)

    return keep


def _windows(model: type[M], pruned: Json, path: Path, array: list[Json], dumps: Dumps) -> None:
    """Validate ``array[KEEP:]`` in the frame of ``pruned``, window by window; raise
    :class:`_Found` at the first window with errors of its own elements (a lower bound
    on the count if elements remain after it). Errors elsewhere (a rule pairing the
    window with a sibling array's first elements) are not the window's: the whole body
    is validated once every element is known to be valid."""
    start, width, depth = KEEP, KEEP, len(path)
    while start < len(array):
        window = array[start:start + width]
        offset = start

        def inside(loc: Loc) -> bool:
            return (tuple(loc[:depth]) == path and len(loc) > depth
                    and isinstance(loc[depth], int))

        def remap(loc: Loc, offset: int = offset) -> Loc:
            if inside(loc):     # which checked that loc[depth] is an index
                return [*loc[:depth], cast(int, loc[depth]) + offset, *loc[depth + 1:]]
            return loc

        try:
            _look(model, _replace(pruned, path, window), dumps, remap, inside)
        except _Found as found:
            found.complete = start + width >= len(array)
            raise
        start += width
        width *= 2


def _count_keys(raw: bytes) -> None:
    """Refuse, before parsing, a body with more keys than its objects can hold: each
    key is followed by a colon and each object opens with a brace, so more than
    MAX_KEYS colons per brace means an object over the cap (colons and braces inside
    strings count too; no string of the API holds either)."""
    keys, objects = raw.count(b":"), raw.count(b"{")
    if keys > MAX_KEYS * max(objects, 1):
        raise invalid((), f"the body holds {keys} keys in {objects} objects; no object of "
                          f"this API has more than {MAX_KEYS}", type="too_many_keys")


def _parse(raw: bytes) -> tuple[Json, Dumps] | None:
    """The parsed body and a matching serialiser; None if orjson and the standard
    library both refuse it (then pydantic reports the malformed JSON)."""
    try:
        return orjson.loads(raw), orjson.dumps
    except orjson.JSONDecodeError:
        pass
    try:   # integers past 64 bits, which orjson refuses but the models may see
        return json.loads(raw), lambda doc: json.dumps(doc).encode()
    except (ValueError, RecursionError):
        return None


def validate_json(raw: bytes, model: type[M]) -> M:
    """Validate ``raw`` JSON as ``model``, the work on a bad body bounded.

    Raises a :class:`RequestValidationError` (400 for malformed JSON, 422 otherwise)
    holding at most MAX_ERRORS errors, with ``error_count`` and ``complete`` set on it.
    """
    try:
        if len(raw) <= SMALL_BODY:
            return _check(model, raw, lambda doc: doc)
        _count_keys(raw)
        parsed = _parse(raw)
        if parsed is None:
            return _check(model, raw, lambda doc: doc)
        doc, dumps = parsed
        cut: Cut = []
        try:
            pruned = _prune(doc, (), cut)
        except RecursionError:     # nesting past Python's limit: no model goes so deep
            return _check(model, raw, lambda doc: doc)
        if not cut:
            return _check(model, pruned, dumps)
        try:
            _look(model, pruned, dumps, None, _not_above(cut))
        except _Found as found:
            found.complete = False
            raise
        if sum(len(array) - KEEP for _, array in cut) <= DIRECT_ELEMENTS:
            # few elements were cut: their errors, if any, are few; one pass, not two
            return _check(model, raw, lambda doc: doc)
        for index, (path, array) in enumerate(cut):
            try:
                _windows(model, pruned, path, array, dumps)
            except _Found as found:
                found.complete = found.complete and index == len(cut) - 1
                raise
        return _check(model, raw, lambda doc: doc)
    except _Found as found:
        raise _BoundedErrors(found.errors, found.count, found.complete) from None


_NOT_JSON = "the body must be JSON, sent as 'Content-Type: application/json'"


class _ValidatedRequest(Request):
    """A request with its body validated as the route's model."""

    validated: BaseModel


async def off_loop_if_large(request: Request, function: Callable[..., T], *args: Any) -> T:
    """``function(*args)``, run off the event loop where the request's body was large
    (over THREAD_BODY, as its validation was): for work that walks the body, such as
    an estimate of its cost, whose time grows with the body's numbers and which the
    loop would otherwise wait for."""
    if request.scope.get(BODY_BYTES, 0) > THREAD_BODY:
        return await to_thread.run_sync(function, *args)
    return function(*args)


class JsonRoute(APIRoute):
    """A FastAPI route whose typed body (a pydantic model) is read and validated once,
    from its bytes, by :func:`validate_json`: a JSON content type (415 otherwise), a
    non-empty body (400), malformed JSON a 400, the work on a bad body bounded (see the
    module's description), a large body validated off the event loop.

    The endpoint is an async function of its body (one parameter typed with a pydantic
    model) and perhaps of the request, that returns a Response; the route calls it with
    the validated model. FastAPI is shown the endpoint as a function of the request
    alone, and the body's model and the ``response_model`` as documentation
    (:func:`service.api.openapi.json_body`, :func:`service.api.openapi.model_returns`):
    FastAPI's analysis of a typed parameter or response model builds a field for it and
    imports pydantic's v1 compatibility layer, which the service's start-up then need
    not load.
    """

    def __init__(self, path: str, endpoint: Callable[..., Any], *,
                 response_model: Any = None,
                 responses: dict[int | str, dict[str, Any]] | None = None,
                 openapi_extra: dict[str, Any] | None = None, **kwargs: Any) -> None:
        self.body_model, self._call = _typed_body(path, endpoint)
        self.documented: tuple[type[BaseModel], ...] = (self.body_model,)
        responses = dict(responses or {})
        if not isinstance(response_model, DefaultPlaceholder) and response_model is not None:
            models = typing.get_args(response_model) or (response_model,)
            self.documented += models
            name = kwargs.get("name") or endpoint.__name__
            responses[200] = model_returns(models, name, responses.get(200))
        documentation = json_body(self.body_model)
        deep_dict_update(documentation, openapi_extra or {})
        super().__init__(path, _request_only(endpoint), response_model=None,
                         responses=responses, openapi_extra=documentation, **kwargs)
        self.app = self._served()

    def _served(self) -> ASGIApp:
        """The route's ASGI app: the request to the handler, its response sent.

        FastAPI's own (``request_response``) opens two exit stacks for dependencies
        with ``yield`` and wraps the exception handlers once more around each call; a
        JsonRoute's endpoint has no dependencies (see :func:`_typed_body`), and an
        exception it raises reaches the same handlers through the application's
        exception middleware, so the extra stacks and wrapping would be work of every
        request for nothing.
        """
        handler = self.get_route_handler()

        async def app(scope: Scope, receive: Receive, send: Send) -> None:
            response = await handler(_ValidatedRequest(scope, receive, send))
            await response(scope, receive, send)

        return app

    def get_route_handler(self) -> Callable[[Request], Coroutine[Any, Any, Response]]:
        model, call = self.body_model, self._call

        async def route_handler(request: Request) -> Response:
            if not _is_json(request.scope["headers"]):
                raise ProblemError(415, _NOT_JSON)
            if not isinstance(request, _ValidatedRequest):
                request = _ValidatedRequest(request.scope, request.receive)
            raw = await request.body()
            if not raw:
                raise ProblemError(400, "the body is not valid JSON: it is empty")
            request.scope[BODY_BYTES] = len(raw)
            if len(raw) > THREAD_BODY:
                request.validated = await to_thread.run_sync(validate_json, raw, model)
            else:
                request.validated = validate_json(raw, model)
            return await call(request)

        return route_handler


def _typed_body(path: str, endpoint: Callable[..., Any]
                ) -> tuple[type[BaseModel], Callable[[_ValidatedRequest], Awaitable[Response]]]:
    """The body's model of a JsonRoute's endpoint, and a call of the endpoint with a
    validated request."""
    hints = typing.get_type_hints(endpoint)
    parameters = list(inspect.signature(endpoint).parameters)
    bodies = [name for name in parameters
              if isinstance(hints.get(name), type) and issubclass(hints[name], BaseModel)]
    requests = [name for name in parameters if hints.get(name) is Request]
    returns = hints.get("return")
    if (len(bodies) != 1 or len(bodies) + len(requests) != len(parameters)
            or not inspect.iscoroutinefunction(endpoint)
            or not (isinstance(returns, type) and issubclass(returns, Response))):
        raise TypeError(f"{path}: a JsonRoute's endpoint is an async function of one body "
                        "(a pydantic model) and perhaps the request, returning a Response")
    name = bodies[0]
    answer = cast(Callable[..., Awaitable[Response]], endpoint)     # as checked above

    async def call(request: _ValidatedRequest) -> Response:
        if requests:
            return await answer(**{name: request.validated, requests[0]: request})
        return await answer(**{name: request.validated})

    return hints[name], call


def _request_only(endpoint: Callable[..., Any]) -> Callable[..., Any]:
    """What FastAPI is shown of ``endpoint``: its name and description, and a signature
    of the request alone (the route calls the endpoint itself)."""

    async def shown(request: Request) -> Response:
        raise NotImplementedError        # never called: JsonRoute.get_route_handler

    shown.__name__, shown.__qualname__ = endpoint.__name__, endpoint.__qualname__
    shown.__doc__, shown.__module__ = endpoint.__doc__, endpoint.__module__
    return shown
