"""One registry of the steady state's output quantities: path, unit, description.

Each :class:`Quantity` names an output by its dotted path in the response
(``"front.deflection"``), with its unit, its description, whether it is null where
undefined (NaN in the model) and how to compute it from the model's parameters and
results. Everything that lists outputs derives from :data:`STEADY_STATE`: the
response models (``schemas/results.py``), the sweep outputs (an enum in OpenAPI),
the CSV headers and column answers, the plot labels and the benchmark. A new output
is one entry here.

Getters take ``(vehicle, load, result)``: the :class:`~service.model.params.Vehicle`,
the :class:`~service.model.params.Load` and the result dict of
:func:`service.model.attitude.steady_state`; they are plain arithmetic, so they
return floats for one point and arrays for many. This module imports nothing, so
that the schemas can read it without loading the physics.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, TypeAlias

if TYPE_CHECKING:
    from .params import Load, Vehicle

#: A quantity's getter: ``get(vehicle, load, result)``, result the model's dict.
Getter: TypeAlias = "Callable[[Vehicle, Load, Mapping[str, Any]], Any]"
#: A per-axle getter: ``get(vehicle, load, result, axle)``.
AxleGetter: TypeAlias = "Callable[[Vehicle, Load, Mapping[str, Any], str], Any]"

__all__ = ["Quantity", "Group", "AXLES", "STEADY_STATE", "GROUPS", "OUTPUTS", "NULLABLE",
           "TRACTION", "TRACTION_OUTPUTS", "by_path", "needs_split", "label", "MAX_BAND_FREQUENCY",
           "AnalysisQuantity", "ANALYSES", "ANALYSIS_OUTPUTS", "ALL_OUTPUTS", "SEAT_OUTPUT",
           "analysis_of", "unit_of"]

#: The axles, in response order.
AXLES = ("front", "rear")

#: Highest frequency of a ride's frequencies and band [Hz] (the model's check and the
#: schema's bound).
MAX_BAND_FREQUENCY = 200.0

_DEG = 180.0 / math.pi


@dataclass(frozen=True)
class Quantity:
    """One output: dotted response path, unit, description and getter."""

    path: str
    unit: str
    description: str
    get: Getter
    nullable: bool = False       #: null in a response where NaN (undefined)
    #: needs the symmetric split of a nonlinear car's pitch (solves of its own)
    split: bool = False

    @property
    def field_description(self) -> str:
        """The description with its unit in brackets, as every schema field has."""
        return f"{self.description} [{self.unit}]"


@dataclass(frozen=True)
class Group:
    """A nested object of the response: its schema name and description."""

    model: str
    description: str


def _key(key: str) -> Getter:
    """A getter of the model's result ``key``."""
    return lambda v, l, r: r[key]


def _axle(name: str, unit: str, description: str, get: AxleGetter | None = None,
          nullable: bool = False) -> tuple[Quantity, ...]:
    """The quantity ``name`` of each axle: ``get(vehicle, load, result, axle)``, or by
    default the model's result ``<axle>_<name>``."""
    def getter(axle: str) -> Getter:
        if get is None:
            return _key(f"{axle}_{name}")
        return lambda v, l, r: get(v, l, r, axle)

    return tuple(Quantity(f"{axle}.{name}", unit, description, getter(axle), nullable)
                 for axle in AXLES)


def _per_axle(*quantities: tuple[Quantity, ...]) -> tuple[Quantity, ...]:
    """Reorder per-axle tuples so that each axle's quantities stay together."""
    return tuple(q for index in range(len(AXLES)) for pair in quantities for q in (pair[index],))


def _axle_force(v: Vehicle, l: Load, r: Mapping[str, Any], axle: str) -> Any:
    return l.front_force if axle == "front" else l.rear_force


def _aero_load(v: Vehicle, l: Load, r: Mapping[str, Any], axle: str) -> Any:
    return getattr(l, f"{axle}_aero_load", 0.0)


def _derivative(v: Vehicle, l: Load, r: Mapping[str, Any], axle: str) -> Any:
    key = f"{axle}_derivative"           # at the solution, when it varies with travel
    return r[key] if key in r else getattr(v, axle).geometry.value


