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

import numpy as np

from balance.control.gains import McbGains
from balance.control.mcb_controller import McbController, SupportTask
from balance.control.transition_scheduler import TransitionEvent, TransitionScheduler
from balance.dynamics.robot_model import RobotModel
from balance.sim.pushes import Push
from feasibility.spatial import Transform
from scenes.motion_phases import com_path, free_windows
from scenes.motion_tracks import SetPointPath, knots_from_waypoints
from scenes.scene import Scene

__all__ = ["MotionSchedule", "chain_schedules", "first_phase_scene", "initial_supports",
           "motion_pushes", "motion_schedule"]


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
    """The supports at t = 0: those that start free are inactive, Q_int, F^def = 0.

    Args:
        scene: the scene (its motion says which contacts start free).
        supports: the support tasks, scene order.
        weights: their Q_sup diagonals (6,) as the scene gives them.
        defaults: F_sup^def (psi_sup, 6) world axes as the scene gives it, or None (zero).
        gains: the controller's gains (Q_int).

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
        q.append(tuple(weight) if active else tuple(gains.q_int))
        if start is not None and not active:
            start[k] = 0.0
    return out, q, start


def motion_pushes(scene: Scene) -> tuple[Push, ...]:
    """The motion's pushes as the harness's :class:`Push` (none without a motion)."""
    if scene.motion is None:
        return ()
    return tuple(Push(p.body, start=p.start, duration=p.duration, force=p.force)
                 for p in scene.motion.pushes)


Schedule = Callable[[float, McbController], None]


def chain_schedules(first: Schedule | None, then: Schedule | None) -> Schedule | None:
    """schedule(t, controller) running `first` then `then` (either may be None)."""
    if first is None or then is None:
        return first or then

    def both(t: float, controller: McbController) -> None:
        first(t, controller)
        then(t, controller)

    return both


@dataclass
class _ScheduledContact:
    name: str
    scheduler: TransitionScheduler
    path: SetPointPath
    last_stage: str = ""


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
    """

    com: object
    base: SetPointPath | None
    contacts: list[_ScheduledContact] = field(default_factory=list)
    tasks: list[_ScheduledTask] = field(default_factory=list)

    def __call__(self, t: float, controller: McbController) -> None:
        """Set the controller's set points and supports for time `t` [s]."""
        point = self.com.at(t)  # type: ignore[attr-defined]
        controller.set_com_reference(point.position, point.velocity, point.acceleration)
        if self.base is not None:
            rot = self.base.at(t)
            controller.set_base_reference(rot.rotation, rot.angular_velocity,
                                          rot.angular_acceleration)
        for contact in self.contacts:
            state = contact.scheduler.state(t)
            steady = state.stage in ("support", "interaction")
            if not steady or state.stage != contact.last_stage:
                controller.set_support_state(contact.name, active=state.active,
                                             weight=state.weight, default=state.default)
            if state.stage != "support":
                target = contact.path.at(t)
                controller.set_support_target(contact.name,
                                              Transform(target.rotation, target.position))
            contact.last_stage = state.stage
        for task in self.tasks:
            target = task.path.at(t)
            controller.set_interaction_reference(
                task.name, Transform(target.rotation, target.position),
                np.concatenate([target.velocity, target.angular_velocity]),
                np.concatenate([target.acceleration, target.angular_acceleration]))


def _contact_path(scene: Scene, name: str, start_pose: Transform, *, point: bool
                  ) -> SetPointPath:
    """The compliance set point of contact `name` over the whole motion (module docstring)."""
    contact = scene.contact(name)
    pose = contact.transform_contact_to_world
    rotation = start_pose.rotation if point else pose.rotation
    track = next((t for t in scene.motion.interactions if t.name == name), None) \
        if scene.motion is not None else None
    times, positions, rotations = [0.0], [np.asarray(pose.translation, float)], [rotation]
    for start, end, made_after in free_windows(scene, name):
        first = start_pose.translation if start == 0.0 else pose.translation
        inside = [w for w in (track.waypoints if track else ()) if start <= w.t < end]
        knots = knots_from_waypoints(inside, start_time=start, start_position=first,
                                     start_rotation=start_pose.rotation if start == 0.0
                                     else rotation,
                                     offset_origin=pose.translation)
        if start == 0.0:
            times, positions, rotations = [], [], []
        times += knots[0]
        positions += knots[1]
        rotations += knots[2]
        if made_after:
            times.append(end)
            positions.append(np.asarray(pose.translation, float))
            rotations.append(rotation)
    interpolation = track.interpolation if track is not None else "smooth"
    return SetPointPath(times, positions, rotations, interpolation)


def motion_schedule(scene: Scene, controller: McbController, robot: RobotModel,
                    frame_of: dict[str, str], *, support_default: np.ndarray | None,
                    weights: Sequence[Sequence[float]], gains: McbGains) -> MotionSchedule:
    """Build the :class:`MotionSchedule` of `scene` for `controller` at the initial posture.

    Args:
        scene: the scene with its motion.
        controller: the MCB (its supports in scene order).
        robot: the model at the initial posture (``robot.update(q)`` done).
        frame_of: contact name -> robot frame.
        support_default: F_sup^def (psi_sup, 6) world axes, or None (zero).
        weights: each contact's support Q diagonal (6,) (as the scene's block gives it).
        gains: the controller's gains (Q_int for free contacts).
    """
    motion = scene.motion
    if motion is None:
        raise ValueError(f"scene {scene.name!r} has no motion")
    com = com_path(scene, np.asarray(controller.com_target, float).copy())
    base = None
    if motion.base is not None:
        rotation0 = np.asarray(controller.base_rotation_target, float).copy()
        times, positions, rotations = knots_from_waypoints(
            motion.base.waypoints, start_time=0.0, start_position=np.zeros(3),
            start_rotation=rotation0)
        base = SetPointPath(times, positions, rotations, motion.base.interpolation)
    schedule = MotionSchedule(com, base)
    defaults = (np.zeros((len(scene.contacts), 6)) if support_default is None
                else np.asarray(support_default, float).reshape(-1, 6))
    for k, contact in enumerate(scene.contacts):
        events = [TransitionEvent(e.t, e.action, e.durations.press, e.durations.weight,
                                  e.durations.load)
                  for e in motion.contacts if e.contact == contact.name]
        if not events:
            continue
        scheduler = TransitionScheduler(
            initially_active=motion.initially_active(contact.name), events=events,
            fmin=contact.fmin, surface_rotation=contact.transform_contact_to_world.rotation,
            support_weight=weights[k], interaction_weight=gains.q_int,
            support_default=defaults[k])
        start_pose = robot.frame_transform(frame_of[contact.name])
        path = _contact_path(scene, contact.name, start_pose, point=not contact.has_area)
        schedule.contacts.append(_ScheduledContact(contact.name, scheduler, path))
    tasks = {t.name: t for t in controller.interactions}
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
