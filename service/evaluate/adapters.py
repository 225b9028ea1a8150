"""From a validated request to the model's parameters: the only code that knows the
request's shape.

The request's data are nested dicts (``model_dump``); any number may be a numpy
array instead (a sweep axis, a column of a column request), and the parameter
objects then hold arrays: the model broadcasts. Model errors name parameters
(:mod:`service.model.params`); :func:`loc_of` maps them back to the request field
that a problem's ``loc`` names.
"""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING, Any

from service.lazy import numpy as np
from service.model.attitude import longitudinal_force
from service.model.errors import ModelInputError
from service.model.geometry import (
    OUTBOARD,
    Constant,
    Geometry,
    derivative_from_anti,
    derivative_from_svic,
)
from service.model.geometry import Curve as GeometryCurve
from service.model.params import STANDARD_GRAVITY, Axle, Body, Load, Vehicle, split_force
from service.model.pitchplane import (
    AIR_DENSITY,
    DRIVES,
    RoadLoad,
    aero_forces,
    grade_angle,
    road_load,
)
from service.model.response import road_displacements
from service.model.road import (
    DEFAULT_WAVINESS,
    check_table,
    class_roughness,
    cosine_bump,
    random_profile,
    tabulated_profile,
)
from service.model.springs import Curve, Linear, Spring, Stop, WithStops

if TYPE_CHECKING:
    from service.model.values import Value

__all__ = ["body_params", "vehicle_params", "load_params", "steady_state_params", "dynamics_params",
           "ride_params", "rough_road", "response_load", "force_profile", "road_displacement",
           "loc_of", "MODAL_PATTERNS", "interconnection_matrix", "pitch_plane", "has_track"]

def _request_fields() -> dict[str, tuple[Any, ...]]:
    """The location (``loc`` without ``"body"``) of every field of every request model
    that the adapters read, by its dotted name: derived from the schemas, so that a new
    field is found without a declaration here."""
    from schemas import ModesRequest, SteadyStateRequest, TimeResponseRequest
    from schemas.braking import BrakingRequest
    from schemas.fields import nested_models
    from schemas.ride import RideRequest

    fields: dict[str, tuple[Any, ...]] = {}

    def walk(model: Any, prefix: tuple[Any, ...]) -> None:
        for name, field in model.model_fields.items():
            loc = (*prefix, field.alias or name)
            fields.setdefault(".".join(loc), loc)
            for inner in nested_models(field):
                walk(inner, loc)

    for model in (SteadyStateRequest, ModesRequest, RideRequest, TimeResponseRequest,
                  BrakingRequest):
        walk(model, ())
    return fields


#: Every request field by its dotted name (see :func:`_request_fields`).
_FIELDS = _request_fields()
#: Model parameters named otherwise than their request field (the request's name of a
#: parameter's leading part); an axle's parameters are under "suspension".
_RENAMED = {"body": "vehicle", "load": "longitudinal",
            "coupling_stiffness": "suspension.coupling_stiffness",
            "interconnection": "suspension.interconnection"}
#: Model parameters whose error is about a group of request fields, or a field of
#: another name: located here, not by the schemas.
_LOCS = {
    "": (),
    "body.mass": ("vehicle",),            # weight or mass
    "body.pitch_inertia": ("vehicle",),   # with the mass
    "vehicle.mass": ("vehicle",),
    "front.spring": ("suspension", "front", "stiffness"),
    "rear.spring": ("suspension", "rear", "stiffness"),
    "front.geometry": ("suspension", "front"),   # derivative, instant centre or curve
    "rear.geometry": ("suspension", "rear"),
    "front.track": ("vehicle", "track", "front"),   # the axle's track: the vehicle's field
    "rear.track": ("vehicle", "track", "rear"),
    "track": ("vehicle", "track"),
    "vehicle.track": ("vehicle", "track"),
    "load.front_lateral_force": ("lateral",),      # Fy1, Fy2: the split of lateral
    "load.rear_lateral_force": ("lateral",),
    "load.lateral_force": ("lateral",),
}
#: Parameters that a request gives as a list: their errors name the element.
_LISTS = {"adhesion": ("adhesion",)}


def loc_of(parameter: str, index: int | None = None) -> tuple[Any, ...]:
    """The request path (``loc`` without ``"body"``) of a model parameter; for a list,
    of its element ``index``: the request field of the same dotted name (after
    :data:`_RENAMED`), else its nearest enclosing field, else the body."""
    if parameter in _LISTS:
        return (*_LISTS[parameter], *(() if index is None else (index,)))
    if parameter in _LOCS:
        return _LOCS[parameter]
    head, dot, rest = parameter.partition(".")
    if head in ("front", "rear"):
        head = f"suspension.{head}"
    head = _RENAMED.get(head, head)
    parts = f"{head}{dot}{rest}".split(".")
    while parts:
        loc = _FIELDS.get(".".join(parts))
        if loc is not None:
            return loc
        parts.pop()
    return ()


