"""`LockedInertiaMpc`: the balancing controller of thesis 8.2, full or P(A, b)-reduced.

One :meth:`LockedInertiaMpc.step` (the MCB's interface, so the harness runs either):
1. kinematics and M(q) at (q, v) into the MCB's :class:`ComJacobianWorkspace`;
2. every `resolve_every` steps: the locked-inertia model (8.20)-(8.22) frozen at this state,
   the preview of the CoM set point over the horizon (t + i T, i = 1..N), the default
   distribution of every predicted step (:func:`static_default`), and the cQP-MPC
   (8.23)-(8.27), full (:func:`build_cqp_mpc`) or reduced (:func:`build_reduced_cqp_mpc`);
   between solves F[0] is held, or (reduced, `first_step_between`) the first step's
   distribution is re-solved against the last plan (:class:`FirstStepQp`);
3. tau = -J'^T F[0] (8.28) + N_null tau_pose (6.31)-(6.33), clipped to the torque limits.

All end effectors are supports (8.2: psi_int = 0). In the returned :class:`McbStep`,
``com_wrench`` is the commanded resultant G F[0] at the CoM, ``delta_c`` that minus the weight
(M_cc v_c_dot of (8.20)), and ``energy`` NaN (no compliance potential).
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from balance.control.clarabel_solver import ClarabelOptions
from balance.control.controller_protocol import StandaloneController
from balance.control.cqp_mpc import (
    CqpMpcProblem,
    CqpMpcSolver,
    MpcSolution,
    SupportWrenchBasis,
    build_cqp_mpc,
)
from balance.control.first_step_qp import FirstStepQp
from balance.control.first_step_solver import FirstStepSolver
from balance.control.gains import McbGains
from balance.control.locked_inertia_model import (
    LockedInertiaModel,
    average_angular_velocity,
    composite_inertia,
    left_jacobian_inverse,
    locked_inertia_state,
    skew3,
)
from balance.control.mcb_controller import McbStep, SupportTask
from balance.control.null_space import NullSpaceTorque, posture_torque
from balance.control.reduced_cqp_mpc import build_first_step_problem, build_reduced_cqp_mpc
from balance.conventions import mujoco_to_pinocchio_state
from balance.dynamics.com_jacobian_workspace import ComJacobianWorkspace
from balance.dynamics.robot_model import RobotModel
from feasibility.exceptions import InvalidInputError

__all__ = ["LockedInertiaMpc", "MpcSettings", "solver_options", "static_default"]

_EYE6 = np.eye(6)
_Vec3 = tuple[float, float, float]
_Vec6 = tuple[float, float, float, float, float, float]


@dataclass(frozen=True, kw_only=True)
class MpcSettings:
    """Horizon, period and weights of the cQP-MPC (8.23); the thesis gives N and T only.

    Attributes:
        horizon: N predicted steps (8.2.2: 10).
        period: T [s] of the prediction (8.2.2: 0.05).
        q_position, q_orientation, q_velocity, q_angular_velocity: diagonal of Q_zeta at every
            predicted step, for x_c [1/m^2], phi [1/rad^2], x_c_dot, omega (relative to q_wrench,
            both scaled by 1 / min(q_wrench) for the solver).
        q_wrench: diagonal of Q_u for one support (forces, torques) [1/N^2, 1/(N m)^2].
        point_default: the default normal force [N] of a point contact in u_d (8.2.2: 15 N on
            TORO's 76.4 kg; the G1 default 6.5 N is that scaled by mass).
        resolve_every: control steps between two MPC solves (1: every step).
        first_step_between: (reduced variant) at the steps between two MPC solves, re-solve
            the first step's distribution against the current state with the later
            resultants held at the last plan (a 1 kHz distribution under a slower MPC).
        qp_tolerance: Clarabel's gap and feasibility tolerance.
    """

    horizon: int = 10
    period: float = 0.05
    q_position: _Vec3 = (1000.0, 1000.0, 1000.0)
    q_orientation: _Vec3 = (100.0, 100.0, 100.0)
    q_velocity: _Vec3 = (10.0, 10.0, 10.0)
    q_angular_velocity: _Vec3 = (1.0, 1.0, 1.0)
    q_wrench: _Vec6 = (1e-3, 1e-3, 1e-3, 3e-3, 3e-3, 3e-3)
    point_default: float = 6.5
    resolve_every: int = 1
    first_step_between: bool = False
    qp_tolerance: float = 1e-8

    def __post_init__(self) -> None:
        if self.horizon < 2:
            raise InvalidInputError(f"horizon must be >= 2, got {self.horizon}")
        if not 0.0 < self.period <= 1.0:
            raise InvalidInputError(f"period must be in (0, 1] s, got {self.period}")
        if self.resolve_every < 1:
            raise InvalidInputError(f"resolve_every must be >= 1, got {self.resolve_every}")
        if min(self.q_wrench) <= 0.0:
            raise InvalidInputError(f"q_wrench must be > 0, got {self.q_wrench}")

    def q_zeta(self) -> np.ndarray:
        """Return the diagonal of Q_zeta for one step (12,)."""
        return np.array([*self.q_position, *self.q_orientation, *self.q_velocity,
                         *self.q_angular_velocity], float)


def static_default(positions: np.ndarray, rotations: np.ndarray, points: np.ndarray,
                   weight: float, q_u: np.ndarray, point_normals: Sequence[float | None]
                   ) -> np.ndarray:
    """Return static distributions F_def (n, 6 psi) [N, N·m], world axes about each frame.

    One per point of `points` (n, 3) [m]. Supports with a value in `point_normals` (point
    contacts) push that normal force; the others share the rest least-squares in Q_u
    (Remark 6.1) so that the resultant about the point is the weight (0, 0, weight, 0, 0, 0):
    each default is an equilibrium with the CoM at its point. Written about the world origin
    the constraint matrix is the same for every point: one pseudo-inverse serves them all.
    """
    points = np.atleast_2d(np.asarray(points, float))
    psi = len(point_normals)
    free = [i for i in range(psi) if point_normals[i] is None]
    fixed = np.zeros(6 * psi)
    rest = np.zeros((points.shape[0], 6))  # the free supports' resultant, about the origin
    rest[:, 2] = weight
    rest[:, 3] = weight * points[:, 1]  # x x (0, 0, weight)
    rest[:, 4] = -weight * points[:, 0]
    for i, normal in enumerate(point_normals):
        if normal is not None:
            force = normal * rotations[i][:, 2]
            fixed[6 * i:6 * i + 3] = force
            rest[:, :3] -= force
            rest[:, 3:] -= skew3(positions[i]) @ force
    g = np.zeros((6, 6 * len(free)))
    for j, i in enumerate(free):
        g[:, 6 * j:6 * j + 6] = _EYE6
        g[3:, 6 * j:6 * j + 3] = skew3(positions[i])
    w_inv = 1.0 / np.asarray(q_u, float).reshape(psi, 6)[free].reshape(-1)
    gw = g * w_inv
    share = np.linalg.solve(gw @ g.T, rest.T).T @ gw  # (n, 6 |free|)
    f_def = np.tile(fixed, (points.shape[0], 1))
    for j, i in enumerate(free):
        f_def[:, 6 * i:6 * i + 6] = share[:, 6 * j:6 * j + 6]
    return f_def


class LockedInertiaMpc(StandaloneController):
    """The locked-inertia cQP-MPC (8.2), full or with F_res in P(A, b) after the first step.

    Args:
        robot: the Pinocchio model.
        supports: the support tasks (their contact rows, as the MCB's).
        com_target: x_c,d [m] now (and for all t when `com_preview` is None).
        base_rotation_target: R_c,d (3, 3) (the reference of phi).
        joint_targets: q_d (n,) of the null-space posture controller.
        gains: the MCB gains it shares (posture stiffness and damping, torque-limit fraction).
        settings: horizon, period and weights.
        wrench_set: (A_P, b_P) of P(A, b) about the world origin: the reduced variant; None:
            the full cQP-MPC.
        com_preview: t [s] -> x_c,d(t) (3,); the preview of the set point (a scene's timeline
            or a step); None: the constant `com_target`.
        gravity: |g| [m/s^2]. timestep: the control period [s] (the controller's clock).
    """

    def __init__(self, robot: RobotModel, *, supports: Sequence[SupportTask],
                 com_target: npt.ArrayLike, base_rotation_target: npt.ArrayLike,
                 joint_targets: npt.ArrayLike, gains: McbGains, settings: MpcSettings,
                 wrench_set: tuple[np.ndarray, np.ndarray] | None = None,
                 com_preview: Callable[[float], np.ndarray] | None = None,
                 gravity: float = 9.81, timestep: float = 0.001) -> None:
        self.robot = robot
        self.supports = tuple(supports)
        self.interactions: list = []
        self.frames = [s.frame for s in self.supports]
        self.joint_targets = np.array(joint_targets, float)
        self.gains = gains
        self.settings = settings
        self.wrench_set = wrench_set
        self.com_preview = com_preview
        self.com_target = np.array(com_target, float)
        self.base_rotation_target = np.array(base_rotation_target, float)
        self.gravity = float(gravity)
        self.timestep = float(timestep)
        self.time = 0.0
        psi = len(self.supports)
        self._reductions = [s.reduction() for s in self.supports]
        self._point_normals = [settings.point_default if s.a_eq_local.shape[0] else None
                               for s in self.supports]
        self._q_u = np.tile(np.asarray(settings.q_wrench, float), psi)
        self._tau_max = gains.torque_limit_fraction * robot.torque_limits
        self._kinematics = ComJacobianWorkspace(robot, self.frames)
        self._null_space = NullSpaceTorque(6 * psi, robot.n_joints)
        self._solvers: dict[str, CqpMpcSolver | FirstStepSolver] = {}
        self._first_step = FirstStepQp(self._reductions, q_u=self._q_u, q_zeta=settings.q_zeta(),
                                       horizon=settings.horizon, period=settings.period,
                                       gravity=self.gravity, tau_max=self._tau_max)
        self._plan: np.ndarray | None = None
        self._wrenches = np.zeros(6 * psi)
        self._steps = 0
        self._q = np.zeros(robot.model.nq)
        self._v = np.zeros(robot.model.nv)
        self.last_problem: CqpMpcProblem | None = None
        self.last_solution: MpcSolution | None = None

    @property
    def kinematics(self) -> ComJacobianWorkspace:
        """The frames' poses, Jacobians and the CoM at the last :meth:`step`'s state."""
        return self._kinematics

    @property
    def reduced(self) -> bool:
        """Whether this is the P(A, b)-reduced variant."""
        return self.wrench_set is not None

    def set_com_target(self, com_target: npt.ArrayLike) -> None:
        """Move the CoM set point x_c,d [m] (used when there is no preview)."""
        self.com_target = np.array(com_target, float)

    def target_at(self, t: float) -> np.ndarray:
        """Return x_c,d(t) [m], world frame: the preview's, else the current set point."""
        if self.com_preview is None:
            return self.com_target.copy()
        return np.asarray(self.com_preview(t), float)

    def build_problem(self, plan: np.ndarray | None = None, *, closed_form: bool = True
                      ) -> CqpMpcProblem:
        """Return the cQP-MPC at the last kinematics update (the model frozen there).

        With a `plan` (N - 1, 6) of later resultants (reduced variant) only the first step's
        distribution is a variable: built by :class:`FirstStepQp` (`closed_form`, the 1 kHz
        path) or by :func:`build_first_step_problem` from the prediction (the same problem).
        """
        kin, robot, s = self._kinematics, self.robot, self.settings
        n, psi = s.horizon, len(self.supports)
        base = robot.data.oMi[1]
        m_cc = composite_inertia(robot.mass_matrix_view(), robot.mass, kin.com,
                                 base.translation, kin.base_rotation)
        omega = average_angular_velocity(robot.mass_matrix_view(), robot.v, robot.mass, kin.com,
                                         base.translation, kin.base_rotation, m_cc)
        zeta = locked_inertia_state(kin.com, kin.base_rotation, kin.com_velocity, omega,
                                    self.base_rotation_target)
        phi_map = left_jacobian_inverse(zeta[3:6])
        zeta_target = np.zeros((n, 12))
        for i in range(n):
            zeta_target[i, :3] = self.target_at(self.time + (i + 1) * s.period)
        positions, rotations = kin.positions[:psi], kin.rotations[:psi]
        weight = robot.mass * self.gravity
        # u_d[l + i] (i = 0..N-1): the equilibrium at the set point of step l + i
        if plan is None:
            points = np.vstack([self.target_at(self.time), zeta_target[:-1, :3]])
        else:  # the first-step problem regularises step l only
            points = self.target_at(self.time)[None]
        defaults = static_default(positions, rotations, points, weight, self._q_u,
                                  self._point_normals)
        if plan is not None and closed_form:
            return self._first_step.build(inertia=m_cc, phi_map=phi_map, zeta=zeta,
                                          zeta_target=zeta_target, wrench_map=kin.wrench_map,
                                          rotations=rotations, default=defaults[0],
                                          joint_jacobian=kin.joint, plan=plan)
        prediction = LockedInertiaModel(m_cc, phi_map, s.period, self.gravity).predict(n)
        basis = SupportWrenchBasis.at(self._reductions, rotations)
        common = dict(prediction=prediction, zeta=zeta, zeta_target=zeta_target,
                      q_zeta=s.q_zeta(), wrench_map=kin.wrench_map, basis=basis, q_u=self._q_u,
                      defaults=defaults, joint_jacobian=kin.joint, tau_max=self._tau_max)
        if plan is not None:
            return build_first_step_problem(**common, plan=plan)
        if self.wrench_set is None:
            return build_cqp_mpc(**common)
        return build_reduced_cqp_mpc(**common, wrench_set=self.wrench_set, com=kin.com.copy())

    def _read_state(self, qpos: npt.ArrayLike, qvel: npt.ArrayLike) -> None:
        """Convert the MuJoCo state, update M(q) and the kinematics workspace (as the MCB)."""
        mujoco_to_pinocchio_state(qpos, qvel, self._q, self._v)
        self.robot.update_dynamics(self._q, self._v)
        self._kinematics.update()

    def step(self, qpos: npt.ArrayLike, qvel: npt.ArrayLike) -> McbStep:
        """Return the torques for MuJoCo state (qpos, qvel); advances the controller's clock."""
        start = time.perf_counter()
        self._read_state(qpos, qvel)
        robot, kin, q, v = self.robot, self._kinematics, self._q, self._v
        if self.com_preview is not None:
            self.com_target = self.target_at(self.time)
        t_qp = time.perf_counter()
        status, solved = "Held", True
        resolve = self._steps % self.settings.resolve_every == 0
        between = (not resolve and self.settings.first_step_between
                   and self._plan is not None)
        if resolve or between:
            problem = self.build_problem(plan=self._plan if between else None)
            slot = "first" if between else "mpc"
            if slot not in self._solvers:
                solver = FirstStepSolver if between else CqpMpcSolver
                self._solvers[slot] = solver(problem, solver_options(self.settings))
            solution = self._solvers[slot].solve(problem)
            self.last_problem, self.last_solution = problem, solution
            status, solved = solution.status, solution.solved
            if solved:
                self._wrenches = solution.first_wrenches
                if resolve and self.reduced:
                    self._plan = solution.resultants[1:].copy()
        t1 = time.perf_counter()
        wrenches = self._wrenches
        tau_pose = posture_torque(q[7:], v[6:], self.joint_targets,
                                  stiffness=self.gains.posture_stiffness,
                                  damping=self.gains.posture_damping)
        m_qq = kin.joint_inertia(robot.mass_matrix_view(), lower_only=True)
        tau = self._null_space(kin.joint, m_qq, tau_pose)
        tau -= kin.joint.T @ wrenches  # (8.28)
        np.clip(tau, -robot.torque_limits, robot.torque_limits, out=tau)
        resultant = kin.wrench_map @ wrenches
        weight = np.array([0.0, 0.0, robot.mass * self.gravity, 0.0, 0.0, 0.0])
        self._steps += 1
        self.time += self.timestep
        end = time.perf_counter()
        return McbStep(tau, wrenches.reshape(-1, 6).copy(), resultant, resultant - weight,
                       status, solved, float("nan"), end - start - (t1 - t_qp), t1 - t_qp,
                       end - start)


def solver_options(settings: MpcSettings) -> ClarabelOptions:
    """Return Clarabel's settings of the MPC: the MCB's fast ones (FAST_CLARABEL).

    Unit-norm rows and newton-sized variables need no equilibration, the KKT solves no
    refinement.
    """
    return dataclasses.replace(ClarabelOptions(), tolerance=settings.qp_tolerance,
                               equilibrate=False, iterative_refinement=False)
