"""The physics of the service: pure functions on floats or numpy arrays.

Nothing here imports FastAPI or Pydantic. ``params`` (the typed parameters) and
``errors``; ``springs`` and ``geometry`` (force and derivative against travel);
``attitude`` (steady state) and ``equilibrium`` (its nonlinear solve); ``systems``
(the one linear system type: the 2-DOF body, the 4-DOF half car), ``modes``, ``ride``
(the frequency domain on ISO 8608 roads, with ``road`` and ``comfort``: ISO 2631-1
weighting), ``response`` (exact time responses) and ``nonlinear`` (curves and stops,
integrated numerically); ``work`` (bounds of long computations); ``braking`` (brake
balance, UN ECE R13);
``design`` (solving for targets); ``quantities`` (the registry of outputs); ``sweep``
(grids); ``paper`` (the published data). This package imports none of them, so that
reading one module (the schemas read ``quantities``) loads no other.
"""
