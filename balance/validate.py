"""`validate_scene`: posture, MuJoCo world, MCB controller, run with pushes, and a verdict.

Decisions (recorded in the report's ``notes``):

* A scene without ``robot`` runs on the default robot, ``g1``. When its mass differs from the
  robot's by more than 5 % (the library's TORO-scale scenes, 76.4 kg), loads are scaled by
  robot mass / scene mass and the CoM height is the robot's standing height (the horizontal CoM
  is kept: static balance depends on it only, Sec. 3.6).
* A load that is a pure force is held by both hands (when the scene has no hand contact): the
  posture puts the hands 10 cm either side of the load point; each hand is an interaction task
  (6.3) with feedforward -f/2 (Exp. 2), and in the simulator carries a body of half the load's
  mass (a vertical load) or a constant force f/2 (otherwise).
* The controller's rectangle contacts are shrunk by ``sole_margin`` (5 mm) on every side. At
  the sole's edge the simulated foot stands on one or two of its contact spheres (condim 3: no
  torsional friction), so a CoP that the cQP puts on a corner leaves no yaw or tipping reserve:
  in the hand-on-wall run (Exp. 1) the loaded foot then pivoted 35 deg about its heel sphere
  and slid 4 cm; with the margin it moves < 1 mm.
"""

from __future__ import annotations

import dataclasses
import enum
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np

from balance.control.gains import McbGains
from balance.control.mcb_controller import (
    InteractionTask,
    McbController,
    McbOptions,
    SupportTask,
)
from balance.control.mpc_setup import ComStep, locked_inertia_controller
from balance.controller_names import CONTROLLERS
from balance.dynamics.robot_model import RobotModel
from balance.posture.scene_posture import contact_frame_name, solve_scene_posture
from balance.robots import resolve_profile
from balance.robots.profile import RobotProfile
from balance.sim.harness import run
from balance.sim.metrics import RunMetrics, compute_metrics
from balance.sim.pushes import Push
from balance.sim.trajectory import Trajectory
from balance.sim.world_builder import AttachedMass, SoftGround, World, build_world
from feasibility.exceptions import InvalidInputError
from scenes.contacts import RectangleSceneContact
from scenes.scene import Scene

__all__ = ["Outcome", "PreparedRun", "ValidationReport", "ValidationSettings",
           "clip_to_robot_sole", "prepare_validation", "robot_scene", "validate_scene"]

MAX_DURATION = 3600.0
"""Longest validation [s] of simulated time (an hour; the default is 5 s)."""

DEFAULT_ROBOT = "g1"


class Outcome(enum.Enum):
    """How a validation run ended (an enum with a message table, like the feasibility verdict)."""

    PASSED = "passed"
    FELL = "fell"
    SLIPPED = "slipped"
    QP_INFEASIBLE = "qp_infeasible"

    @property
    def message(self) -> str:
        """One-line human explanation of the outcome."""
        return _OUTCOME_MESSAGES[self]


_OUTCOME_MESSAGES = {
    Outcome.PASSED: "passed: the robot held the stance, no contact slipped",
    Outcome.FELL: "fell: the CoM left its set point (or did not return to it)",
    Outcome.SLIPPED: "slipped: a support moved more than the slip tolerance",
    Outcome.QP_INFEASIBLE: "qp infeasible: the controller found no admissible contact wrenches",
}


