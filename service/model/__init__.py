"""The physics of the service: pure functions on floats or numpy arrays.

Nothing here imports FastAPI or Pydantic. ``params`` (the typed parameters),
``springs`` and ``geometry`` (force and derivative against travel), ``attitude``
(steady state), ``systems`` and ``dynamics`` (modes, time responses),
``quantities`` (the registry of outputs), ``sweep`` (grids), ``paper`` (the
published data). This package imports none of them, so that reading one module
(the schemas read ``quantities``) loads no other.
"""
