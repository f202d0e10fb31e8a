"""`HmcbController`: hierarchical multi-contact balancing (thesis 7.2, (7.14)-(7.22)).

One :meth:`HmcbController.step`:
1. kinematics and M(q) at (q, v) (one Pinocchio pass, as the MCB's), M in CoM coordinates
   M_bar = T^T M T (3.19)-(3.20), so that the gravity has no joint part;
2. the CoM/base compliance F_c^cpl (6.1), the interaction compliances F_int^cpl (6.3) (plus
   their feedforward) and the posture torque tau_pose (6.33);
3. the task Jacobians in the same coordinates (Table 7.3): support (each support's constrained
   rows in its surface axes), com [I_6 0], interaction [Ad_int J'_int], posture [0 I_n]; the
   projected columns Xi = [J_sup^T, N_2 J_2^T, ..., N_r J_r^T] (7.14) by
   :func:`~balance.control.hierarchy.decompose` with the full (6+n) M_bar;
4. the cQP (7.16)-(7.21) (:class:`~balance.control.hmcb_qp.HmcbWrenchQp`, on the MCB's reduced
   cQP core and contact rows);
5. tau = Xi_l F_opt (7.22), clipped to the motors' limits.

tau_mu (the Coriolis terms that couple the levels) is left out: the thesis allows it for slow
motion (7.1) and a validated stance is held at rest (docs/conventions.md).
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from balance.control.compliance import CartesianCompliance, StackedCompliances
from balance.control.controller_protocol import StandaloneController
from balance.control.gains import McbGains
from balance.control.hierarchy import HierarchyDecomposition, decompose_stacked
from balance.control.hmcb_qp import HmcbWrenchQp
from balance.control.hmcb_tasks import Levels, check_levels
from balance.control.mcb_controller import InteractionTask, SupportTask
from balance.control.null_space import posture_torque
from balance.control.qp_status import QpStatus
from balance.conventions import mujoco_to_pinocchio_state
from balance.dynamics.com_jacobian_workspace import ComJacobianWorkspace
from balance.dynamics.robot_model import RobotModel
from feasibility.spatial import Transform

__all__ = ["HmcbController", "HmcbOptions", "HmcbStep"]


@dataclass(frozen=True, kw_only=True)
class HmcbOptions:
    """How an :class:`HmcbController` controls.

    Attributes:
        gains: the MCB's gains (compliances, Q_c as the CoM task's Q, Q_int, Q_sup, posture).
        levels: the hierarchy (:mod:`balance.control.hmcb_tasks`).
        gravity: |g| [m/s^2].
        q_pose: Q_pose's diagonal entry [1/(N·m)^2] of the posture task: far above Q_c, so
            that the posture torque is not bent to hold (7.16) (then ``mcb-equivalent`` gives
            the MCB's torques, whose posture torque is outside its cQP).
        formulation: "reduced" (the default) or "reference" (:class:`HmcbWrenchQp`).
        coriolis: compensate tau_mu = C_bar(q, nu) nu, all Coriolis and centrifugal forces in
            CoM coordinates (7.14): its upper part enters (7.16), its lower part the torques
            (7.22). Off by default: the thesis allows leaving tau_mu out for slow motion, and
            with every term cancelled (not only the level-coupling ones, which the thesis
            does not give) the G1 fell after a 10 cm hand step under com-over-int.
    """

    gains: McbGains
    levels: Levels
    gravity: float = 9.81
    q_pose: float = 1e5
    formulation: str = "reduced"
    coriolis: bool = False


@dataclass(slots=True)
class HmcbStep:
    """What one step commanded (the harness reads the fields the MCB's step has).

    Attributes:
        torques: tau (n,) [N·m]; wrenches: (psi, 6) [N, N·m] world axes, supports F_sup
            then the interactions' -F_int (the MCB's sign), about each frame.
        com_wrench: m g0 + F_c^cpl (6,); delta_c: the CoM task's residual delta_c (6,) (7.19).
        residuals: (delta_t of every task but the support's) (sum m_t,), the order of
            ``HmcbController.tasks`` (NaN when the cQP failed); :meth:`HmcbController.
            residual_norms` gives their sizes.
        qp_status, qp_solved, energy (V^K of the compliances [J]), time_dynamics, time_qp,
        time_total [s], ctrl (None): as :class:`~balance.control.mcb_controller.McbStep`.
    """

    torques: np.ndarray
    wrenches: np.ndarray
    com_wrench: np.ndarray
    delta_c: np.ndarray
    residuals: np.ndarray
    qp_status: QpStatus
    qp_solved: bool
    energy: float
    time_dynamics: float
    time_qp: float
    time_total: float
    ctrl: np.ndarray | None = None


def _compliance(stiffness, damping) -> CartesianCompliance:
    stiffness, damping = np.asarray(stiffness, float), np.asarray(damping, float)
    return CartesianCompliance(np.diag(stiffness[:3]), np.diag(stiffness[3:]), np.diag(damping))


class HmcbController(StandaloneController):
    """HMCB for fixed supports and interaction tasks (regulation: v_d = 0).

    Args: as :class:`~balance.control.mcb_controller.McbController`'s, with
        :class:`HmcbOptions`. A level's task with no frame (interaction without interaction
        tasks) is left out.
    """

    def __init__(self, robot: RobotModel, *, supports: Sequence[SupportTask],
                 interactions: Sequence[InteractionTask] = (), com_target: npt.ArrayLike,
                 base_rotation_target: npt.ArrayLike, joint_targets: npt.ArrayLike,
                 options: HmcbOptions,
                 support_weights: Sequence[npt.ArrayLike] | None = None,
                 support_default: npt.ArrayLike | None = None) -> None:
        self.options = options
        gains = self.gains = options.gains
        self.robot = robot
        self.supports = tuple(supports)
        self.interactions = list(interactions)
        self.joint_targets = np.array(joint_targets, dtype=float)
        self.gravity_wrench = np.array([0.0, 0.0, robot.mass * options.gravity, 0, 0, 0])
        self.frames = [s.frame for s in self.supports] + [t.frame for t in self.interactions]
        n_sup, n_int, n = len(self.supports), len(self.interactions), robot.n_joints
        levels = check_levels(options.levels)
        self.levels: Levels = tuple(lv for lv in (tuple(t for t in level if t != "interaction"
                                                        or n_int) for level in levels) if lv)
        self.tasks = tuple(t for level in self.levels for t in level if t != "support")
        sizes = {"com": 6, "interaction": 6 * n_int, "posture": n}
        self._task_slices, start = {}, 0
        for task in self.tasks:
            self._task_slices[task] = slice(start, start + sizes[task])
            start += sizes[task]
        self._controls = np.zeros(start)
        self._set_up_compliances(com_target, base_rotation_target)
        q_sup = (np.tile(gains.q_sup, n_sup) if support_weights is None else
                 np.concatenate([np.asarray(w, float) for w in support_weights]))
        self._support_default = (None if support_default is None else
                                 np.asarray(support_default, float).reshape(6 * n_sup).copy())
        weights = {"com": np.asarray(gains.q_com, float),
                   "interaction": np.tile(gains.q_int, n_int),
                   "posture": np.full(n, options.q_pose)}
        self._tau_max = gains.torque_limit_fraction * robot.torque_limits
        self._qp = HmcbWrenchQp(self.supports, q_sup=q_sup,
                                task_weights=np.concatenate([weights[t] for t in self.tasks]),
                                torque_limits=self._tau_max, tolerance=gains.qp_tolerance,
                                formulation=options.formulation)  # type: ignore[arg-type]
        self._bases = [s.reduction().basis for s in self.supports]
        self._kinematics = ComJacobianWorkspace(robot, self.frames)
        nv = robot.model.nv
        self._q = np.zeros(robot.model.nq)
        self._v = np.zeros(nv)
        self._t_bc = np.eye(nv)
        self._e6 = np.zeros((6, nv))
        self._eye6 = np.eye(6, nv)
        self._skew = np.zeros((3, 3))
        self._zero_nv = np.zeros(nv)
        self._accel = np.zeros(nv)
        self._m_bar = np.zeros((nv, nv))
        self._jacobians = np.zeros((6 * (n_sup + n_int), nv))
        self._com_rows = np.eye(6, nv)
        self._pose_rows = np.eye(n, nv, 6)
        self._surface_rotations = np.stack([np.eye(3) if s.surface_rotation is None
                                            else s.surface_rotation for s in self.supports])
        self._surfaces_pending = [k for k, s in enumerate(self.supports)
                                  if s.surface_rotation is None]
        self._selector: np.ndarray | None = None
        self._stacked: np.ndarray | None = None
        self._level_sizes: list[int] = []
        self._rows: dict[str, slice] = {}
        self._task_columns = np.zeros(0, dtype=int)
        self._last = np.zeros((n_sup + n_int, 6))
        self._last_torques = np.zeros(n)
        self.residual_log: list[np.ndarray] = []  # per step: (2 n_tasks,) residual norms
        # each residual entry's group: 2 k (task k's forces) or 2 k + 1 (its torques)
        self._groups = np.concatenate([
            np.full(sizes[t], 2 * k + 1) if t == "posture" else
            (2 * k + (np.arange(sizes[t]) % 6 >= 3)) for k, t in enumerate(self.tasks)]
        ).astype(int)
        self.decomposition: HierarchyDecomposition | None = None

    def _set_up_compliances(self, com_target: npt.ArrayLike,
                            base_rotation_target: npt.ArrayLike) -> None:
        """The CoM/base compliance (6.1), the interaction compliances (6.3), their set points."""
        gains, n_int = self.gains, len(self.interactions)
        com = _compliance((*gains.com_stiffness, *gains.base_rot_stiffness),
                          (*gains.com_damping, *gains.base_rot_damping))
        ints = [_compliance(gains.int_stiffness if t.stiffness is None else t.stiffness,
                            gains.int_damping if t.damping is None else t.damping)
                for t in self.interactions]
        self._compliances = StackedCompliances([com, *ints])
        self._c_positions = np.zeros((1 + n_int, 3))
        self._c_rotations = np.zeros((1 + n_int, 3, 3))
        self._c_twists = np.zeros((1 + n_int, 6))
        self._targets = np.zeros((1 + n_int, 3))
        self._rotation_targets = np.zeros((1 + n_int, 3, 3))
        self._targets[0] = com_target
        self._rotation_targets[0] = base_rotation_target
        self._feedforward = np.zeros((n_int, 6))
        self._refresh_interaction_targets()

    @property
    def surface_rotations(self) -> np.ndarray:
        """R_S (psi_sup, 3, 3): each support's fixed contact axes to world (a copy)."""
        return self._surface_rotations.copy()

    @property
    def kinematics(self) -> ComJacobianWorkspace:
        """The frames' poses, Jacobians and the CoM at the last :meth:`step`'s state."""
        return self._kinematics

    @property
    def com_target(self) -> np.ndarray:
        """x_c,d (3,) [m], world frame (a view)."""
        return self._targets[0]

    @com_target.setter
    def com_target(self, value: npt.ArrayLike) -> None:
        self._targets[0] = value

    @property
    def base_rotation_target(self) -> np.ndarray:
        """R_c,d (3, 3), base to world (a view)."""
        return self._rotation_targets[0]

    def set_com_target(self, com_target: npt.ArrayLike) -> None:
        """Move the CoM set point x_c,d [m], world frame."""
        self.com_target = com_target

    def set_interaction_target(self, name: str, transform_target_to_world: Transform) -> None:
        """Move the set point of interaction task `name` (KeyError when there is none)."""
        for k, task in enumerate(self.interactions):
            if task.name == name:
                self.interactions[k] = InteractionTask(task.name, task.frame,
                                                       transform_target_to_world,
                                                       task.feedforward, task.stiffness,
                                                       task.damping)
                self._refresh_interaction_targets()
                return
        raise KeyError(f"no interaction task {name!r}")

    def _refresh_interaction_targets(self) -> None:
        for k, task in enumerate(self.interactions):
            self._targets[1 + k] = task.transform_target_to_world.translation
            self._rotation_targets[1 + k] = task.transform_target_to_world.rotation
            self._feedforward[k] = task.feedforward

    def com_coordinates(self) -> np.ndarray:
        """Return T_bc (nv, nv) of the last step: Pinocchio's v = T_bc nu, nu = (x_c', w_b, q').

        World-axes CoM velocity and base angular velocity (3.19): v_lin = R_b^T (x_c' - S(x_c -
        p_b) w_b ... ) written as R_b^T x_c' + R_b^T S(x_c - p_b) w_b - R_b^T J_bc q'.
        """
        return self._t_bc.copy()

    def mass_matrix(self) -> np.ndarray:
        """Return M_bar = T_bc^T M T_bc (nv, nv) of the last step, CoM coordinates (3.20)."""
        return self._m_bar.copy()

    def task_jacobians(self) -> dict[str, np.ndarray]:
        """Return each task's Jacobian (rows, nv) in CoM coordinates at the last step.

        support: every support's constrained rows N_i^T blkdiag(R_S^T, R_S^T) [Ad_i J'_i] in
        its surface axes; com: [I_6 0]; interaction: [Ad_int J'_int]; posture: [0 I_n].
        """
        n_sup, jac = len(self.supports), self._jacobians
        if self._selector is None:  # blkdiag(N_i^T blkdiag(R_i^T, R_i^T)): R_S is fixed
            blocks = []
            for basis, rotation in zip(self._bases, self._surface_rotations, strict=True):
                block = np.zeros((6, 6))
                block[:3, :3] = block[3:, 3:] = rotation.T
                blocks.append(basis.T @ block)
            self._selector = np.zeros((sum(b.shape[0] for b in blocks), 6 * n_sup))
            row = 0
            for k, block in enumerate(blocks):
                self._selector[row:row + block.shape[0], 6 * k:6 * k + 6] = block
                row += block.shape[0]
        return {"support": self._selector @ jac[:6 * n_sup], "com": self._com_rows,
                "interaction": jac[6 * n_sup:], "posture": self._pose_rows}

    def _update_dynamics(self) -> None:
        """M_bar and the frames' CoM-coordinate Jacobians [Ad_i J'_i] (3.21)-(3.23)."""
        robot, kin, t = self.robot, self._kinematics, self._t_bc
        r_t = kin.base_rotation.T
        d = kin.com - robot.data.oMi[1].translation
        skew = self._skew
        skew[0, 1], skew[0, 2], skew[1, 2] = -d[2], d[1], -d[0]
        skew[1, 0], skew[2, 0], skew[2, 1] = d[2], -d[1], d[0]
        t[:3, :3] = r_t
        np.matmul(r_t, skew, out=t[:3, 3:6])
        np.matmul(r_t, robot.data.Jcom[:, 6:], out=t[:3, 6:])
        np.negative(t[:3, 6:], out=t[:3, 6:])
        t[3:6, 3:6] = r_t
        # T = I + E, E nonzero in its first 6 rows only: M T = M + M[:, :6] E_6 and
        # T^T (M T) = M T + E_6^T (M T)[:6] (two thin products instead of two square ones)
        e6 = self._e6
        np.subtract(t[:6], self._eye6, out=e6)
        mass = robot.mass_matrix_view()
        mt = mass + mass[:, :6] @ e6
        np.add(mt, e6.T @ mt[:6], out=self._m_bar)
        self._jacobians[:, :6] = kin.wrench_map.T
        self._jacobians[:, 6:] = kin.joint

    def _coriolis(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Return tau_mu = C_bar nu (nv,) in CoM coordinates: T^T (C v + M T_dot nu).

        T_dot nu is the base acceleration (local axes) with x_c_ddot = 0, omega_b_dot = 0 and
        q_ddot = 0: (-R_b^T Jcom_dot v; 0; 0), so C_bar nu = T^T (RNEA(q, v, a) - g(q)).
        """
        robot = self.robot
        model, data = robot.model, robot.data
        zero = self._zero_nv
        pin.centerOfMass(model, data, q, v, zero, compute_subtree_coms=False)
        accel = self._accel
        accel[:3] = -(self._kinematics.base_rotation.T @ data.acom[0])
        forces = pin.rnea(model, data, q, v, accel) - pin.computeGeneralizedGravity(model, data, q)
        return self._t_bc.T @ forces

    def step(self, qpos: npt.ArrayLike, qvel: npt.ArrayLike) -> HmcbStep:
        """Return the torques for MuJoCo state (qpos, qvel) (free joint first)."""
        start = time.perf_counter()
        robot, kin = self.robot, self._kinematics
        q, v = self._q, self._v
        mujoco_to_pinocchio_state(qpos, qvel, q, v)
        robot.update_dynamics(q, v)
        kin.update()
        n_sup = len(self.supports)
        if self._surfaces_pending:
            for k in self._surfaces_pending:
                self._surface_rotations[k] = kin.rotations[k]
            self._surfaces_pending = []
            self._selector = None
        positions, rotations, twists = self._c_positions, self._c_rotations, self._c_twists
        positions[0] = kin.com
        rotations[0] = kin.base_rotation
        twists[0, :3] = kin.com_velocity
        twists[0, 3:] = kin.base_angular_velocity
        if self.interactions:
            positions[1:] = kin.positions[n_sup:]
            rotations[1:] = kin.rotations[n_sup:]
            np.matmul(kin.frame_jacobians[n_sup:], v, out=twists[1:])
        compliance, energy = self._compliances.evaluate(positions, rotations, twists,
                                                        self._targets, self._rotation_targets)
        controls, slices = self._controls, self._task_slices
        if "com" in slices:
            controls[slices["com"]] = compliance[0]
        if "interaction" in slices:
            controls[slices["interaction"]] = (compliance[1:] + self._feedforward).ravel()
        if "posture" in slices:
            controls[slices["posture"]] = posture_torque(
                q[7:], v[6:], self.joint_targets, stiffness=self.gains.posture_stiffness,
                damping=self.gains.posture_damping)
        self._update_dynamics()
        bias = self._coriolis(q, v) if self.options.coriolis else None
        stacked = self._stacked_levels()
        self.decomposition = dec = decompose_stacked(self._m_bar, stacked, self._level_sizes,
                                                     last_basis=False)
        xi = np.hstack(dec.xi)[:, self._task_columns]
        upper, lower = xi[:6], xi[6:]
        t_qp = time.perf_counter()
        solution = self._qp.solve(
            wrench_map=kin.wrench_map[:, :6 * n_sup], joint_jacobian=kin.joint[:6 * n_sup],
            rotations=self._surface_rotations, upper=upper, lower=lower, controls=controls,
            gravity_wrench=self.gravity_wrench, support_default=self._support_default,
            bias=bias)
        t_qp = time.perf_counter() - t_qp
        residuals = solution.residuals
        if solution.solved:
            self._last[:n_sup] = solution.wrenches.reshape(-1, 6)
            if "interaction" in slices:
                self._last[n_sup:] = -(controls[slices["interaction"]]
                                       + residuals[slices["interaction"]]).reshape(-1, 6)
            self._last_torques = solution.torques
        tau = np.clip(self._last_torques, -robot.torque_limits, robot.torque_limits)
        self.residual_log.append(np.sqrt(np.bincount(self._groups, residuals * residuals,
                                                     minlength=2 * len(self.tasks))))
        delta_c = residuals[slices["com"]].copy() if solution.solved else np.zeros(6)
        end = time.perf_counter()
        return HmcbStep(tau, self._last.copy(), self.gravity_wrench + compliance[0], delta_c,
                        residuals, QpStatus.from_solver(solution.status), solution.solved, energy,
                        end - start - t_qp, t_qp, end - start)

    def _stacked_levels(self) -> np.ndarray:
        """The levels' Jacobians stacked (sum m_k, nv), in a buffer laid out at the first call.

        Also sets, on that call, the level sizes and the Xi columns of :attr:`tasks` (in the
        tasks' order, without the support's).
        """
        jacobians = self.task_jacobians()
        if self._stacked is None:
            blocks = [(t, jacobians[t].shape[0]) for level in self.levels for t in level]
            self._stacked = np.zeros((sum(size for _, size in blocks), self.robot.model.nv))
            self._level_sizes = [sum(jacobians[t].shape[0] for t in level)
                                 for level in self.levels]
            self._rows, start, columns = {}, 0, {}
            for task, size in blocks:
                self._rows[task] = slice(start, start + size)
                columns[task] = np.arange(start, start + size)
                start += size
            self._task_columns = np.concatenate([columns[t] for t in self.tasks])
            for task in ("com", "posture"):  # constant rows
                if task in self._rows:
                    self._stacked[self._rows[task]] = jacobians[task]
        for task in ("support", "interaction"):
            if task in self._rows:
                self._stacked[self._rows[task]] = jacobians[task]
        return self._stacked

    def residual_norms(self) -> np.ndarray:
        """Return (T, n_tasks, 2) of every step so far: each task's |delta_t|.

        The force part [N] and the torque part [N·m] per task of :attr:`tasks` (the posture
        task's norm in the torque column).
        """
        return np.array(self.residual_log).reshape(-1, len(self.tasks), 2)
