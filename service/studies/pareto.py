"""Pareto fronts: non-dominated designs, and the epsilon-constraint method.

With objectives ``g_1 .. g_k`` to minimise (``minimize`` as is, ``maximize`` negated,
``minimize_abs`` as ``|value|``), a design dominates another when it is no worse in
every objective and better in one. The epsilon-constraint method (Haimes et al.,
1971) minimises ``g_1`` subject to ``g_j <= eps_j`` (j > 1) for a grid of ``eps``
between each ``g_j``'s best value alone and its value at the best ``g_1``: every
solution of such a problem is weakly Pareto-optimal, and the grid traces the front
evenly in the constrained objectives. Each single-objective problem is solved by a
caller-given function (the design's optimiser, with the targets as constraints).
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, TypeAlias

from service.lazy import numpy as np

if TYPE_CHECKING:
    import numpy.typing as npt

    FloatArray: TypeAlias = npt.NDArray[np.float64]
    #: ``solve_one(objective, eps)``: ``(x, values, met)`` (see :func:`epsilon_front`).
    SolveOne: TypeAlias = Callable[[int, FloatArray | None],
                                   tuple[FloatArray, npt.ArrayLike, bool]]

__all__ = ["minimised", "nondominated", "epsilon_grid", "epsilon_front"]


def minimised(values: npt.ArrayLike, senses: Sequence[str]) -> FloatArray:
    """The objective values as quantities to minimise, ``(m, k)``."""
    values = np.atleast_2d(np.asarray(values, dtype=float))
    columns = []
    for j, sense in enumerate(senses):
        v = values[:, j]
        columns.append(-v if sense == "maximize" else np.abs(v) if sense == "minimize_abs"
                       else v)
    return np.column_stack(columns)


#: Objective values this close, relative to the column's largest magnitude, are equal:
#: an output that does not depend on a free parameter differs by rounding only.
EQUAL_RELATIVE = 1e-9


def nondominated(objectives: npt.ArrayLike) -> npt.NDArray[np.bool_]:
    """Mask of the rows of ``objectives`` ``(m, k)`` (to minimise) that no other row
    dominates; of equal rows the first is kept. Values within :data:`EQUAL_RELATIVE` of
    the column's largest magnitude count as equal."""
    g = np.asarray(objectives, dtype=float)
    tolerance = EQUAL_RELATIVE * np.max(np.abs(g), axis=0, initial=0.0)
    keep = np.ones(len(g), dtype=bool)
    for i in range(len(g)):
        no_worse = np.all(g <= g[i] + tolerance, axis=1)
        better = np.any(g < g[i] - tolerance, axis=1)
        dominated_by = no_worse & better
        same = np.all(np.abs(g - g[i]) <= tolerance, axis=1)
        equal_before = same & (np.arange(len(g)) < i)
        if np.any(dominated_by | equal_before):
            keep[i] = False
    return keep


def epsilon_grid(anchors: npt.ArrayLike, steps: int) -> list[FloatArray]:
    """The eps vectors: for each constrained objective ``j`` (columns 1..k-1 of the
    anchors' objective values ``(k, k)``, row j the design best in objective j), ``steps``
    values from its best (``anchors[j, j]``) to its value at the best first objective
    (``anchors[0, j]``); their Cartesian product."""
    anchors = np.asarray(anchors, dtype=float)
    axes = [np.linspace(anchors[j, j], anchors[0, j], steps) for j in range(1, len(anchors))]
    return [np.array(point) for point in itertools.product(*axes)]


def epsilon_front(solve_one: SolveOne, senses: Sequence[str],
                  steps: int) -> list[tuple[FloatArray, npt.ArrayLike]]:
    """The designs of an epsilon-constraint sweep, non-dominated, by the first objective.

    Parameters
    ----------
    solve_one : callable
        ``solve_one(objective, eps)``: the design that best meets objective index
        ``objective`` with ``g_j <= eps[j - 1]`` for j > 0 (``eps`` None: no such
        constraint) under the caller's own constraints; returns ``(x, values, met)``,
        ``values`` the k objective outputs (raw, as asked) at ``x``.
    senses : sequence of str
        Each objective's sense.
    steps : int
        Grid values per constrained objective (the front has at most
        ``steps^(k-1) + k`` designs).

    Returns
    -------
    list of tuple
        ``(x, values)`` of the non-dominated feasible designs, sorted by the first
        objective.
    """
    found = [solve_one(j, None) for j in range(len(senses))]
    anchors = minimised(np.array([values for _, values, _ in found]), senses)
    for eps in epsilon_grid(anchors, steps):
        found.append(solve_one(0, eps))
    feasible = [(x, values) for x, values, met in found if met]
    if not feasible:
        return []
    g = minimised(np.array([values for _, values in feasible]), senses)
    keep = nondominated(g)
    kept = [(feasible[i], g[i, 0]) for i in np.flatnonzero(keep)]
    return [design for design, _ in sorted(kept, key=lambda item: item[1])]
