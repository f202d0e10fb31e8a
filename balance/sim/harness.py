"""The simulation loop: 1 kHz control on the simulator's state, pushes, recording."""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence

import mujoco
import numpy as np

from balance.control.mcb_controller import McbController
from balance.exceptions import SimulationError
from balance.sim.blas_threads import single_threaded_blas
from balance.sim.pushes import Push
from balance.sim.trajectory import Trajectory
from balance.sim.world_builder import World

__all__ = ["measured_contact_wrenches", "run"]


def measured_contact_wrenches(world: World, support_ids: tuple[np.ndarray, np.ndarray],
                              points: np.ndarray) -> np.ndarray:
    """Return the simulated wrench (psi_sup, 6) [N, N·m] the surfaces apply to each support.

    `support_ids` is ``world.support_ids(names)`` (computed once per run). World axes, about
    `points` (psi_sup, 3) (the support frames' origins). A MuJoCo contact
    between a scene surface and the robot is credited to the support whose robot body it
    touches (`World.contact_bodies`); only when that body carries no support, or several, to
    the support the surface belongs to. (Surfaces extend past their contacts, so a wide foot
    can stand partly on its neighbour's surface.)
    """
    model, data = world.model, world.data
    geoms, bodies = support_ids
    out = np.zeros((geoms.shape[0], 6))
    if data.ncon == 0:
        return out
    contacts = data.contact
    geom1, geom2 = contacts.geom1, contacts.geom2
    first = geom1[:, None] == geoms[None, :]  # the surface is geom1: force on geom2 is +f
    second = geom2[:, None] == geoms[None, :]
    hit = first.any(axis=1) | second.any(axis=1)
    if not hit.any():
        return out
    rows = np.flatnonzero(hit)
    first, second = first[rows], second[rows]
    on_geom1 = first.any(axis=1)
    sign = np.where(on_geom1, 1.0, -1.0)
    robot_body = model.geom_bodyid[np.where(on_geom1, geom2[rows], geom1[rows])]
    by_body = robot_body[:, None] == bodies[None, :]
    unique = by_body.sum(axis=1) == 1
    owner = np.where(unique[:, None], by_body, first | second).astype(float)  # (k, psi_sup)
    forces = contact_forces_local(model, data, rows)
    frames = contacts.frame[rows].reshape(-1, 3, 3)
    f = sign[:, None] * np.einsum("kij,ki->kj", frames, forces)  # frame^T f_local
    r = contacts.pos[rows] - owner @ points
    torque = np.empty_like(f)
    torque[:, 0] = r[:, 1] * f[:, 2] - r[:, 2] * f[:, 1]
    torque[:, 1] = r[:, 2] * f[:, 0] - r[:, 0] * f[:, 2]
    torque[:, 2] = r[:, 0] * f[:, 1] - r[:, 1] * f[:, 0]
    out[:, :3] = owner.T @ f
    out[:, 3:] = owner.T @ torque
    return out


def contact_forces_local(model: mujoco.MjModel, data: mujoco.MjData,
                         rows: np.ndarray) -> np.ndarray:
    """Return the forces (k, 3) [N] of MuJoCo contacts `rows` in their contact frames.

    (normal, tangent 1, tangent 2), as ``mj_contactForce`` gives them. With elliptic cones (the
    worlds Stancelab builds) these are the contacts' constraint forces themselves, read from
    ``efc_force`` in one array expression; pyramidal cones go through ``mj_contactForce``.
    """
    forces = np.zeros((rows.shape[0], 3))
    if model.opt.cone != mujoco.mjtCone.mjCONE_ELLIPTIC:
        local = np.zeros(6)
        for k, c in enumerate(rows.tolist()):
            mujoco.mj_contactForce(model, data, c, local)
            forces[k] = local[:3]
        return forces
    address = data.contact.efc_address[rows]
    dim = data.contact.dim[rows]
    active = address >= 0  # excluded contacts carry no force
    forces[active, 0] = data.efc_force[address[active]]
    frictional = active & (dim >= 3)
    tangential = address[frictional]
    forces[frictional, 1] = data.efc_force[tangential + 1]
    forces[frictional, 2] = data.efc_force[tangential + 2]
    return forces


