"""A scene's optional ``motion:`` block: set points over time and contact/load events.

The block turns a stance into a timeline (docs/scene-format.md, "Motion"):

* ``com`` and ``base``: the CoM and base-orientation set points, as waypoints with an
  interpolation, or (CoM) a sinusoid with an amplitude envelope ramp/hold/ramp (thesis 6.3.3);
* ``interactions``: set points of end-effectors that are not supports at that time (a lifted
  foot, a hand moving to a wall) or of the ``controller:`` block's interaction tasks;
* ``contacts``: make/break events of the scene's contacts with the transition durations of the
  thesis's procedure (6.7.3, Fig. 6.19);
* ``loads``: attach or release a scene load (its wrench ramped);
* ``pushes``: forces on robot bodies.

A contact whose first event is ``make`` starts inactive; one whose first event is ``break``, or
that has none, starts as a support. Cross-field rules are :func:`motion_problems`.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import Annotated, Literal

from pydantic import Field, StrictFloat, model_validator

from scenes.schema_types import Name, Vec3, _Model

__all__ = ["ContactEvent", "LoadEvent", "MotionModel", "MotionPush", "SceneMotion", "Sinusoid",
           "TransitionDurations", "Waypoint", "WaypointTrack", "motion_data",
           "motion_from_model"]

_Time = Annotated[StrictFloat, Field(ge=0.0)]
_Positive = Annotated[StrictFloat, Field(gt=0.0)]

DEFAULT_PHASE_DURATION = 0.25
"""Default duration [s] of each ramp of a contact transition (Fig. 6.19); the thesis gives none
(AMB-22). 0.25 s per ramp keeps the G1's per-step torque change under the threshold of
docs/scene-format.md."""


class WaypointModel(_Model):
    """A set point at time t: an absolute position, or an offset from the initial set point."""

    t: _Time = Field(description="Time [s] from the start of the run.")
    position: Vec3 | None = Field(default=None, description="Position [m], world frame.")
    offset: Vec3 | None = Field(default=None, description="Position [m] relative to the "
                                "initial set point (the scene's CoM, the contact's pose), world "
                                "axes.")
    rpy: Vec3 | None = Field(default=None, description="Orientation [rad] roll, pitch, yaw "
                             "(world), R = Rz Ry Rx; base waypoints need it, others may omit it "
                             "(orientation held).")

    @model_validator(mode="after")
    def _one_position(self) -> WaypointModel:
        if self.position is not None and self.offset is not None:
            raise ValueError("give position or offset, not both")
        return self


class TrackModel(_Model):
    """Waypoints and how to interpolate between them."""

    waypoints: Annotated[list[WaypointModel], Field(min_length=1)] = Field(
        description="Set points in time order; before the first, the initial set point is held "
        "(and interpolated towards it from t = 0), after the last, the last is held.")
    interpolation: Literal["linear", "smooth"] = Field(
        default="smooth", description="linear: constant velocity per segment; smooth: quintic "
        "(minimum-jerk) per segment, zero velocity and acceleration at every waypoint.")


class SinusoidModel(_Model):
    """x_d(t) = x_0 + a(t) sin(2 pi f (t - start)) axis, a(t) ramp 0 -> A, hold, ramp A -> 0."""

    axis: Vec3 = Field(description="Direction (world), normalised on load.")
    amplitude: _Positive = Field(description="Amplitude A [m].")
    frequency: _Positive = Field(description="Frequency f [Hz].")
    start: _Time = Field(default=0.0, description="Start time [s].")
    ramp_up: _Time = Field(default=0.0, description="Envelope 0 -> A over this [s].")
    hold: _Time = Field(description="Envelope held at A for this [s].")
    ramp_down: _Time = Field(default=0.0, description="Envelope A -> 0 over this [s].")


class ComMotionModel(_Model):
    """The CoM set point: waypoints or a sinusoid."""

    waypoints: list[WaypointModel] | None = Field(default=None, description="As in a track.")
    interpolation: Literal["linear", "smooth"] = Field(default="smooth",
                                                       description="As in a track.")
    sinusoid: SinusoidModel | None = Field(default=None, description="A sinusoid (6.3.3).")

    @model_validator(mode="after")
    def _one_kind(self) -> ComMotionModel:
        if (self.waypoints is None) == (self.sinusoid is None):
            raise ValueError("give waypoints or sinusoid (exactly one)")
        return self


class InteractionTrackModel(TrackModel):
    """Set points of one end-effector: a scene contact while it is not a support, or a task."""

    name: Name = Field(description="A contact of the scene or a controller interaction task.")


class DurationsModel(_Model):
    """The ramps of a contact transition (6.7.3, Fig. 6.19) [s]."""

    press: _Time = Field(default=DEFAULT_PHASE_DURATION, description="F^def between 0 and "
                         "(0, 0, f_min, 0, 0, 0) in contact axes (make: first; break: last).")
    weight: _Time = Field(default=DEFAULT_PHASE_DURATION, description="Q_i between the "
                          "interaction and the support weights.")
    load: _Time = Field(default=DEFAULT_PHASE_DURATION, description="F^def between (0, 0, "
                        "f_min, 0, 0, 0) and the support value (make: last; break: first).")


class ContactEventModel(_Model):
    """Make or break a scene contact, starting at t."""

    t: _Time = Field(description="Start of the transition [s].")
    contact: Name = Field(description="A contact of the scene.")
    action: Literal["make", "break"] = Field(description="make: interaction -> support; break: "
                                             "support -> interaction (Fig. 6.19).")
    durations: DurationsModel | None = Field(default=None, description="Ramp durations "
                                             "(default 0.25 s each).")


class LoadEventModel(_Model):
    """Attach or release a scene load: its wrench ramped linearly from 0 or to 0."""

    t: _Time = Field(description="Start of the ramp [s].")
    load: Name = Field(description="A load of the scene.")
    action: Literal["attach", "release"] = Field(description="attach: 0 -> the load's wrench "
                                                 "(the load starts absent when its first event "
                                                 "is attach); release: -> 0.")
    ramp: _Time = Field(default=0.5, description="Ramp duration [s].")


class PushModel(_Model):
    """A constant force on a robot body during [start, start + duration)."""

    body: Name = Field(description="Robot body (MuJoCo name).")
    start: _Time = Field(description="Start time [s].")
    duration: _Positive = Field(description="Duration [s].")
    force: Vec3 = Field(description="Force [N], world axes, at the body's CoM.")


class MotionModel(_Model):
    """The ``motion:`` block (every part optional but the duration)."""

    duration: _Positive = Field(description="Length of the motion [s]; every time must lie in "
                                "[0, duration], and validate runs this long by default.")
    com: ComMotionModel | None = Field(default=None, description="CoM set point over time.")
    base: TrackModel | None = Field(default=None, description="Base orientation set point "
                                    "(waypoints with rpy).")
    interactions: list[InteractionTrackModel] = Field(default_factory=list, description=(
        "End-effector set points over time."))
    contacts: list[ContactEventModel] = Field(default_factory=list, description=(
        "Contact make/break events."))
    loads: list[LoadEventModel] = Field(default_factory=list, description="Load events.")
    pushes: list[PushModel] = Field(default_factory=list, description="Pushes.")


Vec3T = tuple[float, float, float]


@dataclass(frozen=True)
class Waypoint:
    """A set point at time `t` [s]: `position` absolute or `offset` relative (world), rpy."""

    t: float
    position: Vec3T | None = None
    offset: Vec3T | None = None
    rpy: Vec3T | None = None


@dataclass(frozen=True)
class WaypointTrack:
    """Waypoints in time order and their interpolation ("linear" or "smooth")."""

    waypoints: tuple[Waypoint, ...]
    interpolation: str = "smooth"
    name: str = ""


@dataclass(frozen=True)
class Sinusoid:
    """The CoM sinusoid of 6.3.3 (see :class:`SinusoidModel`); `axis` is a unit vector."""

    axis: Vec3T
    amplitude: float
    frequency: float
    hold: float
    start: float = 0.0
    ramp_up: float = 0.0
    ramp_down: float = 0.0

    @property
    def end(self) -> float:
        """When the envelope is back at 0 [s]."""
        return self.start + self.ramp_up + self.hold + self.ramp_down


@dataclass(frozen=True)
class TransitionDurations:
    """The ramp durations [s] of one contact transition (6.7.3)."""

    press: float = DEFAULT_PHASE_DURATION
    weight: float = DEFAULT_PHASE_DURATION
    load: float = DEFAULT_PHASE_DURATION

    @property
    def total(self) -> float:
        """The whole transition [s]."""
        return self.press + self.weight + self.load


@dataclass(frozen=True)
class ContactEvent:
    """Make or break `contact` from `t` [s] (Fig. 6.19)."""

    t: float
    contact: str
    action: str
    durations: TransitionDurations = TransitionDurations()

    @property
    def end(self) -> float:
        """When the transition is complete [s]."""
        return self.t + self.durations.total

    @property
    def switch_time(self) -> float:
        """When the contact model switches (b_i) [s], the phase boundary.

        After `press` (make), or before it (break).
        """
        d = self.durations
        return self.t + d.press if self.action == "make" else self.t + d.load + d.weight


@dataclass(frozen=True)
class LoadEvent:
    """Attach or release `load` with a linear ramp of `ramp` [s] from `t`."""

    t: float
    load: str
    action: str
    ramp: float = 0.5


@dataclass(frozen=True)
class MotionPush:
    """A constant force (3,) [N] on `body` during [start, start + duration)."""

    body: str
    start: float
    duration: float
    force: Vec3T


@dataclass(frozen=True)
class SceneMotion:
    """The scene's timeline (see the module docstring); times in [s] from the start."""

    duration: float
    com: WaypointTrack | Sinusoid | None = None
    base: WaypointTrack | None = None
    interactions: tuple[WaypointTrack, ...] = ()
    contacts: tuple[ContactEvent, ...] = ()
    loads: tuple[LoadEvent, ...] = ()
    pushes: tuple[MotionPush, ...] = ()

    def initially_active(self, contact: str) -> bool:
        """Whether `contact` is a support at t = 0 (its first event is not ``make``)."""
        first = next((e for e in self.contacts if e.contact == contact), None)
        return first is None or first.action == "break"

    def load_initially_present(self, load: str) -> bool:
        """Whether `load` acts at t = 0 (its first event is not ``attach``)."""
        first = next((e for e in self.loads if e.load == load), None)
        return first is None or first.action == "release"


