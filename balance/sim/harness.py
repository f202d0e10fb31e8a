"""The simulation loop: 1 kHz control on the simulator's state, pushes, recording.

The controller reads the robot's part of qpos/qvel (a world's platform joints come after it);
the world's ``drives`` (moving platforms' servos) act before each step.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import InitVar, dataclass, field

import mujoco
import numpy as np

from balance.control.controller_protocol import BalanceController
from balance.control.qp_status import QpStatus
from balance.exceptions import SimulationError
from balance.sim.base_estimation import BaseStateEstimator
from balance.sim.blas_threads import single_threaded_blas
from balance.sim.contact_log import ContactLog, contact_forces_local, support_wrenches
from balance.sim.frozen_gc import frozen_gc
from balance.sim.pushes import Push
from balance.sim.scene_loads import AppliedLoad, LoadApplier, apply_loads
from balance.sim.trajectory import Trajectory
from balance.sim.world_builder import World

__all__ = ["contact_forces_local", "measured_contact_wrenches", "run"]


def measured_contact_wrenches(world: World, support_ids: tuple[np.ndarray, np.ndarray],
                              points: np.ndarray) -> np.ndarray:
    """Return the simulated wrench (psi_sup, 6) [N, N·m] the surfaces apply to each support now.

    `support_ids` is ``world.support_ids(names)`` (computed once per run). World axes, about
    `points` (psi_sup, 3) (the support frames' origins); crediting rules in
    :mod:`balance.sim.contact_log` (:class:`ContactLog` does this for a whole run at once).
    """
    model, data = world.model, world.data
    n = data.ncon
    contacts = data.contact
    rows = {"step": np.zeros(n, dtype=int), "geom1": contacts.geom1, "geom2": contacts.geom2,
            "frame": contacts.frame, "pos": contacts.pos,
            "force": contact_forces_local(model, data, np.arange(n))}
    return support_wrenches(model, support_ids, rows, np.asarray(points, float)[None])[0]


def run(world: World, controller: BalanceController, *, duration: float,
        pushes: Sequence[Push] = (),
        schedule: Callable[[float, BalanceController], None] | None = None,
        qpos_every: int = 20, loads: Sequence[AppliedLoad] = (),
        estimator: BaseStateEstimator | None = None,
        load_scale: Callable[[float], np.ndarray] | None = None) -> Trajectory:
    """Simulate `duration` [s] with `controller` at every simulator step (1 kHz by default).

    Args:
        world: the compiled world (its data is advanced).
        controller: any :class:`BalanceController`, called at every simulator step.
        duration: simulated time [s].
        pushes: pushes to apply.
        schedule: called as schedule(t, controller) before each step (moving set points).
        qpos_every: stride [steps] of the recorded configurations.
        loads: the scene's loads, each a constant wrench at a point fixed on its body.
        estimator: when given, the controller reads its base estimate (thesis 5.2) instead of
            the simulator's true base state (the recorded CoM stays the true one).
        load_scale: load_scale(t) -> (len(loads),) the fraction of each load acting at t (a
            motion's load events); default: all of each, always.

    Raises:
        SimulationError: the state becomes non-finite.
    """
    model = world.model
    steps = int(round(duration / world.timestep))
    names = tuple(s.name for s in controller.supports)
    body_ids = {p.body: model.body(p.body).id for p in pushes}
    extras = _Extras(apply_loads(model, loads) if loads else None, estimator, load_scale)
    records = _Records(steps=steps, n_supports=len(names), n_tasks=len(controller.frames),
                       n_joints=controller.robot.n_joints, log=ContactLog(model))
    start_wall = time.perf_counter()
    with single_threaded_blas(), frozen_gc():
        normals = _loop(world, controller, steps, pushes, schedule, qpos_every, body_ids,
                        len(names), records, extras)
    measured = records.log.wrenches(world.support_ids(names), records.positions)  # at once
    return Trajectory(
        time=records.time, com=records.com, com_target=records.com_target,
        support_names=names, frame_positions=records.positions,
        frame_rotations=records.rotations, commanded=records.commanded, measured=measured,
        normals=normals if normals is not None else np.zeros((len(names), 3)),
        torques=records.torques, torque_limits=controller.robot.torque_limits.copy(),
        qp_solved=records.qp_solved, qp_status=tuple(records.qp_status),
        step_time=records.step_time, qpos=np.array(records.qpos), qpos_every=qpos_every,
        wall_time=time.perf_counter() - start_wall,
        delta_c=records.delta_c if records.has_delta_c else None,  # None: it has no CoM wrench
        storage=records.storage[:, 0] if records.has_storage else None,  # None: no V (6.23)
        power=records.storage[:, 1:] if records.has_storage else None,
        joint_power=records.joint_power)


@dataclass(frozen=True)
class _Extras:
    """What a run adds to the plain loop: the scene's loads, a base-state estimator."""

    loads: LoadApplier | None
    estimator: BaseStateEstimator | None
    load_scale: Callable[[float], np.ndarray] | None = None


@dataclass
class _Records:
    """The run's preallocated per-step buffers (T steps), filled by :func:`_loop`."""

    steps: InitVar[int]
    n_supports: InitVar[int]
    n_tasks: InitVar[int]
    n_joints: InitVar[int]
    log: ContactLog
    time: np.ndarray = field(init=False)
    com: np.ndarray = field(init=False)
    com_target: np.ndarray = field(init=False)
    positions: np.ndarray = field(init=False)
    rotations: np.ndarray = field(init=False)
    commanded: np.ndarray = field(init=False)
    torques: np.ndarray = field(init=False)
    qp_solved: np.ndarray = field(init=False)
    step_time: np.ndarray = field(init=False)
    delta_c: np.ndarray = field(init=False)
    storage: np.ndarray = field(init=False)
    joint_power: np.ndarray = field(init=False)
    has_storage: bool = field(init=False, default=True)  # every step gave storage_terms()
    has_delta_c: bool = field(init=False, default=True)  # every step gave delta_c
    qp_status: list[QpStatus] = field(init=False, default_factory=list)
    qpos: list[np.ndarray] = field(init=False, default_factory=list)

    def __post_init__(self, steps: int, n_supports: int, n_tasks: int, n_joints: int) -> None:
        self.time = np.zeros(steps)
        self.com = np.zeros((steps, 3))
        self.com_target = np.zeros((steps, 3))
        self.positions = np.zeros((steps, n_supports, 3))
        self.rotations = np.zeros((steps, n_supports, 3, 3))
        self.commanded = np.zeros((steps, n_tasks, 6))
        self.torques = np.zeros((steps, n_joints))
        self.qp_solved = np.zeros(steps, dtype=bool)
        self.step_time = np.zeros((steps, 3))
        self.delta_c = np.zeros((steps, 6))
        self.storage = np.zeros((steps, 4))  # V, dissipation, support power, external power
        self.joint_power = np.zeros(steps)  # qdot^T tau [W]


def _loop(world, controller, steps, pushes, schedule, qpos_every, body_ids, n_sup,  # noqa: PLR0913
          records: _Records, extras: _Extras):
    model, data = world.model, world.data
    normals = None
    driven = np.unique(np.array([*body_ids.values(),
                                 *(extras.loads.ids if extras.loads else ())], dtype=int))
    velocity = np.zeros(6)
    base = int(model.jnt_bodyid[0])  # the free joint's body
    estimator = extras.estimator
    nv = controller.robot.model.nv  # the robot's qpos, qvel: views of the data's arrays
    qpos, qvel = data.qpos[:controller.robot.model.nq], data.qvel[:nv]
    for k in range(steps):
        t = data.time
        if schedule is not None:
            schedule(t, controller)
        if estimator is None:
            out = controller.step(qpos, qvel)
        else:  # lifted supports (no commanded normal force) get alpha_i = 0
            loaded = ((records.commanded[k - 1, :n_sup, :3] * normals).sum(axis=1) > 1.0
                      if k and normals is not None else None)
            out = controller.step(*estimator.estimate(qpos, qvel, t, loaded))
        data.ctrl[:] = out.torques if out.ctrl is None else out.ctrl  # servo angles, or tau
        records.joint_power[k] = qvel[6:] @ out.torques
        _apply_external(world, extras, pushes, body_ids, t)
        _record_assumptions(records, k, out, controller.storage_terms(), model, data, driven,
                            velocity)
        t0 = time.perf_counter()
        mujoco.mj_step(model, data)
        t_sim = time.perf_counter() - t0
        if not np.all(np.isfinite(data.qpos)):
            raise SimulationError(f"the simulation diverged at t = {t:.3f} s")
        kinematics = controller.kinematics  # the robot state this step's control used
        records.rotations[k] = kinematics.rotations[:n_sup]
        if normals is None:  # the surfaces' normals, fixed (Assumption 3.2)
            normals = controller.surface_rotations[:, :, 2].copy()
        records.time[k] = t
        # the true CoM (MuJoCo's, at the state this step read) when the controller estimates
        records.com[k] = kinematics.com if estimator is None else data.subtree_com[base]
        records.com_target[k] = controller.com_target
        records.positions[k] = kinematics.positions[:n_sup]
        records.commanded[k] = out.wrenches
        records.log.record(k, data)  # measured wrenches: after the run (ContactLog)
        records.torques[k] = out.torques
        records.qp_solved[k] = out.qp_solved
        records.qp_status.append(out.qp_status)
        records.step_time[k] = (out.time_dynamics, out.time_qp, t_sim)
        if k % qpos_every == 0:
            records.qpos.append(data.qpos.copy())
    return normals


def _apply_external(world: World, extras: _Extras, pushes: Sequence[Push],
                    body_ids: dict[str, int], t: float) -> None:
    """Drive the ground platforms, apply the scene's loads (scaled at t) and the active pushes."""
    data = world.data
    data.xfrc_applied[:] = 0.0
    for drive in world.drives:
        drive(t, data)
    if extras.loads is not None:
        if extras.load_scale is not None:
            extras.loads.scale[:] = extras.load_scale(t)
        extras.loads(data)
    for push in pushes:
        if push.active(t):
            data.xfrc_applied[body_ids[push.body], :3] += push.force


def _record_assumptions(records: _Records, k: int, out, storage, model, data, driven,
                        velocity) -> None:
    """Record delta_c (6.10) and the storage V with the power terms of (6.27) at step k."""
    external = 0.0  # nu^T tau_ext of the pushes and loads: f . v_com + tau . omega
    for body in driven:
        mujoco.mj_objectVelocity(model, data, mujoco.mjtObj.mjOBJ_BODY, body, velocity, 0)
        applied = data.xfrc_applied[body]
        external += applied[:3] @ velocity[3:] + applied[3:] @ velocity[:3]
    if storage is None:  # the controller's (kinetic, dissipation, support power), or none
        records.has_storage = False
    else:
        kinetic, dissipation, support_power = storage
        records.storage[k] = (kinetic + out.energy, dissipation, support_power, external)
    if out.delta_c is None:
        records.has_delta_c = False
    else:
        records.delta_c[k] = out.delta_c
