"""The MCB's solver options (:class:`McbOptions`) and one step's record (:class:`McbStep`)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from balance.control.clarabel_solver import ClarabelOptions
from balance.control.friction_compensation import FrictionCompensation
from balance.control.gains import McbGains
from balance.control.qp_status import QpStatus

__all__ = ["FAST_CLARABEL", "McbOptions", "McbStep"]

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
        support_compliance: the support compliances F_sup^cpl (6.107): each support is held
            by a compliance at its contact pose (gains ``sup_stiffness``, ``sup_damping``),
            GRF convention, added to F_sup^def in delta_sup. Off by default (the thesis
            proposes it as a robustness measure, 6.7.1).
        tracking: MCB+ (thesis 6.3): the feedforward wrench F_ff (6.43) enters delta_c (6.45)
            and tau_ff (6.51) is added to the torques (6.50) (:mod:`balance.control.tracking`).
            False, plain MCB: F_ff = 0 and tau_ff = 0 (the feedback branch is the same: set
            points and their velocities drive the compliances either way).
        pinv_damping: rho [-] of the damped pseudo-inverse (J')^+_rho (6.52) (the thesis
            gives no value; J' is 6 psi x n, not square, on the robots here).
        timestep: the control period [s] (MCB+'s backward differences of T_bc, T_TS^-1).
        friction_compensation: when given, f tanh(qdot / v0) is added to the torques (the
            joints' static friction compensated, :mod:`balance.control.friction_compensation`);
            None (default): no compensation.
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
    support_compliance: bool = False
    tracking: bool = False
    pinv_damping: float = 1e-3
    timestep: float = 0.001
    friction_compensation: FrictionCompensation | None = None


@dataclass(slots=True)  # built at 1 kHz: a frozen dataclass costs ~3 us to build, this ~1
class McbStep:
    """What one step commanded.

    Attributes:
        torques: tau' (n,) [N·m] sent to the motors.
        wrenches: F_opt (psi, 6) [N, N·m], world axes about each task frame (supports first).
        com_wrench: w = m g0 + F_c^cpl + F_ff (6,) at the CoM, world axes (6.45).
        delta_c: Ad^T F - w (6,) (6.10), (6.45).
        qp_status: the cQP's :class:`QpStatus`; qp_solved: whether F_opt is this step's
            solution.
        energy: V_c^K + V_int^K [J] (6.23, potential part).
        time_dynamics: kinematics, compliances, torques [s]; time_qp: the cQP's assembly,
            update and solve [s]; time_total: [s].
        f_ff: F_ff (6,) [N, N·m] at the CoM, world axes (6.43); zero for plain MCB.
        tau_ff: tau_ff (n,) [N·m] (6.51); zero for plain MCB.
        ctrl: None (the motors take ``torques``; the harness's step protocol).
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
    f_ff: np.ndarray | None = None
    tau_ff: np.ndarray | None = None
    ctrl: np.ndarray | None = None
