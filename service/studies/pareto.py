"""Pareto fronts: non-dominated designs, and the epsilon-constraint method.

With objectives ``g_1 .. g_k`` to minimise (``minimize`` as is, ``maximize`` negated,
``minimize_abs`` as ``|value|``), a design dominates another when it is no worse in
every objective and better in one. The epsilon-constraint method (Haimes et al.,
1971) minimises ``g_1`` subject to ``g_j <= eps_j`` (j > 1) for a grid of ``eps``
between each ``g_j``'s best value alone and its worst at the designs best in one
objective (with two objectives, its value at the best ``g_1``). A solution
of such a problem is only weakly Pareto-optimal: where the minimisers of ``g_1``
under the limits form a set (a flat objective, a limit that does not bind), the one
found may be beaten in another objective at no cost in ``g_1``, and the front would
end (or pass) in such points. So each solve is made lexicographic: a second solve
minimises each other objective in turn, from the first answer, with the objectives
already solved held at their found values (the limits' own tolerance), which gives a
Pareto-optimal point; the front is then filtered of any point another dominates.
Each single-objective problem is solved by a caller-given function (the design's
optimiser, with the targets as constraints): :func:`design_front` builds it from
:func:`service.model.design.solve`.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, TypeAlias

from service.lazy import numpy as np
from service.model.design import MET_RTOL, Objective, Target, met_each, solve

if TYPE_CHECKING:
    import numpy.typing as npt

    FloatArray: TypeAlias = npt.NDArray[np.float64]
    #: ``solve_one(objective, limits, start)``: ``(x, values, met)`` (see
    #: :func:`epsilon_front`).
    SolveOne: TypeAlias = Callable[[int, FloatArray, FloatArray | None],
                                   tuple[FloatArray, npt.ArrayLike, bool]]

__all__ = ["minimised", "nondominated", "epsilon_grid", "epsilon_front", "design_front",
           "Front"]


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
    values from its best (``anchors[j, j]``) to its worst among the anchors (the
    payoff table's nadir: with two objectives, its value at the best first
    objective); their Cartesian product."""
    anchors = np.asarray(anchors, dtype=float)
    axes = [np.linspace(anchors[j, j], np.max(anchors[:, j]), steps)
            for j in range(1, len(anchors))]
    return [np.array(point) for point in itertools.product(*axes)]


def _no_worse(g: FloatArray, than: FloatArray, which: list[int]) -> bool:
    """Whether the objectives ``which`` of ``g`` are no worse than those of ``than``, to
    the slack of a met limit (:data:`service.model.design.MET_RTOL` of
    ``max(1, |value|)``)."""
    slack = MET_RTOL * np.maximum(1.0, np.abs(than[which]))
    return bool(np.all(g[which] <= than[which] + slack))


def _lexicographic(solve_one: SolveOne, senses: Sequence[str], first: int,
                   limits: FloatArray) -> tuple[FloatArray, npt.ArrayLike, bool]:
    """``solve_one(first, limits)``, then each other objective minimised in turn from
    the answer so far, with every objective solved before it held at its value: a
    point no other design within the limits dominates (where the solves find their
    optima). A second answer replaces the one before only when it is met and no worse
    in the objectives held or the one minimised."""
    x, values, met = solve_one(first, limits, None)
    if not met:
        return x, values, met
    held = np.array(limits, dtype=float)
    solved = [first]
    for j in range(len(senses)):
        if j == first:
            continue
        g = minimised(values, senses)[0]
        for i in solved:
            held[i] = min(held[i], g[i])
        x2, values2, met2 = solve_one(j, held.copy(), x)
        if met2:
            g2 = minimised(values2, senses)[0]
            if np.all(np.isfinite(g2)) and _no_worse(g2, g, [*solved, j]):
                x, values = x2, values2
        solved.append(j)
    return x, values, met


