"""The physics of the service: pure functions on floats or numpy arrays.

Nothing here imports FastAPI or Pydantic. ``params`` (the typed parameters) and
``errors``; ``springs`` and ``geometry`` (force and derivative against travel);
``attitude`` (steady state) and ``equilibrium`` (its nonlinear solve); ``systems``
and ``dynamics`` (modes, time responses); ``halfcar``, ``road`` and ``comfort`` (the
ride on ISO 8608 roads, ISO 2631-1 weighting); ``braking`` (brake balance, UN ECE R13);
``design`` (solving for targets); ``quantities`` (the registry of outputs); ``sweep``
(grids); ``paper`` (the published data). This package imports none of them, so that
reading one module (the schemas read ``quantities``) loads no other.
"""
