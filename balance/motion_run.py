"""A scene's ``motion:`` in validation: the controller's set points and supports over time.

:class:`MotionSchedule` is the harness's ``schedule(t, controller)``: each step it sets

* the CoM set point with its velocity and acceleration (``set_com_reference``), and the base
  orientation's (``set_base_reference``), from :mod:`scenes.motion_tracks`;
* every contact with events through its Fig. 6.19 scheduler
  (:class:`~balance.control.transition_scheduler.TransitionScheduler`): the fixed-size cQP's
  block (``set_support_state``: active, Q_i, F^def_i) and, while the contact is not a
  support or is in transition, its compliance set point (``set_support_target``, 6.107): at
  the contact pose during transitions, along the scene's waypoints while free;
* the ``controller:`` block's interaction tasks along their waypoints.

A contact's path while free runs from its pose when the break ends (or its posture pose at
t = 0 for a contact that starts free) through its waypoints to its contact pose when the next
make starts. Point contacts (knees, hands) keep the frame's orientation of the posture: their
model constrains the normal force only.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from balance.control.gains import McbGains
from balance.control.mcb_controller import McbController, McbOptions, SupportTask
from balance.control.transition_scheduler import TransitionEvent, TransitionScheduler
from balance.dynamics.robot_model import RobotModel
from balance.sim.pushes import Push
from feasibility.spatial import Transform, rpy_to_matrix
from scenes.motion_phases import com_path, free_windows, load_factor
from scenes.motion_tracks import SetPointPath, knots_from_waypoints
from scenes.scene import Scene

__all__ = ["MotionSchedule", "chain_schedules", "first_phase_scene", "initial_supports",
           "load_scale", "mcb_options", "motion_pushes", "motion_schedule", "run_length",
           "surface_supports"]


def first_phase_scene(scene: Scene) -> Scene:
    """The scene with only the supports active at t = 0 (what the initial posture reaches).

    Without a motion, the scene itself.
    """
    motion = scene.motion
    if motion is None:
        return scene
    contacts = tuple(c for c in scene.contacts if motion.initially_active(c.name))
    return dataclasses.replace(scene, contacts=contacts, motion=None, controller=None)


def initial_supports(scene: Scene, supports: Sequence[SupportTask],
                     weights: Sequence[Sequence[float]], defaults: np.ndarray | None,
                     gains: McbGains
                     ) -> tuple[list[SupportTask], list[tuple[float, ...]], np.ndarray | None]:
    """The supports at t = 0: those that start free are inactive, :func:`free_weight`, F^def 0.

    Args:
        scene: the scene (its motion says which contacts start free).
        supports: the support tasks, scene order.
        weights: their Q_sup diagonals (6,) as the scene gives them.
        defaults: F_sup^def (psi_sup, 6) world axes as the scene gives it, or None (zero).
        gains: the controller's gains (Q_c, whose multiple a free contact gets).

    Returns:
        (supports, their Q diagonals (6,), their F^def (psi_sup, 6) or None), scene order.
    """
    motion = scene.motion
    if motion is None:
        return list(supports), [tuple(w) for w in weights], defaults
    out, q = [], []
    start = None if defaults is None else np.array(defaults, dtype=float).reshape(-1, 6)
    for k, (support, weight) in enumerate(zip(supports, weights, strict=True)):
        active = motion.initially_active(support.name)
        out.append(support if active else dataclasses.replace(support, active=False))
        q.append(tuple(weight) if active else free_weight(gains))
        if start is not None and not active:
            start[k] = 0.0
    return out, q, start


def motion_pushes(scene: Scene) -> tuple[Push, ...]:
    """The motion's pushes as the harness's :class:`Push` (none without a motion)."""
    if scene.motion is None:
        return ()
    return tuple(Push(p.body, start=p.start, duration=p.duration, force=p.force)
                 for p in scene.motion.pushes)


def surface_supports(scene: Scene) -> list[bool]:
    """Per contact, whether the run's tipping test applies to it all along.

    True for a surface contact without events; a lifted foot turns by design
    (:mod:`balance.motion_metrics` tests it while it is a support).
    """
    motion = scene.motion
    return [c.has_area and (motion is None or all(e.contact != c.name for e in motion.contacts))
            for c in scene.contacts]


Schedule = Callable[[float, McbController], None]


def chain_schedules(first: Schedule | None, then: Schedule | None) -> Schedule | None:
    """schedule(t, controller) running `first` then `then` (either may be None)."""
    if first is None or then is None:
        return first or then

    def both(t: float, controller: McbController) -> None:
        first(t, controller)
        then(t, controller)

    return both


@dataclass(frozen=True, slots=True)
class _Pose:
    """A set point: rotation (3, 3) to world, translation (3,) [m].

    Without the validation of :class:`~feasibility.spatial.Transform` (built at 1 kHz from
    poses already orthonormal); the controller reads these two attributes only.
    """

    rotation: np.ndarray
    translation: np.ndarray


@dataclass
class _FreeWindow:
    """Where a free contact's set point goes during [start, end) (the module docstring).

    The first knot is taken when the window is first used: the frame's pose at `capture`
    (a contact that starts free follows its frame until then), or the set point the contact
    had when its break began (`capture` None). After the last knot, when no make follows, the
    set point follows the frame.
    """

    start: float
    end: float
    capture: float | None
    knots: tuple[list[float], list[np.ndarray], list[np.ndarray | None]]
    made_after: bool
    interpolation: str
    path: SetPointPath | None = None

    def target(self, t: float, pose: _Pose, anchor: Transform | _Pose) -> Transform | _Pose:
        """The set point at `t` [s] (world).

        `pose` is the frame's pose now, `anchor` the last set point.
        """
        times = self.knots[0]
        if self.path is None:
            if self.capture is not None and t < self.capture:
                return pose
            first, t0 = (pose, self.capture) if self.capture is not None else \
                (anchor, self.start)
            rotations = [first.rotation]
            for rotation in self.knots[2]:  # None: the orientation before
                rotations.append(rotations[-1] if rotation is None else rotation)
            self.path = SetPointPath([t0, *times], [first.translation, *self.knots[1]],
                                     rotations, self.interpolation)
        if not self.made_after and (not times or t > times[-1]):
            return pose
        point = self.path.at(t)
        return _Pose(point.rotation, point.position)


@dataclass
class _ScheduledContact:
    """A contact with events: its scheduler, its free windows and its last set point."""

    name: str
    index: int
    scheduler: TransitionScheduler
    contact_pose: Transform
    windows: list[_FreeWindow]
    point: bool
    anchor: Transform | _Pose
    last_stage: str = ""
    last: tuple[bool, np.ndarray, np.ndarray] | None = None

    def target(self, t: float, stage: str, pose: _Pose) -> Transform | _Pose | None:
        """The compliance set point at `t`, or None to leave it.

        A settled support keeps the one it has. Point contacts keep the frame's orientation
        (their model holds no torque, so no rotational compliance acts).
        """
        if stage == "support":
            return None
        if stage.startswith("break"):
            target = self.anchor
        elif stage.startswith("make"):
            target = self.contact_pose
        else:
            window = next((w for w in self.windows if w.start <= t < w.end), None)
            target = pose if window is None else window.target(t, pose, self.anchor)
        if self.point:
            target = _Pose(pose.rotation, target.translation)
        self.anchor = target
        return target


@dataclass
class _ScheduledTask:
    name: str
    path: SetPointPath


@dataclass
class MotionSchedule:
    """schedule(t, controller) of a scene's motion (see the module docstring).

    Attributes:
        com: the CoM set-point path; base: the base orientation's, or None.
        contacts: the contacts with events; tasks: the interaction tasks with waypoints.
        initial_poses: support index -> the frame's pose in the initial posture (the frame's
            pose before the first step).
    """

    com: object
    base: SetPointPath | None
    contacts: list[_ScheduledContact] = field(default_factory=list)
    tasks: list[_ScheduledTask] = field(default_factory=list)
    initial_poses: dict[int, _Pose] = field(default_factory=dict)
    scene: Scene | None = None
    load_feedforwards: dict[str, np.ndarray] = field(default_factory=dict)
    _load_last: dict[str, float] = field(default_factory=dict)

    def load_factors(self, names: Sequence[str]) -> Callable[[float], np.ndarray]:
        """Return f(t) -> (len(names),): the fraction of each named load acting at `t`.

        The harness's ``load_scale`` (:func:`scenes.motion_phases.load_factor`).
        """
        scene = self.scene

        def factors(t: float) -> np.ndarray:
            return np.array([1.0 if scene is None else load_factor(scene, n, t) for n in names])

        return factors

    def _ramp_loads(self, t: float, controller: McbController) -> None:
        """Scale each ramped load's interaction feedforward (-wrench, Exp. 2's form)."""
        for name, base in self.load_feedforwards.items():
            factor = load_factor(self.scene, name, t) if self.scene is not None else 1.0
            if self._load_last.get(name) == factor:
                continue
            self._load_last[name] = factor
            k = next(i for i, task in enumerate(controller.interactions) if task.name == name)
            task = controller.interactions[k]
            controller.interactions[k] = dataclasses.replace(task, feedforward=factor * base)
            controller.set_interaction_target(name, task.transform_target_to_world)  # refresh

    def __call__(self, t: float, controller: McbController) -> None:
        """Set the controller's set points and supports for time `t` [s]."""
        point = self.com.at(t)  # type: ignore[attr-defined]
        controller.set_com_reference(point.position, point.velocity, point.acceleration)
        if self.base is not None:
            rot = self.base.at(t)
            controller.set_base_reference(rot.rotation, rot.angular_velocity,
                                          rot.angular_acceleration)
        kin = controller.kinematics
        for contact in self.contacts:
            state = contact.scheduler.state(t)
            steady = state.stage in ("support", "interaction")
            if not steady or state.stage != contact.last_stage:
                _set_state(controller, contact, state)
            k = contact.index
            pose = (_Pose(kin.rotations[k].copy(), kin.positions[k].copy()) if t > 0.0
                    else self.initial_poses[k])
            target = contact.target(t, state.stage, pose)
            if target is not None:
                controller.set_support_target(contact.name, target)
            contact.last_stage = state.stage
        if self.load_feedforwards:
            self._ramp_loads(t, controller)
        for task in self.tasks:
            target = task.path.at(t)
            controller.set_interaction_reference(
                task.name, Transform(target.rotation, target.position),
                np.concatenate([target.velocity, target.angular_velocity]),
                np.concatenate([target.acceleration, target.angular_acceleration]))


