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
from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

from balance import motion_metrics, motion_reach, motion_run
from balance.control.controller_protocol import BalanceController, refuse
from balance.control.dof_split import split_compliances
from balance.control.friction_compensation import FrictionCompensation
from balance.control.gains import McbGains
from balance.control.hmcb_setup import hmcb_for_validation, hmcb_residuals
from balance.control.mcb_act import act_for_validation
from balance.control.mcb_controller import (
    InteractionTask,
    McbController,
    SupportTask,
)
from balance.control.mcb_pc_setup import mcb_pc, pc_report, scene_ground
from balance.control.mpc_setup import ComStep, locked_inertia_controller
from balance.control.scene_inputs import block_interactions, support_default, support_weights
from balance.dynamics.robot_model import RobotModel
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
from balance.sim.base_estimation import table_5_1_estimator
from balance.sim.harness import run
from balance.sim.metrics import RunMetrics, compute_metrics
from balance.sim.scene_loads import AppliedLoad, load_frame_targets, place_loads
from balance.sim.table import table_displacement, table_schedule
from balance.sim.world_builder import World, build_world
from balance.stance_analysis import stance_analysis
from balance.validation_report import ValidationReport
from balance.validation_settings import Outcome, ValidationSettings, for_scene
from feasibility.exceptions import InvalidInputError
from scenes.scene import Scene

__all__ = ["Outcome", "PreparedRun", "ValidationReport", "ValidationSettings",
           "clip_to_robot_sole", "prepare_validation", "robot_scene", "validate_scene"]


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
    controller: BalanceController
    posture_residuals: Mapping[str, float]
    notes: tuple[str, ...]
    loads: tuple[AppliedLoad, ...] = ()
    mass_simulated: float = 0.0
    contacts: tuple = ()
    schedule: motion_run.MotionSchedule | None = None


def _with_friction_feedforward(controller, world, robot):
    """Wrap `controller` in FrictionFeedforward with the world's joint friction."""
    from balance.control.friction_feedforward import FrictionFeedforward

    nv = robot.model.nv
    return FrictionFeedforward(controller, world.model.dof_frictionloss[6:nv])


def prepare_validation(scene: Scene, settings: ValidationSettings) -> PreparedRun:
    """Solve the posture, build the world and the controller of `scene`, in one pass.

    The robot (profile, model, mass scaling) and each contact's frame are resolved once
    (:func:`_robot_for`); the posture, the world, the loads and the controller are built from
    them. Every load becomes a wrench at its point on a robot body
    (:mod:`balance.sim.scene_loads`) and an interaction task on a frame there with feedforward
    -wrench (Exp. 2's form, 6.3).

    Raises:
        RobotModelError, PostureUnreachable, SimulationError, InvalidInputError: one line.
    """
    settings = for_scene(settings, scene)
    if settings.friction_compensation is not None:
        refuse(settings.controller, f"friction_{settings.friction_compensation}")
    notes: list[str] = []
    profile, robot, load_scale, mass_scale = _robot_for(scene, settings, notes)
    frame_of = {c.name: contact_frame_name(c) for c in scene.contacts}
    soft = {name: settings.soft_ground for name in settings.soft_contacts}
    unknown = set(soft) - set(frame_of)
    if unknown:
        raise InvalidInputError(f"soft contacts {sorted(unknown)} are not contacts of the scene")
    posture = solve_scene_posture(  # the first phase of a motion; its surfaces are all built
        motion_run.first_phase_scene(scene), robot,
        com_target=_com_target(scene, settings, robot, load_scale, notes),
        hand_targets=load_frame_targets(scene.loads, profile, set(frame_of.values())) or None)
    robot.update(posture.q)
    world = build_world(scene, profile, posture.qpos, frame_of=frame_of, soft=soft,
                        timestep=settings.timestep, mass_scale=mass_scale,
                        ground=scene_ground(scene, settings))
    loads = place_loads(scene.loads, profile, world.model, world.data,
                        frame_origin=robot.frame_position, scale=load_scale,
                        root_body=profile.base_body, file=scene.file)
    for load in loads:
        if load.frame not in {f.name for f in profile.contact_frames}:
            robot.add_frame(load.frame, load.body, load.local_point)
    robot.update(posture.q)
    effective = [_effective_contact(c, profile, notes, settings.sole_margin)
                 for c in scene.contacts]
    gravity = float(np.linalg.norm(scene.gravity))
    gains = settings.gains or (profile.gains if mass_scale == 1.0
                               else profile.gains.scaled(mass_ratio=mass_scale))
    if scene.controller is not None:
        gains = dataclasses.replace(gains, **scene.controller.gain_overrides)
    mcb = _mcb_controller(scene, settings, robot, profile, posture.q, loads, effective,
                          frame_of, gains, gravity)
    if settings.friction_compensation == "velocity":  # the model's joint friction
        friction = world.model.dof_frictionloss[6:robot.model.nv].copy()
        mcb = mcb.with_options(dataclasses.replace(
            mcb.options, friction_compensation=FrictionCompensation(friction)))
    if scene.motion is not None and settings.controller not in ("mcb", "mcb+"):
        raise InvalidInputError(f"{scene.file}: motion: runs under --controller mcb or mcb+ "
                                f"(its set points and contact events drive the MCB), not "
                                f"{settings.controller}")
    schedule = motion_run.motion_schedule(scene, mcb, robot, frame_of, gravity, gains)
    controller = _controller_of_choice(mcb, scene, settings, effective, frame_of, gains,
                                       gravity, notes)
    if settings.friction_compensation == "acceleration":
        controller = _with_friction_feedforward(controller, world, robot)
    prepared = PreparedRun(scene=scene, profile=profile, robot=robot, world=world,
                           controller=controller, posture_residuals=posture.residuals,
                           notes=tuple(notes), loads=tuple(loads),
                           mass_simulated=simulated_mass(world, profile),
                           contacts=tuple(effective), schedule=schedule)
    if settings.controller == "lipm-mpc":
        from balance.control.lipm_validation import lipm_validation_controller

        lipm_world, lipm = lipm_validation_controller(prepared, controller)
        prepared = dataclasses.replace(prepared, world=lipm_world, controller=lipm)
    return prepared