#: The steady-state outputs, in response order.
STEADY_STATE: tuple[Quantity, ...] = (
    Quantity("bounce", "m", "Steady-state bounce Z_ss, down positive",
             _key("bounce")),
    Quantity("pitch", "rad", "Steady-state pitch theta_ss, nose-up positive",
             _key("pitch")),
    Quantity("pitch_deg", "deg", "Steady-state pitch theta_ss",
             lambda v, l, r: r["pitch"] * _DEG),
    Quantity("longitudinal_force", "N", "Total longitudinal ground force Fx, negative braking",
             lambda v, l, r: l.front_force + l.rear_force),
    Quantity("drag_force", "N",
             "Aerodynamic drag D = rho CdA v^2/2, acting rearward at drag_height; 0 without "
             "aero", lambda v, l, r: getattr(l, "drag_force", 0.0)),
    Quantity("pitch_components.load_transfer", "rad",
             "theta0, pitch of the load transfer alone, nose-up positive",
             _key("theta0"), split=True),
    Quantity("pitch_components.front_geometry", "rad",
             "theta1, pitch due to the front suspension derivative",
             _key("theta1"), split=True),
    Quantity("pitch_components.rear_geometry", "rad",
             "theta2, pitch due to the rear suspension derivative",
             _key("theta2"), split=True),
    Quantity("gradients.pitch_deg_per_g", "deg/g",
             "Pitch gradient, the secant pitch_deg/(Fx/W); null when W is unknown or Fx = 0",
             lambda v, l, r: r["pitch_gradient"] * _DEG, nullable=True),
    Quantity("gradients.bounce_per_g", "m/g",
             "Bounce gradient, the secant bounce/(Fx/W); null when W is unknown or Fx = 0",
             _key("bounce_gradient"), nullable=True),
    Quantity("effectiveness.front_percent", "%", "theta1/theta0*100; null when theta0 = 0",
             _key("front_effectiveness"), nullable=True, split=True),
    Quantity("effectiveness.rear_percent", "%", "theta2/theta0*100; null when theta0 = 0",
             _key("rear_effectiveness"), nullable=True, split=True),
    *_per_axle(
        _axle("longitudinal_force", "N",
              "Longitudinal ground force of the axle, Fx1 or Fx2, negative braking",
              _axle_force),
        _axle("derivative", "-", "Suspension derivative dX/dZ the model used for this axle",
              _derivative),
        _axle("vertical_force", "N",
              "Vertical force on the axle's suspension from geometry and load transfer, "
              "compression positive"),
        _axle("deflection", "m",
              "Steady-state suspension deflection, compression positive"),
        _axle("anti_percent", "%",
              "Share of the axle's load-transfer deflection its geometry cancels "
              "(anti-dive, anti-lift or anti-squat); null when Fx = 0", nullable=True),
        _axle("tyre_deflection", "m",
              "Steady-state tyre deflection, compression positive; 0 for a rigid tyre"),
        _axle("load_change", "N",
              "Tyre load change from the level static load, more load positive: -Fx h/L "
              "front, +Fx h/L rear on a level road in still air; with grade and aero dW1, "
              "dW2 of the pitch plane (docs/PITCH_PLANE.md)"),
        _axle("stop_force", "N",
              "Force in the bump stop (> 0) or the rebound stop (< 0); 0 when clear"),
        _axle("wheel_load", "N",
              "Vertical load on the axle's tyres, static W b/L or W a/L plus the load "
              "change; null when neither weight nor mass is given", nullable=True),
        _axle("aero_load", "N",
              "Aerodynamic lift on the body at the axle, L_i = rho ClA_i v^2/2, up "
              "positive (negative: downforce); 0 without aero", _aero_load),
    ),
)

#: The traction answer's numbers (with ``traction`` in the request only), by path;
#: ``traction.limited_by`` is a code here (0 front, 1 rear, 2 both), a word in a response.
TRACTION: tuple[Quantity, ...] = (
    Quantity("traction.max_acceleration_g", "g",
             "Largest acceleration along the road the tyres can transmit on the adhesion",
             _key("traction_max_acceleration_g")),
    Quantity("traction.limited_by", "-",
             "The axle whose adhesion limits the acceleration: 'front', 'rear' or 'both' "
             "(0, 1, 2 in columns)", _key("traction_limited_by")),
    Quantity("traction.utilisation.front", "-",
             "Front adhesion utilisation Fx1/N1 at the requested force",
             _key("front_utilisation"), nullable=True),
    Quantity("traction.utilisation.rear", "-",
             "Rear adhesion utilisation Fx2/N2 at the requested force",
             _key("rear_utilisation"), nullable=True),
    Quantity("traction.wheelspin", "-",
             "Whether a driven axle needs more than the adhesion: the requested acceleration "
             "is past the limit (1 or 0 in columns)", _key("traction_wheelspin")),
)
#: The traction outputs by path, as sweeps and columns name them.
TRACTION_OUTPUTS: tuple[str, ...] = tuple(q.path for q in TRACTION)