@dataclass(frozen=True, kw_only=True)
class ValidationSettings:
    """Options of :func:`validate_scene`.

    Attributes:
        duration: simulated time [s].
        pushes: pushes to apply.
        robot: robot name overriding the scene's.
        gains: MCB gains (default: the robot profile's).
        com_target: CoM set point [m], world frame (default: the scene's / the robust point).
        soft_contacts: names of contacts whose surface is soft (``soft_ground``).
        soft_ground: the soft contact parameters.
        settle: time [s] excluded from the slip/force/CoM-max metrics.
        slip_tolerance: max support displacement [m] to pass.
        com_tolerance: max final CoM error [m] to pass.
        fall_distance: CoM error [m] that counts as a fall.
        timestep: simulator and control period [s] (1 kHz).
        schedule: schedule(t, controller) before each step (moving set points).
        sole_margin: the controller's rectangle contacts are shrunk by this [m] on each side
            (CoP kept off the sole's edge; see the module docstring).
        controller: "mcb" (6.1), "li-mpc" (8.2, the locked-inertia cQP-MPC),
            "li-mpc-reduced" (8.2.2, later steps' resultant in P(A, b)) or "lipm-mpc" (8.1, the
            LIPM MPC with a momentum observer on position-actuated legs); docs/controllers.md.
        com_step: a step in the CoM set point (the MPCs preview it over their horizon).
    """

    duration: float = 5.0
    pushes: tuple[Push, ...] = ()
    robot: str | None = None
    gains: McbGains | None = None
    com_target: tuple[float, float, float] | None = None
    soft_contacts: tuple[str, ...] = ()
    soft_ground: SoftGround = SoftGround()
    settle: float = 0.2
    slip_tolerance: float = 0.01
    com_tolerance: float = 0.03
    fall_distance: float = 0.25
    timestep: float = 0.001
    sole_margin: float = 0.005
    schedule: Callable[[float, McbController], None] | None = field(default=None, compare=False)
    controller: str = "mcb"
    com_step: ComStep | None = None

    def __post_init__(self) -> None:
        if self.controller not in CONTROLLERS:
            raise InvalidInputError(f"--controller must be one of {', '.join(CONTROLLERS)}, got "
                                    f"{self.controller!r}")
        if not 0.0 < self.duration <= MAX_DURATION:
            raise InvalidInputError(f"duration must be > 0 and at most {MAX_DURATION:g} s "
                                    f"(simulated), got {self.duration}")
        if not 0.0 < self.timestep <= 0.01:
            raise InvalidInputError(f"timestep must be in (0, 0.01] s, got {self.timestep}")
        if not 0.0 <= self.sole_margin < 0.05:
            raise InvalidInputError(f"sole_margin must be in [0, 0.05) m, got {self.sole_margin}")


@dataclass(frozen=True, kw_only=True)
class PreparedRun:
    """Everything :func:`validate_scene` builds before simulating (tests drive it directly).

    Attributes:
        scene, profile, robot, world, controller: what runs.
        posture_residuals: task -> residual of the initial posture.
        notes: decisions taken for this scene (scaling, held loads).
        load_pushes: constant forces standing for held loads that are not a carried mass.
        contacts: the feasibility contacts the controller constrains (clipped, sole margin
            applied): the reduced MPC's P(A, b).
    """

    scene: Scene
    profile: RobotProfile
    robot: RobotModel
    world: World
    controller: McbController
    posture_residuals: Mapping[str, float]
    notes: tuple[str, ...]
    load_pushes: tuple[Push, ...] = ()
    contacts: tuple = ()