def _vec(values: list[float] | None) -> Vec3T | None:
    if values is None:
        return None
    x, y, z = (float(v) for v in values)
    return x, y, z


def _waypoints(models: list[WaypointModel]) -> tuple[Waypoint, ...]:
    return tuple(Waypoint(float(w.t), _vec(w.position), _vec(w.offset), _vec(w.rpy))
                 for w in models)


def motion_from_model(model: MotionModel) -> SceneMotion:
    """Return the :class:`SceneMotion` of a validated ``motion:`` block (axis normalised)."""
    com: WaypointTrack | Sinusoid | None = None
    if model.com is not None and model.com.sinusoid is not None:
        s = model.com.sinusoid
        norm = sum(v * v for v in s.axis) ** 0.5
        x, y, z = (v / norm for v in s.axis) if norm > 0 else s.axis
        com = Sinusoid((x, y, z), s.amplitude, s.frequency, s.hold, s.start, s.ramp_up, s.ramp_down)
    elif model.com is not None and model.com.waypoints is not None:
        com = WaypointTrack(_waypoints(model.com.waypoints), model.com.interpolation)
    base = None if model.base is None else WaypointTrack(_waypoints(model.base.waypoints),
                                                         model.base.interpolation)
    return SceneMotion(
        duration=float(model.duration), com=com, base=base,
        interactions=tuple(WaypointTrack(_waypoints(i.waypoints), i.interpolation, i.name)
                           for i in model.interactions),
        contacts=tuple(ContactEvent(float(e.t), e.contact, e.action,
                                    TransitionDurations() if e.durations is None else
                                    TransitionDurations(e.durations.press, e.durations.weight,
                                                        e.durations.load))
                       for e in model.contacts),
        loads=tuple(LoadEvent(float(e.t), e.load, e.action, float(e.ramp)) for e in model.loads),
        pushes=tuple(MotionPush(p.body, float(p.start), float(p.duration), _vec(p.force) or
                                (0.0, 0.0, 0.0)) for p in model.pushes))


