"""The locked-inertia model (8.20)-(8.22), the cQP-MPC's pieces and the reduced variant's
resultant cost, each against an independent computation."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from balance.control.cqp_mpc import SupportWrenchBasis, regulariser
from balance.control.locked_inertia_model import (
    LockedInertiaModel,
    average_angular_velocity,
    composite_inertia,
    left_jacobian_inverse,
    rotation_log,
)
from balance.control.locked_inertia_mpc import static_default
from balance.control.reduced_cqp_mpc import resultant_cost, wrench_set_rows_at_com
from balance.control.support_reduction import SupportReduction
from balance.dynamics.robot_model import RobotModel
from balance.robots import builtin_profile
from feasibility.spatial import rpy_to_matrix, skew


@pytest.fixture(scope="module")
def g1_state():
    robot = RobotModel(builtin_profile("g1"))
    rng = np.random.default_rng(3)
    q = pin.randomConfiguration(robot.model, -0.3 * np.ones(robot.model.nq),
                                0.3 * np.ones(robot.model.nq))
    q[3:7] = pin.Quaternion(pin.rpy.rpyToMatrix(0.1, -0.2, 0.3)).coeffs()
    v = rng.normal(size=robot.model.nv)
    robot.update(q, v)
    robot.update_dynamics(q, v)
    return robot, q, v


def test_composite_inertia_is_pinocchios_centroidal_inertia(g1_state) -> None:
    """M_cc = blkdiag(m I, I_c) equals Pinocchio's composite centroidal inertia Ig (ccrba),
    world axes, to 1e-9."""
    robot, q, v = g1_state
    base = robot.data.oMi[1]
    m_cc = composite_inertia(robot.mass_matrix_view(), robot.mass, robot.com(),
                             base.translation, base.rotation)
    data = robot.model.createData()
    pin.ccrba(robot.model, data, q, v)
    np.testing.assert_allclose(m_cc, data.Ig.matrix(), atol=1e-9)


def test_average_angular_velocity_is_the_centroidal_momentum_over_the_inertia(g1_state) -> None:
    """omega_c = I_c^-1 L_c with L_c Pinocchio's centroidal angular momentum (hg), 1e-9."""
    robot, q, v = g1_state
    base = robot.data.oMi[1]
    m_cc = composite_inertia(robot.mass_matrix_view(), robot.mass, robot.com(),
                             base.translation, base.rotation)
    omega = average_angular_velocity(robot.mass_matrix_view(), v, robot.mass, robot.com(),
                                     base.translation, base.rotation, m_cc)
    data = robot.model.createData()
    pin.computeCentroidalMomentum(robot.model, data, q, v)
    np.testing.assert_allclose(m_cc[3:, 3:] @ omega, data.hg.angular, atol=1e-9)


def test_rotation_log_inverts_the_exponential_and_its_jacobian_maps_rates() -> None:
    """log(exp(S(phi))) = phi; d/dt log(R R_ref^T) = J_l^-1 omega for R_dot = S(omega) R
    (central difference, 1e-6)."""
    rng = np.random.default_rng(0)
    for _ in range(5):
        phi = rng.normal(size=3)
        phi *= rng.uniform(0.1, 2.5) / np.linalg.norm(phi)
        r = pin.exp3(phi)
        np.testing.assert_allclose(rotation_log(r), phi, atol=1e-10)
        omega, h = rng.normal(size=3), 1e-6
        rate = (rotation_log(pin.exp3(h * omega) @ r) - rotation_log(pin.exp3(-h * omega) @ r))
        np.testing.assert_allclose(rate / (2 * h), left_jacobian_inverse(phi) @ omega,
                                   atol=1e-6)


def test_prediction_is_the_euler_free_fall_in_closed_form() -> None:
    """With W = 0 over the horizon (8.22) gives the explicit Euler free fall:
    v_i = v_0 - i T g, x_i = x_0 + i T v_0 - T^2 g i (i - 1) / 2; and a constant W = m g e_z
    (the weight) keeps the state."""
    model = LockedInertiaModel(np.diag([30.0, 30.0, 30.0, 2.0, 3.0, 1.0]), np.eye(3), 0.05)
    pred = model.predict(10)
    zeta = np.zeros(12)
    zeta[:3] = [0.1, 0.0, 0.7]
    zeta[6:9] = [0.2, 0.0, 0.1]
    states = (pred.a_s @ zeta + pred.c_s).reshape(10, 12)
    i = np.arange(1, 11)
    np.testing.assert_allclose(states[:, 8], 0.1 - i * 0.05 * 9.81, atol=1e-12)
    np.testing.assert_allclose(states[:, 2], 0.7 + i * 0.05 * 0.1
                               - 0.05**2 * 9.81 * i * (i - 1) / 2, atol=1e-12)
    np.testing.assert_allclose(states[:, 0], 0.1 + i * 0.05 * 0.2, atol=1e-12)
    hold = np.tile([0.0, 0.0, 30.0 * 9.81, 0.0, 0.0, 0.0], 10)
    held = (pred.a_s @ zeta + pred.b_s @ hold + pred.c_s).reshape(10, 12)
    np.testing.assert_allclose(held[:, 8], 0.1, atol=1e-12)