#: The nested objects of the response, by path.
GROUPS: dict[str, Group] = {
    "pitch_components": Group("PitchComponents",
                              "The breakdown theta_ss = theta0 + theta1 + theta2 "
                              "(eq. (13), (22))."),
    "effectiveness": Group("Effectiveness",
                           "Relative effectiveness of the geometry (eqs. (14), (15), (23), "
                           "(24), corrected)."),
    "gradients": Group("Gradients",
                       "Pitch and bounce per g of longitudinal acceleration (secants)."),
    "front": Group("AxleResult", "One axle's forces, deflections, anti percentage and "
                                 "wheel load."),
    "rear": Group("AxleResult", "One axle's forces, deflections, anti percentage and "
                                "wheel load."),
}

#: Every output by dotted response path, in response order.
OUTPUTS: tuple[str, ...] = tuple(q.path for q in STEADY_STATE)
#: The outputs that are null where undefined.
NULLABLE: frozenset[str] = frozenset(q.path for q in STEADY_STATE if q.nullable)

_BY_PATH = {q.path: q for q in (*STEADY_STATE, *TRACTION)}


def by_path(path: str) -> Quantity:
    """The quantity at ``path`` (KeyError if none)."""
    return _BY_PATH[path]


def needs_split(paths: Any) -> bool:
    """Whether any of the outputs ``paths`` (None: all) needs the symmetric split of a
    nonlinear car's pitch (``steady_state(..., split=...)``)."""
    return paths is None or any(_BY_PATH[p].split for p in paths if p in _BY_PATH)


def label(path: str) -> str:
    """A plot label: the path with its unit, ``"pitch_deg [deg]"``."""
    return f"{path} [{unit_of(path)}]"


# --- the other analyses' outputs: a design point's modes, ride and braking ----------------

@dataclass(frozen=True)
class AnalysisQuantity:
    """An output of another analysis than the steady state, named
    ``<analysis>.<path of a scalar in that analysis' own answer>``.

    ``key`` is that path inside the analysis' answer (for modes, ``<mode>.<field>`` with
    the mode by its name, or ``ride.<field>``); ``nullable`` where the answer may hold
    null (a 4-DOF-only field of a 2-DOF car).
    """

    analysis: str
    key: str
    unit: str
    description: str
    nullable: bool = False

    @property
    def path(self) -> str:
        return f"{self.analysis}.{self.key}"

    @property
    def field_description(self) -> str:
        return f"{self.description} [{self.unit}]"


#: The analyses a design point may run besides the steady state.
ANALYSES = ("modes", "ride", "braking")

_MODE_NAMES = ("bounce", "pitch", "front_wheel_hop", "rear_wheel_hop")
_MODE_FIELDS = (("natural_frequency", "Hz", "Undamped natural frequency of the {} mode"),
                ("damped_frequency", "Hz", "Damped frequency |Im(s)|/(2 pi) of the {} mode"),
                ("damping_ratio", "-", "Damping ratio -Re(s)/|s| of the {} mode"),
                ("node", "m", "Centre of oscillation of the {} mode, forward of the c.g. "
                              "positive; null for a pure bounce"))
_MODAL_RIDE = (("front_frequency", "Hz", "Front uncoupled ride frequency", False),
               ("rear_frequency", "Hz", "Rear uncoupled ride frequency", False),
               ("pitch_to_bounce_ratio", "-", "Pitch mode over bounce mode frequency", False),
               ("dynamic_index", "-", "Dynamic index I_y/(M a b)", False),
               ("front_ride_rate", "N/m", "Front ride rate K Kt/(K + Kt); 4-DOF only", True),
               ("rear_ride_rate", "N/m", "Rear ride rate K Kt/(K + Kt); 4-DOF only", True),
               ("front_hop_frequency", "Hz", "Front wheel-hop frequency; 4-DOF only", True),
               ("rear_hop_frequency", "Hz", "Rear wheel-hop frequency; 4-DOF only", True))
