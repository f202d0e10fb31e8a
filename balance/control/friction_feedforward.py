"""`FrictionFeedforward`: joint dry-friction feed-forward for any balancing controller.

The simulated G1 has dry joint friction (MuJoCo ``frictionloss``, 0.3 N·m per joint) that no
thesis controller models. At rest it holds back the small torque changes that a lower task's
null-space projection relies on (V2: a CoM step moves the hands under ``int-over-com``). A
velocity-signed compensation f tanh(q_dot / v0) cannot act at q_dot = 0 and, entering outside
the projections, made V2 worse (docs/controllers.md). This feed-forward uses the direction in
which the controller's own command accelerates the joints, from its model (3.7):

    q_ddot = M^-1 (S^T tau + sum_i J_i^T F_i - h(q, v)),     tau += f tanh(q_ddot_j / a0)

with F_i the commanded support wrenches (world axes about each support frame, J_i the frames'
LOCAL_WORLD_ALIGNED Jacobians), h Pinocchio's nonlinear effects; clipped to the motors' limits.
It wraps a controller (the harness's duck-typed interface) and leaves its cQP untouched, so that
every controller gets the same compensation.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from balance.conventions import mujoco_to_pinocchio_state

__all__ = ["FrictionFeedforward"]

#: a0 [rad/s^2]: joint accelerations well above it get the full friction torque
ACCELERATION_SCALE = 0.5


class FrictionFeedforward:
    """A controller whose torques get the joints' dry friction in their predicted direction.

    Args:
        controller: an MCB/HMCB-like controller (``robot``, ``supports``, ``frames``, ``step``
            whose result has ``torques`` (n,) and ``wrenches`` (psi, 6), supports first).
        friction: f (n,) [N·m], the joints' dry friction (MuJoCo ``dof_frictionloss``).
        acceleration_scale: a0 [rad/s^2].

    Every other attribute is the wrapped controller's.
    """

    def __init__(self, controller, friction: npt.ArrayLike, *,
                 acceleration_scale: float = ACCELERATION_SCALE) -> None:
        self.controller = controller
        self.friction = np.asarray(friction, dtype=float)
        self.acceleration_scale = float(acceleration_scale)
        robot = controller.robot
        if self.friction.shape != (robot.n_joints,):
            raise ValueError(f"friction needs {robot.n_joints} entries, got "
                             f"{self.friction.shape}")
        self._ids = [robot.frame_id(s.frame) for s in controller.supports]
        self._q = np.zeros(robot.model.nq)
        self._v = np.zeros(robot.model.nv)
        self._force = np.zeros(robot.model.nv)

    def __getattr__(self, name: str):
        return getattr(self.controller, name)

    def predicted_acceleration(self, torques: np.ndarray, wrenches: np.ndarray) -> np.ndarray:
        """Return q_ddot (nv,) of the command at the last step's state (Pinocchio's v order).

        Call after the wrapped controller's step (its M(q) and joint Jacobians are current).
        """
        robot = self.controller.robot
        model, data = robot.model, robot.data
        force = self._force
        force[:6] = 0.0
        force[6:] = torques
        force -= pin.nonLinearEffects(model, data, self._q, self._v)
        for frame_id, wrench in zip(self._ids, wrenches, strict=False):
            jac = pin.getFrameJacobian(model, data, frame_id, pin.LOCAL_WORLD_ALIGNED)
            force += jac.T @ wrench
        return np.linalg.solve(robot.mass_matrix_view(), force)

    def step(self, qpos: npt.ArrayLike, qvel: npt.ArrayLike):
        """Return the wrapped controller's step with tau += f tanh(q_ddot_j / a0), clipped."""
        out = self.controller.step(qpos, qvel)
        robot = self.controller.robot
        mujoco_to_pinocchio_state(np.asarray(qpos), np.asarray(qvel), self._q, self._v)
        n_sup = len(self._ids)
        accel = self.predicted_acceleration(out.torques, out.wrenches[:n_sup])
        out.torques = np.clip(out.torques + self.friction * np.tanh(accel[6:]
                                                                    / self.acceleration_scale),
                              -robot.torque_limits, robot.torque_limits)
        return out