def _given(value: Any, default: Any) -> Any:
    """``value``, or ``default`` where the request leaves it out (None)."""
    return default if value is None else value


def _geometry(axle: str, data: dict[str, Any], request: dict[str, Any]) -> Geometry:
    anti = data.get("anti_percent")
    if anti is not None:
        if request.get("longitudinal") is None:
            return Constant(0.0)        # the dynamics do not use the geometry
        load, vehicle = load_params(request), request["vehicle"]
        return Constant(derivative_from_anti(
            axle, anti, getattr(load, f"{axle}_force"), load.front_force + load.rear_force,
            vehicle["cg_height"], vehicle["a"] + vehicle["b"]))
    curve = data.get("derivative_curve")
    if curve is not None:
        return GeometryCurve(curve["deflection"], curve["derivative"])
    derivative = data.get("derivative")
    if derivative is None:
        centre = data["instant_centre"]
        derivative = derivative_from_svic(axle, centre["distance"], centre["height"],
                                          _given(data.get("torque_reaction"), OUTBOARD),
                                          data.get("wheel_radius"))
    return Constant(derivative)


def _stop(data: dict[str, Any] | None) -> Stop | None:
    return None if data is None else Stop(data["clearance"], data["stiffness"])


def _spring(data: dict[str, Any]) -> Spring:
    curve = data.get("spring_curve")
    spring = Linear(data["stiffness"]) if curve is None else Curve(curve["deflection"],
                                                                   curve["force"])
    bump, rebound = _stop(data.get("bump_stop")), _stop(data.get("rebound_stop"))
    if bump is None and rebound is None:
        return spring
    return WithStops(spring, bump, rebound)


#: The axle's parameters of the whole car only: the track (the request's
#: ``vehicle.track``), the bar and the roll centre.
_WHOLE_CAR_AXLE = ("track", "anti_roll_bar", "roll_centre_height")
#: The axle's parameters that a request gives by the same name, as plain numbers.
_PLAIN_AXLE = tuple(f.name for f in dataclasses.fields(Axle)
                    if f.name not in ("spring", "geometry", *_WHOLE_CAR_AXLE))
#: Those of a whole car's axle: with the bar and the roll centre.
_WHOLE_CAR_PLAIN = (*_PLAIN_AXLE, *_WHOLE_CAR_AXLE[1:])

#: The deflection patterns of a modal interconnection, signs per corner FL FR RL RR
#: (API.md "v1.3 additions: the whole car").
MODAL_PATTERNS: dict[str, tuple[float, float, float, float]] = {
    "heave": (1.0, 1.0, 1.0, 1.0), "pitch": (1.0, 1.0, -1.0, -1.0),
    "roll": (-1.0, 1.0, -1.0, 1.0), "warp": (1.0, -1.0, -1.0, 1.0)}


def interconnection_matrix(interconnection: dict[str, Any]) -> Any:
    """The corner stiffness matrix [N/m] of a request's ``suspension.interconnection``:
    ``(1/4) sum_m k_m psi_m psi_m^T`` of the modal rates (shape ``(*points, 4, 4)``
    when a rate is an array), or the ``corner_stiffness`` given."""
    modal = interconnection.get("modal")
    if modal is None:
        return np.asarray(interconnection["corner_stiffness"], dtype=float)
    total: Any = np.zeros((4, 4))
    for name, signs in MODAL_PATTERNS.items():
        rate = np.asarray(_given(modal.get(name), 0.0), dtype=float)
        psi = np.asarray(signs)
        total = total + rate[..., None, None] * (np.outer(psi, psi) / 4.0)
    return total


def has_track(data: dict[str, Any]) -> bool:
    """Whether a request's vehicle has a track (the whole car)."""
    vehicle = data.get("vehicle")
    return isinstance(vehicle, dict) and vehicle.get("track") is not None


def _check_whole_car(data: dict[str, Any]) -> None:
    """``lateral`` and ``suspension.interconnection`` are of the whole car: refused
    without ``vehicle.track``."""
    if has_track(data):
        return
    if data.get("lateral") is not None:
        raise ModelInputError("lateral needs vehicle.track: a lateral force is answered "
                              "by the whole car (four corners)", parameter="lateral")
    if data["suspension"].get("interconnection") is not None:
        raise ModelInputError("suspension.interconnection needs vehicle.track: it joins "
                              "the whole car's four corners", parameter="interconnection")


