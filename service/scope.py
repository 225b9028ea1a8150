"""Keys that the server's own protocol (:mod:`service.connections`) sets in an ASGI
scope for the application to read: a module of its own, so that the application
imports no server code (uvicorn's protocols) to know them."""

from __future__ import annotations

__all__ = ["OVER_CAPACITY"]

#: Set (True) on a request that arrived over the connection cap: answered with a 503.
OVER_CAPACITY = "attitude.over_capacity"
