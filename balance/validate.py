"""`validate_scene`: posture, MuJoCo world, MCB controller, run with pushes, and a verdict.

Decisions (recorded in the report's ``notes``):

* A scene without ``robot`` runs on the default robot, ``g1``. When its mass differs from the
  robot's by more than 5 % (the library's TORO-scale scenes, 76.4 kg), loads are scaled by
  robot mass / scene mass and the CoM height is the robot's standing height (the horizontal CoM
  is kept: static balance depends on it only, Sec. 3.6).
* A scene that names a robot and a mass other than the model's runs with the model's masses
  (and the gains) scaled to it, 0.5x-2x; outside that range validation refuses (one line).
* Every load acts at its own point on one robot body (its ``link``, else the body nearest the
  point; :mod:`balance.sim.scene_loads`): in the simulator a constant wrench at that
  body-fixed point, in the controller an interaction task (6.3) on a frame there with
  feedforward -wrench (Exp. 2). A load whose ``link`` is a hand frame puts the hand there.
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
from typing import Literal

import numpy as np

from balance import motion_metrics, motion_reach, motion_run
from balance.control.gains import McbGains
from balance.control.mcb_controller import (
    InteractionTask,
    McbController,
    SupportTask,
)
from balance.control.mpc_setup import ComStep, locked_inertia_controller
from balance.control.scene_inputs import block_interactions, support_default, support_weights
from balance.controller_names import CONTROLLERS
from balance.dynamics.robot_model import RobotModel
from balance.dynamics.support_rank import (
    BlindDirections,
    SupportRank,
)
from balance.posture.scene_posture import solve_scene_posture
from balance.robots import resolve_profile
from balance.robots.profile import RobotProfile
from balance.robots.soles import (
    DEFAULT_ROBOT,
    clip_to_robot_sole,
    contact_frame_name,
    robot_scene,
    sole_frame,
)
from balance.scene_mass import mass_scales, optimal_com_target, standing_com
from balance.sim.base_estimation import ImuModel, table_5_1_estimator
from balance.sim.harness import run
from balance.sim.metrics import RunMetrics, compute_metrics
from balance.sim.pushes import Push
from balance.sim.scene_loads import AppliedLoad, load_frame_targets, place_loads
from balance.sim.trajectory import Trajectory
from balance.sim.world_builder import SoftGround, World, build_world
from balance.stance_analysis import stance_analysis
from feasibility.exceptions import InvalidInputError
from scenes.scene import Scene

__all__ = ["Outcome", "PreparedRun", "ValidationReport", "ValidationSettings",
           "clip_to_robot_sole", "prepare_validation", "robot_scene", "validate_scene"]

MAX_DURATION = 3600.0
"""Longest validation [s] of simulated time (an hour; the default is 5 s)."""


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
        delta_c_limit: the balancing task counts as sacrificed (Assumption 6.1 violated) when
            |delta_c| (6.10) exceeds this fraction of the weight m|g| [N] in force, or of
            m|g| x 0.1 m [N·m] in torque, at any step after settling and before a fall.
        state: the base state the controller reads: "true" (the simulator's) or "estimated"
            (thesis 5.2: contact kinematics and an IMU, :mod:`balance.sim.base_estimation`).
        alpha_imu: with "estimated", the trust in the IMU's tilt and rate (Table 5.1: 1).
        imu: with "estimated", the simulated IMU's noise and yaw drift.
        controller: "mcb" (6.1), "mcb+" (6.3: MCB with the tracking feedforward F_ff,
            tau_ff), "li-mpc" (8.2, the locked-inertia cQP-MPC),
            "li-mpc-reduced" (8.2.2, later steps' resultant in P(A, b)) or "lipm-mpc" (8.1, the
            LIPM MPC with a momentum observer on position-actuated legs); docs/controllers.md.
        com_step: a step in the CoM set point (the MPCs preview it over their horizon).
        disturbance_bodies: the robot bodies whose blind force directions (7.32) are reported
            (default: every body in contact with nothing).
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
    delta_c_limit: float = 0.02
    state: Literal["true", "estimated"] = "true"
    alpha_imu: float = 1.0
    imu: ImuModel = ImuModel()
    schedule: Callable[[float, McbController], None] | None = field(default=None, compare=False)
    controller: str = "mcb"
    com_step: ComStep | None = None
    disturbance_bodies: tuple[str, ...] = ()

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
        if self.state not in ("true", "estimated"):
            raise InvalidInputError(f"state must be 'true' or 'estimated', got {self.state!r}")
        if not 0.0 <= self.alpha_imu <= 1.0:
            raise InvalidInputError(f"alpha_imu must be in [0, 1], got {self.alpha_imu}")
        if not self.delta_c_limit > 0.0:
            raise InvalidInputError(f"delta_c_limit must be > 0, got {self.delta_c_limit}")


@dataclass(frozen=True, kw_only=True)
class PreparedRun:
    """Everything :func:`validate_scene` builds before simulating (tests drive it directly).

    Attributes:
        scene, profile, robot, world, controller: what runs.
        posture_residuals: task -> residual of the initial posture.
        notes: decisions taken for this scene (scaling, soles, the CoM set point).
        loads: every scene load as simulated (body, point, wrench).
        mass_simulated: the robot's mass in the simulation [kg].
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
    loads: tuple[AppliedLoad, ...] = ()
    mass_simulated: float = 0.0
    contacts: tuple = ()
    schedule: motion_run.MotionSchedule | None = None