def pitch_plane(data: dict[str, Any]) -> dict[str, Any]:
    """A request's data as the pitch-plane car (the analyses that do not model the
    whole car yet): without the track and the interconnection; the bars and roll
    centres are unused there. ``lateral`` and an interconnection without a track are
    refused as by :func:`vehicle_params`."""
    _check_whole_car(data)
    vehicle = {k: v for k, v in data["vehicle"].items() if k != "track"}
    suspension = {k: v for k, v in data["suspension"].items() if k != "interconnection"}
    return {**data, "vehicle": vehicle, "suspension": suspension}


def _axle(axle: str, data: dict[str, Any], geometry: bool, request: dict[str, Any]) -> Axle:
    get = data.get
    has_geometry = (get("derivative") is not None or get("instant_centre") is not None
                    or get("derivative_curve") is not None or get("anti_percent") is not None)
    if geometry and not has_geometry:
        raise ModelInputError("give derivative or instant_centre (or derivative_curve or "
                              "anti_percent)", parameter=f"{axle}.geometry")
    track = request["vehicle"].get("track")
    plain = {name: value for name in (_PLAIN_AXLE if track is None else _WHOLE_CAR_PLAIN)
             if (value := get(name)) is not None}
    if track is not None:
        plain["track"] = track[axle]
    return Axle(_spring(data), _geometry(axle, data, request) if has_geometry else Constant(0.0),
                **plain)


def _mass(vehicle: dict[str, Any]) -> Value | None:
    mass: Value | None = None
    if vehicle.get("mass") is not None:
        mass = vehicle["mass"]
    elif vehicle.get("weight") is not None:
        mass = vehicle["weight"] / STANDARD_GRAVITY
    return mass


def body_params(vehicle: dict[str, Any]) -> Body:
    """The :class:`Body` of a request's ``vehicle``, its wheelbase checked."""
    body = Body(vehicle["a"], vehicle["b"], vehicle["cg_height"], _mass(vehicle),
                vehicle.get("pitch_inertia"))
    body.check(vehicle.get("wheelbase"))
    return body


def vehicle_params(data: dict[str, Any], geometry: bool = True) -> Vehicle:
    """The :class:`Vehicle` of a request's ``vehicle`` and ``suspension``, checked
    (wheelbase, positive definite suspension matrix); each axle's geometry required
    unless ``geometry`` is False (the modes and the ride do not use it: then an axle
    without one has derivative 0)."""
    _check_whole_car(data)
    vehicle, suspension = data["vehicle"], data["suspension"]
    interconnection = suspension.get("interconnection")
    result = Vehicle(
        body=Body(vehicle["a"], vehicle["b"], vehicle["cg_height"], _mass(vehicle),
                  vehicle.get("pitch_inertia")),
        front=_axle("front", suspension["front"], geometry, data),
        rear=_axle("rear", suspension["rear"], geometry, data),
        coupling_stiffness=_given(suspension.get("coupling_stiffness"), 0.0),
        interconnection=(None if interconnection is None
                         else interconnection_matrix(interconnection)),
    )
    result.check(vehicle.get("wheelbase"))
    return result


def load_params(data: dict[str, Any]) -> Load:
    """The :class:`Load` of a request's ``longitudinal`` (with its ``vehicle``); on a
    grade, with aero or with traction the :class:`RoadLoad` of :func:`road_load_params`."""
    longitudinal = _longitudinal_load(data)
    lateral = _lateral_forces(data)        # after the longitudinal load: its refusals first
    if isinstance(longitudinal, tuple):    # the usual load: built once, lateral forces in
        return Load(*longitudinal) if lateral is None else Load(*longitudinal, *lateral)
    if lateral is None:
        return longitudinal
    return dataclasses.replace(longitudinal, front_lateral_force=lateral[0],
                               rear_lateral_force=lateral[1])


def _longitudinal_load(data: dict[str, Any]) -> Load | tuple[Value, Value]:
    """The road load of a request, or the axle forces ``(Fx1, Fx2)`` of a level road."""
    if (_grade_percent(data) is not None or data.get("aero") is not None
            or data.get("traction") is not None):
        return road_load_params(data)
    longitudinal, vehicle = data["longitudinal"], data["vehicle"]
    if longitudinal.get("front_force") is not None:
        return longitudinal["front_force"], longitudinal["rear_force"]
    force = longitudinal.get("force")
    if force is None:
        force = longitudinal_force(longitudinal["acceleration_g"], weight=vehicle.get("weight"),
                                   mass=vehicle.get("mass"))
    return split_force(force, force_ratio=longitudinal.get("force_ratio"),
                       front_fraction=longitudinal.get("front_fraction"))