@dataclass(frozen=True, kw_only=True)
class ValidationReport:
    """The verdict and the metrics of a validation run.

    Attributes:
        scene: scene name; robot: robot name.
        outcome: :class:`Outcome`; passed: outcome is PASSED.
        metrics: the :class:`RunMetrics`.
        fmin: contact name -> its scene fmin [N].
        posture_residuals: task -> residual of the initial posture.
        notes: decisions taken for this scene (scaling, held loads).
        trajectory: the recorded run.
        model: the MuJoCo model that ran it (robot, surfaces, held loads), for rendering.
    """

    scene: str
    robot: str
    outcome: Outcome
    metrics: RunMetrics
    fmin: Mapping[str, float]
    posture_residuals: Mapping[str, float]
    notes: tuple[str, ...]
    trajectory: Trajectory = field(repr=False, compare=False)
    model: object | None = field(default=None, repr=False, compare=False)

    @property
    def passed(self) -> bool:
        """Whether the outcome is PASSED."""
        return self.outcome is Outcome.PASSED

    def to_dict(self) -> dict[str, object]:
        """Return the JSON object of ``stancelab validate --json`` (stable keys)."""
        m = self.metrics
        return {
            "scene": self.scene, "robot": self.robot, "outcome": self.outcome.value,
            "passed": self.passed, "fell": m.fell, "com_error_max": m.com_error_max,
            "com_error_final": m.com_error_final, "slip_max": m.slip_max, "slip": dict(m.slip),
            "min_normal_force": dict(m.min_normal_force), "fmin": dict(self.fmin),
            "min_commanded_normal_force": dict(m.min_commanded_normal_force),
            "force_error_rms": dict(m.force_error_rms), "torque_ratio_max": m.torque_ratio_max,
            "qp_failures": m.qp_failures, "real_time_factor": m.real_time_factor,
            "controller_step_ms": dict(m.controller_step_ms),
            "breakdown_ms": dict(m.breakdown_ms), "duration": self.trajectory.duration,
            "posture_residuals": dict(self.posture_residuals), "notes": list(self.notes),
        }


def _held_load(scene: Scene, profile: RobotProfile, frames: set[str], notes: list[str],
               scale: float):
    """Return (hand targets, per-hand load force (3,)) of the first pure-force load, or None."""
    hands = profile.hand_frames
    for load in scene.loads:
        force = scale * np.array(load.wrench[:3])
        if np.allclose(load.wrench[3:], 0.0) and not frames & set(hands):
            point = np.array(load.point)
            targets = {hands[0]: point + [0.0, 0.1, 0.0], hands[1]: point - [0.0, 0.1, 0.0]}
            notes.append(f"load {load.name!r} is held by both hands at {point.round(3).tolist()}")
            return targets, force / 2.0
    return None


