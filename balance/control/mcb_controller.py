"""`McbController`: the multi-contact balancing controller MCB (thesis 6.1, 6.2) and MCB+ (6.3).

One :meth:`McbController.step`:
1. kinematics and M(q) at (q, v), one Pinocchio pass (MuJoCo state converted in
   :mod:`balance.conventions`), into a preallocated :class:`ComJacobianWorkspace`;
2. CoM/base compliance F_c^cpl (6.1) and interaction compliances F_int^cpl (6.3)-(6.5);
3. the cQP (6.9)-(6.14) on Clarabel, built once and updated, each support's rows in its
   surface's axes fixed when the contact is made (Assumption 3.2). By default in its reduced form
   (:class:`ReducedWrenchQp`: support equalities substituted, wrenches in contact axes) with
   screened torque rows (:class:`TorqueScreenedSolver`), which gives the full cQP's solution
   (Clarabel sees its cost times 1 / min(Q): the same minimiser, resolved in fewer
   iterations, see :func:`~balance.control.torque_screening.default_cost_scale`), each step
   first on the last step's active set, kept when the KKT conditions certify it
   (:class:`ActiveSetReuse`);
   ``formulation="reference"`` solves :func:`build_wrench_qp`'s problem as written;
4. tau = -J'^T F_opt (6.17) with the CoM-coordinate J' (3.22), which already compensates gravity;
5. tau' = tau + N_null tau_pose (6.31)-(6.33) (+ the joints' friction compensation when
   ``options.friction_compensation``), clipped to the torque limits.

Moving set points enter the compliances as Delta v = v - Omega v_d (Table 4.4). Supports stay
in the cQP whether active or not (the fixed-size cQP, 6.108-6.112: an inactive support's rows
are relaxed); with ``McbOptions.support_compliance`` each support is held by a compliance at
its contact pose (6.107, :mod:`balance.control.support_compliance`). The tasks are in
:mod:`balance.control.mcb_tasks`, the options and step record in
:mod:`balance.control.mcb_options`, the solvers in :mod:`balance.control.mcb_solvers`.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable, Sequence

import numpy as np
import numpy.typing as npt

from balance.control.clarabel_solver import ClarabelWrenchSolver, QpSolution
from balance.control.compliance import CartesianCompliance, StackedCompliances
from balance.control.mcb_options import FAST_CLARABEL, McbOptions, McbStep
from balance.control.mcb_solvers import reference_rows, screened_solver
from balance.control.mcb_tasks import InteractionTask, SupportTask, interaction_compliance
from balance.control.null_space import NullSpaceTorque, posture_torque
from balance.control.qp_status import QpStatus
from balance.control.reduced_wrench_qp import ReducedWrenchQp
from balance.control.support_compliance import SupportCompliance
from balance.control.torque_screening import TorqueScreenedSolver
from balance.control.tracking import TrackingFeedforward, desired_task_velocities
from balance.control.wrench_qp import build_wrench_qp
from balance.conventions import mujoco_to_pinocchio_state
from balance.dynamics.com_jacobian_workspace import ComJacobianWorkspace
from balance.dynamics.robot_model import RobotModel
from feasibility.spatial import Transform

__all__ = ["FAST_CLARABEL", "ComWrenchHook", "InteractionTask", "McbController", "McbOptions",
           "McbStep", "SupportTask"]

ComWrenchHook = Callable[[np.ndarray, np.ndarray, np.ndarray, np.ndarray], np.ndarray]
"""hook(com_position (3,), com_twist (6,), stiffness_wrench (6,), damping_wrench (6,)) -> F_c
(6,) [N, N·m]: replaces F_c^cpl = stiffness + damping in w (world axes, at the CoM)."""


def _vector(value: npt.ArrayLike | None, size: int) -> np.ndarray:
    """Return `value` as a float (size,) array; None: zeros."""
    out = np.zeros(size) if value is None else np.asarray(value, dtype=float).reshape(size)
    return out


class McbController:
    """MCB / MCB+ for supports and interaction tasks (thesis 6.1-6.3, 6.7).

    Set points move through :meth:`set_com_reference`, :meth:`set_base_reference` and
    :meth:`set_interaction_reference` (with velocities: Delta v = v - Omega v_d, Table 4.4);
    supports switch through :meth:`set_support_state` (fixed-size cQP, 6.108-6.112).

    Args:
        robot: the Pinocchio model (its data is used as scratch space).
        supports: support tasks, psi_sup >= 1 (some may start inactive).
        interactions: interaction tasks.
        com_target: x_c,d [m], world frame.
        base_rotation_target: R_c,d = R_b,d (3, 3).
        joint_targets: q_d (n,) [rad] of the null-space posture controller.
        options: gains, gravity and the solver choices (:class:`McbOptions`).
        support_weights: per support, the diagonal (6,) of its Q_sup block (world axes);
            default ``gains.q_sup`` for every active support, ``gains.q_int`` for an inactive
            one (the interaction value, 6.7.2).
        support_default: F_sup^def (psi_sup, 6) [N, N·m], world axes about each support frame
            (6.11); default zero.

    Attributes:
        com_wrench_hook: None, or a :data:`ComWrenchHook` replacing F_c^cpl in w (MCB-ACT's
            mixing (6.101), (6.106) plugs in here).
    """

    def __init__(self, robot: RobotModel, *, supports: Sequence[SupportTask],
                 interactions: Sequence[InteractionTask] = (), com_target: npt.ArrayLike,
                 base_rotation_target: npt.ArrayLike, joint_targets: npt.ArrayLike,
                 options: McbOptions,
                 support_weights: Sequence[npt.ArrayLike] | None = None,
                 support_default: npt.ArrayLike | None = None) -> None:
        self.options = options
        gains, gravity = options.gains, options.gravity
        self.robot = robot
        self.supports = tuple(supports)
        self.interactions = list(interactions)
        self.joint_targets = np.array(joint_targets, dtype=float)
        self.gains = gains
        self.com_wrench_hook: ComWrenchHook | None = None
        self.gravity_wrench = np.array([0.0, 0.0, robot.mass * gravity, 0.0, 0.0, 0.0])
        self.frames = [s.frame for s in self.supports] + [t.frame for t in self.interactions]
        com_compliance = CartesianCompliance(
            np.diag(gains.com_stiffness), np.diag(gains.base_rot_stiffness),
            np.diag(gains.com_damping + gains.base_rot_damping))
        int_compliances = [interaction_compliance(task, gains) for task in self.interactions]
        n_sup, n_int = len(self.supports), len(self.interactions)
        # row 0: the CoM/base compliance (6.1); rows 1..: the interaction compliances (6.3)
        self._compliances = StackedCompliances([com_compliance, *int_compliances])
        self._init_task_arrays(1 + n_int)
        self.com_target = com_target
        self.base_rotation_target = base_rotation_target
        self._feedforward = np.zeros((n_int, 6))
        self._refresh_interaction_targets()
        self._active = np.array([s.active for s in self.supports], dtype=bool)
        self._q_sup = (np.concatenate([gains.q_sup if s.active else gains.q_int
                                       for s in self.supports]) if support_weights is None
                       else np.concatenate([np.asarray(w, float) for w in support_weights]))
        if self._q_sup.shape != (6 * n_sup,) or np.any(self._q_sup <= 0.0):
            raise ValueError("support_weights: one positive 6-vector per support")
        self._support_default = (None if support_default is None else
                                 np.asarray(support_default, float).reshape(6 * n_sup).copy())
        self._q_int = np.tile(gains.q_int, n_int)
        self._tau_max = gains.torque_limit_fraction * robot.torque_limits
        self._kinematics = ComJacobianWorkspace(robot, self.frames)
        self._reduced = ReducedWrenchQp([s.reduction() for s in self.supports], n_int,
                                        q_com=gains.q_com, q_sup=self._q_sup, q_int=self._q_int,
                                        torque_limits=self._tau_max, lifted=options.lifted)
        for k in np.flatnonzero(~self._active):
            self._reduced.relax_support(int(k), relaxed=True)
        self._stacked_rows = [s.stacked_rows() for s in self.supports]
        self._solver: TorqueScreenedSolver | ClarabelWrenchSolver | None = None
        self._last = np.zeros(6 * (n_sup + n_int))
        self._f_int = np.zeros(6 * n_int)
        self._f_int_rows = self._f_int.reshape(-1, 6)  # a view
        self._q = np.zeros(robot.model.nq)
        self._v = np.zeros(robot.model.nv)
        self._null_space = NullSpaceTorque(6 * (n_sup + n_int), robot.n_joints)
        self._neg_torque_limits = np.empty_like(robot.torque_limits)  # -tau_max, each step
        # R_S of every support, fixed; supports without one take the link's at the first step
        self._surface_rotations = np.stack([np.eye(3) if s.surface_rotation is None
                                            else s.surface_rotation for s in self.supports])
        self._surfaces_pending = [k for k, s in enumerate(self.supports)
                                  if s.surface_rotation is None]
        self._support_compliance = SupportCompliance(n_sup, gains) \
            if options.support_compliance else None
        self._tracking = TrackingFeedforward(robot, options.pinv_damping, options.timestep) \
            if options.tracking else None
        self._s = np.zeros(6 * (1 + n_sup + n_int))  # Omega xi_d (MCB+), then its derivative
        self._s_dot = np.zeros_like(self._s)

    def _init_task_arrays(self, m: int) -> None:
        """Allocate the compliance tasks' stacked states and set points (m = 1 + psi_int)."""
        self._c_positions = np.zeros((m, 3))
        self._c_rotations = np.zeros((m, 3, 3))
        self._c_twists = np.zeros((m, 6))
        self._c_errors = np.zeros((m, 6))  # Delta v = v - Omega v_d
        # set points stacked like the tasks; row 0 (x_c,d, R_c,d) is com_target and
        # base_rotation_target; v_d and v_d_dot (world axes), zero while regulating
        self._c_position_targets = np.zeros((m, 3))
        self._c_rotation_targets = np.zeros((m, 3, 3))
        self._c_twist_targets = np.zeros((m, 6))
        self._c_accel_targets = np.zeros((m, 6))
        self._moving = False

    @property
    def surface_rotations(self) -> np.ndarray:
        """R_S (psi_sup, 3, 3): each support's fixed contact axes to world (a copy)."""
        return self._surface_rotations.copy()

    @property
    def mcb(self) -> McbController:
        """This controller (the MCB that ``BalanceController.mcb`` names)."""
        return self

    @property
    def support_active(self) -> np.ndarray:
        """Whether each support's contact model holds (psi_sup,) (a copy)."""
        return self._active.copy()

    @property
    def interaction_wrenches(self) -> np.ndarray:
        """F_int^cpl + feedforward (psi_int, 6) [N, N·m] this step, robot on environment.

        World axes about each interaction frame (a read-only view; MCB-ACT's F_int, 6.97).
        """
        view = self._f_int_rows.view()
        view.flags.writeable = False
        return view

    def with_options(self, options: McbOptions) -> McbController:
        """A new controller for the same robot, tasks, weights and set points, with `options`."""
        supports = [dataclasses.replace(s, active=bool(a))
                    for s, a in zip(self.supports, self._active, strict=True)]
        other = McbController(self.robot, supports=supports, interactions=self.interactions,
                              com_target=self.com_target,
                              base_rotation_target=self.base_rotation_target,
                              joint_targets=self.joint_targets, options=options,
                              support_weights=list(self._q_sup.reshape(-1, 6)),
                              support_default=self._support_default)
        for name in ("_c_twist_targets", "_c_accel_targets", "_c_position_targets",
                     "_c_rotation_targets"):
            getattr(other, name)[:] = getattr(self, name)
        other._moving = self._moving  # noqa: SLF001 - same class
        other.com_wrench_hook = self.com_wrench_hook
        for k, w in enumerate(self._q_int.reshape(-1, 6)):
            other.set_interaction_weight(self.interactions[k].name, w)
        return other

    @property
    def com_target(self) -> np.ndarray:
        """x_c,d (3,) [m], world frame (a view: assign to it, or use :meth:`set_com_target`)."""
        return self._c_position_targets[0]

    @com_target.setter
    def com_target(self, value: npt.ArrayLike) -> None:
        self._c_position_targets[0] = value

    @property
    def base_rotation_target(self) -> np.ndarray:
        """R_c,d = R_b,d (3, 3), base to world (a view, like :attr:`com_target`)."""
        return self._c_rotation_targets[0]

    @base_rotation_target.setter
    def base_rotation_target(self, value: npt.ArrayLike) -> None:
        self._c_rotation_targets[0] = value

    @property
    def kinematics(self) -> ComJacobianWorkspace:
        """The frames' poses, Jacobians and the CoM at the last :meth:`step`'s state."""
        return self._kinematics

    def storage_terms(self) -> tuple[float, float, float]:
        """Return the passivity terms (6.23), (6.27) at the last :meth:`step`'s state.

        (1/2 nu^T M nu [J], the kinetic part of V (the same in base or CoM coordinates);
        Dv_c^T D_c Dv_c + Dv_int^T D_int Dv_int [W], the compliances' dissipation (Dv =
        v - Omega v_d, v itself while regulating); v_sup^T F_sup [W], the power of the
        commanded support wrenches at the supports' twists). The potential part V_c^K +
        V_int^K is :attr:`McbStep.energy`. Not part of the step (the harness calls it to
        watch Assumption 6.1).
        """
        v, kin, n_sup = self._v, self._kinematics, len(self.supports)
        kinetic = 0.5 * float(v @ self.robot.mass_matrix_view() @ v)
        errors = self._c_errors if self._moving else self._c_twists
        dissipation = float(np.einsum("ki,kij,kj->", errors, self._compliances.damping, errors))
        support_twists = kin.frame_jacobians[:n_sup] @ v
        support_power = float(np.vdot(support_twists, self._last[:6 * n_sup]))
        return kinetic, dissipation, support_power

    def set_com_target(self, com_target: npt.ArrayLike) -> None:
        """Move the CoM set point x_c,d [m], world frame (its velocity unchanged)."""
        self.com_target = com_target

    def set_com_reference(self, position: npt.ArrayLike, velocity: npt.ArrayLike | None = None,
                          acceleration: npt.ArrayLike | None = None) -> None:
        """Set x_c,d [m], x_c,d_dot [m/s], x_c,d_ddot [m/s^2] (world frame; None: zero)."""
        self.com_target = position
        self._c_twist_targets[0, :3] = _vector(velocity, 3)
        self._c_accel_targets[0, :3] = _vector(acceleration, 3)
        self._update_moving()

    def set_base_reference(self, rotation: npt.ArrayLike,
                           angular_velocity: npt.ArrayLike | None = None,
                           angular_acceleration: npt.ArrayLike | None = None) -> None:
        """Set R_b,d (3, 3), omega_b,d [rad/s] and its derivative (world axes; None: zero)."""
        self.base_rotation_target = rotation
        self._c_twist_targets[0, 3:] = _vector(angular_velocity, 3)
        self._c_accel_targets[0, 3:] = _vector(angular_acceleration, 3)
        self._update_moving()

    def set_interaction_reference(self, name: str, transform: Transform,
                                  twist: npt.ArrayLike | None = None,
                                  twist_dot: npt.ArrayLike | None = None) -> None:
        """Set interaction task `name`'s pose, twist (v; omega) and its derivative (world).

        Raises:
            KeyError: no interaction task `name`.
        """
        k = self._interaction_index(name)
        self.set_interaction_target(name, transform)
        self._c_twist_targets[1 + k] = _vector(twist, 6)
        self._c_accel_targets[1 + k] = _vector(twist_dot, 6)
        self._update_moving()

    def _update_moving(self) -> None:
        self._moving = bool(np.any(self._c_twist_targets) or np.any(self._c_accel_targets))

    def _feedforward_terms(self) -> tuple[np.ndarray, np.ndarray]:
        """Return MCB+'s (F_ff (6,), tau_ff (n,)) (6.43), (6.51); zeros for plain MCB or at rest."""
        if self._tracking is None or not self._moving:
            if self._tracking is not None:
                self._tracking.reset()
            return np.zeros(6), np.zeros(self.robot.n_joints)
        desired_task_velocities(self._c_rotations, self._c_rotation_targets, self._c_twists,
                                self._c_twist_targets, self._c_accel_targets,
                                len(self.supports), self._s, self._s_dot)
        return self._tracking.compute(self._kinematics, self._s, self._s_dot)

    def _interaction_index(self, name: str) -> int:
        for k, task in enumerate(self.interactions):
            if task.name == name:
                return k
        raise KeyError(f"no interaction task {name!r}")

    def _support_index(self, name: str) -> int:
        for k, task in enumerate(self.supports):
            if task.name == name:
                return k
        raise KeyError(f"no support {name!r}")

    def set_interaction_target(self, name: str, transform_target_to_world: Transform) -> None:
        """Move the set point of interaction task `name` (its velocity unchanged).

        The way to change an interaction task: the controller keeps the set points and
        feedforwards in stacked arrays, refreshed here (not from `interactions` at each step).
        """
        k = self._interaction_index(name)
        self.interactions[k] = dataclasses.replace(
            self.interactions[k], transform_target_to_world=transform_target_to_world)
        self._refresh_interaction_targets()

    def set_interaction_weight(self, name: str, weight: npt.ArrayLike) -> None:
        """Set the diagonal (6,) of interaction task `name`'s Q_int block (world axes)."""
        k = self._interaction_index(name)
        self._reduced.set_weights(len(self.supports) + k, weight)
        self._q_int[6 * k:6 * k + 6] = weight

    def set_support_state(self, name: str, *, active: bool | None = None,
                          weight: npt.ArrayLike | None = None,
                          default: npt.ArrayLike | None = None) -> None:
        """Change support `name` in the fixed-size cQP (6.108)-(6.112); None: unchanged.

        `active`: False relaxes its contact rows with a large finite b (6.111), True restores
        them (its contact axes and compliance set point are then taken anew at the next step
        where the task gives none); `weight`: the (6,) diagonal of its Q block; `default`: its
        F^def (6,) [N, N·m], world axes about its frame. The QP's structure never changes.

        Raises:
            KeyError: no support `name`. ValueError: a bad weight, or a support with equality
            rows made inactive.
        """
        k = self._support_index(name)
        if weight is not None:
            self._reduced.set_weights(k, weight)
            self._q_sup[6 * k:6 * k + 6] = weight
        if default is not None:
            if self._support_default is None:
                self._support_default = np.zeros(6 * len(self.supports))
            self._support_default[6 * k:6 * k + 6] = _vector(default, 6)
        if active is not None and bool(active) != bool(self._active[k]):
            self._reduced.relax_support(k, relaxed=not active)
            self._active[k] = bool(active)
            if active:
                if self.supports[k].surface_rotation is None:
                    self._surfaces_pending.append(k)
                if self._support_compliance is not None:
                    self._support_compliance.pending.append(k)

    def set_support_target(self, name: str, transform: Transform) -> None:
        """Set support `name`'s compliance set point (6.107) (default: its pose when made)."""
        if self._support_compliance is None:
            raise ValueError("support compliances are off (McbOptions.support_compliance)")
        self._support_compliance.set_target(self._support_index(name), transform)

    def _refresh_interaction_targets(self) -> None:
        """Copy the interaction set points and feedforwards into the stacked arrays."""
        for k, task in enumerate(self.interactions):
            target = task.transform_target_to_world
            self._c_position_targets[1 + k] = target.translation
            self._c_rotation_targets[1 + k] = target.rotation
            self._feedforward[k] = task.feedforward

    def _read_task_states(self, n_sup: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Fill and return the compliance tasks' (positions, rotations, twists), world axes."""
        kin = self._kinematics
        positions, rotations, twists = self._c_positions, self._c_rotations, self._c_twists
        positions[0] = kin.com
        rotations[0] = kin.base_rotation
        twists[0, :3] = kin.com_velocity
        twists[0, 3:] = kin.base_angular_velocity
        if self.interactions:
            positions[1:] = kin.positions[n_sup:]
            rotations[1:] = kin.rotations[n_sup:]
            np.matmul(kin.frame_jacobians[n_sup:], self._v, out=twists[1:])
        return positions, rotations, twists

    def _twist_errors(self) -> np.ndarray:
        """Return Delta v = v - Omega v_d (1 + psi_int, 6), Omega = blkdiag(I, R_A R_D^T)."""
        errors, targets = self._c_errors, self._c_twist_targets
        np.subtract(self._c_twists[:, :3], targets[:, :3], out=errors[:, :3])
        relative = self._c_rotations @ self._c_rotation_targets.transpose(0, 2, 1)
        np.subtract(self._c_twists[:, 3:], np.einsum("kij,kj->ki", relative, targets[:, 3:]),
                    out=errors[:, 3:])
        return errors

    def step(self, qpos: npt.ArrayLike, qvel: npt.ArrayLike) -> McbStep:
        """Return the torques for MuJoCo state (qpos, qvel) (free joint first, see conventions).

        ``time_dynamics`` covers steps 1, 2, 4 and 5 of the module docstring, ``time_qp`` the
        cQP's assembly, update and solve (step 3).
        """
        start = time.perf_counter()
        robot, kin = self.robot, self._kinematics
        q, v = self._q, self._v
        mujoco_to_pinocchio_state(qpos, qvel, q, v)
        robot.update_dynamics(q, v)
        kin.update()
        n_sup = len(self.supports)
        if self._surfaces_pending:  # the contact is made now: its axes stay these
            for k in self._surfaces_pending:
                self._surface_rotations[k] = kin.rotations[k]
            self._surfaces_pending = []
        positions, rotations, twists = self._read_task_states(n_sup)
        errors = self._twist_errors() if self._moving else twists
        compliance, energy = self._compliances.evaluate(
            positions, rotations, errors, self._c_position_targets, self._c_rotation_targets)
        np.add(compliance[1:], self._feedforward, out=self._f_int_rows)
        f_c = compliance[0]
        if self.com_wrench_hook is not None:
            damping = -(self._compliances.damping[0] @ errors[0])
            f_c = np.asarray(self.com_wrench_hook(kin.com.copy(), twists[0].copy(),
                                                  f_c - damping, damping), dtype=float)
        f_ff, tau_ff = self._feedforward_terms()
        w = self.gravity_wrench + f_c + f_ff  # (6.45)
        support_reference = self._support_default
        if self._support_compliance is not None:
            support_reference = self._support_compliance.reference(kin, v, support_reference)
            energy += self._support_compliance.energy
        t_qp = time.perf_counter()
        if self.options.formulation == "reference":
            solution, wrenches = self._distribute_reference(w, support_reference)
        else:
            solution, wrenches = self._distribute_reduced(w, support_reference)
        if solution.solved:
            self._last = wrenches
        wrenches = self._last
        t1 = time.perf_counter()
        t_qp = t1 - t_qp
        tau_pose = posture_torque(q[7:], v[6:], self.joint_targets,
                                  stiffness=self.gains.posture_stiffness,
                                  damping=self.gains.posture_damping)
        m_qq = kin.joint_inertia(robot.mass_matrix_view(), lower_only=True)
        tau = self._null_space(kin.joint, m_qq, tau_pose)
        tau -= kin.joint.T @ wrenches  # -J'^T F_opt (6.17)
        tau += tau_ff  # (6.50)
        if self.options.friction_compensation is not None:
            tau += self.options.friction_compensation.torque(v[6:])
        np.minimum(tau, robot.torque_limits, out=tau)  # the motors' clamp: the robot's limits
        np.maximum(tau, np.negative(robot.torque_limits, out=self._neg_torque_limits), out=tau)
        end = time.perf_counter()
        return McbStep(tau, wrenches.reshape(-1, 6).copy(), w,
                       kin.wrench_map @ wrenches - w, QpStatus.from_solver(solution.status),
                       solution.solved,
                       energy, end - start - t_qp, t_qp, end - start, f_ff, tau_ff)

    def _distribute_reduced(self, w: np.ndarray, support_reference: np.ndarray | None
                            ) -> tuple[QpSolution, np.ndarray]:
        """Solve the reduced cQP; return (solution, F (6 psi,) world axes)."""
        kin, rq = self._kinematics, self._reduced
        rq.update(wrench_map=kin.wrench_map, joint_jacobian=kin.joint,
                  support_rotations=self._surface_rotations, com_wrench=w,
                  interaction_wrench=self._f_int, support_default=support_reference)
        if not isinstance(self._solver, TorqueScreenedSolver):
            self._solver = screened_solver(self._reduced, self.options)
        solution = self._solver.solve()
        return solution, solution.wrenches if solution.solved else solution.x

    def _distribute_reference(self, w: np.ndarray, support_reference: np.ndarray | None
                              ) -> tuple[QpSolution, np.ndarray]:
        """Solve the cQP as :func:`build_wrench_qp` writes it (world axes, +- equality pairs)."""
        kin = self._kinematics
        rows = reference_rows([s.name for s in self.supports], self._stacked_rows,
                              self._surface_rotations, self._reduced.relaxed)
        n_sup = len(self.supports)
        qp = build_wrench_qp(
            adjoint=kin.adjoint(), joint_jacobian=kin.joint, contact_rows=rows, com_wrench=w,
            interaction_wrench=self._f_int.copy(),
            support_default=(np.zeros(6 * n_sup) if support_reference is None
                             else support_reference.copy()),
            q_com=self.gains.q_com, q_sup=self._q_sup, q_int=self._q_int,
            torque_limits=self._tau_max)
        if self._solver is None or isinstance(self._solver, TorqueScreenedSolver):
            if self.options.qp_solver == "osqp":
                from balance.control.osqp_solver import OsqpWrenchSolver

                self._solver = OsqpWrenchSolver(qp)  # type: ignore[assignment]
            else:
                self._solver = ClarabelWrenchSolver(qp, tolerance=self.gains.qp_tolerance)
        solution = self._solver.solve(qp)
        return solution, solution.x