def _lateral_forces(data: dict[str, Any]) -> tuple[Value, Value] | None:
    """The axle forces ``(Fy1, Fy2)`` of a request's ``lateral`` (None without one):
    ``Fy`` given or ``acceleration_g W``, ``Fy1 = front_fraction Fy`` (default ``b/L``,
    the share of a steady turn), ``Fy2 = Fy - Fy1``."""
    lateral = data.get("lateral")
    if lateral is None:
        return None
    vehicle = data["vehicle"]
    force = lateral.get("force")
    if force is None:
        force = longitudinal_force(lateral["acceleration_g"], weight=vehicle.get("weight"),
                                   mass=vehicle.get("mass"))
    fraction = lateral.get("front_fraction")
    if fraction is None:
        fraction = vehicle["b"] / (vehicle["a"] + vehicle["b"])
    front = fraction * force
    return front, force - front


def _grade_percent(data: dict[str, Any]) -> float | None:
    """The steady-state road's grade [%], or None (no road, or a time response's road)."""
    road = data.get("road")
    return None if not isinstance(road, dict) else road.get("grade_percent")


def road_load_params(data: dict[str, Any]) -> RoadLoad:
    """The :class:`RoadLoad` of a request with ``road``, ``aero`` or ``traction``.

    ``longitudinal.acceleration_g`` is the acceleration along the road:
    ``X = W (acceleration_g + sin(alpha))`` and the tyre force ``Fx = X + D``;
    ``force`` or ``front_force``/``rear_force`` are the tyre forces (``X = Fx - D``).
    Front or rear drive put the whole tyre force on that axle; otherwise the
    distribution splits it.
    """
    longitudinal, vehicle = data["longitudinal"], data["vehicle"]
    body = Body(vehicle["a"], vehicle["b"], vehicle["cg_height"], _mass(vehicle))
    weight = _given(vehicle.get("weight"), body.weight)     # as given, not via the mass
    grade_percent, aero, traction = _grade_percent(data), data.get("aero"), data.get("traction")
    grade = 0.0 if grade_percent is None else grade_angle(grade_percent)
    drag: Value = 0.0
    front_lift: Value = 0.0
    rear_lift: Value = 0.0
    drag_height = 0.0
    if aero is not None:
        lift = _given(aero.get("lift_area"), {})
        drag, front_lift, rear_lift = aero_forces(
            aero["speed"], _given(aero.get("air_density"), AIR_DENSITY), aero["drag_area"],
            _given(lift.get("front"), 0.0), _given(lift.get("rear"), 0.0))
        drag_height = aero["drag_height"]
    drive = None if traction is None else traction["drive"]
    share: Any = DRIVES[drive] if drive is not None else None
    if longitudinal.get("front_force") is not None:
        forces = {"front_force": longitudinal["front_force"],
                  "rear_force": longitudinal["rear_force"]}
    else:
        if share is None:
            share = Load.split(1.0, force_ratio=longitudinal.get("force_ratio"),
                               front_fraction=longitudinal.get("front_fraction")).front_force
        forces = {"force": longitudinal.get("force"),
                  "acceleration_g": longitudinal.get("acceleration_g"), "front_share": share}
    return road_load(a=body.a, b=body.b, cg_height=body.cg_height, weight=weight, grade=grade,
                     drag_force=drag, drag_height=drag_height, front_lift=front_lift,
                     rear_lift=rear_lift,
                     adhesion=None if traction is None else traction["adhesion"],
                     drive_share=None if drive is None else DRIVES[drive], **forces)


def steady_state_params(data: dict[str, Any]) -> tuple[Vehicle, Load]:
    """Vehicle and load of a steady-state request."""
    return vehicle_params(data), load_params(data)


def dynamics_params(data: dict[str, Any], geometry: bool = True,
                    whole_car: bool = False) -> Vehicle:
    """The vehicle of a dynamics request: mass (or weight) and pitch inertia required,
    the geometry unless ``geometry`` is False (the modes, the ride). Tyres and unsprung
    masses are checked by the half car (:func:`service.model.systems.ride_system`) or
    the full car: unsprung masses on both axles or neither, tyre stiffness with them
    only. Unless ``whole_car`` (the modes and the ride of a car with a track), the
    pitch-plane car: the track and the interconnection left out."""
    vehicle = vehicle_params(data if whole_car else pitch_plane(data), geometry)
    if vehicle.body.mass is None or vehicle.body.pitch_inertia is None:
        raise ModelInputError("the dynamics need vehicle.pitch_inertia and vehicle.mass or "
                              "vehicle.weight", parameter="body.pitch_inertia")
    return vehicle


