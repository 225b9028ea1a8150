"""Response bodies of the public contract (``shared/API.md``)."""

from __future__ import annotations

from pydantic import BaseModel, Field

__all__ = [
    "PitchComponents", "Effectiveness", "AxleResult", "SteadyStateResponse",
    "BatchResponse", "Preset",
]


class PitchComponents(BaseModel):
    """The breakdown theta_ss = theta0 + theta1 + theta2 (eq. (13), (22))."""

    load_transfer: float = Field(
        description="theta0, pitch of the load transfer alone, nose-up positive [rad]")
    front_geometry: float = Field(
        description="theta1, pitch due to the front suspension derivative [rad]")
    rear_geometry: float = Field(
        description="theta2, pitch due to the rear suspension derivative [rad]")


class Effectiveness(BaseModel):
    """Relative effectiveness of the geometry (eqs. (14), (15), (23), (24), corrected)."""

    front_percent: float | None = Field(
        description="theta1/theta0*100; null when theta0 = 0 [%]")
    rear_percent: float | None = Field(
        description="theta2/theta0*100; null when theta0 = 0 [%]")


class AxleResult(BaseModel):
    """One axle's forces, deflection and anti percentage."""

    longitudinal_force: float = Field(
        description="Longitudinal ground force of the axle, Fx1 or Fx2, negative braking [N]")
    derivative: float = Field(
        description="Suspension derivative dX/dZ the model used for this axle [-]")
    vertical_force: float = Field(
        description="Vertical force on the axle's suspension from geometry and load "
                    "transfer, compression positive [N]")
    deflection: float = Field(
        description="Steady-state suspension deflection, compression positive [m]")
    anti_percent: float | None = Field(
        description="Share of the axle's load-transfer deflection its geometry cancels "
                    "(anti-dive, anti-lift or anti-squat); null when Fx = 0 [%]")


class SteadyStateResponse(BaseModel):
    """Steady-state attitude and its breakdown."""

    bounce: float = Field(description="Steady-state bounce Z_ss, down positive [m]")
    pitch: float = Field(description="Steady-state pitch theta_ss, nose-up positive [rad]")
    pitch_deg: float = Field(description="Steady-state pitch theta_ss [deg]")
    longitudinal_force: float = Field(
        description="Total longitudinal ground force Fx, negative braking [N]")
    pitch_components: PitchComponents
    effectiveness: Effectiveness
    front: AxleResult
    rear: AxleResult


class BatchResponse(BaseModel):
    """Steady-state results in the order of the request's items."""

    results: list[SteadyStateResponse]


class Preset(BaseModel):
    """A published vehicle as a ready-to-post steady-state request."""

    id: str = Field(description="Preset id")
    title: str = Field(description="Short title")
    description: str = Field(description="What the preset is and where it comes from")
    request: dict = Field(description="Steady-state request body, ready to POST")
