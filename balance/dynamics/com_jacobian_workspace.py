"""`ComJacobianWorkspace`: (3.20)-(3.23) for a fixed list of frames, refilled in place each step.

The same quantities as the straightforward reference the tests keep
(tests/balance/dynamics/com_jacobians_reference.py), in preallocated arrays and read from one
:meth:`RobotModel.update_dynamics` (no second kinematics pass), for the 1 kHz controller.
Shapes are fixed by the frame list.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from scipy.linalg import blas

from balance.dynamics.robot_model import RobotModel

__all__ = ["ComJacobianWorkspace"]


class ComJacobianWorkspace:
    """Preallocated CoM-coordinate Jacobians of psi frames.

    Attributes (valid after :meth:`update`, world axes):
        com: x_c (3,) [m]; com_velocity: x_c_dot (3,) [m/s].
        base_rotation: R_b (3, 3); base_angular_velocity: omega_b (3,) [rad/s].
        positions: frame origins x_i (psi, 3) [m]; rotations: R_i (psi, 3, 3) (views of one
            array of homogeneous transforms).
        frame_jacobians: J_i (psi, 6, nv), Pinocchio's v, LOCAL_WORLD_ALIGNED.
        joint: J' (6 psi, n) (3.22).
        wrench_map: G = Ad^T (6, 6 psi): G F = sum_i Ad_i^T F_i, the wrench at the CoM (6.10).
    """

    def __init__(self, robot: RobotModel, frames: Sequence[str]) -> None:
        self.robot = robot
        self.frames = tuple(frames)
        # RobotModelError for an unknown frame, now
        self._frame_ids = tuple(robot.frame_id(name) for name in self.frames)
        psi, n, nv = len(self.frames), robot.n_joints, robot.model.nv
        self.com = np.zeros(3)
        self.com_velocity = np.zeros(3)
        self.base_rotation = np.eye(3)
        self.base_angular_velocity = np.zeros(3)
        self._poses = np.zeros((psi, 4, 4))  # homogeneous transforms; views below
        self.positions = self._poses[:, :3, 3]
        self.rotations = self._poses[:, :3, :3]
        self.frame_jacobians = np.zeros((psi, 6, nv))
        self.joint = np.zeros((6 * psi, n))
        self._joint_blocks = self.joint.reshape(psi, 6, n)
        self.wrench_map = np.zeros((6, 6 * psi))
        for k in range(psi):
            self.wrench_map[:, 6 * k:6 * k + 6] = np.eye(6)
        # view of G's rows 3:6 as (3, psi, 6): [a, k, b] is G[3 + a, 6 k + b]; its [:, :, :3]
        # holds S(x_i - x_c) (3.21), linear in d = x_i - x_c: S(d) = (d @ _SKEW) as (3, 3)
        self._skew_blocks = self.wrench_map[3:].reshape(3, psi, 6)[:, :, :3]
        self._skew = np.zeros((3, 9))
        for a, b, c, sign in ((0, 1, 2, -1.0), (0, 2, 1, 1.0), (1, 0, 2, 1.0), (1, 2, 0, -1.0),
                              (2, 0, 1, -1.0), (2, 1, 0, 1.0)):
            self._skew[c, 3 * a + b] = sign  # S(d)[a, b] = sign d_c
        self._m_qq = np.zeros((n, n))

    def update(self) -> None:
        """Refill every attribute from the robot's last :meth:`RobotModel.update_dynamics`."""
        robot, data = self.robot, self.robot.data
        v, j_com = robot.v, data.Jcom  # Jcom: a view of Pinocchio's matrix
        self.com[:] = data.com[0]
        np.matmul(j_com, v, out=self.com_velocity)
        self.base_rotation[:] = data.oMi[1].rotation
        np.matmul(self.base_rotation, v[3:6], out=self.base_angular_velocity)
        j_bc = j_com[:, 6:]
        robot.read_frames(self._frame_ids, self._poses, self.frame_jacobians)
        # Ad_i^T's lower-left block S(x_c - x_i)^T = S(x_i - x_c) (3.21), all frames at once
        d = self.positions - self.com
        self._skew_blocks[:] = (d @ self._skew).reshape(-1, 3, 3).transpose(1, 0, 2)
        np.subtract(self.frame_jacobians[:, :3, 6:], j_bc, out=self._joint_blocks[:, :3])
        self._joint_blocks[:, 3:] = self.frame_jacobians[:, 3:, 6:]
        self._j_bc = j_bc

    def adjoint(self) -> np.ndarray:
        """Return Ad = G^T (6 psi, 6), Ad_i = Ad(I, x_c - x_i) (3.21) (a copy)."""
        return self.wrench_map.T.copy()

    def joint_inertia(self, mass_matrix: np.ndarray, *, lower_only: bool = False) -> np.ndarray:
        """Return M_qq (n, n) of M_bar = T^T M T (3.20), T's joint columns (-R_b^T J_bc; 0; I).

        Pinocchio's free-flyer velocity is in base axes, so M's base-linear rows are the linear
        momentum's: M[:3, :3] = m I and M[:3, 6:] = m R_b^T J_bc. The joint block of T^T M T
        then reduces to M_qq = M_jj - m J_bc^T J_bc (the joint inertia with the CoM held; the
        tests' reference forms T^T M T itself and compares). The returned array is reused by the
        next call.

        With `lower_only` only the lower triangle is M_qq's (the upper one holds M_jj's), from
        one symmetric rank-3 update (BLAS dsyrk, half the work): all that the Cholesky of
        :class:`~balance.control.null_space.NullSpaceTorque` reads. A new array.
        """
        if lower_only:
            # dsyrk on the (symmetric) M_jj in Fortran order, upper triangle: its transpose
            # is C-ordered with M_qq in the lower triangle
            return blas.dsyrk(-self.robot.mass, self._j_bc, beta=1.0, c=mass_matrix[6:, 6:],
                              trans=1, lower=0).T
        m_qq = np.matmul(self._j_bc.T, self._j_bc, out=self._m_qq)
        m_qq *= -self.robot.mass
        m_qq += mass_matrix[6:, 6:]
        return m_qq
