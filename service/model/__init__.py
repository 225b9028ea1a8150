"""The physics of the service: pure functions on floats or numpy arrays.

Nothing here imports FastAPI or Pydantic: ``attitude`` (steady state),
``geometry`` (suspension derivatives from instant centres), ``inputs`` (request
data to model parameters), ``paper`` (the published data).
"""

from .attitude import STANDARD_GRAVITY, ModelInputError, steady_state
from .inputs import steady_state_inputs

__all__ = ["STANDARD_GRAVITY", "ModelInputError", "steady_state", "steady_state_inputs"]