def rough_road(road: dict[str, Any]) -> dict[str, Any]:
    """``speed`` [m/s], ``road_class`` (or None), ``roughness`` Gd(n0) [m^3] and
    ``waviness`` [-] of a request's ISO 8608 ``road``."""
    name = road.get("road_class")
    roughness = class_roughness(name) if name is not None else road["roughness"]
    return {"speed": road["speed"], "road_class": name, "roughness": roughness,
            "waviness": _given(road.get("waviness"), DEFAULT_WAVINESS),
            "coherence": _given(road.get("coherence"), "isotropic")}


def ride_params(data: dict[str, Any], whole_car: bool | None = None
                ) -> tuple[Vehicle, dict[str, Any]]:
    """The vehicle of a ride request and the keyword inputs of
    :func:`service.model.ride.ride` other than the vehicle's: ``speed``,
    ``roughness``, ``waviness``, ``band``, ``seats`` and the log-spaced ``frequency``;
    of the whole car (``whole_car``, by default when the vehicle has a track) the seats
    as ``(x, y)`` and ``coherence_kind``, its vehicle with the track."""
    road, grid, band = rough_road(data["road"]), data["frequencies"], data["band"]
    whole = has_track(data) if whole_car is None else whole_car
    inputs: dict[str, Any] = {
        "speed": road["speed"], "roughness": road["roughness"], "waviness": road["waviness"],
        "band": (band["low"], band["high"]),
        "seats": {seat["name"]: ((seat["x"], _given(seat.get("y"), 0.0)) if whole
                                 else seat["x"]) for seat in data["seats"]},
        "frequency": np.geomspace(grid["start"], grid["stop"], grid["num"]),
    }
    if whole:
        inputs["coherence_kind"] = road["coherence"]
    return dynamics_params(data, geometry=False, whole_car=whole), inputs


def response_load(data: dict[str, Any]) -> Load:
    """The full :class:`Load` of a time-response request; none without ``longitudinal``."""
    return Load(0.0, 0.0) if data.get("longitudinal") is None else load_params(data)


def force_profile(simulation: dict[str, Any]) -> tuple[Any, ...]:
    """The longitudinal force's scale of a time-response request as ``(times [s],
    scales [-])`` (linear between, held beyond), and its final scale.

    ``force_profile`` as given; else a linear rise from 0 over ``rise_time`` (a step
    at t = 0 when 0).
    """
    profile = simulation.get("force_profile")
    if profile is not None:
        return (profile["time"], profile["scale"]), float(profile["scale"][-1])
    rise = simulation["rise_time"]
    return (([0.0, rise], [0.0, 1.0]) if rise > 0 else ([0.0], [1.0])), 1.0


#: Distance between the points of a random road [m] (shortest ISO 8608 wavelength 0.35 m).
RANDOM_ROAD_SPACING = 0.05
#: Most points of a random road.
RANDOM_ROAD_POINTS = 2_000_000


def road_displacement(road: dict[str, Any] | None, time: np.ndarray,
                      wheelbase: float) -> np.ndarray | None:
    """``(samples, 2)`` road displacements under the front and rear wheels [m], down
    positive, of a time-response request's ``road``; None for a level road.

    A table (0 outside it), a cosine bump, or a random ISO 8608 road of the class from
    the seed (from distance 0 to where the front wheel is at the end of the run).
    """
    if road is None:
        return None
    speed = road["speed"]
    if road.get("profile") is not None:
        table = road["profile"]
        check_table(table["distance"], table["height"])
        distance, height = np.asarray(table["distance"]), np.asarray(table["height"])
    elif road.get("bump") is not None:
        bump = road["bump"]
        return road_displacements(time, speed, wheelbase,
                                  lambda x: cosine_bump(x, bump["start"], bump["length"],
                                                        bump["height"]))
    else:
        length = max(speed * float(time[-1]), RANDOM_ROAD_SPACING)
        if length / RANDOM_ROAD_SPACING > RANDOM_ROAD_POINTS:
            raise ModelInputError(
                f"the random road would need over {RANDOM_ROAD_POINTS} points of "
                f"{RANDOM_ROAD_SPACING} m: use a lower speed or a shorter duration",
                parameter="road.speed")
        distance, height = random_profile(length, RANDOM_ROAD_SPACING,
                                          class_roughness(road["road_class"]),
                                          seed=_given(road.get("seed"), 0))
    return road_displacements(time, speed, wheelbase,
                              lambda x: tabulated_profile(x, distance, height))
