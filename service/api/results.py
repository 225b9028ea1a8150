"""Model results to the response layout of the contract (plain dicts, JSON-ready)."""

from __future__ import annotations

import math

import numpy as np

__all__ = ["steady_state_response", "steady_state_responses"]


def _nullable(value: float) -> float | None:
    return None if math.isnan(value) else value


def steady_state_response(inputs: dict, result: dict) -> dict:
    """The ``/v1/steady-state`` response of one point (floats in ``inputs`` and ``result``)."""
    pitch = result["pitch"]
    return {
        "bounce": result["bounce"],
        "pitch": pitch,
        "pitch_deg": math.degrees(pitch),
        "longitudinal_force": inputs["front_force"] + inputs["rear_force"],
        "pitch_components": {
            "load_transfer": result["theta0"],
            "front_geometry": result["theta1"],
            "rear_geometry": result["theta2"],
        },
        "effectiveness": {
            "front_percent": _nullable(result["front_effectiveness"]),
            "rear_percent": _nullable(result["rear_effectiveness"]),
        },
        "front": {
            "longitudinal_force": inputs["front_force"],
            "derivative": inputs["front_derivative"],
            "vertical_force": result["front_vertical_force"],
            "deflection": result["front_deflection"],
            "anti_percent": _nullable(result["front_anti_percent"]),
        },
        "rear": {
            "longitudinal_force": inputs["rear_force"],
            "derivative": inputs["rear_derivative"],
            "vertical_force": result["rear_vertical_force"],
            "deflection": result["rear_deflection"],
            "anti_percent": _nullable(result["rear_anti_percent"]),
        },
    }


def steady_state_responses(inputs: dict, result: dict, size: int) -> list[dict]:
    """One response per point of column arrays ``inputs`` and ``result``."""
    def column(value):
        return np.broadcast_to(value, (size,)).tolist()

    inputs_cols = {key: column(value) for key, value in inputs.items()}
    result_cols = {key: column(value) for key, value in result.items()}
    return [
        steady_state_response({k: v[i] for k, v in inputs_cols.items()},
                              {k: v[i] for k, v in result_cols.items()})
        for i in range(size)
    ]
