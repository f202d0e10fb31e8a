"""The P(A, b)-reduced cQP-MPC the thesis proposes in 8.2.2 (never run there).

Only the first step keeps an explicit distribution F[0] (the full cQP-MPC's reduced coordinates
z[0], its contact and torque rows); every later step's variable is the resultant at the CoM
W[i] = Ad_sup^T F[i] (6,), constrained to the offline polyhedron of feasible resultants:

    A_P Ad(I, x_c)^-T W[i] <= b_P,   i = 1..N-1

P(A, b) comes from our pipeline (:func:`feasibility.stance.build_stance_wrench_set`) about the
world origin; Ad(I, x_c)^-T moves a wrench about the CoM there (tau_O = tau_c + x_c x f, the
reference-point shift of (3.51), thesis-ch3 A4). For 4 contacts this is 6 psi + 6 (N - 1) = 78
wrench variables (the thesis's "60" miscounts), fewer still in reduced coordinates; torque limits
hold at the first step only (as in the full MPC).

The later steps' cost on W is the full MPC's distribution cost minimised over the distributions
with that resultant (exact while their contact rows are inactive):
1/2 (W - w_def)^T Q_W (W - w_def), Q_W = (K H^-1 K^T)^-1, K = G T, H = T^T Q_u T, and w_def the
resultant of the distribution nearest F_def. So the reduced problem is the full one with the
later steps' contact rows relaxed to their projection P(A, b).
"""

from __future__ import annotations

import numpy as np

from balance.control.cqp_mpc import (
    CqpMpcProblem,
    SupportWrenchBasis,
    condensed_cost,
    regulariser,
    torque_rows,
    tracking_cost,
    unit_rows,
)
from balance.control.locked_inertia_model import Prediction
from feasibility.spatial import skew

__all__ = ["build_first_step_problem", "build_reduced_cqp_mpc", "resultant_cost",
           "wrench_set_rows_at_com"]


def wrench_set_rows_at_com(a_world: np.ndarray, b_world: np.ndarray, com: np.ndarray
                           ) -> tuple[np.ndarray, np.ndarray]:
    """Return P's rows on a wrench about the CoM: A_P Ad(I, x_c)^-T, b_P (unit-norm rows)."""
    shift = np.eye(6)
    shift[3:, :3] = skew(com)  # tau_O = tau_c + x_c x f
    return unit_rows(a_world @ shift, b_world)


