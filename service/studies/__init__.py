"""Studies over populations of designs, pure (no web import): design points from
quasi-random samples, summary statistics, global sensitivity and Pareto fronts.

- :mod:`service.studies.sampling`: unit-cube points (scipy.stats.qmc) mapped through
  each parameter's distribution;
- :mod:`service.studies.summary`: per-output statistics of columns;
- :mod:`service.studies.sensitivity`: Sobol' indices by Saltelli's scheme.
"""
