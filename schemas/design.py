"""Design (``POST /v1/design``): free fields, targets and objective; the answer."""

from __future__ import annotations

from typing import Literal, Self

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from .points import DesignPoint
from .requests import StrictModel
from .results import SteadyStateResponse
from .sweeps import Output
from .warnings import Warnings

__all__ = ["FreeField", "DesignTarget", "DesignObjective", "DesignRequest",
           "TargetResult", "DesignResponse", "ParetoDesign", "ParetoResponse", "MAX_FREE",
           "GENERATIONS_REFUSED"]

#: The most free fields of one design [-].
MAX_FREE = 8
#: Why a design's ``generations`` is refused.
GENERATIONS_REFUSED = (
    "generations is not used: the Pareto front is an epsilon-constraint sweep of the design "
    "optimiser (no evolutionary search, so no generations); leave it out, and set "
    "population, the epsilon steps per constrained objective, for a finer front")


class FreeField(StrictModel):
    """A numeric field of the base request that the design may change, within bounds."""

    parameter: str = Field(
        description="Dotted path of a numeric field set in the base request, as for sweep "
                    "axes, e.g. 'suspension.front.derivative'")
    min: float = Field(description="Lowest value, inside the field's own bounds [as the field]")
    max: float = Field(description="Highest value, above min and inside the field's own "
                                   "bounds [as the field]")


class DesignTarget(StrictModel):
    """A target on one output: `equals` (within `tolerance`), or `min` and/or `max`."""

    output: Output = Field(description="The output, by dotted response path")
    equals: float | None = Field(
        None, description="The value to reach; give equals, or min and/or max (one kind, "
                          "at least one bound) [output unit]")
    tolerance: float = Field(
        1e-6, ge=0, description="Allowed distance from equals; with equals only "
                                "[output unit]")
    min: float | None = Field(
        None, description="Lowest allowed value, not above max; instead of equals "
                          "[output unit]")
    max: float | None = Field(
        None, description="Highest allowed value; instead of equals [output unit]")

    @model_validator(mode="after")
    def _one_kind(self) -> Self:
        limits = self.min is not None or self.max is not None
        if self.equals is None and not limits:
            raise ValueError("give equals, or min and/or max")
        if self.equals is not None and limits:
            raise ValueError("give equals, or min and/or max, not both")
        if self.min is not None and self.max is not None and self.min > self.max:
            raise ValueError("min must not be above max")
        if "tolerance" in self.model_fields_set and self.equals is None:
            raise ValueError("tolerance goes with equals")
        return self


class DesignObjective(StrictModel):
    """What to optimise once the targets are met: exactly one of the three."""

    minimize: Output | None = Field(None, description="An output to make as small as possible")
    maximize: Output | None = Field(None, description="An output to make as large as possible")
    minimize_abs: Output | None = Field(
        None, description="An output to bring as close to zero as possible")

    @model_validator(mode="after")
    def _one(self) -> Self:
        given = [n for n in ("minimize", "maximize", "minimize_abs") if getattr(self, n)]
        if len(given) != 1:
            raise ValueError("give exactly one of 'minimize', 'maximize', 'minimize_abs'")
        return self

    @property
    def sense(self) -> str:
        """The name of the one given: ``"minimize"``, ``"maximize"``, ``"minimize_abs"``."""
        return next(n for n in ("minimize", "maximize", "minimize_abs") if getattr(self, n))

    @property
    def output(self) -> str:
        """The output of the one given."""
        output: str = getattr(self, self.sense)
        return output