@dataclass(frozen=True, kw_only=True)
class ValidationReport:
    """The verdict and the metrics of a validation run.

    Attributes:
        scene: scene name; robot: robot name.
        outcome: :class:`Outcome`; passed: outcome is PASSED.
        metrics: the :class:`RunMetrics`.
        fmin: contact name -> its scene fmin [N].
        posture_residuals: task -> residual of the initial posture.
        notes: decisions taken for this scene (scaling, where each load acts).
        trajectory: the recorded run.
        model: the MuJoCo model that ran it (robot, surfaces), for rendering.
        loads_applied: every scene load as simulated (body, point, wrench).
        mass_simulated: the robot's mass in the simulation [kg].
        balance_sacrificed: |delta_c| exceeded ``ValidationSettings.delta_c_limit``.
        support_rank: rank of J_sup and J'_sup at the posture (7.31).
        blind_directions: per body in contact with nothing, the force directions routed into
            the supports unseen by the controller (7.32); bodies with none are left out.
        base_orientation_error_max: with an estimated base state, the largest angle [rad]
            between the estimated and the true base orientation; None otherwise.
        phases: with a motion, one :class:`PhaseMetrics` per phase (else empty).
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
    loads_applied: tuple[AppliedLoad, ...] = field(default=(), compare=False)
    mass_simulated: float = 0.0
    balance_sacrificed: bool = False
    support_rank: SupportRank | None = None
    blind_directions: tuple[BlindDirections, ...] = field(default=(), compare=False)
    base_orientation_error_max: float | None = None
    phases: tuple[motion_metrics.PhaseMetrics, ...] = field(default=(), compare=False)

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
            "loads_applied": [load.to_dict() for load in self.loads_applied],
            "mass_simulated": self.mass_simulated, "fall_time": m.fall_time,
            "delta_c_max": m.delta_c_max, "storage_increase_max": m.storage_increase_max,
            "balance_sacrificed": self.balance_sacrificed,
            "support_rank": None if self.support_rank is None else self.support_rank.to_dict(),
            "blind_directions": [b.to_dict() for b in self.blind_directions],
            "base_orientation_error_max": self.base_orientation_error_max,
            **({"phases": [p.to_dict() for p in self.phases]} if self.phases else {}),
        }


def prepare_validation(scene: Scene, settings: ValidationSettings) -> PreparedRun:
    """Solve the posture, build the world and the controller of `scene`.

    Every load becomes a wrench at its point on a robot body (:mod:`balance.sim.scene_loads`)
    and an interaction task on a frame there with feedforward -wrench (Exp. 2's form, 6.3).

    Raises:
        RobotModelError, PostureUnreachable, SimulationError, InvalidInputError: one line.
    """
    notes: list[str] = []
    robot_name = settings.robot or scene.robot or DEFAULT_ROBOT
    if scene.robot is None and settings.robot is None:
        notes.append(f"the scene names no robot; using {DEFAULT_ROBOT}")
    profile = resolve_profile(robot_name)
    robot = RobotModel(profile)
    load_scale, mass_scale = mass_scales(scene, robot, notes,
                                          explicit_robot=scene.robot is not None)
    if mass_scale != 1.0:
        robot.scale_mass(mass_scale)
    com_target = None if settings.com_target is None else np.array(settings.com_target, float)
    if load_scale != 1.0 and com_target is None and scene.com is not None:
        com_target = standing_com(scene, robot, scene.com)
    if com_target is None and scene.com is None:
        com_target = optimal_com_target(scene, robot, notes)
    frame_of = {c.name: contact_frame_name(c) for c in scene.contacts}
    targets = load_frame_targets(scene.loads, profile, set(frame_of.values()))
    posture = solve_scene_posture(motion_run.first_phase_scene(scene), robot,
                                  com_target=com_target, hand_targets=targets or None)
    gravity = float(np.linalg.norm(scene.gravity))
    robot.update(posture.q)
    soft = {name: settings.soft_ground for name in settings.soft_contacts}
    unknown = set(soft) - set(frame_of)
    if unknown:
        raise InvalidInputError(f"soft contacts {sorted(unknown)} are not contacts of the scene")
    world = build_world(scene, profile, posture.qpos, frame_of=frame_of, soft=soft,
                        timestep=settings.timestep, mass_scale=mass_scale)
    loads = place_loads(scene.loads, profile, world.model, world.data,
                        frame_origin=robot.frame_position, scale=load_scale,
                        root_body=profile.base_body, file=scene.file)
    for load in loads:
        if load.frame not in {f.name for f in profile.contact_frames}:
            robot.add_frame(load.frame, load.body, load.local_point)
    robot.update(posture.q)
    interactions = [InteractionTask(load.name, load.frame, robot.frame_transform(load.frame),
                                    -load.wrench) for load in loads]
    effective = [_effective_contact(c, profile, notes, settings.sole_margin)
                 for c in scene.contacts]
    supports = [SupportTask.from_contact(contact, frame_of[c.name])
                for contact, c in zip(effective, scene.contacts, strict=True)]
    gains = settings.gains or (profile.gains if mass_scale == 1.0
                               else profile.gains.scaled(mass_ratio=mass_scale))
    block = scene.controller
    if block is not None:
        gains = dataclasses.replace(gains, **block.gain_overrides)
        interactions += block_interactions(block, robot, profile)
    supports, weights, defaults = motion_run.initial_supports(scene, supports, support_weights(
        scene, gains), support_default(scene, robot, frame_of, gravity), gains)
    controller = McbController(
        robot, supports=supports, interactions=interactions, com_target=robot.com(),
        base_rotation_target=robot.base_rotation(), joint_targets=posture.q[7:],
        options=motion_run.mcb_options(scene, gains, gravity, settings),
        support_weights=weights, support_default=defaults)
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
                           notes=tuple(notes), loads=tuple(loads),
                           mass_simulated=simulated_mass(world, profile),
                           contacts=tuple(effective), schedule=motion_run.motion_schedule(
                               scene, controller, robot, frame_of, gravity, gains))
    if settings.controller == "lipm-mpc":
        from balance.control.lipm_validation import lipm_validation_controller

        lipm_world, lipm = lipm_validation_controller(prepared, controller)
        prepared = dataclasses.replace(prepared, world=lipm_world, controller=lipm)
    return prepared


def simulated_mass(world: World, profile: RobotProfile) -> float:
    """Return the robot's total mass [kg] in the MuJoCo world (its base body's subtree)."""
    model = world.model
    return float(model.body_subtreemass[model.body(profile.base_body).id])


def _effective_contact(contact, profile: RobotProfile, notes: list[str], margin: float = 0.0):
    """Return the scene contact as the controller constrains it.

    A rectangle is clipped to the robot sole it is on (:func:`clip_to_robot_sole`), then shrunk
    by `margin` [m] on each side where it stays wider than 2 `margin`.
    """
    if sole_frame(contact, profile) is None:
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


def balance_sacrificed(metrics: RunMetrics, weight: float, settings: ValidationSettings
                       ) -> bool:
    """Whether |delta_c| exceeded ``settings.delta_c_limit`` (of `weight` m|g| [N])."""
    delta = metrics.delta_c_max
    limit = settings.delta_c_limit * weight
    return delta is not None and (delta["force"] > limit or delta["torque"] > 0.1 * limit)


def _assumption_notes(metrics: RunMetrics, weight: float, settings: ValidationSettings,
                      notes: list[str]) -> bool:
    """Add the notes on Assumption 6.1 and QP failures; return whether balance was sacrificed."""
    sacrificed = balance_sacrificed(metrics, weight, settings)
    if sacrificed:
        delta = metrics.delta_c_max
        notes.append(f"the balancing task was sacrificed (Assumption 6.1): |delta_c| reached "
                     f"{delta['force']:.1f} N, {delta['torque']:.1f} N·m (limit "
                     f"{settings.delta_c_limit * weight:.1f} N, "
                     f"{0.1 * settings.delta_c_limit * weight:.2f} N·m): the supports could not "
                     "produce the wrench the CoM compliance asked for")
    if metrics.qp_failures:
        notes.append(f"the wrench-distribution QP failed at {metrics.qp_failures} steps, first at "
                     f"t = {metrics.first_qp_failure:.3f} s (the last solution was held)")
    if metrics.fall_time is not None:
        notes.append(f"the robot fell at t = {metrics.fall_time:.3f} s; force minima and slip "
                     "are read up to then")
    return sacrificed


def _outcome(metrics: RunMetrics, settings: ValidationSettings, notes: list[str]) -> Outcome:
    if metrics.fell:
        if metrics.first_qp_failure is not None and metrics.first_qp_failure <= metrics.fall_time:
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
    settings = settings or ValidationSettings(duration=motion_run.run_length(scene))
    motion_reach.check_motion_run(scene, settings)
    for push in settings.pushes:
        if push.start >= settings.duration:
            raise InvalidInputError(f"push on {push.body!r} starts at {push.start:g} s, after the "
                                    f"end of the {settings.duration:g} s run")
    prepared = prepare_validation(scene, settings)
    mcb = isinstance(prepared.controller, McbController)  # the MPCs have their own models
    rank, blind = stance_analysis(prepared.robot, prepared.controller, prepared.profile,
                                  settings.disturbance_bodies or None) if mcb else (None, [])
    if settings.state == "estimated" and not mcb:
        raise InvalidInputError(f"--state estimated needs the mcb controller, not "
                                f"{settings.controller!r}")
    estimator = None if settings.state == "true" else table_5_1_estimator(
        prepared.robot, prepared.scene, prepared.controller.supports, prepared.world.data.qpos,
        alpha_imu=settings.alpha_imu, imu=settings.imu)
    pushes = (*settings.pushes, *motion_run.motion_pushes(scene))
    for push in pushes:
        if push.body not in {prepared.world.model.body(i).name
                             for i in range(prepared.world.model.nbody)}:
            raise InvalidInputError(f"push body {push.body!r} is not a body of the robot")
    schedule = motion_run.chain_schedules(prepared.schedule, settings.schedule)
    if settings.com_step is not None and settings.controller in ("mcb", "mcb+", "lipm-mpc"):
        schedule = _step_schedule(settings.com_step, prepared.controller, schedule)
    trajectory = run(prepared.world, prepared.controller, duration=settings.duration,
                     pushes=pushes, schedule=schedule, loads=prepared.loads,
                     estimator=estimator, load_scale=motion_run.load_scale(prepared))
    metrics = compute_metrics(trajectory, settle=settings.settle,
                              fall_distance=settings.fall_distance,
                              surface_supports=motion_run.surface_supports(scene),
                              frictionless=[c.friction == 0.0 for c in scene.contacts])
    notes = list(prepared.notes)
    metrics, phases = motion_metrics.by_phase(scene, trajectory, metrics, settings, notes)
    if rank is not None and not rank.full:
        notes.append(f"the support Jacobian has rank {rank.rank} of {rank.rows} rows (7.31; "
                     f"redundant: {', '.join('-'.join(p) for p in rank.redundant) or 'none'}): "
                     "the commanded and the simulated contact wrenches can differ at rest")
    weight = prepared.robot.mass * float(np.linalg.norm(scene.gravity))
    sacrificed = _assumption_notes(metrics, weight, settings, notes)
    outcome = _outcome(metrics, settings, notes)
    fmin = {c.name: c.fmin for c in scene.contacts}
    return ValidationReport(scene=scene.name, robot=prepared.profile.name, outcome=outcome,
                            metrics=metrics, fmin=fmin,
                            posture_residuals=dict(prepared.posture_residuals),
                            notes=tuple(notes), trajectory=trajectory,
                            model=prepared.world.model, loads_applied=prepared.loads,
                            mass_simulated=prepared.mass_simulated,
                            balance_sacrificed=sacrificed, support_rank=rank,
                            blind_directions=tuple(b for b in blind if b.directions.size),
                            base_orientation_error_max=None if estimator is None
                            else estimator.orientation_error_max, phases=phases)


def _step_schedule(step: ComStep, controller: McbController,
                   inner: Callable[[float, McbController], None] | None):
    """Return schedule(t, controller) applying `step` to the MCB's set point (then `inner`)."""
    target = step.preview(controller.com_target)

    def schedule(t: float, ctl: McbController) -> None:
        ctl.set_com_target(target(t))
        if inner is not None:
            inner(t, ctl)

    return schedule