def _set_state(controller: McbController, contact: _ScheduledContact, state) -> None:
    """Pass the cQP only what changed since the last step (a new Q costs a Gram update)."""
    last = contact.last
    active = None if last is not None and last[0] == state.active else state.active
    weight = None if last is not None and np.array_equal(last[1], state.weight) \
        else state.weight
    default = None if last is not None and np.array_equal(last[2], state.default) \
        else state.default
    controller.set_support_state(contact.name, active=active, weight=weight, default=default)
    contact.last = (state.active, state.weight, state.default)


FREE_WEIGHT_FACTOR = 10.0
"""A free end-effector's Q block is this times Q_c's diagonal (the CoM task's), so that the cQP
keeps its wrench at F^def + F^cpl (6.12) instead of using it for the CoM task: a free limb has
nothing to push on (with the profile's Q_int = 1 < Q_c = 10, a free knee got 10 N and dragged
the standing foot on its leg). docs/conventions.md records this choice."""


def free_weight(gains: McbGains) -> tuple[float, ...]:
    """The Q diagonal (6,) of a free end-effector (:data:`FREE_WEIGHT_FACTOR` Q_c)."""
    return tuple(FREE_WEIGHT_FACTOR * float(q) for q in gains.q_com)


APPROACH = 1.0
"""Seconds [s] in which a contact that starts free moves from where it is to its contact pose
before its make (when the scene gives no waypoints for it)."""


