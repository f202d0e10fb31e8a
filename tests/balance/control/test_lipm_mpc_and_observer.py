"""The LIPM MPC gains (8.15) and the momentum observer (8.6)-(8.9), (8.16)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from balance.control.lipm_mpc import LipmModel, lipm_mpc_gains
from balance.control.momentum_observer import (
    MomentumObserver,
    disturbance_torques,
    interaction_wrenches,
)
from balance.dynamics.robot_model import RobotModel
from balance.robots import builtin_profile

MODEL = LipmModel(mass=33.3, height=0.66, period=0.02)
Q_ZETA = np.array([100.0, 100.0, 1.0, 1.0])


@pytest.fixture(scope="module")
def gains():
    return lipm_mpc_gains(MODEL, horizon=40, q_zeta=Q_ZETA, q_u=1.0, q_e=10.0)


def test_gains_solve_the_equality_constrained_qp(gains) -> None:
    """K_zeta zeta + K_end zeta_end + K_e e is the first CoP of the QP (8.12)-(8.14) solved
    independently (null-space method on the stacked problem, by a rollout of (8.10)),
    for random data (1e-8); the terminal constraint holds on the rollout."""
    a, b, e = MODEL.matrices()
    n, rng = 40, np.random.default_rng(0)

    def rollout(zeta, u, dist):
        states, x = [], zeta
        for i in range(n):
            x = a @ x + b @ u[2 * i:2 * i + 2] + e @ dist
            states.append(x)
        return np.concatenate(states)

    zeta, zeta_end, dist = rng.normal(size=4) * 0.05, rng.normal(size=4) * 0.02, rng.normal(size=2)
    base = rollout(zeta, np.zeros(2 * n), dist)
    jac = np.column_stack([rollout(zeta, u, dist) - base for u in np.eye(2 * n)])
    d = np.kron(np.eye(n), b[2:])
    d0 = np.tile(e[2:] @ dist, n)
    h = jac.T @ (np.tile(Q_ZETA, n)[:, None] * jac) + np.eye(2 * n) + 10.0 * d.T @ d
    f = jac.T @ (np.tile(Q_ZETA, n) * base) + 10.0 * d.T @ d0
    c, r = jac[-4:], zeta_end - base[-4:]
    u_p = np.linalg.lstsq(c, r, rcond=None)[0]
    z = np.linalg.svd(c)[2][4:].T
    u = u_p + z @ np.linalg.solve(z.T @ h @ z, -z.T @ (h @ u_p + f))
    np.testing.assert_allclose(gains.cop(zeta, zeta_end, dist), u[:2], atol=1e-8)
    np.testing.assert_allclose(rollout(zeta, u, dist)[-4:], zeta_end, atol=1e-10)


def test_closed_loop_is_stable_and_balances_the_disturbance(gains) -> None:
    """The receding-horizon loop zeta+ = A zeta + B p(zeta) + E e: spectral radius < 1. Under a
    constant 5 N m disturbance moment it settles where x_ddot = 0, i.e. at the closed form
    (I - K_x) x = K_e e - (tau_y, -tau_x) / (m g) (K_x = K_zeta's position columns; 1e-9 m):
    with K_e = 0 (V9's mechanism) more than 2 mm off the set point, with K_e less than 10 % of
    that (Q_u's pull of the CoP toward 0 leaves the rest)."""
    a, b, e = MODEL.matrices()
    closed = a + b @ gains.k_zeta
    assert np.abs(np.linalg.eigvals(closed)).max() < 1.0
    dist = np.array([-2.0, 5.0])  # tau_y = 5 N m: the moment of a push at the hands
    offsets = []
    for use in (False, True):
        zeta = np.zeros(4)
        for _ in range(3000):
            p = gains.cop(zeta, np.zeros(4), dist, use_disturbance=use)
            zeta = a @ zeta + b @ p + e @ dist
        offsets.append(float(np.linalg.norm(zeta[:2])))
        np.testing.assert_allclose(zeta[2:], 0.0, atol=1e-9)  # settled
        moment = np.array([dist[1], -dist[0]]) / (MODEL.mass * 9.81)
        k_e = gains.k_e @ dist if use else 0.0
        expected = np.linalg.solve(np.eye(2) - gains.k_zeta[:, :2], k_e - moment)
        np.testing.assert_allclose(zeta[:2], expected, atol=1e-9)
    assert offsets[0] > 0.002
    assert offsets[1] < 0.1 * offsets[0]


def test_observer_converges_with_first_order_dynamics_on_a_known_wrench() -> None:
    """(8.7) on the G1's rigid-body dynamics (Pinocchio ABA, semi-implicit Euler at 1 kHz, no
    supports): a constant 20 N, 3 N m wrench at the right hand from t = 0 gives
    F_obsv(t) = F (1 - exp(-K t)) within 2 % of |F| at t = 1/K, 2/K and 5/K (K = 50 / s),
    recovered through (8.9) from tau_obsv."""
    robot = RobotModel(builtin_profile("g1"))
    model, data = robot.model, robot.model.createData()
    frame = robot.frame_id("right_hand")
    q, v = pin.neutral(model), np.zeros(model.nv)
    q[2] = 1.0
    k, dt = 50.0, 1e-3
    observer = MomentumObserver(np.full(model.nv, k), dt)
    wrench = np.array([20.0, -5.0, 10.0, 0.0, 3.0, 0.0])
    tau = np.zeros(model.nv)
    checks = {int(round(m / k / dt)): m for m in (1, 2, 5)}
    for step in range(max(checks) + 1):
        pin.computeJointJacobians(model, data, q)
        pin.updateFramePlacements(model, data)
        jac = pin.getFrameJacobian(model, data, frame, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        mass = pin.crba(model, data, q)
        mass = np.triu(mass) + np.triu(mass, 1).T
        coriolis = pin.computeCoriolisMatrix(model, data, q, v)
        gravity = pin.computeGeneralizedGravity(model, data, q)
        estimate = observer.update(mass @ v, coriolis.T @ v - gravity + tau)
        if step in checks:
            f_obsv = interaction_wrenches(estimate, jac)
            expected = wrench * (1.0 - np.exp(-checks[step]))
            assert np.linalg.norm(f_obsv - expected) < 0.02 * np.linalg.norm(wrench), step
        accel = pin.aba(model, data, q, v, tau + jac.T @ wrench)
        v = v + dt * accel
        q = pin.integrate(model, q, dt * v)


def test_disturbance_torques_select_the_moment_about_the_origin() -> None:
    """(8.16): a 10 N push along -x at 1 m height, 0.3 m in front gives tau_y = -10 N m
    (about the floor origin) and tau_x = 0; an extra pure torque adds to it."""
    wrench = np.array([[-10.0, 0.0, 0.0, 0.5, 0.0, 0.0]])
    e = disturbance_torques(wrench, np.array([[0.3, 0.0, 1.0]]), np.zeros(3))
    np.testing.assert_allclose(e, [0.5, -10.0])