def run(world: World, controller: McbController, *, duration: float,
        pushes: Sequence[Push] = (),
        schedule: Callable[[float, McbController], None] | None = None,
        qpos_every: int = 20) -> Trajectory:
    """Simulate `duration` [s] with `controller` at every simulator step (1 kHz by default).

    Args:
        world: the compiled world (its data is advanced).
        controller: the MCB controller, called at every simulator step.
        duration: simulated time [s].
        pushes: pushes to apply.
        schedule: called as schedule(t, controller) before each step (moving set points).
        qpos_every: stride [steps] of the recorded configurations.

    Raises:
        SimulationError: the state becomes non-finite.
    """
    model = world.model
    steps = int(round(duration / world.timestep))
    names = tuple(s.name for s in controller.supports)
    psi = len(controller.frames)
    n = controller.robot.n_joints
    body_ids = {p.body: model.body(p.body).id for p in pushes}
    rec_t = np.zeros(steps)
    rec_com = np.zeros((steps, 3))
    rec_target = np.zeros((steps, 3))
    rec_pos = np.zeros((steps, len(names), 3))
    rec_rot = np.zeros((steps, len(names), 3, 3))
    rec_cmd = np.zeros((steps, psi, 6))
    rec_meas = np.zeros((steps, len(names), 6))
    rec_tau = np.zeros((steps, n))
    rec_ok = np.zeros(steps, dtype=bool)
    rec_status: list[str] = []
    rec_time = np.zeros((steps, 3))
    rec_qpos = []
    normals = None
    start_wall = time.perf_counter()
    with single_threaded_blas():
        normals = _loop(world, controller, steps, pushes, schedule, qpos_every, body_ids, names,
                        (rec_t, rec_com, rec_target, rec_pos, rec_rot, rec_cmd, rec_meas, rec_tau,
                         rec_ok, rec_status, rec_time, rec_qpos))
    wall = time.perf_counter() - start_wall
    return Trajectory(rec_t, rec_com, rec_target, names, rec_pos, rec_rot, rec_cmd, rec_meas,
                      normals if normals is not None else np.zeros((len(names), 3)), rec_tau,
                      controller.robot.torque_limits.copy(), rec_ok, tuple(rec_status),
                      rec_time, np.array(rec_qpos), qpos_every, wall)


def _loop(world, controller, steps, pushes, schedule, qpos_every, body_ids, names, records):
    (rec_t, rec_com, rec_target, rec_pos, rec_rot, rec_cmd, rec_meas, rec_tau, rec_ok,
     rec_status, rec_time, rec_qpos) = records
    model, data = world.model, world.data
    support_ids = world.support_ids(names)
    normals = None
    for k in range(steps):
        t = data.time
        if schedule is not None:
            schedule(t, controller)
        out = controller.step(data.qpos, data.qvel)
        data.ctrl[:] = out.torques
        data.xfrc_applied[:] = 0.0
        for push in pushes:
            if push.active(t):
                data.xfrc_applied[body_ids[push.body], :3] += push.force
        t0 = time.perf_counter()
        mujoco.mj_step(model, data)
        t_sim = time.perf_counter() - t0
        if not np.all(np.isfinite(data.qpos)):
            raise SimulationError(f"the simulation diverged at t = {t:.3f} s")
        kinematics = controller.kinematics  # the robot state this step's control used
        positions = kinematics.positions[:len(names)]
        rec_rot[k] = kinematics.rotations[:len(names)]
        if normals is None:
            normals = kinematics.rotations[:len(names), :, 2].copy()
        rec_t[k] = t
        rec_com[k] = kinematics.com
        rec_target[k] = controller.com_target
        rec_pos[k] = positions
        rec_cmd[k] = out.wrenches
        rec_meas[k] = measured_contact_wrenches(world, support_ids, positions)
        rec_tau[k] = out.torques
        rec_ok[k] = out.qp_solved
        rec_status.append(out.qp_status)
        rec_time[k] = (out.time_dynamics, out.time_qp, t_sim)
        if k % qpos_every == 0:
            rec_qpos.append(data.qpos.copy())
    return normals
