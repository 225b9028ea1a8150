"""Optional API keys: when any is configured, ``/v1/*`` needs ``Authorization: Bearer``.

Each request that passes carries its key's owner name in the scope (:data:`OWNER`): a
digest of the key, so that job records never hold a key. Without keys every request
is the one owner ``""``.
"""

from __future__ import annotations

import hashlib
import hmac

from starlette.types import ASGIApp, Receive, Scope, Send

from .problems import problem_response

__all__ = ["ApiKey", "OWNER", "owner_of"]

#: Scope key: the owner of the request's key.
OWNER = "attitude.owner"


def owner_of(key: str) -> str:
    """The owner name of ``key`` (a SHA-256 digest, hex, of 32 characters)."""
    return hashlib.sha256(key.encode()).hexdigest()[:32]


class ApiKey:
    """ASGI middleware: 401 problem+json on ``/v1/*`` without one of the configured keys.

    Probes, metrics and docs stay open.
    """

    def __init__(self, app: ASGIApp, key: str | list[str], prefix: str = "/v1/") -> None:
        self.app = app
        keys = [key] if isinstance(key, str) else list(key)
        self.expected = [(k.encode(), owner_of(k)) for k in keys]
        self.prefix = prefix

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] == "http" and scope["path"].startswith(self.prefix):
            given = next((v for n, v in scope["headers"] if n == b"authorization"), b"")
            # RFC 7235: the scheme is case-insensitive, one or more spaces before the token
            scheme, _, token = given.partition(b" ")
            token = token.lstrip(b" ")
            owner = None
            for expected, name in self.expected:   # every key compared: no timing by position
                if hmac.compare_digest(token, expected):
                    owner = name
            if scheme.lower() != b"bearer":
                owner = None
            if owner is None:
                detail = ("a valid API key is required: send 'Authorization: Bearer <key>'"
                          if given else "this API requires 'Authorization: Bearer <key>'")
                response = problem_response(401, detail, instance=scope["path"],
                                            headers={"WWW-Authenticate": "Bearer"})
                await response(scope, receive, send)
                return
            scope[OWNER] = owner
        await self.app(scope, receive, send)
