"""Build the thesis 8.1 setup for a prepared stance: a position-actuated world, a LIPM MPC.

The controller comes with its observer, ZMP controller, leg IK and hand compliances.

Defaults (the thesis gives none for 8.1): LIPM MPC T = 20 ms, N = 50, Q_zeta = diag(100, 100,
1, 1), Q_u = 1, Q_e = 10; K_obsv = 50 /s; K_ZMP such that m omega0^2 K_ZMP = 4 /s; leg and
waist servos kp = 8000 N m/rad, kv = 100 N m s/rad; hands 300 N/m, 20 N m/rad.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from balance.control.compliance import CartesianCompliance
from balance.control.lipm_mpc import LipmModel, lipm_mpc_gains
from balance.control.lipm_mpc_controller import HandTask, LipmMpcController
from balance.control.momentum_observer import MomentumObserver
from balance.control.zmp_position_controller import LegIk, ZmpPositionController
from balance.conventions import mujoco_to_pinocchio_q
from balance.posture.scene_posture import contact_frame_name
from balance.robots.position_servos import position_servo_loader
from balance.sim.world_builder import World, build_world

__all__ = ["LipmSettings", "hand_push_schedule", "lipm_setup"]


@dataclass(frozen=True, kw_only=True)
class LipmSettings:
    """The 8.1 parameters (see the module docstring for the defaults' rationale)."""

    period: float = 0.02
    horizon: int = 50
    q_zeta: tuple[float, float, float, float] = (100.0, 100.0, 1.0, 1.0)
    q_u: float = 1.0
    q_e: float = 10.0
    observer_gain: float = 50.0
    zmp_rate: float = 4.0
    zmp_sign: float = -1.0
    servo_kp: float = 8000.0
    servo_kv: float = 100.0
    hand_stiffness: float = 300.0
    hand_rot_stiffness: float = 20.0
    hand_damping: float = 20.0
    use_disturbance: bool = True


def hand_push_schedule(controller: LipmMpcController, push: np.ndarray, *, start: float,
                       ramp: float):
    """Return schedule(t, controller) that pushes the hands' set points.

    Each moves by `push` (3,) [m] (world axes at the start posture, held relative to the hip)
    over [start, start + ramp] s.
    """
    offsets = [task.offset.copy() for task in controller.hands]
    local = controller.robot.base_rotation().T @ np.asarray(push, float)

    def schedule(t: float, ctl: LipmMpcController) -> None:
        s = min(1.0, max(0.0, (t - start) / ramp))
        for task, offset in zip(ctl.hands, offsets, strict=True):
            task.offset = offset + s * local

    return schedule


def lipm_setup(prepared, *, feet: tuple[str, ...], hands: tuple[str, ...],
               settings: LipmSettings = LipmSettings(), timestep: float = 0.001
               ) -> tuple[World, LipmMpcController]:
    """Return (world with the legs and waist on servos, controller) for a :class:`PreparedRun`.

    `feet` and `hands` are contact frames of the prepared scene; the hands are compliance tasks
    (not supports) at their posture poses relative to the base.
    """
    robot = prepared.robot
    q0 = mujoco_to_pinocchio_q(prepared.world.data.qpos)
    robot.update(q0)
    ik = LegIk(robot, feet, [robot.frame_transform(f) for f in feet], q0)
    legs = ik.joint_indices()
    waist = np.array([k for k, name in enumerate(robot.joint_names) if name.startswith("waist")],
                     int)
    servo = np.union1d(legs, waist)
    names = {robot.joint_names[k] for k in servo}
    frame_of = {c.name: contact_frame_name(c) for c in prepared.scene.contacts}
    world = build_world(prepared.scene, prepared.profile, prepared.world.data.qpos.copy(),
                        frame_of=frame_of, timestep=timestep,
                        load_robot=position_servo_loader(names, kp=settings.servo_kp,
                                                         kv=settings.servo_kv))
    world.data.ctrl[:] = 0.0
    base = robot.base_rotation(), q0[:3]
    tasks = []
    for h in hands:
        pose = robot.frame_transform(h)
        tasks.append(HandTask(h, base[0].T @ (pose.translation - base[1]),
                              base[0].T @ pose.rotation))
    com = robot.com()
    floor = float(np.mean([robot.frame_position(f)[2] for f in feet]))
    model = LipmModel(mass=robot.mass, height=float(com[2] - floor), period=settings.period)
    gains = lipm_mpc_gains(model, horizon=settings.horizon, q_zeta=np.array(settings.q_zeta),
                           q_u=settings.q_u, q_e=settings.q_e)
    zmp = ZmpPositionController(mass=robot.mass, omega0=model.omega0,
                                gain=np.full(2, settings.zmp_rate
                                             / (robot.mass * model.omega0**2)),
                                period=timestep, start=com[:2], sign=settings.zmp_sign)
    k, kr, d = settings.hand_stiffness, settings.hand_rot_stiffness, settings.hand_damping
    compliance = CartesianCompliance(k * np.eye(3), kr * np.eye(3),
                                     np.diag([d, d, d, 1.0, 1.0, 1.0]))
    observer = MomentumObserver(np.full(robot.model.nv, settings.observer_gain), timestep)
    controller = LipmMpcController(robot, gains=gains, zmp=zmp, leg_ik=ik, feet=feet,
                                   hands=tasks, hand_compliance=compliance, observer=observer,
                                   com_setpoint=com, floor_height=floor, servo_joints=servo,
                                   use_disturbance=settings.use_disturbance)
    q_init = q0[7:]
    for a in range(world.model.nu):
        j = world.model.jnt_dofadr[world.model.actuator_trnid[a, 0]] - 6
        if j in servo:
            world.data.ctrl[a] = q_init[j]
    return world, controller
