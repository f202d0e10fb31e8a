"""The position-based ZMP controller of thesis 8.1.4 (Krause et al. 2012) and its leg IK.

(8.17)-(8.19): the CoM set point of a position-controlled robot integrates the CoP error,

    x_c,d = x_c,d(0) + s m omega0^2 K_ZMP int (p_d - p_meas) dt                          (8.19)

with s = +1 as printed. Checked in simulation (tests/balance/test_thesis_8_1_5.py): behind the
LIPM MPC, whose CoP law p_d = K_x x + ... has K_x > 1, s = +1 closes a positive loop
(quasi-statically p_meas follows x_c, so x_c_dot ~ (K_x - 1) x_c); s = -1, the sign of the
corrected LIPM, is the stable one and the default here (docs/conventions.md).
The measured CoP p_meas comes from the feet's wrenches (the F/T sensors). The legs follow
x_c,d through :class:`LegIk`: the base is moved horizontally until the CoM of the kinematic
reference is on x_c,d, the feet held at their poses.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pinocchio as pin

from balance.dynamics.robot_model import RobotModel
from feasibility.exceptions import InvalidInputError
from feasibility.spatial import Transform

__all__ = ["LegIk", "ZmpPositionController", "measured_cop"]


def measured_cop(wrenches: np.ndarray, positions: np.ndarray, floor_height: float
                 ) -> np.ndarray:
    """Return the combined CoP (x, y) [m] of foot wrenches (k, 6) (world axes, about `positions`).

    tau = r x f convention: about o = (0, 0, h), p = (-tau_y / f_z, tau_x / f_z).
    """
    w = np.asarray(wrenches, float).reshape(-1, 6)
    lever = np.asarray(positions, float).reshape(-1, 3) - [0.0, 0.0, floor_height]
    force = w[:, :3].sum(axis=0)
    torque = w[:, 3:].sum(axis=0) + np.cross(lever, w[:, :3]).sum(axis=0)
    if force[2] <= 1e-6:
        return np.zeros(2)
    return np.array([-torque[1] / force[2], torque[0] / force[2]])


class ZmpPositionController:
    """(8.19) as an Euler integrator.

    Args:
        mass: m [kg]; omega0: [1/s]; gain: K_ZMP (2,) diagonal [m / (N s)]; period: T [s].
        start: x_c,d(0) (2,) [m]; sign: s (+1 printed, -1 default: see the module docstring).
        limit: the most |x_c,d - x_c,d(0)| [m] per axis (a sole-sized bound).
    """

    def __init__(self, *, mass: float, omega0: float, gain: Sequence[float], period: float,
                 start: np.ndarray, sign: float = -1.0, limit: float = 0.08) -> None:
        if sign not in (1.0, -1.0):
            raise InvalidInputError(f"the ZMP controller sign must be +1 or -1, got {sign}")
        self.rate = mass * omega0**2 * np.asarray(gain, float) * period * sign
        self.start = np.array(start, float)
        self.target = self.start.copy()
        self.limit = float(limit)

    def update(self, cop_desired: np.ndarray, cop_measured: np.ndarray) -> np.ndarray:
        """Return x_c,d (2,) [m] after one step with the CoP error p_d - p_meas."""
        self.target += self.rate * (np.asarray(cop_desired) - np.asarray(cop_measured))
        np.clip(self.target, self.start - self.limit, self.start + self.limit, out=self.target)
        return self.target


class LegIk:
    """Leg joint angles that hold the feet at their poses with the base at a given pose.

    Each leg is solved by damped Newton steps on its foot's 6-D pose error (its own joints,
    from the kinematic tree), warm-started from the last solution; the base is shifted
    horizontally by the CoM error of the kinematic reference (Gauss-Newton with dx_c/dx_b = I).

    Args:
        robot: the Pinocchio model (its own data is used).
        feet: foot frame names; foot_poses: their world poses to hold.
        q: the initial configuration (Pinocchio's), its base pose the initial reference.
    """

    def __init__(self, robot: RobotModel, feet: Sequence[str], foot_poses: Sequence[Transform],
                 q: np.ndarray) -> None:
        self.robot = robot
        self.model = robot.model
        self.data = self.model.createData()
        self.frames = [robot.frame_id(f) for f in feet]
        self.targets = [pin.SE3(p.rotation, p.translation) for p in foot_poses]
        self.q = np.array(q, float)
        self.chains = []
        for fid in self.frames:
            joint = self.model.frames[fid].parentJoint
            joints = [j for j in self.model.supports[joint].tolist() if j > 1]
            self.chains.append((np.array([self.model.joints[j].idx_v for j in joints]),
                                np.array([self.model.joints[j].idx_q for j in joints])))

    def joint_indices(self) -> np.ndarray:
        """Return the leg joints' indices among the n actuated joints (idx_v - 6)."""
        return np.concatenate([v for v, _ in self.chains]) - 6

    def solve(self, com_target_xy: np.ndarray, joints: np.ndarray, *, iterations: int = 2
              ) -> np.ndarray:
        """Return the reference configuration q (nq,) with the CoM moved toward the target.

        `joints` (n,) are the current joint angles (the arms and waist are taken from them).
        """
        model, data, q = self.model, self.data, self.q
        legs = self.joint_indices()
        others = np.setdiff1d(np.arange(len(joints)), legs)
        q[7 + others] = joints[others]
        com = pin.centerOfMass(model, data, q)
        q[:2] += np.asarray(com_target_xy) - com[:2]
        for _ in range(iterations):
            pin.forwardKinematics(model, data, q)
            pin.updateFramePlacements(model, data)
            pin.computeJointJacobians(model, data, q)
            for fid, target, (iv, iq) in zip(self.frames, self.targets, self.chains,
                                             strict=True):
                error = pin.log6(data.oMf[fid].actInv(target)).vector
                jac = pin.getFrameJacobian(model, data, fid, pin.ReferenceFrame.LOCAL)[:, iv]
                step = np.linalg.solve(jac.T @ jac + 1e-6 * np.eye(len(iv)), jac.T @ error)
                q[iq] += step
        return q.copy()
