"""Request bodies of the public contract (openapi/openapi.json), as Pydantic v2 models.

Numbers are strict (no booleans, no numeric strings) and finite; unknown fields
are rejected. Rules between fields that are about which fields are given (weight
or mass, a force or an acceleration, one form of the brake distribution) live
here; rules about the numbers themselves across fields (the wheelbase equals
``a + b``, the coupled suspension matrix is positive definite) live with the
physics, so that they hold for every point of a sweep as well.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

__all__ = [
    "StrictModel", "Vehicle", "InstantCentre", "SpringCurve", "Stop", "DerivativeCurve", "Axle",
    "ModalAxle", "Suspension", "ModalSuspension", "ConventionalSuspension", "CoupledSuspension",
    "ConventionalModalSuspension", "CoupledModalSuspension", "Longitudinal", "SteadyStateRequest",
    "BatchRequest", "ModesRequest",
]


class StrictModel(BaseModel):
    """Base of every request model: strict, finite numbers; unknown fields rejected.

    Validators are built on first use (``defer_build``), which keeps start-up short.
    """

    model_config = ConfigDict(extra="forbid", strict=True, allow_inf_nan=False,
                              defer_build=True)


def _given(model: BaseModel, *names: str) -> list[str]:
    return [name for name in names if getattr(model, name) is not None]


def _exactly_one(model: BaseModel, names: tuple[str, ...], what: str) -> None:
    given = _given(model, *names)
    if len(given) != 1:
        listed = ", ".join(f"'{n}'" for n in names)
        found = f"; got {', '.join(given)}" if given else ""
        raise ValueError(f"give exactly one of {listed} for {what}{found}")




class Vehicle(StrictModel):
    """The rigid body: weight or mass, pitch inertia, c.g. position."""

    weight: float | None = Field(
        None, gt=0, description="Vehicle weight W; or give mass instead [N]")
    mass: float | None = Field(
        None, gt=0, description="Vehicle mass M = W/g; or give weight instead [kg]")
    pitch_inertia: float | None = Field(
        None, gt=0,
        description="Pitch mass moment of inertia I_y about the c.g.; needed for dynamics "
                    "[kg m^2]")
    a: float = Field(gt=0, description="Distance a from the c.g. to the front axle [m]")
    b: float = Field(gt=0, description="Distance b from the c.g. to the rear axle [m]")
    wheelbase: float | None = Field(
        None, gt=0, description="Wheelbase L; optional, must equal a + b within 1 mm [m]")
    cg_height: float = Field(gt=0, description="Height h of the c.g. above the ground [m]")

    @model_validator(mode="after")
    def _weight_or_mass(self):
        if self.weight is not None and self.mass is not None:
            raise ValueError("give weight or mass, not both")
        return self


class InstantCentre(StrictModel):
    """The side-view instant centre (SVIC) of a wheel."""

    distance: float = Field(
        gt=0, description="Horizontal distance of the SVIC from the tyre contact patch, "
                          "towards the c.g. [m]")
    height: float = Field(description="Height of the SVIC above the ground [m]")


def _strictly_increasing(values: list[float]) -> bool:
    return all(x < y for x, y in zip(values, values[1:]))


class SpringCurve(StrictModel):
    """A tabulated spring: linear between points, the end slopes beyond."""

    deflection: list[float] = Field(
        min_length=2, description="Deflections from the static position, compression "
                                  "positive, strictly increasing, 0 among them [m]")
    force: list[float] = Field(
        min_length=2, description="Suspension force change at the wheel at each deflection, "
                                  "strictly increasing, 0 at deflection 0 [N]")

    @model_validator(mode="after")
    def _rules(self):
        if len(self.deflection) != len(self.force):
            raise ValueError("deflection and force must have the same length")
        if not (_strictly_increasing(self.deflection) and _strictly_increasing(self.force)):
            raise ValueError("deflection and force must be strictly increasing")
        if not any(d == 0 and f == 0 for d, f in zip(self.deflection, self.force)):
            raise ValueError("the point (0, 0) must be one of the curve's points")
        return self


class Stop(StrictModel):
    """A bump or rebound stop at the wheel."""

    clearance: float = Field(ge=0, description="Travel from the static position before the "
                                               "stop engages [m]")
    stiffness: float = Field(gt=0, description="Rate of the stop at the wheel [N/m]")


class DerivativeCurve(StrictModel):
    """The suspension derivative against travel: linear between points, end values beyond."""

    deflection: list[float] = Field(
        min_length=2, description="Suspension deflections, compression positive, strictly "
                                  "increasing [m]")
    derivative: list[float] = Field(
        min_length=2, description="Suspension derivative dX/dZ at each deflection [-]")

    @model_validator(mode="after")
    def _rules(self):
        if len(self.deflection) != len(self.derivative):
            raise ValueError("deflection and derivative must have the same length")
        if not _strictly_increasing(self.deflection):
            raise ValueError("deflection must be strictly increasing")
        return self


class ModalAxle(StrictModel):
    """One axle: spring (stiffness or curve, optional stops), damper, geometry (optional
    here: the dynamics do not use it), tyres and unsprung mass. Linear analyses (modes,
    ride) use a spring curve's static rate and do not see the stops."""

    stiffness: float | None = Field(
        None, gt=0, description="Effective spring stiffness at the wheel, K1 or K2 (1K1 or "
                                "2K2 when coupled); or give spring_curve [N/m]")
    spring_curve: SpringCurve | None = Field(
        None, description="Tabulated spring force against deflection, instead of stiffness")
    bump_stop: Stop | None = Field(None, description="Bump stop, acting in compression")
    rebound_stop: Stop | None = Field(None, description="Rebound stop, acting in extension")
    derivative_curve: DerivativeCurve | None = Field(
        None, description="Suspension derivative varying with travel, instead of derivative "
                          "or instant_centre")
    damping: float | None = Field(
        None, ge=0, description="Damping coefficient C1 or C2; optional for steady state "
                                "[N s/m]")
    derivative: float | None = Field(
        None, description="Suspension derivative dX/dZ of the axle; or give instant_centre "
                          "[-]")
    instant_centre: InstantCentre | None = Field(
        None, description="Side-view instant centre, instead of derivative")
    anti_percent: float | None = Field(
        None, description="Anti-dive, anti-lift or anti-squat of the axle for the request's "
                          "own force distribution, instead of derivative, instant_centre or "
                          "derivative_curve; needs a longitudinal force on the axle [%]")
    torque_reaction: Literal["outboard", "inboard"] = Field(
        "outboard", description="With instant_centre: 'outboard' (torque reacted by the "
                                "upright) or 'inboard' (by the body; needs wheel_radius)")
    wheel_radius: float | None = Field(
        None, gt=0, description="Loaded wheel radius, for an inboard torque reaction [m]")
    tyre_stiffness: float | None = Field(
        None, gt=0, description="Tyre vertical stiffness Kt of the axle (both tyres), in "
                                "series with the suspension; absent: rigid tyres. The "
                                "dynamics need it with unsprung_mass, and refuse it without "
                                "[N/m]")
    tyre_damping: float | None = Field(
        None, ge=0, description="Tyre damping Ct of the axle (both tyres); dynamics with "
                                "unsprung_mass only; absent: 0 [N s/m]")
    unsprung_mass: float | None = Field(
        None, gt=0, description="Unsprung mass of the axle, both wheels; on both axles or "
                                "neither: then the dynamics are the 4-DOF half car; not used "
                                "by the steady state [kg]")

    @model_validator(mode="after")
    def _geometry(self):
        _exactly_one(self, ("stiffness", "spring_curve"), "the spring")
        if self.anti_percent is not None and (self.derivative is not None
                                              or self.instant_centre is not None
                                              or self.derivative_curve is not None):
            raise ValueError("anti_percent replaces derivative, instant_centre and "
                             "derivative_curve: give one")
        if self.derivative_curve is not None and (self.derivative is not None
                                                  or self.instant_centre is not None):
            raise ValueError("derivative_curve replaces derivative and instant_centre: "
                             "give one")
        if self.derivative is not None and self.instant_centre is not None:
            raise ValueError("give derivative or instant_centre, not both")
        if self.instant_centre is None and (
                "torque_reaction" in self.model_fields_set or self.wheel_radius is not None):
            raise ValueError("torque_reaction and wheel_radius go with instant_centre")
        if self.torque_reaction == "inboard" and self.wheel_radius is None:
            raise ValueError("an 'inboard' torque_reaction needs wheel_radius")
        return self


