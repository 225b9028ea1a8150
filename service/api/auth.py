"""Optional API key: when one is configured, ``/v1/*`` needs ``Authorization: Bearer``."""

from __future__ import annotations

import hmac

from .problems import problem_response

__all__ = ["ApiKey"]


class ApiKey:
    """ASGI middleware: 401 problem+json on ``/v1/*`` without the configured key.

    Probes, metrics and docs stay open.
    """

    def __init__(self, app, key: str, prefix: str = "/v1/") -> None:
        self.app = app
        self.expected = key.encode()
        self.prefix = prefix

    async def __call__(self, scope, receive, send) -> None:
        if scope["type"] == "http" and scope["path"].startswith(self.prefix):
            given = next((v for n, v in scope["headers"] if n == b"authorization"), b"")
            # RFC 7235: the scheme is case-insensitive, one or more spaces before the token
            scheme, _, token = given.partition(b" ")
            if not (scheme.lower() == b"bearer"
                    and hmac.compare_digest(token.lstrip(b" "), self.expected)):
                detail = ("a valid API key is required: send 'Authorization: Bearer <key>'"
                          if given else "this API requires 'Authorization: Bearer <key>'")
                response = problem_response(401, detail, instance=scope["path"],
                                            headers={"WWW-Authenticate": "Bearer"})
                await response(scope, receive, send)
                return
        await self.app(scope, receive, send)
