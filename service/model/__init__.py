"""The physics of the service: pure functions on floats or numpy arrays.

Nothing here imports FastAPI or Pydantic. ``values`` (the value types), ``params``
(the typed parameters) and ``errors``; ``springs`` and ``geometry`` (force and
derivative against travel); ``attitude`` (steady state), ``checks`` (its finite and
lift-off checks), ``reference`` (its matrix formulation), ``equilibrium`` (its
nonlinear solve) and ``symmetric_split`` (the axles of the pitch's split); ``results``
(the analyses' typed results); ``systems`` (the one linear system type: the 2-DOF
body, the 4-DOF half car), ``modes``, ``ride`` (the frequency domain on ISO 8608
roads, with ``road`` and ``comfort``: ISO 2631-1 weighting, and ``ride_batch``, the
ride of many designs at once), ``response`` (exact time responses) and ``nonlinear``
(curves and stops, integrated numerically); ``work`` (bounds of long computations);
``braking`` (brake balance, UN ECE R13) and ``braking_columns`` (its numbers for many
designs); ``design`` (solving for targets, with ``design_linear`` and
``design_search`` for its two paths); ``quantities`` (the registry of outputs);
``sweep`` (grids); ``paper`` (the published data). This package imports none of them,
so that reading one module (the schemas read ``quantities``) loads no other.
"""
