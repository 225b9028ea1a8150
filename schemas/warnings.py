"""Warnings of an answer: plausible input, but probably not meant (API.md "Warnings")."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field

__all__ = ["WarningCode", "ResultWarning", "Warnings"]

#: What a warning is about: ``units`` (a number outside its unit's plausible range),
#: ``anti_over_100`` (more than 100 % anti at an axle), ``rigid_tyres`` (a ride or
#: time response of the 2-DOF body, no unsprung masses given), ``wheel_near_lift_off``
#: (a wheel load under 10 % of its static load).
WarningCode = Literal["units", "anti_over_100", "rigid_tyres", "wheel_near_lift_off"]


class ResultWarning(BaseModel):
    """Something in the request or the answer that is plausible but probably not meant;
    the answer stands."""

    model_config = ConfigDict(defer_build=True)

    code: WarningCode = Field(
        description="'units': a travel or deflection over 0.3 m, a stiffness under 1 000 "
                    "N/m or a mass over 100 t (mm or N/mm typed as SI?); 'anti_over_100': "
                    "more than 100 % anti at an axle (the body rises there under braking); "
                    "'rigid_tyres': a ride or time response of the 2-DOF body on rigid "
                    "tyres, as no unsprung masses were given; 'wheel_near_lift_off': a "
                    "wheel load under 10 % of its static load")
    message: str = Field(description="What was found, in words")
    loc: list[str | int] = Field(
        description="The field it concerns, as a problem's loc: from 'body' for a request "
                    "field, from 'response' for a number of the answer")


#: The type of an answer's ``warnings`` field (default None: absent when there is
#: nothing to say).
Warnings = Annotated[list[ResultWarning] | None, Field(
    description="Warnings about the request or the answer (absent when none); the answer "
                "stands")]