def prepare_validation(scene: Scene, settings: ValidationSettings) -> PreparedRun:
    """Solve the posture, build the world and the controller of `scene`.

    Raises:
        RobotModelError, PostureUnreachable, SimulationError: with a one-line reason.
    """
    notes: list[str] = []
    robot_name = settings.robot or scene.robot or DEFAULT_ROBOT
    if scene.robot is None and settings.robot is None:
        notes.append(f"the scene names no robot; using {DEFAULT_ROBOT}")
    profile = resolve_profile(robot_name)
    robot = RobotModel(profile)
    scale = 1.0
    com_target = None if settings.com_target is None else np.array(settings.com_target, float)
    if (scene.robot is None and not scene.mass_from_robot
            and abs(scene.mass - robot.mass) > 0.05 * robot.mass):
        scale = robot.mass / scene.mass
        notes.append(f"scene mass {scene.mass:g} kg scaled to the robot's {robot.mass:.1f} kg "
                     "(loads scaled, CoM height from the standing posture)")
        if com_target is None and scene.com is not None:
            robot.update(robot.configuration(base_position=[0, 0, profile.base_height],
                                             base_quat_wxyz=[1, 0, 0, 0],
                                             joints=profile.standing_vector(robot.joint_names)))
            height = float(robot.com()[2]) + float(np.mean([c.position[2]
                                                             for c in scene.contacts]))
            com_target = np.array([scene.com[0], scene.com[1], height])
    frame_of = {c.name: contact_frame_name(c) for c in scene.contacts}
    held = _held_load(scene, profile, set(frame_of.values()), notes, scale)
    posture = solve_scene_posture(scene, robot, com_target=com_target,
                                  hand_targets=held[0] if held else None)
    gravity = float(np.linalg.norm(scene.gravity))
    attached, interactions, pushes = [], [], []
    robot.update(posture.q)
    if held:
        for hand in held[0]:
            force = held[1]
            if np.allclose(force[:2], 0.0) and force[2] < 0.0:
                attached.append(AttachedMass(hand, -force[2] / gravity))
            else:
                pushes.append(Push(profile.frame(hand).body, start=0.0, duration=1e9,
                                   force=force))
            interactions.append(InteractionTask(hand, hand, robot.frame_transform(hand),
                                                np.concatenate([-force, np.zeros(3)])))
    soft = {name: settings.soft_ground for name in settings.soft_contacts}
    unknown = set(soft) - set(frame_of)
    if unknown:
        raise InvalidInputError(f"soft contacts {sorted(unknown)} are not contacts of the scene")
    world = build_world(scene, profile, posture.qpos, frame_of=frame_of, soft=soft,
                        attached=attached, timestep=settings.timestep)
    effective = [_effective_contact(c, profile, notes, settings.sole_margin)
                 for c in scene.contacts]
    supports = [SupportTask.from_contact(contact, frame_of[c.name])
                for contact, c in zip(effective, scene.contacts, strict=True)]
    gains = settings.gains or profile.gains
    controller = McbController(robot, supports=supports, interactions=interactions,
                               com_target=robot.com(), base_rotation_target=robot.base_rotation(),
                               joint_targets=posture.q[7:],
                               options=McbOptions(gains=gains, gravity=gravity))
    if settings.controller in ("li-mpc", "li-mpc-reduced"):
        preview = (settings.com_step.preview(controller.com_target)
                   if settings.com_step is not None else None)
        controller = locked_inertia_controller(  # type: ignore[assignment]
            controller, effective, reduced=settings.controller == "li-mpc-reduced",
            com_preview=preview, gravity=gravity, timestep=settings.timestep)
        notes.append(f"controller {settings.controller} (thesis 8.2)")
    if settings.controller == "lipm-mpc":
        notes.append("controller lipm-mpc (thesis 8.1): legs and waist on position servos")
    prepared = PreparedRun(scene=scene, profile=profile, robot=robot, world=world,
                           controller=controller, posture_residuals=posture.residuals,
                           notes=tuple(notes), load_pushes=tuple(pushes),
                           contacts=tuple(effective))
    if settings.controller == "lipm-mpc":
        from balance.control.lipm_validation import lipm_validation_controller

        lipm_world, lipm = lipm_validation_controller(prepared, controller)
        prepared = dataclasses.replace(prepared, world=lipm_world, controller=lipm)
    return prepared


def _sole_frame(contact, profile: RobotProfile):
    """The robot's rectangle frame under a rectangle scene contact, or None."""
    frame = profile.frame(contact_frame_name(contact))
    if (not isinstance(contact, RectangleSceneContact) or frame.kind != "rectangle"
            or frame.extent_x is None):
        return None
    return frame


def clip_to_robot_sole(contact, profile: RobotProfile):
    """Return the scene contact intersected with the robot sole it is on.

    Only a rectangle on a rectangle frame changes; other contacts are returned as they are.
    The real foot cannot push beyond its collision geometry, so this is the contact the robot
    makes; the support polygon of these contacts is the one simulation can be held to.
    """
    frame = _sole_frame(contact, profile)
    if frame is None:
        return contact
    (x0, x1), (y0, y1) = contact.rectangle_extent
    ex = (max(x0, frame.extent_x[0]), min(x1, frame.extent_x[1]))
    ey = (max(y0, frame.extent_y[0]), min(y1, frame.extent_y[1]))
    if (ex, ey) == ((x0, x1), (y0, y1)):
        return contact
    return contact.with_extent(ex, ey)


def robot_scene(scene: Scene, robot: str | None = None) -> Scene:
    """Return `scene` with every sole rectangle clipped to the robot's (:func:`clip_to_robot_sole`).

    `robot` is a robot name or profile file (default: the scene's, else g1).
    """
    profile = resolve_profile(robot or scene.robot or DEFAULT_ROBOT)
    return dataclasses.replace(scene, contacts=tuple(clip_to_robot_sole(c, profile)
                                                     for c in scene.contacts))