def _free_windows(scene: Scene, name: str, *, point: bool) -> list[_FreeWindow]:
    """The free windows of contact `name` with their knots after the first (module docstring)."""
    pose = scene.contact(name).transform_contact_to_world
    motion = scene.motion
    track = next((t for t in motion.interactions if t.name == name), None) \
        if motion is not None else None
    interpolation = track.interpolation if track is not None else "smooth"
    out = []
    for start, end, made_after in free_windows(scene, name):
        inside = [w for w in (track.waypoints if track else ()) if start <= w.t < end]
        capture = None
        if start == 0.0 and motion is not None and not motion.initially_active(name):
            if not (made_after or inside):
                continue  # free all along: it follows its frame
            capture = max(0.0, (inside[0].t if inside else end) - APPROACH)
        times: list[float] = []
        positions: list[np.ndarray] = []
        rotations: list[np.ndarray | None] = []
        for w in inside:
            times.append(w.t)
            positions.append(np.asarray(w.position, float) if w.position is not None else
                             np.asarray(pose.translation, float) + np.asarray(
                                 w.offset if w.offset is not None else (0.0, 0.0, 0.0)))
            rotations.append(None if w.rpy is None else rpy_to_matrix(w.rpy))
        if made_after:
            times.append(end)
            positions.append(np.asarray(pose.translation, float))
            rotations.append(None if point else pose.rotation)
        out.append(_FreeWindow(start, end, capture, (times, positions, rotations), made_after,
                               interpolation))
    return out


