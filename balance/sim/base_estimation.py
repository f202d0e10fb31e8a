"""Base-state estimation from contact kinematics and an IMU (thesis 5.2, Table 5.1, (11.8)).

The controller reads (x_b, R_b, xdot_b, omega_b) of the floating base; TORO had no ground truth.
:class:`BaseStateEstimator` rebuilds them every step, in the thesis's mandatory order, from the
joint encoders (q, qdot: the simulator's), a simulated IMU (R_b and omega_b with white noise and
a yaw drift) and the supports' world poses (x_i, R_i), measured once when the contact is made
(the world is fixed at initialisation):

1. R_b: per contact R_b^(i) = R_i (^bR_i(q))^T, averaged with weights alpha_i by the quaternion
   mean (11.8) (signs aligned to one hemisphere); the kinematic and the IMU estimates split as
   R = R_ver R_hor (R_hor the least rotation taking R^T e_z to e_z, R_ver about the vertical);
   R_hor = mean(R_hor,kin, R_hor,IMU) with weight alpha_IMU on the IMU; R_b = R_ver,kin R_hor.
   A yaw drift of the IMU enters its R_ver only, which is discarded.
2. omega_b: per contact from omega_i = 0, omega_b^(i) = -R_b ^b omega_i(q, qdot), averaged; then
   blended with the IMU rate, alpha_IMU omega_IMU + (1 - alpha_IMU) omega_kin.
3. x_b^(i) = x_i - R_b ^b x_i(q), averaged (kinematics only).
4. xdot_b^(i) = -omega_b x (R_b ^b x_i) - R_b ^b v_i(q, qdot), averaged (kinematics only).

^b x_i, ^bR_i, ^b v_i, ^b omega_i are the contact frame's pose and velocity relative to the base,
in base axes (Pinocchio with the base at the origin). Weights (Table 5.1): the surface
contacts (soles, knees as rectangles) share 1 equally, point contacts and hands get 0 (if no
surface contact, the points share it); a contact that carries no load gets 0.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from balance.dynamics.robot_model import RobotModel
from feasibility.spatial import matrix_to_quat_wxyz, quat_wxyz_to_matrix

__all__ = ["BaseStateEstimator", "ImuModel", "quaternion_mean", "split_vertical",
           "table_5_1_estimator"]

_LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
_EZ = np.array([0.0, 0.0, 1.0])


@dataclass(frozen=True)
class ImuModel:
    """A simulated IMU on the base.

    Attributes:
        orientation_noise: standard deviation [rad] of a random rotation per step.
        rate_noise: standard deviation [rad/s] of the angular-rate noise per axis.
        yaw_drift: drift rate [rad/s] of the IMU's yaw about the world vertical.
        seed: numpy random seed (reproducible runs).
    """

    orientation_noise: float = 0.0
    rate_noise: float = 0.0
    yaw_drift: float = 0.0
    seed: int = 0


def quaternion_mean(quats: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """Return the weighted mean (w, x, y, z) of unit quaternions (11.8), one hemisphere.

    eta = sum alpha_i eta_i / |sum alpha_i eta_i|, each eta_i first flipped into the hemisphere
    of the highest-weight one (q and -q are the same rotation). Valid for nearby rotations.
    """
    reference = quats[int(np.argmax(weights))]
    signs = np.where(quats @ reference < 0.0, -1.0, 1.0)
    total = (weights * signs) @ quats
    return total / np.linalg.norm(total)


def split_vertical(rotation: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Return (R_ver, R_hor) with R = R_ver R_hor (thesis 5.2, after Fritsch 2013).

    R_hor is the least rotation taking b = R^T e_z to e_z (about b x e_z, a horizontal axis of
    the base frame), R_ver = R R_hor^T a rotation about the world vertical.
    """
    b = rotation.T @ _EZ
    axis = np.cross(b, _EZ)
    sin, cos = np.linalg.norm(axis), float(np.clip(b @ _EZ, -1.0, 1.0))
    if sin < 1e-15:
        horizontal = np.eye(3)
    else:
        horizontal = _axis_angle(axis / sin, np.arctan2(sin, cos))
    return rotation @ horizontal.T, horizontal


def _axis_angle(axis: np.ndarray, angle: float) -> np.ndarray:
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * (k @ k)


