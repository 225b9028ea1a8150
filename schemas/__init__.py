"""Pydantic v2 models of the public contract: requests, results, problems."""

from .problems import ErrorItem, Problem
from .requests import (
    Axle, BatchRequest, InstantCentre, Longitudinal, ModalAxle, ModalSuspension,
    SteadyStateRequest, Suspension, Vehicle,
)
from .results import (
    AxleResult, BatchResponse, Effectiveness, PitchComponents, Preset, SteadyStateResponse,
)

__all__ = [
    "Axle", "AxleResult", "BatchRequest", "BatchResponse", "Effectiveness", "ErrorItem",
    "InstantCentre", "Longitudinal", "ModalAxle", "ModalSuspension", "PitchComponents",
    "Preset", "Problem", "SteadyStateRequest", "SteadyStateResponse", "Suspension", "Vehicle",
]