class Axle(ModalAxle):
    """One axle's spring (stiffness or curve, optional stops), damper, geometry
    (derivative, instant centre or derivative curve, required here), and optionally its
    tyres and unsprung mass."""

    @model_validator(mode="after")
    def _derivative_or_centre(self):
        if (self.derivative_curve is None and self.derivative is None
                and self.instant_centre is None and self.anti_percent is None):
            raise ValueError("give derivative or instant_centre (or derivative_curve or "
                             "anti_percent)")
        return self


_TYPE = ("'conventional' (independent axles) or 'coupled' (front-rear interconnected, "
         "with coupling_stiffness)")


class _Conventional(StrictModel):
    type: Literal["conventional"] = Field(description=_TYPE)


class _Coupled(StrictModel):
    type: Literal["coupled"] = Field(description=_TYPE)
    coupling_stiffness: float = Field(
        description="Coupling stiffness 1K2 = 2K1 = Kc, negative when it stiffens pitch; "
                    "[[K1, Kc], [Kc, K2]] must be positive definite [N/m]")


class ConventionalSuspension(_Conventional):
    """Independent front and rear axles."""

    front: Axle = Field(description="Front axle (index 1)")
    rear: Axle = Field(description="Rear axle (index 2)")


class CoupledSuspension(_Coupled):
    """Front and rear axles interconnected: 1K1, 2K2 and the coupling 1K2 = 2K1."""

    front: Axle = Field(description="Front axle (index 1): stiffness 1K1")
    rear: Axle = Field(description="Rear axle (index 2): stiffness 2K2")