class BaseStateEstimator:
    """Estimates MuJoCo's base (qpos[:7], qvel[:6]) from the joints, the supports and an IMU.

    Args:
        robot: the robot model (its Pinocchio model; a data of its own is used).
        frames: the support frames.
        weights: alpha_i per support (normalised to sum 1).
        qpos: the MuJoCo state at which the contacts are made (their poses measured there).
        alpha_imu: trust in the IMU's horizontal orientation and rate, in [0, 1].
        imu: the simulated IMU.
    """

    def __init__(self, robot: RobotModel, frames: Sequence[str], weights: Sequence[float],
                 qpos: np.ndarray, *, alpha_imu: float = 1.0, imu: ImuModel = ImuModel()
                 ) -> None:
        if not 0.0 <= alpha_imu <= 1.0:
            raise ValueError(f"alpha_imu must be in [0, 1], got {alpha_imu}")
        self.model = robot.model
        self.data = robot.model.createData()
        self.frame_ids = [robot.frame_id(name) for name in frames]
        w = np.asarray(weights, float)
        self.weights = w / w.sum()
        self.alpha_imu = float(alpha_imu)
        self.imu = imu
        self._rng = np.random.default_rng(imu.seed)
        self._q = np.zeros(self.model.nq)
        self._q[6] = 1.0
        self._v = np.zeros(self.model.nv)
        # the contacts' world poses, measured from the state at which they are made
        rotation = quat_wxyz_to_matrix(qpos[3:7])
        rel = self._relative(qpos, np.zeros(self.model.nv))
        self.positions = np.array([qpos[:3] + rotation @ p for p, _, _, _ in rel])
        self.rotations = np.array([rotation @ r for _, r, _, _ in rel])
        self.orientation_error_max = 0.0

    def _relative(self, qpos: np.ndarray, qvel: np.ndarray):
        """Each support's (^b x_i, ^bR_i, ^b v_i, ^b omega_i): relative to the base, base axes."""
        q, v = self._q, self._v
        q[7:] = qpos[7:]
        v[6:] = qvel[6:]
        pin.forwardKinematics(self.model, self.data, q, v)
        pin.computeJointJacobians(self.model, self.data, q)
        out = []
        for frame_id in self.frame_ids:
            placement = pin.updateFramePlacement(self.model, self.data, frame_id)
            jacobian = pin.getFrameJacobian(self.model, self.data, frame_id, _LWA)
            twist = jacobian[:, 6:] @ v[6:]
            out.append((placement.translation.copy(), placement.rotation.copy(), twist[:3],
                        twist[3:]))
        return out

    def _imu(self, qpos: np.ndarray, qvel: np.ndarray, t: float):
        """The IMU's (R_b, omega_b world) with its noise and drift."""
        rotation = quat_wxyz_to_matrix(qpos[3:7])
        omega = rotation @ qvel[3:6]
        imu = self.imu
        if imu.yaw_drift:
            rotation = _axis_angle(_EZ, imu.yaw_drift * t) @ rotation
        if imu.orientation_noise:
            tilt = self._rng.normal(scale=imu.orientation_noise, size=3)
            angle = np.linalg.norm(tilt)
            if angle > 0.0:
                rotation = _axis_angle(tilt / angle, angle) @ rotation
        if imu.rate_noise:
            omega = omega + self._rng.normal(scale=imu.rate_noise, size=3)
        return rotation, omega

    def estimate(self, qpos: np.ndarray, qvel: np.ndarray, t: float,
                 loaded: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Return the estimated MuJoCo (qpos, qvel): the joints as read, the base estimated.

        `loaded` (psi_sup,) bool: supports that carry load; the others get alpha_i = 0 (a
        lifted contact), the weights renormalised (all of them when none is loaded).
        """
        rel = self._relative(qpos, qvel)
        w = self.weights
        if loaded is not None and np.any(w[loaded] > 0.0):
            w = np.where(loaded, w, 0.0)
            w = w / w.sum()
        quats = np.array([matrix_to_quat_wxyz(r_i @ r_b.T)
                          for (_, r_b, _, _), r_i in zip(rel, self.rotations, strict=True)])
        r_kin = quat_wxyz_to_matrix(quaternion_mean(quats, w))
        r_imu, omega_imu = self._imu(qpos, qvel, t)
        vertical, hor_kin = split_vertical(r_kin)
        _, hor_imu = split_vertical(r_imu)
        pair = np.array([matrix_to_quat_wxyz(hor_kin), matrix_to_quat_wxyz(hor_imu)])
        horizontal = quat_wxyz_to_matrix(quaternion_mean(
            pair, np.array([1.0 - self.alpha_imu, self.alpha_imu])))
        r_b = vertical @ horizontal
        omega_kin = -sum(a * (r_b @ om) for a, (_, _, _, om) in zip(w, rel, strict=True))
        omega = self.alpha_imu * omega_imu + (1.0 - self.alpha_imu) * omega_kin
        offsets = [r_b @ p for p, _, _, _ in rel]
        x_b = sum(a * (x_i - o) for a, x_i, o in zip(w, self.positions, offsets, strict=True))
        xdot_b = -sum(a * (np.cross(omega, o) + r_b @ vel)
                      for a, o, (_, _, vel, _) in zip(w, offsets, rel, strict=True))
        out_q, out_v = np.array(qpos, float), np.array(qvel, float)
        out_q[:3], out_q[3:7] = x_b, matrix_to_quat_wxyz(r_b)
        out_v[:3], out_v[3:6] = xdot_b, r_b.T @ omega
        truth = quat_wxyz_to_matrix(qpos[3:7])
        error = np.arccos(np.clip((np.trace(truth.T @ r_b) - 1.0) / 2.0, -1.0, 1.0))
        self.orientation_error_max = max(self.orientation_error_max, float(error))
        return out_q, out_v


def table_5_1_estimator(robot: RobotModel, scene, supports, qpos: np.ndarray, *,
                        alpha_imu: float, imu: ImuModel) -> BaseStateEstimator:
    """The estimator of a scene's supports with Table 5.1's weights.

    alpha_i: the surface contacts (``has_area``) share 1 equally, point contacts and hands 0;
    without a surface contact the point contacts share it. `supports` are the controller's
    support tasks (their frames), in the scene's contact order.
    """
    surfaces = np.array([c.has_area for c in scene.contacts], dtype=float)
    weights = surfaces if surfaces.any() else np.ones(surfaces.size)
    return BaseStateEstimator(robot, [s.frame for s in supports], weights,
                              np.array(qpos, float), alpha_imu=alpha_imu, imu=imu)