def _robot_for(scene: Scene, settings: ValidationSettings, notes: list[str]
               ) -> tuple[RobotProfile, RobotModel, float, float]:
    """Resolve the robot once: (profile, model with masses scaled, load scale, mass scale)."""
    robot_name = settings.robot or scene.robot or DEFAULT_ROBOT
    if scene.robot is None and settings.robot is None:
        notes.append(f"the scene names no robot; using {DEFAULT_ROBOT}")
    profile = resolve_profile(robot_name)
    robot = RobotModel(profile)
    load_scale, mass_scale = mass_scales(scene, robot, notes,
                                          explicit_robot=scene.robot is not None)
    if mass_scale != 1.0:
        robot.scale_mass(mass_scale)
    return profile, robot, load_scale, mass_scale


def _com_target(scene: Scene, settings: ValidationSettings, robot: RobotModel,
                load_scale: float, notes: list[str]) -> np.ndarray | None:
    """The posture's CoM target [m], world frame: the settings', a rescaled or optimal one."""
    if settings.com_target is not None:
        return np.array(settings.com_target, float)
    if scene.com is not None:
        return standing_com(scene, robot, scene.com) if load_scale != 1.0 else None
    return optimal_com_target(scene, robot, notes)


def _mcb_controller(scene: Scene, settings: ValidationSettings, robot: RobotModel,  # noqa: PLR0913
                    profile: RobotProfile, q: np.ndarray, loads, effective, frame_of,
                    gains: McbGains, gravity: float) -> McbController:
    """The MCB (6.1; `tracking` for mcb+, 6.3) on the scene's contacts, loads and block."""
    supports = [SupportTask.from_contact(contact, frame_of[c.name])
                for contact, c in zip(effective, scene.contacts, strict=True)]
    interactions = [InteractionTask(load.name, load.frame, robot.frame_transform(load.frame),
                                    -load.wrench) for load in loads
                    ] + split_compliances(supports, profile, robot, gains)  # toe-off (9.1.2)
    if scene.controller is not None:
        interactions += block_interactions(scene.controller, robot, profile)
    # a motion's contacts that start free are inactive supports (the fixed-size cQP, 6.7.2)
    supports, weights, defaults = motion_run.initial_supports(scene, supports, support_weights(
        scene, gains), support_default(scene, robot, frame_of, gravity), gains)
    return McbController(
        robot, supports=supports, interactions=interactions, com_target=robot.com(),
        base_rotation_target=robot.base_rotation(), joint_targets=q[7:],
        options=motion_run.mcb_options(scene, gains, gravity, settings),
        support_weights=weights, support_default=defaults)


