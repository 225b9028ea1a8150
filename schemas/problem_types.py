"""The kinds of problem the service answers: one registry of RFC 9457 problem types.

Every problem+json the service sends (the routes, the connection limits, a failed
job) takes its ``type`` from here: ``/problems/<kind>``, a page the service serves
(``GET /problems/<kind>``, and the registry as JSON at ``GET /problems``).

The URIs are relative references. RFC 9457 (section 3.1.1) resolves a relative
``type`` against the response's URI, so each one names the page on the very server
that answered, whatever host or port it is reached by; the string itself stays the
same on every deployment, so a client can compare it as the problem's identifier.
An absolute URI would need the service to know its public host, which it does not.

A status no kind is registered for (one the service never sends, say one raised
inside the framework) keeps ``about:blank``: RFC 9457 (section 4.2.1) reserves it
for a problem with no semantics beyond its HTTP status, which is then the case.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

__all__ = ["Kind", "ProblemKind", "KINDS", "PROBLEMS_PATH", "BLANK", "kind_for", "type_of"]

#: Where the pages are served; every type URI is this path and the kind's name.
PROBLEMS_PATH = "/problems"
#: RFC 9457's type of a problem that is its HTTP status alone.
BLANK = "about:blank"

#: The names of the kinds (static, so that a raise site names a kind that exists).
Kind = Literal[
    "validation", "wheel-lift", "no-unique-equilibrium", "not-converged", "overflow",
    "model-domain", "work-limit", "malformed-body", "bad-header", "unauthorized",
    "not-found", "method-not-allowed", "not-acceptable", "request-timeout",
    "job-conflict", "job-quota", "stream-limit", "too-large", "unsupported-media-type",
    "headers-too-large",
    "internal-error", "job-process-lost", "over-budget", "deadline",
    "too-many-connections", "store-unavailable", "storage-full",
]


@dataclass(frozen=True)
class ProblemKind:
    """One kind of problem: its status, its title, when it happens and what to do."""

    name: Kind
    status: int
    title: str
    when: str
    action: str
    #: Whether this is the kind of a problem of ``status`` whose raiser names none.
    default: bool = False

    @property
    def type(self) -> str:
        """The problem type URI (relative: see the module's docstring)."""
        return f"{PROBLEMS_PATH}/{self.name}"

    def as_json(self) -> dict[str, str | int]:
        return {"type": self.type, "kind": self.name, "title": self.title,
                "status": self.status, "when": self.when, "action": self.action}


_KINDS = (
    ProblemKind(
        "validation", 422, "The request does not match the schema",
        "A field is missing, of the wrong type, outside its bounds or not a field of "
        "the request, or a rule between fields fails (wheelbase = a + b, exactly one of "
        "force and acceleration_g, a sweep or study parameter that is not a numeric "
        "field). The problem's errors list each one with its loc, the path of the "
        "input in the body, query or path.",
        "Correct each input at its loc; the OpenAPI document (/openapi.json) gives "
        "every field's type, unit and bounds.", default=True),
    ProblemKind(
        "wheel-lift", 422, "A wheel lifts off",
        "The load transfer exceeds an axle's static load: a wheel load would be "
        "negative (the front or rear wheels lift off, or the rear axle carries no load "
        "under braking), where the model has no answer.",
        "Check the inputs for a slip of units first (a c.g. height or wheelbase typed "
        "in millimetres, a mass typed as a weight); then ask for a smaller "
        "acceleration or deceleration, a lower c.g. or a longer wheelbase."),
    ProblemKind(
        "no-unique-equilibrium", 422, "No unique equilibrium",
        "The nonlinear suspension has no single steady state: an axle's net rate "
        "(spring rate less the force's geometric term) is not positive at every "
        "travel (a falling spring curve, a derivative rising too fast), or the "
        "coupled suspension's Jacobian is not positive definite.",
        "Give spring curves whose rate stays positive over the travel, a geometry "
        "that changes more slowly with travel, or a smaller coupling stiffness."),
    ProblemKind(
        "not-converged", 422, "The solver did not converge",
        "An iterative solution failed: the equilibrium of a nonlinear suspension was "
        "not found to the model's tolerance, or the nonlinear time integration failed "
        "(too many stop contacts and kinks).",
        "Check the spring curves and stops for abrupt changes; for a time response, "
        "ask for a shorter duration."),
    ProblemKind(
        "overflow", 422, "Inputs of an unphysical magnitude",
        "The inputs are so large or so small that a result overflowed to a non-finite "
        "number.",
        "Check the inputs' magnitudes and units (SI throughout: metres, newtons, "
        "kilograms, seconds)."),
    ProblemKind(
        "model-domain", 422, "Inputs outside the model's domain",
        "The request is well formed but the model cannot use its inputs together: a "
        "suspension matrix that is not positive definite, ride rates without tyres "
        "and unsprung masses, unsprung masses heavier than the car, a force the "
        "analysis has no meaning for. The problem's errors locate the input.",
        "Read the detail and change the input at the error's loc."),
    ProblemKind(
        "work-limit", 422, "Too much work for one request",
        "The evaluation reached the service's cap on the work one request may ask "
        "for (evaluations of a design search, a study's model runs).",
        "Ask for less work: a smaller grid, fewer samples or iterations, or a long "
        "study as a job (Prefer: respond-async)."),
    ProblemKind(
        "malformed-body", 400, "The body is not valid JSON",
        "The request body is empty or does not parse as JSON.",
        "Send one JSON document, UTF-8, with Content-Type: application/json.",
        default=True),
    ProblemKind(
        "bad-header", 400, "A malformed header",
        "A request header the service reads (Prefer) is not in its syntax.",
        "Send 'Prefer: respond-async' (RFC 7240) to run a request as a job, or no "
        "Prefer header."),
    ProblemKind(
        "unauthorized", 401, "An API key is required",
        "The server is configured with an API key and the request to /v1/* sent none, "
        "or a wrong one.",
        "Send 'Authorization: Bearer <key>' with a key the operator gave you.",
        default=True),
    ProblemKind(
        "not-found", 404, "No such resource",
        "Nothing is at the path: an unknown route, preset, job, figure or page.",
        "Check the path against the OpenAPI document; a job's id is the one its "
        "creation answered.", default=True),
    ProblemKind(
        "method-not-allowed", 405, "Method not allowed",
        "The path exists but not with this method.",
        "Use a method the Allow header lists.", default=True),
    ProblemKind(
        "not-acceptable", 406, "No such representation",
        "The Accept header asks for a media type the resource does not offer (a "
        "job's results are JSON, CSV, NPZ or Parquet by its kind).",
        "Accept one of the media types the detail names.", default=True),
    ProblemKind(
        "request-timeout", 408, "The request did not arrive in time",
        "The request's head or body took longer to arrive than the service's "
        "connection deadlines; the connection is closed.",
        "Send the whole request promptly; check the network or proxy between.",
        default=True),
    ProblemKind(
        "job-conflict", 409, "The job has no results",
        "The job's results were asked for while it is still accepted or running, "
        "after it failed, or after it was dismissed.",
        "Wait until the job's status is successful (poll it or follow its events); "
        "a failed job's problem says why it failed.", default=True),
    ProblemKind(
        "job-quota", 429, "A job quota is full",
        "A key (or, without keys, the one anonymous owner) has as many active jobs, "
        "stored jobs or bytes of results as the service allows "
        "(ATTITUDE_JOB_MAX_ACTIVE, ATTITUDE_JOB_MAX_STORED, ATTITUDE_JOB_MAX_BYTES); "
        "the detail names the quota.",
        "For active jobs, wait (Retry-After) until one ends; for stored jobs or bytes, "
        "dismiss (DELETE) finished jobs you no longer need.", default=True),
    ProblemKind(
        "stream-limit", 429, "Too many event streams open",
        "A job's event stream was asked for while the job, or the key (without keys: "
        "the one anonymous owner), has as many streams open as the service allows "
        "(ATTITUDE_JOB_EVENT_STREAMS_PER_JOB, ATTITUDE_JOB_EVENT_STREAMS_PER_KEY); the "
        "detail names the limit.",
        "Close a stream you no longer read and retry after the Retry-After seconds, or "
        "poll the job's status (GET /v1/jobs/{jobID}) instead."),
    ProblemKind(
        "too-large", 413, "The request is too large",
        "The body is larger than the service accepts, or it holds more items or rows "
        "than one request may (a batch, a column request).",
        "Split the request, or run a long study as a job (Prefer: respond-async).",
        default=True),
    ProblemKind(
        "unsupported-media-type", 415, "Unsupported media type",
        "The body is not sent as application/json.",
        "Send the body with Content-Type: application/json.", default=True),
    ProblemKind(
        "headers-too-large", 431, "Request head too large",
        "The request line and headers exceed the service's cap; the connection is "
        "closed.",
        "Send shorter headers (cookies, long tokens) or a shorter URL.", default=True),
    ProblemKind(
        "internal-error", 500, "Internal error",
        "A fault in the service itself, not in the request.",
        "Retry later; if it persists, report it with the time and the X-Request-ID "
        "header of the answer.", default=True),
    ProblemKind(
        "job-process-lost", 500, "The job's process kept stopping",
        "The process running the job stopped several times before the job could end "
        "(killed, or out of memory).",
        "Submit the job again with less work in one request (fewer points or "
        "samples); report it if it persists."),
    ProblemKind(
        "over-budget", 503, "Busy: over the memory budget",
        "The request needs more memory than is free of the budget for work in flight, "
        "and none came free within the admission wait.",
        "Retry after the Retry-After seconds, or ask for less work at once.",
        default=True),
    ProblemKind(
        "deadline", 503, "Past the computation's deadline",
        "The computation ran longer than the service's deadline and was stopped. No "
        "Retry-After: the same request would take as long again.",
        "Ask for less work (a smaller grid, fewer samples, shorter curves), or run it "
        "as a job (Prefer: respond-async)."),
    ProblemKind(
        "too-many-connections", 503, "Too many open connections",
        "The service has as many connections open as it allows; the connection is "
        "closed.",
        "Retry after the Retry-After seconds; reuse one connection for many requests."),
    ProblemKind(
        "store-unavailable", 503, "A store cannot be read or written",
        "The job store (its database) or the results store could not be reached or "
        "written; jobs wait for it.",
        "Retry after the Retry-After seconds; the operator's logs name the cause."),
    ProblemKind(
        "storage-full", 507, "The results store is full",
        "A job's results could not be written: the results store's file system or "
        "quota is full.",
        "Dismiss finished jobs you no longer need, or ask the operator for space.",
        default=True),
)

#: Each kind by its name, in the order of the registry.
KINDS: dict[str, ProblemKind] = {kind.name: kind for kind in _KINDS}
#: The kind of a problem of each status whose raiser names none.
_DEFAULTS: dict[int, ProblemKind] = {kind.status: kind for kind in _KINDS if kind.default}


def kind_for(status: int, kind: Kind | None = None) -> ProblemKind | None:
    """The kind of a problem of ``status``: ``kind``, else the status's default (None
    for a status no kind is registered for)."""
    return KINDS[kind] if kind is not None else _DEFAULTS.get(status)


def type_of(status: int, kind: Kind | None = None) -> str:
    """The ``type`` of a problem of ``status`` and ``kind`` (see :func:`kind_for`)."""
    found = kind_for(status, kind)
    return BLANK if found is None else found.type
