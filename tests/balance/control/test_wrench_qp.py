"""The cQP (6.9)-(6.14): Remark 6.1's closed form when constraints are inactive, active bounds."""

from __future__ import annotations

import numpy as np

from balance.control.clarabel_solver import ClarabelWrenchSolver
from balance.control.wrench_qp import build_wrench_qp
from feasibility.spatial import skew


def _adjoint(points: np.ndarray, com: np.ndarray) -> np.ndarray:
    blocks = []
    for x in points:
        ad = np.eye(6)
        ad[:3, 3:] = skew(com - x)
        blocks.append(ad)
    return np.vstack(blocks)


def _problem(fmin: float = 0.0):
    points = np.array([[0.0, 0.1, 0.0], [0.0, -0.1, 0.0], [0.3, -0.3, 1.0]])
    com = np.array([0.02, -0.01, 0.7])
    ad = _adjoint(points, com)
    rng = np.random.default_rng(2)
    jp = rng.normal(size=(18, 20))
    rows = [(f"c{k}", np.array([[0.0, 0.0, -1.0, 0.0, 0.0, 0.0]]), np.array([-fmin]))
            for k in range(2)]
    w = np.array([5.0, -3.0, 330.0, 1.0, -2.0, 0.5])
    f_int = np.array([0.0, 0.0, 20.0, 0.0, 0.0, 0.0])
    kwargs = dict(adjoint=ad, joint_jacobian=jp, contact_rows=rows, com_wrench=w,
                  interaction_wrench=f_int, support_default=np.zeros(12),
                  q_com=np.full(6, 10.0), q_sup=np.tile([1e-3] * 3 + [3e-3] * 3, 2),
                  q_int=np.full(6, 1.0), torque_limits=np.full(20, 1e4))
    return ad, w, f_int, kwargs


def test_unconstrained_solution_matches_remark_6_1() -> None:
    """With inactive constraints the QP's solution is the stationary point P x = -q (a KKT solve,
    1e-3 N), and F_sup equals (6.16) (exact residuals) to 0.5 % since Q_sup / Q_c = 1e-4, and
    F_int = -F_int^cpl."""
    ad, w, f_int, kwargs = _problem()
    qp = build_wrench_qp(**kwargs)
    solution = ClarabelWrenchSolver(qp).solve(qp)
    assert solution.solved
    np.testing.assert_allclose(solution.x, np.linalg.solve(qp.p, -qp.q), atol=1e-3)
    ad_sup, ad_int = ad[:12], ad[12:]
    q_inv = np.diag(1.0 / kwargs["q_sup"])
    target = w + ad_int.T @ f_int
    closed = q_inv @ ad_sup @ np.linalg.solve(ad_sup.T @ q_inv @ ad_sup, target)
    np.testing.assert_allclose(solution.x[:12], closed, rtol=0, atol=0.005 * 175.0)
    np.testing.assert_allclose(solution.x[12:], -f_int, atol=0.02 * 20.0)  # Q_sup/Q_int = 1e-3
    np.testing.assert_allclose(qp.residuals(solution.x, adjoint=ad, com_wrench=w), 0.0, atol=0.5)


def test_minimum_force_bound_is_active() -> None:
    """An fmin above the unconstrained share is met with equality on one contact (6.13)."""
    _, _, _, kwargs = _problem()
    kwargs["contact_rows"] = [("c0", np.array([[0.0, 0.0, -1.0, 0, 0, 0]]), np.array([-250.0])),
                              ("c1", np.array([[0.0, 0.0, -1.0, 0, 0, 0]]), np.array([0.0]))]
    qp = build_wrench_qp(**kwargs)
    solution = ClarabelWrenchSolver(qp).solve(qp)
    assert solution.solved
    assert abs(solution.x[2] - 250.0) < 1e-3
    assert np.all(qp.a @ solution.x <= qp.b + 1e-6)


def test_update_matches_a_fresh_solver_and_infeasible_is_reported() -> None:
    """Updating one solver gives the fresh solver's answer; contradictory rows report
    PrimalInfeasible without raising."""
    _, w, _, kwargs = _problem()
    qp1 = build_wrench_qp(**kwargs)
    solver = ClarabelWrenchSolver(qp1)
    solver.solve(qp1)
    kwargs["com_wrench"] = w * 1.3
    qp2 = build_wrench_qp(**kwargs)
    np.testing.assert_allclose(solver.solve(qp2).x, ClarabelWrenchSolver(qp2).solve(qp2).x,
                               atol=1e-3)
    kwargs["contact_rows"] = [("c0", np.array([[0, 0, -1.0, 0, 0, 0], [0, 0, 1.0, 0, 0, 0]]),
                               np.array([-10.0, 5.0])),
                              ("c1", np.array([[0, 0, -1.0, 0, 0, 0], [0, 0, 1.0, 0, 0, 0]]),
                               np.array([0.0, 1.0]))]
    qp3 = build_wrench_qp(**kwargs)
    bad = ClarabelWrenchSolver(qp3).solve(qp3)
    assert not bad.solved and "Infeasible" in bad.status
    assert qp3.row_labels[:2] == ("c0[0]", "c0[1]") and len(qp3.row_labels) == qp3.a.shape[0]
