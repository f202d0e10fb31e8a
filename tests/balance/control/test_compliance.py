"""Chapter 4 compliances: potentials agree, small-angle stiffness, wrench signs."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from balance.control.compliance import (
    CartesianCompliance,
    StackedCompliances,
    cartesian_compliance,
    co_stiffness,
    damping_wrench,
    rotational_potential_quaternion,
    rotational_potential_trace,
    rotational_torque,
    translational_wrench,
)

K_ROT = np.array([[30.0, 2.0, 0.0], [2.0, 20.0, 1.0], [0.0, 1.0, 10.0]])


def test_co_stiffness_closed_form() -> None:
    """K~ = tr(K)/2 I - K (4.22): for diag(30, 20, 10) it is diag(0, 10, 20)."""
    np.testing.assert_allclose(co_stiffness(np.diag([30.0, 20.0, 10.0])),
                               np.diag([0.0, 10.0, 20.0]))


def test_trace_and_quaternion_potentials_are_equal() -> None:
    """(4.18) and (4.22) give the same energy for random rotations (App. 11.1)."""
    rng = np.random.default_rng(1)
    for _ in range(20):
        r_a = pin.exp3(rng.normal(size=3))
        r_d = pin.exp3(rng.normal(size=3))
        np.testing.assert_allclose(rotational_potential_trace(r_a, r_d, K_ROT),
                                   rotational_potential_quaternion(r_a, r_d, K_ROT), atol=1e-10)


def test_small_angle_torque_is_minus_k_theta() -> None:
    """For R_A = exp(S(theta)) R_D with |theta| = 1e-6 rad, tau_A = -K_rot theta (4.28)."""
    r_d = pin.exp3(np.array([0.3, -0.2, 0.5]))
    theta = 1e-6 * np.array([1.0, -2.0, 0.5])
    torque = rotational_torque(pin.exp3(theta) @ r_d, r_d, K_ROT)
    np.testing.assert_allclose(torque, -K_ROT @ theta, rtol=1e-5, atol=1e-14)


def test_torque_is_minus_gradient_of_potential() -> None:
    """tau_A = -dV/dtheta: finite differences of (4.22) along world rotations match (4.28)."""
    rng = np.random.default_rng(5)
    r_a, r_d = pin.exp3(rng.normal(size=3)), pin.exp3(rng.normal(size=3))
    h = 1e-6
    grad = np.array([(rotational_potential_trace(pin.exp3(h * e) @ r_a, r_d, K_ROT)
                      - rotational_potential_trace(pin.exp3(-h * e) @ r_a, r_d, K_ROT)) / (2 * h)
                     for e in np.eye(3)])
    np.testing.assert_allclose(rotational_torque(r_a, r_d, K_ROT), -grad, atol=1e-6)


def test_translational_wrench_and_damping() -> None:
    """F = (-K dx; 0) - D v (4.15, 4.32) and the energy 1/2 dx^T K dx at R_A = R_D."""
    k = np.diag([100.0, 200.0, 300.0])
    np.testing.assert_allclose(translational_wrench([1.0, 1.0, 1.0], [0.9, 1.0, 1.2], k),
                               [-10.0, 0.0, 60.0, 0.0, 0.0, 0.0])
    wrench, energy = cartesian_compliance(
        position=[0.1, 0.0, 0.0], rotation=np.eye(3), twist=[0, 1.0, 0, 0, 0, 2.0],
        position_target=np.zeros(3), rotation_target=np.eye(3), k_trans=k, k_rot=K_ROT,
        damping=np.diag([1.0, 2.0, 3.0, 4.0, 5.0, 6.0]))
    np.testing.assert_allclose(wrench, [-10.0, -2.0, 0.0, 0.0, 0.0, -12.0])
    assert energy == 0.5 * 100.0 * 0.01


def test_cartesian_compliance_is_the_sum_of_its_parts() -> None:
    """The written-out (4.10) equals (4.15) + (4.28) + (4.32) and (4.22)'s energy at random
    poses, twists and full (non-diagonal) gains (1e-10 relative)."""
    rng = np.random.default_rng(7)
    for _ in range(20):
        r_a, r_d = pin.exp3(rng.normal(size=3)), pin.exp3(rng.normal(size=3))
        x_a, x_d, twist = rng.normal(size=3), rng.normal(size=3), rng.normal(size=6)
        a = rng.normal(size=(3, 3))
        k_trans = a @ a.T + np.eye(3)
        b = rng.normal(size=(6, 6))
        damping = b @ b.T
        wrench, energy = cartesian_compliance(
            position=x_a, rotation=r_a, twist=twist, position_target=x_d, rotation_target=r_d,
            k_trans=k_trans, k_rot=K_ROT, damping=damping)
        expected = translational_wrench(x_a, x_d, k_trans)
        expected[3:] += rotational_torque(r_a, r_d, K_ROT)
        expected += damping_wrench(twist, np.zeros(6), damping, rotation_a=r_a, rotation_d=r_d)
        np.testing.assert_allclose(wrench, expected, rtol=1e-10, atol=1e-10)
        dx = x_a - x_d
        np.testing.assert_allclose(energy, 0.5 * dx @ k_trans @ dx
                                   + rotational_potential_trace(r_a, r_d, K_ROT), rtol=1e-10)


def test_stacked_compliances_equal_the_parts_task_by_task() -> None:
    """`StackedCompliances` gives each task's (4.15) + (4.28) + (4.32) wrench and the sum of
    their (4.22) energies (1e-10): diagonal gains (the controller's elementwise path) and full
    ones, one task and three."""
    rng = np.random.default_rng(11)
    diagonal = CartesianCompliance(np.diag([1500.0, 1500.0, 2000.0]),
                                   np.diag([300.0, 300.0, 150.0]),
                                   np.diag([250.0, 250.0, 300.0, 30.0, 30.0, 15.0]))
    b = rng.normal(size=(6, 6))
    full = CartesianCompliance(np.diag([1.0, 2.0, 3.0]) + 0.1, K_ROT, b @ b.T)
    for group in ([diagonal], [diagonal, diagonal, diagonal], [diagonal, full, full]):
        m = len(group)
        stacked = StackedCompliances(group)
        poses = [(rng.normal(size=3), pin.exp3(rng.normal(size=3)), rng.normal(size=6),
                  rng.normal(size=3), pin.exp3(rng.normal(size=3))) for _ in range(m)]
        wrenches, energy = stacked.evaluate(*(np.array([p[i] for p in poses]) for i in range(5)))
        one = [_sum_of_parts(c, *p) for c, p in zip(group, poses, strict=True)]
        np.testing.assert_allclose(wrenches, [w for w, _ in one], rtol=1e-10, atol=1e-10)
        np.testing.assert_allclose(energy, sum(e for _, e in one), rtol=1e-10)


def _sum_of_parts(c: CartesianCompliance, x_a, r_a, twist, x_d, r_d) -> tuple[np.ndarray, float]:
    """(4.10) of one task from the separate terms (4.15), (4.28), (4.32) and (4.22)."""
    k_rot = c.k_rot
    wrench = translational_wrench(x_a, x_d, c.k_trans)
    wrench[3:] += rotational_torque(r_a, r_d, k_rot)
    wrench += damping_wrench(twist, np.zeros(6), c.damping, rotation_a=r_a, rotation_d=r_d)
    dx = x_a - x_d
    return wrench, 0.5 * dx @ c.k_trans @ dx + rotational_potential_trace(r_a, r_d, k_rot)