def _two_feet_and_a_hand():
    """Two free 6-D feet and a frictionless point hand (normal only, (3.44)) on a front wall."""
    positions = np.array([[0.0, 0.1, 0.0], [0.0, -0.1, 0.0], [0.3, -0.2, 0.85]])
    rotations = np.array([np.eye(3), np.eye(3), rpy_to_matrix([0.0, -np.pi / 2, 0.0])])
    a_eq = np.zeros((5, 6))
    a_eq[[0, 1, 2, 3, 4], [0, 1, 3, 4, 5]] = 1.0
    reductions = [SupportReduction.from_rows(np.zeros((0, 6)), np.zeros(0), np.zeros((0, 6)),
                                             np.zeros(0))] * 2 + [
        SupportReduction.from_rows(np.array([[0, 0, -1.0, 0, 0, 0]]), np.zeros(1), a_eq,
                                   np.zeros(5))]
    return positions, rotations, reductions


def _wrench_map(positions, point):
    g = np.zeros((6, 6 * len(positions)))
    for i, x in enumerate(positions):
        g[:, 6 * i:6 * i + 6] = np.eye(6)
        g[3:, 6 * i:6 * i + 3] = skew(x - point)
    return g


def test_static_default_is_an_equilibrium_at_the_point() -> None:
    """F_def's resultant about the given point is the weight, the hand pushes its default
    along its normal, and F_def is the Q_u-least-squares such distribution (Remark 6.1: its
    foot part is orthogonal, in Q_u, to every feet-only null-space direction)."""
    positions, rotations, _ = _two_feet_and_a_hand()
    point = np.array([0.03, 0.0, 0.7])
    q_u = np.tile([1e-3, 1e-3, 1e-3, 3e-3, 3e-3, 3e-3], 3)
    f = static_default(positions, rotations, point, 327.0, q_u, [None, None, 6.5])[0]
    g = _wrench_map(positions, point)
    np.testing.assert_allclose(g @ f, [0, 0, 327.0, 0, 0, 0], atol=1e-9)
    np.testing.assert_allclose(f[12:15], [-6.5, 0.0, 0.0], atol=1e-12)
    _, _, vt = np.linalg.svd(g[:, :12])
    null = vt[6:].T
    np.testing.assert_allclose(null.T @ (q_u[:12] * f[:12]), 0.0, atol=1e-9)


def test_resultant_cost_is_the_least_distribution_cost() -> None:
    """1/2 (W - w_def)^T Q_W (W - w_def) differs from min over distributions with resultant W
    of 1/2 |F - F_def|^2_Q_u (solved here by its KKT system) by one constant, for random W."""
    positions, rotations, reductions = _two_feet_and_a_hand()
    basis = SupportWrenchBasis.at(reductions, rotations)
    point = np.array([0.0, 0.0, 0.7])
    g = _wrench_map(positions, point)
    q_u = np.tile([1e-3, 2e-3, 1e-3, 3e-3, 3e-3, 4e-3], 3)
    f_def = static_default(positions, rotations, point, 327.0, q_u, [None, None, 6.5])[0]
    f_def[12:18] += [0.0, 2.0, 0.0, 0.0, 0.0, 0.0]  # off the hand's subspace
    q_w, w_def = resultant_cost(basis, g, q_u, f_def[None])
    h_mat, h = regulariser(basis, q_u, f_def[None])
    k = g @ basis.transform
    rng = np.random.default_rng(1)
    gaps = []
    for _ in range(4):
        w = w_def[0] + rng.normal(scale=20.0, size=6)
        kkt = np.block([[h_mat, k.T], [k, np.zeros((6, 6))]])
        z = np.linalg.solve(kkt, np.concatenate([-h[0], w - g @ basis.offset]))[:basis.size]
        f = basis.transform @ z + basis.offset
        best = 0.5 * (f - f_def) @ (q_u * (f - f_def))
        gaps.append(best - 0.5 * (w - w_def[0]) @ q_w @ (w - w_def[0]))
    np.testing.assert_allclose(gaps, gaps[0], atol=1e-9)


def test_wrench_set_rows_move_a_com_wrench_to_the_origin() -> None:
    """A_P Ad(I, x_c)^-T W = A_P (f, tau_c + x_c x f) up to each row's positive scale."""
    rng = np.random.default_rng(2)
    a, b = rng.normal(size=(5, 6)), rng.uniform(1, 2, size=5)
    com, w = np.array([0.1, -0.2, 0.7]), rng.normal(size=6)
    rows, rhs = wrench_set_rows_at_com(a, b, com)
    moved = np.concatenate([w[:3], w[3:] + np.cross(com, w[:3])])
    scale = (a @ moved) / (rows @ w)
    assert np.all(scale > 0)
    np.testing.assert_allclose(rhs * scale, b, rtol=1e-12)


def test_prediction_equals_the_rollout_of_the_euler_step() -> None:
    """(8.22)'s condensed matrices equal N applications of (8.21) for random Phi, state and
    wrenches (1e-12)."""
    rng = np.random.default_rng(4)
    model = LockedInertiaModel(np.diag([30.0, 30.0, 30.0, 2.0, 3.0, 1.0]),
                               np.eye(3) + 0.1 * rng.normal(size=(3, 3)), 0.05)
    pred = model.predict(10)
    a, b, c = model.discrete()
    zeta, wrenches = rng.normal(size=12), rng.normal(size=60)
    rollout, x = [], zeta
    for i in range(10):
        x = a @ x + b @ wrenches[6 * i:6 * i + 6] + c
        rollout.append(x)
    np.testing.assert_allclose(pred.a_s @ zeta + pred.b_s @ wrenches + pred.c_s,
                               np.concatenate(rollout), atol=1e-12)