def resultant_cost(basis: SupportWrenchBasis, wrench_map: np.ndarray, q_u: np.ndarray,
                   defaults: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Return (Q_W (6, 6), w_def (n, 6)): the distribution cost as a cost on the resultant.

    min over z with G (T z + F0) = W of 1/2 |T z + F0 - F_def|^2_Q_u is
    1/2 (W - w_def)^T Q_W (W - w_def) + const, `defaults` F_def (n, 6 psi).
    """
    t = basis.transform
    k = wrench_map @ t
    h_mat, h = regulariser(basis, q_u, defaults)
    h_inv = np.linalg.inv(h_mat)
    q_w = np.linalg.inv(k @ h_inv @ k.T)
    z_free = -h @ h_inv  # the unconstrained minimisers, one row per step
    w_def = (z_free @ t.T + basis.offset) @ wrench_map.T
    return 0.5 * (q_w + q_w.T), w_def


def build_reduced_cqp_mpc(*, prediction: Prediction, zeta: np.ndarray, zeta_target: np.ndarray,
                          q_zeta: np.ndarray, wrench_map: np.ndarray, basis: SupportWrenchBasis,
                          q_u: np.ndarray, defaults: np.ndarray, joint_jacobian: np.ndarray,
                          tau_max: np.ndarray, wrench_set: tuple[np.ndarray, np.ndarray],
                          com: np.ndarray) -> CqpMpcProblem:
    """Build the reduced cQP-MPC: x = (z[0] (k,), W[1..N-1] (6 (N - 1),)).

    Arguments as :func:`~balance.control.cqp_mpc.build_cqp_mpc`, plus `wrench_set`
    (A_P, b_P) about the world origin, world axes, and the CoM x_c [m] (the frozen reference
    point of the resultants).
    """
    n = prediction.horizon
    k = basis.size
    nf = 6 * (n - 1)
    b_s, e0, qz = tracking_cost(prediction, zeta, zeta_target, q_zeta)
    gt = wrench_map @ basis.transform
    s = np.zeros((6 * n, k + nf))
    s[:6, :k] = gt
    s[6:, k:] = np.eye(nf)
    w0 = np.zeros(6 * n)
    w0[:6] = wrench_map @ basis.offset
    b_x = b_s @ s
    e = e0 + b_s @ w0
    p, q = condensed_cost(b_x, e, qz)
    defaults = np.atleast_2d(defaults)
    h_mat, h = regulariser(basis, q_u, defaults[:1])
    p[:k, :k] += h_mat
    q[:k] += h[0]
    q_w, w_def = resultant_cost(basis, wrench_map, q_u, defaults[1:])
    p[k:, k:] += np.kron(np.eye(n - 1), q_w)
    q[k:] -= (w_def @ q_w).reshape(-1)
    scale = 1.0 / float(np.min(q_u))
    a_p, b_p = wrench_set_rows_at_com(*wrench_set, np.asarray(com, float))
    r, rp = basis.a.shape[0], a_p.shape[0]
    t_a, t_b = torque_rows(basis, joint_jacobian, tau_max)
    nt = t_a.shape[0]
    a = np.zeros((r + nt + (n - 1) * rp, k + nf))
    a_mask = np.zeros(a.shape, dtype=bool)
    a[:r, :k] = basis.a
    a_mask[:r, :k] = basis.a != 0.0
    a[r:r + nt, :k] = t_a
    a_mask[r:r + nt, :k] = True
    for i in range(n - 1):
        rows = slice(r + nt + i * rp, r + nt + (i + 1) * rp)
        a[rows, k + 6 * i:k + 6 * i + 6] = a_p
        a_mask[rows, k + 6 * i:k + 6 * i + 6] = True
    b = np.concatenate([basis.b, t_b, np.tile(b_p, n - 1)])
    labels = (("contacts@0",) * r + tuple(f"tau_max{sign}" for sign in "+-"
                                          for _ in range(nt // 2))
              + tuple(f"P(A,b)@{i + 1}" for i in range(n - 1) for _ in range(rp)))
    return CqpMpcProblem(p * scale, q * scale, a, b, a_mask, 0, basis, "reduced", (b_x, e),
                         np.asarray(zeta_target, float).reshape(-1), (s, w0), scale, labels)


def build_first_step_problem(*, prediction: Prediction, zeta: np.ndarray,
                             zeta_target: np.ndarray, q_zeta: np.ndarray,
                             wrench_map: np.ndarray, basis: SupportWrenchBasis, q_u: np.ndarray,
                             defaults: np.ndarray, joint_jacobian: np.ndarray,
                             tau_max: np.ndarray, plan: np.ndarray) -> CqpMpcProblem:
    """Build the reduced cQP-MPC with the later resultants fixed: x = z[0] only.

    `plan` (N - 1, 6) holds W[1..N-1] (the last reduced solve's); the first step's
    distribution is re-solved against the current state with the contact and torque rows of
    the full problem. At the plan's own state it has the same z[0] as the reduced problem
    (its other variables held at their optimum). Other arguments as
    :func:`build_reduced_cqp_mpc`.
    """
    n = prediction.horizon
    k = basis.size
    b_s, e0, qz = tracking_cost(prediction, zeta, zeta_target, q_zeta)
    s = np.zeros((6 * n, k))
    s[:6] = wrench_map @ basis.transform
    w0 = np.concatenate([wrench_map @ basis.offset, np.asarray(plan, float).reshape(-1)])
    b_x = b_s @ s
    e = e0 + b_s @ w0
    p, q = condensed_cost(b_x, e, qz)
    h_mat, h = regulariser(basis, q_u, np.atleast_2d(defaults)[:1])
    p += h_mat
    q += h[0]
    scale = 1.0 / float(np.min(q_u))
    t_a, t_b = torque_rows(basis, joint_jacobian, tau_max)
    a = np.vstack([basis.a, t_a])
    a_mask = np.zeros(a.shape, dtype=bool)
    a_mask[:basis.a.shape[0]] = basis.a != 0.0
    a_mask[basis.a.shape[0]:] = True
    labels = ("contacts@0",) * basis.a.shape[0] + ("tau_max",) * t_a.shape[0]
    return CqpMpcProblem(p * scale, q * scale, a, np.concatenate([basis.b, t_b]), a_mask, 0,
                         basis, "first-step", (b_x, e),
                         np.asarray(zeta_target, float).reshape(-1), (s, w0), scale, labels)
