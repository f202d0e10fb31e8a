"""`LipmMpcController`: interaction-aware balancing of thesis 8.1 (Fig. 8.1).

The lower body is position-actuated.

One :meth:`LipmMpcController.step` at 1 kHz:
1. the momentum observer (8.6)-(8.7) on the whole body (measured joint torques, the feet's
   wrenches, nu), its estimate mapped to the hands (8.9) and to the LIPM's disturbance
   e = (tau_x, tau_y) about W (8.16);
2. the LIPM MPC's CoP p_d = K_zeta zeta + K_e e (8.15) (K_e = 0: the run without the observer's
   input), zeta the CoM's offset from its set point and velocity;
3. the ZMP controller (8.19) moves the CoM set point of the legs, :class:`LegIk` turns it into
   leg and waist joint angles for the position servos;
4. the upper body: each hand on a Cartesian compliance (Ch. 4) relative to the hip, plus gravity
   compensation of the arm joints.
Returns MuJoCo's ctrl: joint angles [rad] for the servos, torques [N m] for the arm motors.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from balance.control.compliance import CartesianCompliance
from balance.control.lipm_mpc import LipmGains
from balance.control.momentum_observer import (
    MomentumObserver,
    disturbance_torques,
    interaction_wrenches,
)
from balance.control.zmp_position_controller import LegIk, ZmpPositionController, measured_cop
from balance.conventions import mujoco_to_pinocchio_state
from balance.dynamics.robot_model import RobotModel

__all__ = ["HandTask", "LipmMpcController", "LipmMpcStep"]

_LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


@dataclass
class HandTask:
    """A hand held by a compliance at `offset` [m] from the base and `rotation`, base axes.

    The controller reads `offset` at every step: move it to push (8.1.5's 9 cm forward).
    """

    frame: str
    offset: np.ndarray
    rotation: np.ndarray


@dataclass
class LipmMpcStep:
    """What one step commanded and estimated.

    Attributes:
        ctrl: MuJoCo's ctrl (nu,).
        com: x_c (3,) [m]; com_target: x_c,d of the legs (2,).
        cop_desired, cop_measured: (2,) [m], world x-y.
        hand_wrenches: the observer's F_obsv_int (psi_int, 6), on the robot, world axes.
        disturbance: e = (tau_x, tau_y) [N m] about W.
    """

    ctrl: np.ndarray
    com: np.ndarray
    com_target: np.ndarray
    cop_desired: np.ndarray
    cop_measured: np.ndarray
    hand_wrenches: np.ndarray
    disturbance: np.ndarray


class LipmMpcController:
    """Thesis 8.1 with a momentum observer, for a robot whose leg/waist actuators are servos.

    Args:
        robot: the Pinocchio model.
        gains: the LIPM MPC gains (8.15).
        zmp: the ZMP controller (8.19), started at the CoM set point.
        leg_ik: the legs' IK (feet held).
        feet: the foot frames (their measured wrenches enter the observer and the CoP).
        hands: the hands' compliance tasks.
        hand_compliance: the compliance of each hand (ref W).
        observer: the momentum observer.
        com_setpoint: x_c,d of the MPC (3,) [m]; W's origin is below it on the floor.
        floor_height: [m].
        servo_joints: indices (among the n joints) on position servos; the rest torque motors.
        use_disturbance: K_e != 0 (True) or K_e = 0.
        posture_stiffness, posture_damping: the arm joints' PD toward the start posture
            [N m/rad, N m s/rad] (the MCB's (6.33) defaults).
    """

    def __init__(self, robot: RobotModel, *, gains: LipmGains, zmp: ZmpPositionController,
                 leg_ik: LegIk, feet: Sequence[str], hands: Sequence[HandTask],
                 hand_compliance: CartesianCompliance, observer: MomentumObserver,
                 com_setpoint: np.ndarray, floor_height: float, servo_joints: np.ndarray,
                 use_disturbance: bool = True, posture_stiffness: float = 40.0,
                 posture_damping: float = 1.0) -> None:
        self.robot, self.gains, self.zmp, self.leg_ik = robot, gains, zmp, leg_ik
        self.feet = [robot.frame_id(f) for f in feet]
        self.hands = list(hands)
        self._hand_ids = [robot.frame_id(h.frame) for h in hands]
        self.compliance = hand_compliance
        self.observer = observer
        self.com_setpoint = np.array(com_setpoint, float)
        self.origin = np.array([com_setpoint[0], com_setpoint[1], floor_height])
        self.servo_joints = np.asarray(servo_joints, int)
        self.motor_joints = np.setdiff1d(np.arange(robot.n_joints), self.servo_joints)
        self.use_disturbance = use_disturbance
        self.posture_stiffness = float(posture_stiffness)
        self.posture_damping = float(posture_damping)
        self._hold = leg_ik.q[7:].copy()  # servo joints off the legs (the waist) hold these
        legs = leg_ik.joint_indices()
        self._held = np.setdiff1d(self.servo_joints, legs)
        self._q = np.zeros(robot.model.nq)
        self._v = np.zeros(robot.model.nv)
        self._data = robot.model.createData()

    def step(self, qpos: np.ndarray, qvel: np.ndarray, joint_torques: np.ndarray,
             foot_wrenches: np.ndarray) -> LipmMpcStep:
        """Return the commands for MuJoCo state (qpos, qvel).

        `joint_torques` (n,) are the actuators' measured torques, `foot_wrenches` (k, 6) the
        wrenches the floor applies to the feet, world axes about the foot frames.
        """
        model, data = self.robot.model, self._data
        q, v = self._q, self._v
        mujoco_to_pinocchio_state(qpos, qvel, q, v)
        pin.computeJointJacobians(model, data, q)
        pin.updateFramePlacements(model, data)
        mass = pin.crba(model, data, q)
        mass = np.triu(mass) + np.triu(mass, 1).T
        coriolis = pin.computeCoriolisMatrix(model, data, q, v)
        gravity = pin.computeGeneralizedGravity(model, data, q)
        com = pin.centerOfMass(model, data, q, v)
        com_velocity = np.array(data.vcom[0])
        foot_positions = np.array([data.oMf[f].translation for f in self.feet])
        rate = coriolis.T @ v - gravity
        rate[6:] += joint_torques
        for f, wrench in zip(self.feet, foot_wrenches, strict=True):
            rate += pin.getFrameJacobian(model, data, f, _LWA).T @ wrench
        tau_obsv = self.observer.update(mass @ v, rate)
        hand_jac = np.array([pin.getFrameJacobian(model, data, h, _LWA)
                             for h in self._hand_ids]).reshape(-1, model.nv)
        hand_positions = np.array([data.oMf[h].translation
                                   for h in self._hand_ids]).reshape(-1, 3)
        if self._hand_ids:
            hand_wrenches = interaction_wrenches(tau_obsv, hand_jac).reshape(-1, 6)
            disturbance = disturbance_torques(hand_wrenches, hand_positions, self.origin)
        else:  # (8.8): no interaction end effector, no disturbance input
            hand_wrenches, disturbance = np.zeros((0, 6)), np.zeros(2)
        zeta = np.concatenate([com[:2] - self.origin[:2], com_velocity[:2]])
        cop_w = self.gains.cop(zeta, np.zeros(4), disturbance,
                               use_disturbance=self.use_disturbance)
        cop_desired = self.origin[:2] + cop_w
        cop = measured_cop(foot_wrenches, foot_positions, self.origin[2])
        target = self.zmp.update(cop_desired, cop)
        joints = q[7:].copy()
        joints[self._held] = self._hold[self._held]
        reference = self.leg_ik.solve(target, joints)
        ctrl = np.zeros(self.robot.n_joints)
        ctrl[self.servo_joints] = reference[7 + self.servo_joints]
        ctrl[self.motor_joints] = self._arm_torques(q, v, gravity, hand_jac, hand_positions)
        return LipmMpcStep(ctrl, com.copy(), target.copy(), cop_desired, cop, hand_wrenches,
                           disturbance)

    def _arm_torques(self, q, v, gravity, hand_jac, hand_positions) -> np.ndarray:
        """Return the motor joints' torques.

        Gravity compensation + J^T F_cpl of each hand, plus a joint PD toward the start
        posture (6.33's gains) that holds free arms.
        """
        data = self._data
        base = data.oMi[1]
        tau = gravity[6:].copy()
        tau -= self.posture_stiffness * (q[7:] - self._hold) + self.posture_damping * v[6:]
        for k, task in enumerate(self.hands):
            placement = data.oMf[self._hand_ids[k]]
            jac = hand_jac[6 * k:6 * k + 6]
            target = base.translation + base.rotation @ task.offset
            wrench, _ = self.compliance.evaluate(hand_positions[k], placement.rotation,
                                                 jac @ v, target,
                                                 base.rotation @ task.rotation)
            tau += jac[:, 6:].T @ wrench
        return tau[self.motor_joints]