class ConventionalModalSuspension(_Conventional):
    """Independent front and rear axles, for the dynamics: geometry optional."""

    front: ModalAxle = Field(description="Front axle (index 1)")
    rear: ModalAxle = Field(description="Rear axle (index 2)")


class CoupledModalSuspension(_Coupled):
    """Interconnected front and rear axles, for the dynamics: geometry optional."""

    front: ModalAxle = Field(description="Front axle (index 1): stiffness 1K1")
    rear: ModalAxle = Field(description="Rear axle (index 2): stiffness 2K2")


#: The suspension, a union discriminated by ``type``.
Suspension = Annotated[ConventionalSuspension | CoupledSuspension,
                       Field(discriminator="type")]
#: The suspension of a dynamics request, a union discriminated by ``type``.
ModalSuspension = Annotated[ConventionalModalSuspension | CoupledModalSuspension,
                            Field(discriminator="type")]


class Longitudinal(StrictModel):
    """The longitudinal ground force and its front-rear distribution."""

    force: float | None = Field(
        None, description="Total longitudinal ground force Fx = Fx1 + Fx2, negative when "
                          "braking [N]")
    acceleration_g: float | None = Field(
        None, description="Longitudinal acceleration instead of force, Fx = acceleration_g "
                          "W; negative when braking; needs weight or mass [g]")
    force_ratio: float | None = Field(
        None, ge=0, description="Force ratio lambda = Fx1/Fx2, front over rear (the paper's "
                                "Table 2 definition) [-]")
    front_fraction: float | None = Field(
        None, ge=0, le=1, description="Front share of the force, Fx1/Fx, in [0, 1] [-]")
    front_force: float | None = Field(
        None, description="Front axle force Fx1, with rear_force, instead of force and a "
                          "distribution [N]")
    rear_force: float | None = Field(
        None, description="Rear axle force Fx2, with front_force [N]")

    @model_validator(mode="after")
    def _one_form(self):
        axle_forces = _given(self, "front_force", "rear_force")
        if axle_forces:
            if len(axle_forces) == 1:
                raise ValueError("give front_force and rear_force together")
            extra = _given(self, "force", "acceleration_g", "force_ratio", "front_fraction")
            if extra:
                raise ValueError(
                    f"front_force and rear_force replace {', '.join(extra)}: give one form")
            return self
        _exactly_one(self, ("force", "acceleration_g"), "the longitudinal force")
        _exactly_one(self, ("force_ratio", "front_fraction"), "the force distribution "
                     "(or give front_force and rear_force)")
        return self


class SteadyStateRequest(StrictModel):
    """A vehicle, its suspension and a constant longitudinal force."""

    vehicle: Vehicle
    suspension: Suspension
    longitudinal: Longitudinal

    @model_validator(mode="after")
    def _acceleration_needs_weight(self):
        if (self.longitudinal.acceleration_g is not None
                and self.vehicle.weight is None and self.vehicle.mass is None):
            raise ValueError("longitudinal.acceleration_g needs vehicle.weight or vehicle.mass")
        return self


class BatchRequest(StrictModel):
    """Many steady-state requests at once."""

    items: list[SteadyStateRequest] = Field(
        description="Steady-state requests; answered in the same order")


class ModesRequest(StrictModel):
    """A vehicle and its suspension, for the vibration modes.

    Mass (or weight) and pitch_inertia are required; absent damping is 0; any
    suspension geometry is accepted and not used.
    """

    vehicle: Vehicle
    suspension: ModalSuspension