_RIDE_RMS = (("bounce_acceleration", "m/s^2", "Rms bounce acceleration over the band", False),
             ("pitch_acceleration", "rad/s^2", "Rms pitch acceleration over the band", False),
             ("front_suspension_travel", "m", "Rms front suspension travel", False),
             ("rear_suspension_travel", "m", "Rms rear suspension travel", False),
             ("front_tyre_load", "N", "Rms front dynamic tyre load; 4-DOF only", True),
             ("rear_tyre_load", "N", "Rms rear dynamic tyre load; 4-DOF only", True),
             ("front_load_ratio", "-", "Rms front tyre load over the static load; 4-DOF only",
              True),
             ("rear_load_ratio", "-", "Rms rear tyre load over the static load; 4-DOF only",
              True))

#: Every output of the other analyses with a fixed name, in analysis order (the seats'
#: comfort, named by the request's seats, is :data:`SEAT_OUTPUT`).
ANALYSIS_OUTPUTS: tuple[AnalysisQuantity, ...] = (
    *(AnalysisQuantity("modes", f"{mode}.{name}", unit, text.format(mode.replace("_", " ")),
                       nullable=name == "node" or "hop" in mode)
      for mode in _MODE_NAMES for name, unit, text in _MODE_FIELDS),
    *(AnalysisQuantity("modes", f"ride.{name}", unit, text, nullable)
      for name, unit, text, nullable in _MODAL_RIDE),
    AnalysisQuantity("ride", "comfort.total", "m/s^2",
                     "ISO 2631-1 vibration total value at the c.g., "
                     "sqrt(vertical^2 + (0.4 pitch)^2)"),
    AnalysisQuantity("ride", "comfort.vertical", "m/s^2", "Wk-weighted rms vertical "
                                                          "acceleration at the c.g."),
    AnalysisQuantity("ride", "comfort.pitch", "rad/s^2", "We-weighted rms pitch acceleration"),
    *(AnalysisQuantity("ride", f"rms.{name}", unit, text, nullable)
      for name, unit, text, nullable in _RIDE_RMS),
    AnalysisQuantity("braking", "critical_deceleration", "g",
                     "Critical braking rate z* at which both axles lock; null when none"
                     , nullable=True),
    AnalysisQuantity("braking", "efficiency", "-",
                     "Braking efficiency z/max(f1, f2) at the design's own braking rate"),
    AnalysisQuantity("braking", "adhesion_utilisation.front", "-",
                     "Front adhesion utilisation f1 at the design's own braking rate"),
    AnalysisQuantity("braking", "adhesion_utilisation.rear", "-",
                     "Rear adhesion utilisation f2 at the design's own braking rate"),
    AnalysisQuantity("braking", "max_deceleration", "g",
                     "Largest braking rate on the road of braking.adhesion"),
    AnalysisQuantity("braking", "regulation.passes", "-",
                     "1 when the distribution passes UN ECE R13 (braking.category), else 0"),
)

_SEAT_FIELDS = {"total": ("m/s^2", "ISO 2631-1 vibration total value at the seat"),
                "vertical": ("m/s^2", "Wk-weighted rms vertical acceleration at the seat")}
#: The pattern of a seat's comfort output, ``ride.comfort.seats.<name>.total|vertical``.
SEAT_OUTPUT = r"^ride\.comfort\.seats\.[^.]+\.(total|vertical)$"

_ANALYSIS_BY_PATH = {q.path: q for q in ANALYSIS_OUTPUTS}

#: Every output with a fixed name: the steady state's, then the other analyses'.
ALL_OUTPUTS: tuple[str, ...] = OUTPUTS + TRACTION_OUTPUTS + tuple(_ANALYSIS_BY_PATH)


def _seat(path: str) -> AnalysisQuantity | None:
    parts = path.split(".")
    if len(parts) == 5 and parts[:3] == ["ride", "comfort", "seats"] and parts[4] in _SEAT_FIELDS:
        unit, text = _SEAT_FIELDS[parts[4]]
        return AnalysisQuantity("ride", ".".join(parts[1:]), unit, f"{text} {parts[3]!r}")
    return None


def analysis_of(path: str) -> AnalysisQuantity | None:
    """The quantity of another analysis at ``path``; None for a steady-state output
    (KeyError when ``path`` is neither)."""
    if path in _BY_PATH:
        return None
    found = _ANALYSIS_BY_PATH.get(path) or _seat(path)
    if found is None:
        raise KeyError(path)
    return found


def unit_of(path: str) -> str:
    """The unit of any output."""
    found = analysis_of(path)
    return by_path(path).unit if found is None else found.unit
