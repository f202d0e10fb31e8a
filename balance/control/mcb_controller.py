"""`McbController`: the basic multi-contact balancing controller (thesis 6.1) with (6.2).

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
5. tau' = tau + N_null tau_pose (6.31)-(6.33), clipped to the torque limits.
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
import numpy.typing as npt

from balance.control.active_set_reuse import ActiveSetReuse
from balance.control.clarabel_solver import (
    ClarabelDenseQp,
    ClarabelOptions,
    ClarabelWrenchSolver,
    QpSolution,
)
from balance.control.compliance import CartesianCompliance, StackedCompliances
from balance.control.gains import McbGains
from balance.control.null_space import NullSpaceTorque, posture_torque
from balance.control.qp_status import QpStatus
from balance.control.reduced_wrench_qp import ReducedWrenchQp
from balance.control.support_reduction import SupportReduction
from balance.control.torque_screening import TorqueScreenedSolver, default_cost_scale
from balance.control.wrench_qp import build_wrench_qp
from balance.conventions import mujoco_to_pinocchio_state
from balance.dynamics.com_jacobian_workspace import ComJacobianWorkspace
from balance.dynamics.robot_model import RobotModel
from feasibility.contacts import Contact
from feasibility.spatial import Transform

__all__ = ["FAST_CLARABEL", "InteractionTask", "McbController", "McbOptions", "McbStep",
           "SupportTask"]

FAST_CLARABEL = ClarabelOptions(equilibrate=False, iterative_refinement=False,
                                max_step_fraction=0.995)
"""The reduced cQP's Clarabel settings: its rows are unit-scaled and its variables in newtons,
so equilibration (kept from the first problem) only adds iterations, and the KKT solves are
accurate enough without refinement (bench/bench_controller_step.py compares the result with the
reference formulation); steps of 0.995 of the way to the cone boundary (Clarabel: 0.99) on the
scaled cost (bench/README.md has the iteration counts)."""


@dataclass(frozen=True, kw_only=True)
class McbOptions:
    """How an :class:`McbController` solves: gains, gravity and the cQP's solver choices.

    Attributes:
        gains: every gain and weight.
        gravity: |g| [m/s^2].
        qp_solver: "clarabel" (default, interior point) or "osqp" (optional, warm-started
            ADMM; needs the bench dependency group).
        formulation: "reduced" (default: equalities substituted, torque rows screened; the
            same solution) or "reference" (the cQP exactly as :func:`build_wrench_qp` writes
            it).
        torque_slots: the most joints whose torque rows the reduced cQP holds: those at or
            above `torque_hold_ratio` of their limit at the last step (every other joint is
            checked at the solution and added when it binds; see
            :class:`TorqueScreenedSolver`).
        torque_hold_ratio: |tau_j| / tau_max,j from which a joint's rows are held.
        clarabel_options: Clarabel's settings for the reduced cQP (its tolerance is
            ``gains.qp_tolerance``); the full-row fallback and the reference formulation use
            Clarabel's robust defaults (equilibration, iterative refinement).
        lifted: the reduced cQP in its lifted form (CoM residual as 6 variables and equality
            rows, block-diagonal P; see :mod:`balance.control.reduced_wrench_qp`); default:
            when it has more than 12 variables, where it solves faster. The same solution.
        active_set_reuse: (Clarabel, reduced formulation) first solve each step's cQP with
            the last solution's active rows as equalities and keep that solution when the
            KKT conditions certify it (:class:`ActiveSetReuse`): the same solution in 0-1
            interior-point iterations while the active set holds; the screened QP otherwise.
    """

    gains: McbGains
    gravity: float = 9.81
    qp_solver: Literal["clarabel", "osqp"] = "clarabel"
    formulation: Literal["reduced", "reference"] = "reduced"
    torque_slots: int = 4
    torque_hold_ratio: float = 0.8
    clarabel_options: ClarabelOptions = FAST_CLARABEL
    lifted: bool | None = None
    active_set_reuse: bool = True


@dataclass(frozen=True)
class SupportTask:
    """A support end-effector: a robot frame and its contact model (6.13).

    Attributes:
        name: the contact's name.
        frame: robot contact frame.
        a_local: inequality rows (r, 6) on the local wrench (f; tau) about the frame origin,
            contact axes (the contact's face matrix).
        b: (r,) right-hand side [N, N·m].
        a_eq_local: equality rows (e, 6), same axes (a frictionless point contact's); may be
            empty.
        b_eq: (e,).
        surface_rotation: R_S (3, 3), the surface's contact axes to world (z the normal into
            the robot), fixed when the contact is made (Assumption 3.2, thesis 3.4.3): the rows
            act on the wrench in these axes, whatever the link's rotation. None: the link's
            rotation at the controller's first step.
    """

    name: str
    frame: str
    a_local: np.ndarray
    b: np.ndarray
    a_eq_local: np.ndarray = field(default_factory=lambda: np.zeros((0, 6)))
    b_eq: np.ndarray = field(default_factory=lambda: np.zeros(0))
    surface_rotation: np.ndarray | None = None

    @classmethod
    def from_contact(cls, contact: Contact, frame: str) -> SupportTask:
        """Build from a feasibility contact (its face matrix, (3.42) / (3.44) / polygon).

        The rows are held in the contact's own axes (its surface), not the link's.
        """
        face = contact.face_matrix()
        return cls(contact.name, frame, np.asarray(face.A, float), np.asarray(face.b, float),
                   np.asarray(face.A_eq, float).reshape(-1, 6),
                   np.asarray(face.b_eq, float).reshape(-1),
                   np.array(contact.transform_contact_to_world.rotation, dtype=float))

    def stacked_rows(self) -> tuple[np.ndarray, np.ndarray]:
        """Return (A, b) with the equalities as +- inequality pairs (the reference cQP's rows)."""
        return (np.vstack([self.a_local, self.a_eq_local, -self.a_eq_local]),
                np.concatenate([self.b, self.b_eq, -self.b_eq]))

    def reduction(self) -> SupportReduction:
        """Return the reduced coordinates with the equalities substituted out."""
        return SupportReduction.from_rows(self.a_local, self.b, self.a_eq_local, self.b_eq)


@dataclass(frozen=True)
class InteractionTask:
    """An interaction end-effector held by a compliance (6.3) plus a feedforward wrench.

    Attributes:
        name: task name.
        frame: robot frame.
        transform_target_to_world: set point pose.
        feedforward: wrench (6,) [N, N·m] the robot exerts on the environment, world axes, about
            the frame (e.g. +z to hold a box, Exp. 2's 62 N).
        stiffness: diagonal (6,) [N/m, N·m/rad] of this task's compliance (default: the gains'
            ``int_stiffness``); damping: its (6,) [N·s/m, N·m·s/rad] (default ``int_damping``).
    """

    name: str
    frame: str
    transform_target_to_world: Transform
    feedforward: np.ndarray = field(default_factory=lambda: np.zeros(6))
    stiffness: np.ndarray | None = None
    damping: np.ndarray | None = None


@dataclass(slots=True)  # built at 1 kHz: a frozen dataclass costs ~3 us to build, this ~1
class McbStep:
    """What one step commanded.

    Attributes:
        torques: tau' (n,) [N·m] sent to the motors.
        wrenches: F_opt (psi, 6) [N, N·m], world axes about each task frame (supports first).
        com_wrench: w = m g0 + F_c^cpl (6,) at the CoM, world axes.
        delta_c: Ad^T F - w (6,) (6.10).
        qp_status: the cQP's :class:`QpStatus`; qp_solved: whether F_opt is this step's
            solution.
        energy: V_c^K + V_int^K [J] (6.23, potential part).
        time_dynamics: kinematics, compliances, torques [s]; time_qp: the cQP's assembly,
            update and solve [s]; time_total: [s].
    """

    torques: np.ndarray
    wrenches: np.ndarray
    com_wrench: np.ndarray
    delta_c: np.ndarray
    qp_status: QpStatus
    qp_solved: bool
    energy: float
    time_dynamics: float
    time_qp: float
    time_total: float


def _interaction_compliance(task: InteractionTask, gains: McbGains) -> CartesianCompliance:
    """The compliance (6.3) of `task`: its own diagonal gains, else the gains' int_*."""
    stiffness = np.asarray(gains.int_stiffness if task.stiffness is None else task.stiffness)
    damping = np.asarray(gains.int_damping if task.damping is None else task.damping)
    return CartesianCompliance(np.diag(stiffness[:3]), np.diag(stiffness[3:]), np.diag(damping))


class McbController:
    """MCB for fixed supports and interaction tasks (regulation: v_d = 0).

    Args:
        robot: the Pinocchio model (its data is used as scratch space).
        supports: support tasks, psi_sup >= 1.
        interactions: interaction tasks.
        com_target: x_c,d [m], world frame.
        base_rotation_target: R_c,d = R_b,d (3, 3).
        joint_targets: q_d (n,) [rad] of the null-space posture controller.
        options: gains, gravity and the solver choices (:class:`McbOptions`).
        support_weights: per support, the diagonal (6,) of its Q_sup block (world axes);
            default ``gains.q_sup`` for every support.
        support_default: F_sup^def (psi_sup, 6) [N, N·m], world axes about each support frame
            (6.11); default zero.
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
        self.gravity_wrench = np.array([0.0, 0.0, robot.mass * gravity, 0.0, 0.0, 0.0])
        self.frames = [s.frame for s in self.supports] + [t.frame for t in self.interactions]
        com_compliance = CartesianCompliance(
            np.diag(gains.com_stiffness), np.diag(gains.base_rot_stiffness),
            np.diag(gains.com_damping + gains.base_rot_damping))
        int_compliances = [_interaction_compliance(task, gains) for task in self.interactions]
        n_sup, n_int = len(self.supports), len(self.interactions)
        # row 0: the CoM/base compliance (6.1); rows 1..: the interaction compliances (6.3)
        self._compliances = StackedCompliances([com_compliance, *int_compliances])
        self._c_positions = np.zeros((1 + n_int, 3))
        self._c_rotations = np.zeros((1 + n_int, 3, 3))
        self._c_twists = np.zeros((1 + n_int, 6))
        # set points stacked like the tasks; row 0 (x_c,d, R_c,d) is com_target and
        # base_rotation_target
        self._c_position_targets = np.zeros((1 + n_int, 3))
        self._c_rotation_targets = np.zeros((1 + n_int, 3, 3))
        self.com_target = com_target
        self.base_rotation_target = base_rotation_target
        self._feedforward = np.zeros((n_int, 6))
        self._refresh_interaction_targets()
        self._q_sup = (np.tile(gains.q_sup, n_sup) if support_weights is None else
                       np.concatenate([np.asarray(w, float) for w in support_weights]))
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

    @property
    def surface_rotations(self) -> np.ndarray:
        """R_S (psi_sup, 3, 3): each support's fixed contact axes to world (a copy)."""
        return self._surface_rotations.copy()

    def with_options(self, options: McbOptions) -> McbController:
        """A new controller for the same robot, tasks and current set points, with `options`."""
        return McbController(self.robot, supports=self.supports, interactions=self.interactions,
                             com_target=self.com_target,
                             base_rotation_target=self.base_rotation_target,
                             joint_targets=self.joint_targets, options=options)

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
        v_c^T D_c v_c + v_int^T D_int v_int [W], the compliances' dissipation (v_d = 0);
        v_sup^T F_sup [W], the power of the commanded support wrenches at the supports' twists).
        The potential part V_c^K + V_int^K is :attr:`McbStep.energy`. Not part of the step
        (the harness calls it to watch Assumption 6.1).
        """
        v, kin, n_sup = self._v, self._kinematics, len(self.supports)
        kinetic = 0.5 * float(v @ self.robot.mass_matrix_view() @ v)
        twists = self._c_twists
        dissipation = float(np.einsum("ki,kij,kj->", twists, self._compliances.damping, twists))
        support_twists = kin.frame_jacobians[:n_sup] @ v
        support_power = float(np.vdot(support_twists, self._last[:6 * n_sup]))
        return kinetic, dissipation, support_power

    def set_com_target(self, com_target: npt.ArrayLike) -> None:
        """Move the CoM set point x_c,d [m], world frame."""
        self.com_target = com_target

    def set_interaction_target(self, name: str, transform_target_to_world: Transform) -> None:
        """Move the set point of interaction task `name`.

        The way to change an interaction task: the controller keeps the set points and
        feedforwards in stacked arrays, refreshed here (not from `interactions` at each step).
        """
        for k, task in enumerate(self.interactions):
            if task.name == name:
                self.interactions[k] = InteractionTask(task.name, task.frame,
                                                       transform_target_to_world,
                                                       task.feedforward)
                self._refresh_interaction_targets()
                return
        raise KeyError(f"no interaction task {name!r}")

    def _refresh_interaction_targets(self) -> None:
        """Copy the interaction set points and feedforwards into the stacked arrays."""
        for k, task in enumerate(self.interactions):
            target = task.transform_target_to_world
            self._c_position_targets[1 + k] = target.translation
            self._c_rotation_targets[1 + k] = target.rotation
            self._feedforward[k] = task.feedforward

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
        positions, rotations, twists = self._c_positions, self._c_rotations, self._c_twists
        positions[0] = kin.com
        rotations[0] = kin.base_rotation
        twists[0, :3] = kin.com_velocity
        twists[0, 3:] = kin.base_angular_velocity
        if self.interactions:
            positions[1:] = kin.positions[n_sup:]
            rotations[1:] = kin.rotations[n_sup:]
            np.matmul(kin.frame_jacobians[n_sup:], v, out=twists[1:])
        compliance, energy = self._compliances.evaluate(
            positions, rotations, twists, self._c_position_targets, self._c_rotation_targets)
        np.add(compliance[1:], self._feedforward, out=self._f_int_rows)
        w = self.gravity_wrench + compliance[0]
        t_qp = time.perf_counter()
        if self.options.formulation == "reference":
            solution, wrenches = self._distribute_reference(w)
        else:
            solution, wrenches = self._distribute_reduced(w)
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
        np.minimum(tau, robot.torque_limits, out=tau)  # the motors' clamp: the robot's limits
        np.maximum(tau, np.negative(robot.torque_limits, out=self._neg_torque_limits), out=tau)
        end = time.perf_counter()
        return McbStep(tau, wrenches.reshape(-1, 6).copy(), w,
                       kin.wrench_map @ wrenches - w, QpStatus.from_solver(solution.status),
                       solution.solved,
                       energy, end - start - t_qp, t_qp, end - start)

    def _distribute_reduced(self, w: np.ndarray) -> tuple[QpSolution, np.ndarray]:
        """Solve the reduced cQP; return (solution, F (6 psi,) world axes)."""
        kin, rq = self._kinematics, self._reduced
        rq.update(wrench_map=kin.wrench_map, joint_jacobian=kin.joint,
                  support_rotations=self._surface_rotations, com_wrench=w,
                  interaction_wrench=self._f_int, support_default=self._support_default)
        if not isinstance(self._solver, TorqueScreenedSolver):
            self._solver = self._screened_solver()
        solution = self._solver.solve()
        return solution, solution.wrenches if solution.solved else solution.x

    def _screened_solver(self) -> TorqueScreenedSolver:
        """Build the reduced cQP's solver: fast settings, robust full-row fallback."""
        options = self.options
        if options.qp_solver == "osqp":
            from balance.control.osqp_solver import OsqpDenseQp

            return TorqueScreenedSolver(self._reduced, OsqpDenseQp, slots=options.torque_slots,
                                        hold_ratio=options.torque_hold_ratio)
        fast = dataclasses.replace(options.clarabel_options, tolerance=self.gains.qp_tolerance)
        robust = ClarabelOptions(tolerance=self.gains.qp_tolerance)

        def screened(p, q, a, b, **pattern):
            return ClarabelDenseQp(p, q, a, b, options=fast, **pattern)

        def full(p, q, a, b, **pattern):
            return ClarabelDenseQp(p, q, a, b, options=robust, **pattern)

        # the equality QPs of the active-set reuse: refined, so that W's rows hold to ~1e-11
        exact = dataclasses.replace(fast, iterative_refinement=True)

        def equality(p, q, a, b, **pattern):
            return ClarabelDenseQp(p, q, a, b, options=exact, **pattern)

        scale = default_cost_scale(self._reduced)
        reuse = ActiveSetReuse(self._reduced, equality, cost_scale=scale) \
            if options.active_set_reuse else None
        return TorqueScreenedSolver(self._reduced, screened, full_factory=full,
                                    slots=options.torque_slots,
                                    hold_ratio=options.torque_hold_ratio, cost_scale=scale,
                                    reuse=reuse)

    def _distribute_reference(self, w: np.ndarray) -> tuple[QpSolution, np.ndarray]:
        """Solve the cQP as :func:`build_wrench_qp` writes it (world axes, +- equality pairs)."""
        kin = self._kinematics
        rows = []
        for k, (support, (a_local, b)) in enumerate(zip(self.supports, self._stacked_rows,
                                                        strict=True)):
            r_t = self._surface_rotations[k].T
            rows.append((support.name, np.hstack([a_local[:, :3] @ r_t, a_local[:, 3:] @ r_t]),
                         b))
        n_sup = len(self.supports)
        qp = build_wrench_qp(
            adjoint=kin.adjoint(), joint_jacobian=kin.joint, contact_rows=rows, com_wrench=w,
            interaction_wrench=self._f_int.copy(),
            support_default=(np.zeros(6 * n_sup) if self._support_default is None
                             else self._support_default),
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
