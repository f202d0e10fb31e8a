"""Remark 6.1: without contact and torque rows, and with delta_c and delta_int ~ 0, the cQP's
solution is F_sup = (Ad_sup)^{Q+,T} (m g0 + F_c^cpl + Ad_int^T F_int^cpl) + N_sup F_sup^def
(6.16), for the reference formulation and the controller's reduced one."""

from __future__ import annotations

import numpy as np

from balance.control.reduced_wrench_qp import ReducedWrenchQp
from balance.control.support_reduction import SupportReduction
from balance.control.wrench_qp import build_wrench_qp


def _adjoint_t(r: np.ndarray) -> np.ndarray:
    """Ad_i^T (6, 6): a wrench about the frame at r (relative to the CoM) moved to the CoM."""
    cross = np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])
    return np.block([[np.eye(3), np.zeros((3, 3))], [cross, np.eye(3)]])


def _stance():
    rng = np.random.default_rng(11)
    supports = [rng.normal(scale=0.3, size=3) for _ in range(3)]
    interaction = rng.normal(scale=0.3, size=3)
    g = np.hstack([_adjoint_t(r) for r in [*supports, interaction]])  # Ad^T (6, 24)
    q_sup = rng.uniform(1e-3, 5e-3, size=18)  # non-isotropic: F^def's null space matters
    f_def = rng.normal(scale=50.0, size=18)
    w = np.array([3.0, -2.0, 330.0, 4.0, -1.0, 0.5])  # m g0 + F_c^cpl
    f_int_cpl = rng.normal(scale=10.0, size=6)
    return g, q_sup, f_def, w, f_int_cpl


def _closed_form(g, q_sup, f_def, w, f_int_cpl):
    g_sup, g_int = g[:, :18], g[:, 18:]
    q_inv = 1.0 / q_sup
    pinv_t = (q_inv[:, None] * g_sup.T) @ np.linalg.inv(g_sup @ (q_inv[:, None] * g_sup.T))
    null = np.eye(18) - pinv_t @ g_sup
    return pinv_t @ (w + g_int @ f_int_cpl) + null @ f_def


def test_reference_cqp_unconstrained_solution_is_6_16() -> None:
    """build_wrench_qp with no contact rows: -P^-1 q equals (6.16) to 1e-5 N (Q_c = Q_int =
    1e5 against Q_sup ~ 1e-3: the soft rows hold to ~1e-8 relative, and the solve stays well
    conditioned), and F^def moves it by more than 1 N."""
    g, q_sup, f_def, w, f_int_cpl = _stance()
    qp = build_wrench_qp(adjoint=g.T, joint_jacobian=np.zeros((24, 1)),
                         contact_rows=[(f"s{k}", np.zeros((0, 6)), np.zeros(0)) for k in range(3)],
                         com_wrench=w, interaction_wrench=f_int_cpl, support_default=f_def,
                         q_com=np.full(6, 1e5), q_sup=q_sup, q_int=np.full(6, 1e5),
                         torque_limits=np.array([1e9]))
    solution = np.linalg.solve(qp.p, -qp.q)
    expected = _closed_form(g, q_sup, f_def, w, f_int_cpl)
    np.testing.assert_allclose(solution[:18], expected, atol=1e-5)
    np.testing.assert_allclose(solution[18:], -f_int_cpl, atol=1e-5)
    assert np.abs(expected - _closed_form(g, q_sup, np.zeros(18), w, f_int_cpl)).max() > 1.0


def test_reduced_cqp_unconstrained_solution_is_6_16() -> None:
    """The controller's ReducedWrenchQp (supports in their surfaces' axes, rotated) with
    F^def: its unconstrained minimiser, mapped to F = T x + F0, is (6.16) to 1e-5 N."""
    g, q_sup, f_def, w, f_int_cpl = _stance()
    free = [SupportReduction.from_rows(np.zeros((0, 6)), np.zeros(0), np.zeros((0, 6)),
                                       np.zeros(0)) for _ in range(3)]
    qp = ReducedWrenchQp(free, 1, q_com=np.full(6, 1e5), q_sup=q_sup, q_int=np.full(6, 1e5),
                         torque_limits=np.array([1e9]), lifted=False)
    angles = np.random.default_rng(5).uniform(-1.0, 1.0, size=(3, 3))
    rotations = np.stack([_rotation(a) for a in angles])
    qp.update(wrench_map=g, joint_jacobian=np.zeros((24, 1)), support_rotations=rotations,
              com_wrench=w, interaction_wrench=f_int_cpl, support_default=f_def)
    x = np.linalg.solve(qp.p, -qp.q)
    np.testing.assert_allclose(qp.wrenches(x)[:18], _closed_form(g, q_sup, f_def, w, f_int_cpl),
                               atol=1e-5)


def _rotation(rpy: np.ndarray) -> np.ndarray:
    from feasibility.spatial import rpy_to_matrix

    return rpy_to_matrix(rpy)