def _effective_contact(contact, profile: RobotProfile, notes: list[str], margin: float = 0.0):
    """Return the scene contact as the controller constrains it.

    A rectangle is clipped to the robot sole it is on (:func:`clip_to_robot_sole`), then shrunk
    by `margin` [m] on each side where it stays wider than 2 `margin`.
    """
    if _sole_frame(contact, profile) is None:
        return contact.to_contact()
    clipped = clip_to_robot_sole(contact, profile)
    ex, ey = clipped.rectangle_extent
    if clipped is not contact:
        notes.append(f"contact {contact.name!r} clipped to the robot's sole: x {ex}, y {ey} m")
    if margin > 0.0 and ex[1] - ex[0] > 2 * margin and ey[1] - ey[0] > 2 * margin:
        ex, ey = (ex[0] + margin, ex[1] - margin), (ey[0] + margin, ey[1] - margin)
        notes.append(f"contact {contact.name!r}: the controller keeps its CoP {margin * 1e3:g} mm "
                     "inside the rectangle's edges")
        clipped = clipped.with_extent(ex, ey)
    return clipped.to_contact()


def _outcome(metrics: RunMetrics, trajectory: Trajectory, settings: ValidationSettings,
             notes: list[str]) -> Outcome:
    error = np.linalg.norm(trajectory.com - trajectory.com_target, axis=1)
    if metrics.fell:
        fall_time = float(trajectory.time[np.argmax(error > settings.fall_distance)])
        if metrics.first_qp_failure is not None and metrics.first_qp_failure <= fall_time:
            return Outcome.QP_INFEASIBLE
        return Outcome.FELL
    if metrics.qp_failures:
        return Outcome.QP_INFEASIBLE
    if metrics.slip_max > settings.slip_tolerance:
        return Outcome.SLIPPED
    if metrics.com_error_final > settings.com_tolerance:
        notes.append(f"the CoM did not return within {settings.com_tolerance} m")
        return Outcome.FELL
    return Outcome.PASSED


def validate_scene(scene: Scene, *, settings: ValidationSettings | None = None
                   ) -> ValidationReport:
    """Run `scene` in MuJoCo under the MCB controller and judge it.

    Returns:
        The :class:`ValidationReport` (metrics in SI units, world frame).

    Raises:
        RobotModelError, PostureUnreachable, SimulationError, InvalidInputError.
    """
    settings = settings or ValidationSettings()
    prepared = prepare_validation(scene, settings)
    pushes = (*settings.pushes, *prepared.load_pushes)
    for push in pushes:
        if push.body not in {prepared.world.model.body(i).name
                             for i in range(prepared.world.model.nbody)}:
            raise InvalidInputError(f"push body {push.body!r} is not a body of the robot")
    schedule = settings.schedule
    if settings.com_step is not None and settings.controller in ("mcb", "lipm-mpc"):
        schedule = _step_schedule(settings.com_step, prepared.controller, schedule)
    trajectory = run(prepared.world, prepared.controller, duration=settings.duration,
                     pushes=pushes, schedule=schedule)
    metrics = compute_metrics(trajectory, settle=settings.settle,
                              fall_distance=settings.fall_distance)
    notes = list(prepared.notes)
    outcome = _outcome(metrics, trajectory, settings, notes)
    fmin = {c.name: c.fmin for c in scene.contacts}
    return ValidationReport(scene=scene.name, robot=prepared.profile.name, outcome=outcome,
                            metrics=metrics, fmin=fmin,
                            posture_residuals=dict(prepared.posture_residuals),
                            notes=tuple(notes), trajectory=trajectory,
                            model=prepared.world.model)


def _step_schedule(step: ComStep, controller: McbController,
                   inner: Callable[[float, McbController], None] | None):
    """Return schedule(t, controller) applying `step` to the MCB's set point (then `inner`)."""
    target = step.preview(controller.com_target)

    def schedule(t: float, ctl: McbController) -> None:
        ctl.set_com_target(target(t))
        if inner is not None:
            inner(t, ctl)

    return schedule
