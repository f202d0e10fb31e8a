"""CoM-based Jacobians (3.21)-(3.23): twists, and -J'^T F containing gravity compensation."""

from __future__ import annotations

import numpy as np
import pytest

from balance.dynamics.robot_model import RobotModel
from balance.robots import builtin_profile
from tests.balance.dynamics.com_jacobians_reference import (
    com_coordinates_joint_inertia,
    com_frame_jacobians,
)

FRAMES = ["left_foot", "right_foot", "right_hand"]


@pytest.fixture(scope="module")
def robot() -> RobotModel:
    return RobotModel(builtin_profile("g1"))


def _state(robot: RobotModel, seed: int):
    rng = np.random.default_rng(seed)
    joints = robot.profile.standing_vector(robot.joint_names) + 0.2 * rng.normal(size=29)
    quat = np.array([1.0, 0.1, -0.05, 0.2])
    q = robot.configuration(base_position=[0.1, -0.2, 0.8],
                            base_quat_wxyz=quat / np.linalg.norm(quat), joints=joints)
    return q, rng.normal(size=robot.model.nv)


def test_twists_from_com_coordinates_equal_frame_twists(robot: RobotModel) -> None:
    """v_i = Ad_i v_c + J'_i q_dot (3.23) equals J_i v for every frame, v_c = (x_c_dot; omega_b)."""
    q, v = _state(robot, 0)
    robot.update(q, v)
    jac = com_frame_jacobians(robot, FRAMES)
    v_c = np.concatenate([robot.com_velocity(), robot.base_angular_velocity()])
    twists = jac.adjoint @ v_c + jac.joint @ v[6:]
    expected = np.concatenate([robot.frame_twist(f) for f in FRAMES])
    np.testing.assert_allclose(twists, expected, atol=1e-10)


def test_minus_jt_f_compensates_gravity(robot: RobotModel) -> None:
    """With sum f_i = m g e_z and zero CoM moment, -J'^T F = g_q(q) - J_B'^T F (section 3.6):
    the CoM-coordinate law needs no separate g(q) term."""
    q, _ = _state(robot, 1)
    robot.update(q)
    jac = com_frame_jacobians(robot, FRAMES[:2])
    weight = robot.mass * 9.81
    com = robot.com()
    # two vertical forces whose moment about the CoM vanishes in x and y
    x1, x2 = jac.positions
    s = np.linalg.lstsq(np.array([[x1[0] - x2[0]], [x1[1] - x2[1]]]),
                        com[:2] - x2[:2], rcond=None)[0][0]
    forces = np.zeros(12)
    forces[2], forces[8] = s * weight, (1 - s) * weight
    forces[3:6] = np.cross(x1 - com, forces[:3]) * 0  # no extra torque
    ad_wrench = jac.adjoint.T @ forces
    forces[3:6] -= 0.5 * (ad_wrench[3:] - 0.0)
    forces[9:12] -= 0.5 * (ad_wrench[3:] - 0.0)
    np.testing.assert_allclose(jac.adjoint.T @ forces, [0, 0, weight, 0, 0, 0], atol=1e-9)
    base_jac = np.vstack([robot.frame_jacobian(f)[:, 6:] for f in FRAMES[:2]])
    gravity_q = robot.gravity()[6:]
    np.testing.assert_allclose(-jac.joint.T @ forces, gravity_q - base_jac.T @ forces, atol=1e-8)


def test_joint_inertia_in_com_coordinates_is_symmetric_positive(robot: RobotModel) -> None:
    """M_qq of (3.20) is symmetric positive definite and differs from the base-frame block."""
    q, _ = _state(robot, 2)
    robot.update(q)
    m = robot.mass_matrix()
    m_qq = com_coordinates_joint_inertia(robot, m)
    np.testing.assert_allclose(m_qq, m_qq.T, atol=1e-12)
    assert np.linalg.eigvalsh(m_qq).min() > 0
    assert np.abs(m_qq - m[6:, 6:]).max() > 1e-3


def test_workspace_matches_the_reference_functions(robot: RobotModel) -> None:
    """`ComJacobianWorkspace` after one `update_dynamics` gives the same Ad, J', x_i, R_i, M and
    M_qq as `com_frame_jacobians` / `com_coordinates_joint_inertia` after `update` (1e-12), and
    the lower triangle of M_qq's dsyrk form (the null space's input) equals it (1e-12)."""
    from balance.dynamics.com_jacobian_workspace import ComJacobianWorkspace

    workspace = ComJacobianWorkspace(robot, FRAMES)
    for seed in (1, 2):
        q, v = _state(robot, seed)
        robot.update_dynamics(q, v)
        workspace.update()
        fast_m = robot.mass_matrix_view().copy()
        fast_mqq = workspace.joint_inertia(fast_m)
        fast = (workspace.adjoint(), workspace.joint.copy(), workspace.positions.copy(),
                workspace.rotations.copy(), workspace.com.copy(), workspace.com_velocity.copy())
        robot.update(q, v)
        jac = com_frame_jacobians(robot, FRAMES)
        mass = robot.mass_matrix()
        expected = (jac.adjoint, jac.joint, jac.positions, jac.rotations, robot.com(),
                    robot.com_velocity())
        for got, want in zip(fast, expected, strict=True):
            np.testing.assert_allclose(got, want, atol=1e-12)
        np.testing.assert_allclose(fast_m, mass, atol=1e-12)
        np.testing.assert_allclose(fast_mqq, com_coordinates_joint_inertia(robot, mass),
                                   atol=1e-10)
        lower = workspace.joint_inertia(fast_m, lower_only=True)  # the controller's form
        np.testing.assert_allclose(np.tril(lower), np.tril(fast_mqq), atol=1e-12)