class DesignRequest(StrictModel):
    """The base request, the fields free to change, the targets and the objective."""

    base: DesignPoint = Field(description="The design to start from (with the other "
                                          "analyses' inputs where their outputs are asked)")
    free: list[FreeField] = Field(
        min_length=1, max_length=MAX_FREE,
        description=f"The fields to solve for, 1 to {MAX_FREE}, each once")
    targets: list[DesignTarget] = Field(
        default_factory=list, max_length=32,
        description="Targets on outputs, all to be met (the constraints of a Pareto "
                    "search); may be empty when an objective or objectives are given")
    objective: DesignObjective | None = Field(
        None, description="Optional; by default the smallest change from the base, "
                          "sum(((x - x_base)/(max - min))^2)")
    objectives: list[DesignObjective] | None = Field(
        None, min_length=2, max_length=3,
        description="2 or 3 objectives instead of objective: the answer is their Pareto "
                    "front under the targets")
    population: int | None = Field(
        None, ge=2, le=64, description="With objectives: the epsilon steps per constrained "
                                       "objective (the front's resolution); absent: 12 "
                                       "(two objectives) or 5 (three) [-]")
    generations: int | None = Field(
        None, ge=1, le=1000,
        description="Refused (422) when given: the front is an epsilon-constraint sweep of "
                    "the design optimiser, which has no generations to run; its "
                    "resolution is population. Kept in the schema so that typed clients of "
                    "earlier versions still build [-]")
    seed: int | None = Field(None, ge=0, le=2**32 - 1,
                             description="With objectives: the search's seed (the sweep is "
                                         "deterministic whatever it is) [-]")

    @model_validator(mode="after")
    def _objectives(self) -> Self:
        if self.objectives is not None and self.objective is not None:
            raise ValueError("give objective or objectives, not both")
        if not self.targets and self.objective is None and self.objectives is None:
            raise ValueError("give at least one target, or an objective")
        if self.objectives is None and any(v is not None for v in
                                           (self.population, self.generations, self.seed)):
            raise ValueError("population, generations and seed go with objectives")
        if self.objectives is not None:
            outputs = [o.output for o in self.objectives]
            if len(set(outputs)) != len(outputs):
                raise ValueError("each objective must name a different output")
        return self

    @field_validator("generations")
    @classmethod
    def _no_generations(cls, generations: int | None) -> int | None:
        # an evolutionary search's option that the epsilon-constraint sweep has nothing
        # to do with: taking it and answering the same front would hide that
        if generations is not None:
            raise ValueError(GENERATIONS_REFUSED)
        return generations

    @field_validator("free")
    @classmethod
    def _distinct(cls, free: list[FreeField]) -> list[FreeField]:
        names = [f.parameter for f in free]
        repeated = sorted({n for n in names if names.count(n) > 1})
        if repeated:
            raise ValueError(f"each field may be free once; repeated: {', '.join(repeated)}")
        return free


class _Result(BaseModel):
    model_config = ConfigDict(defer_build=True)


class TargetResult(_Result):
    """One target at the answer."""

    output: Output = Field(description="The target's output")
    value: float | None = Field(description="The output at the answer; null where undefined "
                                            "[output unit]")
    met: bool = Field(description="Whether the target is met")
    violation: float | None = Field(
        description="How far from met: |value - equals| - tolerance, min - value or "
                    "value - max, where positive, else 0; null where undefined [output unit]")


class DesignResponse(_Result):
    """The answer: the free fields' values, the steady state there, and the verdicts."""

    met: bool = Field(description="Whether every target is met (false also when a cap "
                                  "stopped the search)")
    values: dict[str, float] = Field(description="Each free field's value, by its path "
                                                 "[as the field]")
    result: SteadyStateResponse = Field(  # type: ignore[valid-type]  # built from the registry
        description="The steady state at the answer")
    targets: list[TargetResult] = Field(description="Each target, in request order")
    evaluations: int = Field(description="Steady states evaluated in all [-]")
    method: Literal["linear", "optimizer"] = Field(
        description="'linear': every output used was found affine in the free fields and "
                    "the problem solved as linear algebra; 'optimizer': scipy.optimize")
    stopped_by: Literal["evaluations", "seconds"] | None = Field(
        description="The cap that stopped the search (service settings), else null")
    warnings: Warnings = None


class ParetoDesign(_Result):
    """One design of a Pareto front."""

    values: dict[str, float] = Field(description="Each free field's value, by its path "
                                                 "[as the field]")
    outputs: dict[str, float | None] = Field(
        description="The objectives' and targets' outputs there; null where undefined "
                    "[output unit]")


class ParetoResponse(_Result):
    """The Pareto front of a design with objectives."""

    pareto: list[ParetoDesign] = Field(
        description="Designs that meet every target, none dominated by another, sorted by "
                    "the first objective")
    evaluations: int = Field(description="Design points evaluated in all [-]")
    method: Literal["epsilon-constraint"] = Field(
        description="'epsilon-constraint': the first objective optimised under a grid of "
                    "bounds on the others, by the design optimiser")
    stopped_by: Literal["evaluations", "seconds"] | None = Field(
        description="The cap that stopped the search (service settings), else null")
    warnings: Warnings = None