def _controller_of_choice(mcb: McbController, scene: Scene, settings: ValidationSettings,  # noqa: PLR0913
                          effective, frame_of, gains: McbGains, gravity: float,
                          notes: list[str]):
    """Return the controller `settings.controller` names, built on `mcb`.

    Each builder shares `mcb`'s contacts, compliances and cQP core, and returns its input
    unchanged when the name is not its own.
    """
    controller = mcb
    if settings.controller in ("li-mpc", "li-mpc-reduced"):
        preview = (settings.com_step.preview(mcb.com_target)
                   if settings.com_step is not None else None)
        controller = locked_inertia_controller(
            mcb, effective, reduced=settings.controller == "li-mpc-reduced",
            com_preview=preview, gravity=gravity, timestep=settings.timestep)
        notes.append(f"controller {settings.controller} (thesis 8.2)")
    controller = hmcb_for_validation(controller, scene, settings, frame_of, gravity, notes)
    controller = act_for_validation(settings.controller, controller, effective, scene, notes,
                                    gravity=gravity, timestep=settings.timestep)
    controller = mcb_pc(controller, effective, scene, gains, gravity, settings, notes)
    if settings.controller == "lipm-mpc":
        notes.append("controller lipm-mpc (thesis 8.1): legs and waist on position servos"
                     + ("; the scene's loads are not fed forward: the momentum observer (8.6)-"
                        "(8.9) estimates them" if scene.loads else ""))
    return controller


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
    """Run `scene` in MuJoCo under ``settings.controller`` and judge it.

    Every controller gets the stance analysis (7.31)-(7.32), pushes, loads, ``--state
    estimated`` and ``--com-step``, or a one-line refusal naming it and the reason
    (:func:`balance.control.controller_protocol.refusal`).

    Returns:
        The :class:`ValidationReport` (metrics in SI units, world frame).

    Raises:
        RobotModelError, PostureUnreachable, SimulationError, InvalidInputError.
    """
    settings = for_scene(settings or ValidationSettings(duration=motion_run.run_length(scene)),
                         scene)
    motion_reach.check_motion_run(scene, settings)
    for push in settings.pushes:
        if push.start >= settings.duration:
            raise InvalidInputError(f"push on {push.body!r} starts at {push.start:g} s, after the "
                                    f"end of the {settings.duration:g} s run")
    if settings.com_step is not None:
        refuse(settings.controller, "com_step")
    if scene.table is not None and settings.controller == "lipm-mpc":  # its own servo world
        raise InvalidInputError(f"{scene.file}: table: is pushed under the MCB's controllers, "
                                "not lipm-mpc (position-servoed legs)")
    prepared = prepare_validation(scene, settings)
    rank, blind = stance_analysis(prepared.robot, prepared.controller, prepared.profile,
                                  settings.disturbance_bodies or None)
    estimator = None if settings.state == "true" else table_5_1_estimator(
        prepared.robot, prepared.scene, prepared.controller.supports, prepared.world.data.qpos,
        alpha_imu=settings.alpha_imu, imu=settings.imu)
    pushes = (*settings.pushes, *motion_run.motion_pushes(scene))
    for push in pushes:
        if push.body not in {prepared.world.model.body(i).name
                             for i in range(prepared.world.model.nbody)}:
            raise InvalidInputError(f"push body {push.body!r} is not a body of the robot")
    schedule = motion_run.chain_schedules(prepared.schedule, settings.schedule)
    if settings.com_step is not None:  # li-mpc previews it too (its MPC's horizon)
        schedule = _step_schedule(settings.com_step, prepared.controller, schedule)
    if scene.table is not None:  # the hands' set points push the table (balance.sim.table)
        schedule = table_schedule(scene.table, prepared.controller, schedule)
    trajectory = run(prepared.world, prepared.controller, duration=settings.duration,
                     pushes=pushes, schedule=schedule, loads=prepared.loads,
                     estimator=estimator, load_scale=motion_run.load_scale(prepared))
    metrics = compute_metrics(trajectory, settle=settings.settle,
                              fall_distance=settings.fall_distance,
                              surface_supports=motion_run.surface_supports(scene),
                              frictionless=[c.friction == 0.0 for c in scene.contacts])
    notes = list(prepared.notes)
    if scene.table is not None:
        world = prepared.world
        notes.append(f"the table slid {table_displacement(world.model, world.data):.3f} m")
    metrics, phases = motion_metrics.by_phase(scene, trajectory, metrics, settings, notes)
    mcb = prepared.controller.mcb
    hook = None if mcb is None else mcb.com_wrench_hook  # MCB-ACT's V_P gradient (6.101)
    notes += [hook.summary()] if hook is not None else []
    if not rank.full:
        notes.append(rank.note())
    weight = prepared.robot.mass * float(np.linalg.norm(scene.gravity))
    sacrificed = _assumption_notes(metrics, weight, settings, notes)
    outcome = _outcome(metrics, settings, notes)
    energy, trajectory = pc_report(prepared.controller, trajectory, notes)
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
                            else estimator.orientation_error_max,
                            task_residuals=hmcb_residuals(prepared, trajectory, settings, weight,
                                                          metrics.fall_time), energy=energy,
                            phases=phases)


def _step_schedule(step: ComStep, controller: BalanceController,
                   inner: Callable[[float, BalanceController], None] | None):
    """Return schedule(t, controller): `step` on the controller's set point, then `inner`."""
    target = step.preview(controller.com_target)

    def schedule(t: float, ctl: BalanceController) -> None:
        ctl.set_com_target(target(t))
        if inner is not None:
            inner(t, ctl)

    return schedule