def _track_data(track: WaypointTrack) -> dict[str, object]:
    points = [{k: (list(v) if isinstance(v, tuple) else v) for k, v in vars(w).items()
               if v is not None} for w in track.waypoints]
    data: dict[str, object] = {"waypoints": points, "interpolation": track.interpolation}
    if track.name:
        data = {"name": track.name, **data}
    return data


def motion_data(motion: SceneMotion) -> dict[str, object]:
    """Return the block as plain data (YAML), the inverse of :func:`motion_from_model`."""
    data: dict[str, object] = {"duration": motion.duration}
    if isinstance(motion.com, Sinusoid):
        s = motion.com
        data["com"] = {"sinusoid": {"axis": list(s.axis), "amplitude": s.amplitude,
                                    "frequency": s.frequency, "start": s.start,
                                    "ramp_up": s.ramp_up, "hold": s.hold,
                                    "ramp_down": s.ramp_down}}
    elif motion.com is not None:
        data["com"] = _track_data(motion.com)
    if motion.base is not None:
        data["base"] = _track_data(motion.base)
    if motion.interactions:
        data["interactions"] = [_track_data(t) for t in motion.interactions]
    if motion.contacts:
        data["contacts"] = [{"t": e.t, "contact": e.contact, "action": e.action,
                             "durations": vars(e.durations).copy()} for e in motion.contacts]
    if motion.loads:
        data["loads"] = [vars(e).copy() for e in motion.loads]
    if motion.pushes:
        data["pushes"] = [{**vars(p), "force": list(p.force)} for p in motion.pushes]
    return data