def epsilon_front(solve_one: SolveOne, senses: Sequence[str],
                  steps: int) -> list[tuple[FloatArray, npt.ArrayLike]]:
    """The designs of an epsilon-constraint sweep, non-dominated, by the first objective.

    Parameters
    ----------
    solve_one : callable
        ``solve_one(objective, limits, start)``: the design that best meets objective
        index ``objective`` with ``g_j <= limits[j]`` for each j (``inf``: no limit)
        under the caller's own constraints, searched from ``start`` (None: the
        caller's own start); returns ``(x, values, met)``, ``values`` the k objective
        outputs (raw, as asked) at ``x``, ``met`` whether the caller's constraints
        hold there.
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
    k = len(senses)
    free = np.full(k, np.inf)
    found = [_lexicographic(solve_one, senses, j, free) for j in range(k)]
    anchors = minimised(np.array([values for _, values, _ in found]), senses)
    for eps in epsilon_grid(anchors, steps):
        found.append(_lexicographic(solve_one, senses, 0, np.concatenate([[np.inf], eps])))
    feasible = [(x, values) for x, values, met in found if met]
    if not feasible:
        return []
    g = minimised(np.array([values for _, values in feasible]), senses)
    keep = nondominated(g)
    kept = [(feasible[i], g[i, 0]) for i in np.flatnonzero(keep)]
    return [design for design, _ in sorted(kept, key=lambda item: item[1])]


@dataclass
class Front:
    """The answer of :func:`design_front`.

    Attributes
    ----------
    designs : list of tuple
        ``(x, values)`` of the front's designs, as :func:`epsilon_front` gives them.
    evaluations : int
        Points evaluated by every solve [-].
    stopped_by : str or None
        ``"evaluations"`` or ``"seconds"`` when a cap cut the sweep short.
    """

    designs: list[tuple[FloatArray, npt.ArrayLike]]
    evaluations: int
    stopped_by: str | None


def _limit_targets(column: int, sense: str, limit: float) -> list[Target]:
    """``g <= limit`` on the objective output ``column`` as a target on the output."""
    if sense == "maximize":
        return [Target(column, low=-limit)]
    if sense == "minimize_abs":
        return [Target(column, low=-limit, high=limit)]
    return [Target(column, high=limit)]


def design_front(f: Callable[[FloatArray], FloatArray], base: FloatArray, lower: FloatArray,
                 upper: FloatArray, targets: list[Target], objectives: list[Objective],
                 steps: int, *, max_evaluations: int, max_seconds: float) -> Front:
    """The Pareto front of ``objectives`` under ``targets`` over the free parameters
    within ``[lower, upper]``: :func:`epsilon_front` with each solve by
    :func:`service.model.design.solve` on ``f`` (as that function takes it), from
    ``base`` or from the answer a lexicographic second solve starts at; the caps bound
    the whole sweep."""
    import time

    senses = [o.sense for o in objectives]
    used: dict[str, Any] = {"evaluations": 0, "stopped_by": None}
    deadline = time.monotonic() + max_seconds

    def solve_one(index: int, limits: FloatArray,
                  start: FloatArray | None) -> tuple[FloatArray, FloatArray, bool]:
        extra = [t for j, limit in enumerate(limits.tolist()) if math.isfinite(limit)
                 for t in _limit_targets(objectives[j].column, senses[j], limit)]
        left = max_evaluations - used["evaluations"]
        seconds = deadline - time.monotonic()
        if left < 1 or seconds <= 0:
            used["stopped_by"] = "evaluations" if left < 1 else "seconds"
            return base, np.full(len(objectives), np.nan), False
        solution = solve(f, base if start is None else start, lower, upper, targets + extra,
                         objectives[index], max_evaluations=left, max_seconds=seconds,
                         polish=start is not None)
        assert solution is not None, "solve answers None only when exact_only"
        used["evaluations"] += solution.evaluations
        if solution.stopped_by is not None:
            used["stopped_by"] = solution.stopped_by
        values = np.array([solution.outputs[o.column] for o in objectives])
        met = bool(np.all(met_each(targets, solution.violations[:len(targets)])))
        if start is not None:          # a second solve: its limits must hold as well
            met = met and bool(solution.met)
        return solution.x, values, met and bool(np.all(np.isfinite(values)))

    designs = epsilon_front(solve_one, senses, steps)
    return Front(designs=designs, evaluations=used["evaluations"],
                 stopped_by=used["stopped_by"])