def load_scale(prepared) -> Callable[[float], np.ndarray] | None:
    """The harness's ``load_scale`` of a prepared run: its motion's load events, or None."""
    schedule = prepared.schedule
    if schedule is None or not schedule.load_feedforwards:
        return None
    return schedule.load_factors([load.name for load in prepared.loads])


def run_length(scene: Scene) -> float:
    """The simulated time [s] `validate` runs by default: the motion's, else 5 s."""
    return scene.motion.duration if scene.motion is not None else 5.0


def mcb_options(scene: Scene, gains: McbGains, gravity: float, settings: Any) -> McbOptions:
    """The MCB's options for `scene` under `settings` (ValidationSettings).

    ``mcb+`` is the MCB with tracking (6.3); the timestep is the settings'.

    With the support compliances (6.107) when the scene's controller block asks for them, or
    when its motion makes or breaks a contact: they hold every end-effector, free or
    supporting.
    """
    events = scene.motion is not None and bool(scene.motion.contacts)
    asked = scene.controller is not None and scene.controller.support_compliance
    return McbOptions(gains=gains, gravity=gravity, tracking=settings.controller == "mcb+",
                      timestep=settings.timestep, support_compliance=bool(asked or events))


def motion_schedule(scene: Scene, controller: McbController, robot: RobotModel,
                    frame_of: dict[str, str], gravity: float, gains: McbGains
                    ) -> MotionSchedule | None:
    """Build the :class:`MotionSchedule` of `scene` for `controller` at the initial posture.

    Args:
        scene: the scene (None is returned without a motion).
        controller: the MCB (its supports in scene order).
        robot: the model at the initial posture (``robot.update(q)`` done).
        frame_of: contact name -> robot frame.
        gravity: |g| [m/s^2] (for the scene's ``support_default: auto``).
        gains: the controller's gains (:func:`free_weight` for free contacts).
    """
    motion = scene.motion
    if motion is None:
        return None
    from balance.control.scene_inputs import support_default, support_weights

    weights = support_weights(scene, gains)
    given = support_default(scene, robot, frame_of, gravity)
    com = com_path(scene, np.asarray(controller.com_target, float).copy())
    base = None
    if motion.base is not None:
        rotation0 = np.asarray(controller.base_rotation_target, float).copy()
        times, positions, rotations = knots_from_waypoints(
            motion.base.waypoints, start_time=0.0, start_position=np.zeros(3),
            start_rotation=rotation0)
        base = SetPointPath(times, positions, rotations, motion.base.interpolation)
    schedule = MotionSchedule(com, base)
    defaults = (np.zeros((len(scene.contacts), 6)) if given is None
                else np.asarray(given, float).reshape(-1, 6))
    for k, contact in enumerate(scene.contacts):
        events = [TransitionEvent(e.t, e.action, e.durations.press, e.durations.weight,
                                  e.durations.load)
                  for e in motion.contacts if e.contact == contact.name]
        if not events:
            continue
        scheduler = TransitionScheduler(
            initially_active=motion.initially_active(contact.name), events=events,
            fmin=contact.fmin, surface_rotation=contact.transform_contact_to_world.rotation,
            support_weight=weights[k], interaction_weight=free_weight(gains),
            support_default=defaults[k])
        frame = robot.frame_transform(frame_of[contact.name])
        pose = _Pose(frame.rotation, frame.translation)
        schedule.initial_poses[k] = pose
        schedule.contacts.append(_ScheduledContact(
            contact.name, k, scheduler, contact.transform_contact_to_world,
            _free_windows(scene, contact.name, point=not contact.has_area),
            point=not contact.has_area, anchor=pose))
    tasks = {t.name: t for t in controller.interactions}
    schedule.scene = scene
    for name in {e.load for e in motion.loads}:
        if name in tasks:  # the load's interaction task (its feedforward: -wrench)
            schedule.load_feedforwards[name] = np.array(tasks[name].feedforward, dtype=float)
    for track in motion.interactions:
        if track.name not in tasks:
            continue
        start = tasks[track.name].transform_target_to_world
        knots = knots_from_waypoints(track.waypoints, start_time=0.0,
                                     start_position=start.translation,
                                     start_rotation=start.rotation)
        schedule.tasks.append(_ScheduledTask(track.name, SetPointPath(*knots,
                                                                      track.interpolation)))
    return schedule