def _track_problems(track: WaypointTrack, path: str, duration: float, *, need_rpy: bool
                    ) -> Iterator[tuple[str, str]]:
    last = -1.0
    for k, point in enumerate(track.waypoints):
        where = f"{path}.waypoints[{k}]"
        if point.t > duration:
            yield f"{where}.t", f"is {point.t:g} s, beyond the motion's duration ({duration:g} s)"
        if point.t <= last:
            yield f"{where}.t", f"must be after the waypoint before it ({last:g} s), got " \
                                f"{point.t:g}"
        last = point.t
        if need_rpy and point.rpy is None:
            yield f"{where}.rpy", "is required for a base waypoint"
        if not need_rpy and point.position is None and point.offset is None:
            yield where, "needs position or offset"


def motion_problems(motion: SceneMotion, contacts: set[str], loads: set[str],
                    tasks: set[str]) -> Iterator[tuple[str, str]]:
    """Yield (field path, problem) for the block's cross-field rules.

    Unknown contacts, loads and interaction names; times out of order or beyond the duration;
    overlapping transitions of one contact; make/break out of sequence (making a support).
    """
    duration = motion.duration
    if isinstance(motion.com, WaypointTrack):
        yield from _track_problems(motion.com, "motion.com", duration, need_rpy=False)
    elif isinstance(motion.com, Sinusoid):
        if sum(v * v for v in motion.com.axis) == 0.0:
            yield "motion.com.sinusoid.axis", "must not be zero"
        if motion.com.end > duration + 1e-9:
            yield ("motion.com.sinusoid", f"ends at {motion.com.end:g} s, beyond the motion's "
                   f"duration ({duration:g} s)")
    if motion.base is not None:
        yield from _track_problems(motion.base, "motion.base", duration, need_rpy=True)
    seen: set[str] = set()
    for k, track in enumerate(motion.interactions):
        path = f"motion.interactions[{k}]"
        if track.name not in contacts | tasks:
            yield f"{path}.name", f"{track.name!r} is neither a contact nor a controller " \
                                  f"interaction task ({', '.join(sorted(contacts | tasks))})"
        if track.name in seen:
            yield f"{path}.name", f"repeats {track.name!r}"
        seen.add(track.name)
        yield from _track_problems(track, path, duration, need_rpy=False)
    yield from _event_problems(motion, contacts, duration)
    for k, load_event in enumerate(motion.loads):
        path = f"motion.loads[{k}]"
        if load_event.load not in loads:
            names = ", ".join(sorted(loads)) or "the scene has none"
            yield f"{path}.load", f"{load_event.load!r} is not a load of the scene ({names})"
        if load_event.t + load_event.ramp > duration + 1e-9:
            yield f"{path}.t", f"the ramp ends at {load_event.t + load_event.ramp:g} s, beyond " \
                               f"the motion's duration ({duration:g} s)"
    for k, push in enumerate(motion.pushes):
        if push.start >= duration:
            yield f"motion.pushes[{k}].start", f"is {push.start:g} s, at or after the end of " \
                                               f"the motion ({duration:g} s)"


def _event_problems(motion: SceneMotion, contacts: set[str], duration: float
                    ) -> Iterator[tuple[str, str]]:
    last_t = -1.0
    state: dict[str, tuple[str, float, int]] = {}  # contact -> (last action, its end, index)
    for k, event in enumerate(motion.contacts):
        path = f"motion.contacts[{k}]"
        if event.contact not in contacts:
            yield f"{path}.contact", f"{event.contact!r} is not a contact of the scene " \
                                     f"({', '.join(sorted(contacts))})"
            continue
        if event.t < last_t:
            yield f"{path}.t", f"events must be in time order: {event.t:g} s is before the " \
                               f"event before it ({last_t:g} s)"
        last_t = event.t
        if event.end > duration + 1e-9:
            yield f"{path}.t", f"the transition ends at {event.end:g} s, beyond the motion's " \
                               f"duration ({duration:g} s)"
        before = state.get(event.contact)
        if before is not None:
            action, end, index = before
            if event.t < end - 1e-9:
                yield f"{path}.t", f"the {event.action} of {event.contact!r} at {event.t:g} s " \
                                   f"overlaps its {action} (motion.contacts[{index}], until " \
                                   f"{end:g} s)"
            if action == event.action:
                yield f"{path}.action", f"{event.contact!r} is already " \
                                        f"{'made' if action == 'make' else 'broken'} " \
                                        f"(motion.contacts[{index}])"
        state[event.contact] = (event.action, event.end, k)
