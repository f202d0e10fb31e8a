"""The simulation loop: 1 kHz control on the simulator's state, pushes, recording."""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence

import mujoco
import numpy as np

from balance.control.mcb_controller import McbController
from balance.exceptions import SimulationError
from balance.sim.base_estimation import BaseStateEstimator
from balance.sim.blas_threads import single_threaded_blas
from balance.sim.contact_log import ContactLog, contact_forces_local, support_wrenches
from balance.sim.frozen_gc import frozen_gc
from balance.sim.pushes import Push
from balance.sim.scene_loads import AppliedLoad, apply_loads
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


def run(world: World, controller: McbController, *, duration: float,
        pushes: Sequence[Push] = (),
        schedule: Callable[[float, McbController], None] | None = None,
        qpos_every: int = 20, loads: Sequence[AppliedLoad] = (),
        estimator: BaseStateEstimator | None = None) -> Trajectory:
    """Simulate `duration` [s] with `controller` at every simulator step (1 kHz by default).

    Args:
        world: the compiled world (its data is advanced).
        controller: the MCB controller, called at every simulator step.
        duration: simulated time [s].
        pushes: pushes to apply.
        schedule: called as schedule(t, controller) before each step (moving set points).
        qpos_every: stride [steps] of the recorded configurations.
        loads: the scene's loads, each a constant wrench at a point fixed on its body.
        estimator: when given, the controller reads its base estimate (thesis 5.2) instead of
            the simulator's true base state.

    Raises:
        SimulationError: the state becomes non-finite.
    """
    model = world.model
    steps = int(round(duration / world.timestep))
    names = tuple(s.name for s in controller.supports)
    psi = len(controller.frames)
    n = controller.robot.n_joints
    body_ids = {p.body: model.body(p.body).id for p in pushes}
    applier = apply_loads(model, loads) if loads else None
    rec_t = np.zeros(steps)
    rec_com = np.zeros((steps, 3))
    rec_target = np.zeros((steps, 3))
    rec_pos = np.zeros((steps, len(names), 3))
    rec_rot = np.zeros((steps, len(names), 3, 3))
    rec_cmd = np.zeros((steps, psi, 6))
    log = ContactLog(model)
    rec_tau = np.zeros((steps, n))
    rec_ok = np.zeros(steps, dtype=bool)
    rec_status: list[str] = []
    rec_time = np.zeros((steps, 3))
    rec_qpos = []
    rec_delta = np.zeros((steps, 6))
    rec_storage = np.zeros((steps, 4))
    normals = None
    start_wall = time.perf_counter()
    with single_threaded_blas(), frozen_gc():
        normals = _loop(world, controller, steps, pushes, schedule, qpos_every, body_ids, names,
                        applier, estimator,
                        (rec_t, rec_com, rec_target, rec_pos, rec_rot, rec_cmd, log, rec_tau,
                         rec_ok, rec_status, rec_time, rec_qpos, rec_delta, rec_storage))
    rec_meas = log.wrenches(world.support_ids(names), rec_pos)  # every step's, at once
    wall = time.perf_counter() - start_wall
    return Trajectory(rec_t, rec_com, rec_target, names, rec_pos, rec_rot, rec_cmd, rec_meas,
                      normals if normals is not None else np.zeros((len(names), 3)), rec_tau,
                      controller.robot.torque_limits.copy(), rec_ok, tuple(rec_status),
                      rec_time, np.array(rec_qpos), qpos_every, wall, rec_delta,
                      rec_storage[:, 0], rec_storage[:, 1:])


def _loop(world, controller, steps, pushes, schedule, qpos_every, body_ids, names, applier,
          estimator, records):
    (rec_t, rec_com, rec_target, rec_pos, rec_rot, rec_cmd, log, rec_tau, rec_ok,
     rec_status, rec_time, rec_qpos, rec_delta, rec_storage) = records
    model, data = world.model, world.data
    normals = None
    driven = np.unique(np.array([*body_ids.values(), *(applier.ids if applier else ())],
                                dtype=int))
    velocity = np.zeros(6)
    base = int(model.jnt_bodyid[0])  # the free joint's body
    for k in range(steps):
        t = data.time
        if schedule is not None:
            schedule(t, controller)
        if estimator is None:
            out = controller.step(data.qpos, data.qvel)
        else:  # lifted supports (no commanded normal force) get alpha_i = 0
            loaded = (rec_cmd[k - 1, :len(names), :3] * normals).sum(axis=1) > 1.0 \
                if k and normals is not None else None
            out = controller.step(*estimator.estimate(data.qpos, data.qvel, t, loaded))
        data.ctrl[:] = out.torques
        data.xfrc_applied[:] = 0.0
        if applier is not None:
            applier(data)
        for push in pushes:
            if push.active(t):
                data.xfrc_applied[body_ids[push.body], :3] += push.force
        external = 0.0  # nu^T tau_ext of the pushes and loads: f . v_com + tau . omega
        for body in driven:
            mujoco.mj_objectVelocity(model, data, mujoco.mjtObj.mjOBJ_BODY, body, velocity, 0)
            applied = data.xfrc_applied[body]
            external += applied[:3] @ velocity[3:] + applied[3:] @ velocity[:3]
        kinetic, dissipation, support_power = controller.storage_terms()
        rec_storage[k] = (kinetic + out.energy, dissipation, support_power, external)
        rec_delta[k] = out.delta_c
        t0 = time.perf_counter()
        mujoco.mj_step(model, data)
        t_sim = time.perf_counter() - t0
        if not np.all(np.isfinite(data.qpos)):
            raise SimulationError(f"the simulation diverged at t = {t:.3f} s")
        kinematics = controller.kinematics  # the robot state this step's control used
        positions = kinematics.positions[:len(names)]
        rec_rot[k] = kinematics.rotations[:len(names)]
        if normals is None:  # the surfaces' normals, fixed (Assumption 3.2)
            normals = controller.surface_rotations[:, :, 2].copy()
        rec_t[k] = t
        # the true CoM (MuJoCo's, at the state this step read) when the controller estimates
        rec_com[k] = kinematics.com if estimator is None else data.subtree_com[base]
        rec_target[k] = controller.com_target
        rec_pos[k] = positions
        rec_cmd[k] = out.wrenches
        log.record(k, data)  # measured wrenches: after the run (ContactLog)
        rec_tau[k] = out.torques
        rec_ok[k] = out.qp_solved
        rec_status.append(out.qp_status)
        rec_time[k] = (out.time_dynamics, out.time_qp, t_sim)
        if k % qpos_every == 0:
            rec_qpos.append(data.qpos.copy())
    return normals
