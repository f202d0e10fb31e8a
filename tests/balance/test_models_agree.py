"""Pinocchio and MuJoCo agree on mass matrix, gravity and CoM for every built-in robot."""

from __future__ import annotations

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from balance.conventions import pinocchio_to_mujoco_qpos, velocity_map_mujoco_to_pinocchio
from balance.dynamics.robot_model import RobotModel
from balance.robots import builtin_profile
from balance.robots.torque_motors import load_spec_with_torque_motors
from tests.balance.robot_params import robot_params


def _random_configuration(robot: RobotModel, rng: np.random.Generator) -> np.ndarray:
    lower = np.maximum(robot.q_lower, -2.0)
    upper = np.minimum(robot.q_upper, 2.0)
    joints = lower + (upper - lower) * rng.random(robot.n_joints)
    quat = rng.normal(size=4)
    quat /= np.linalg.norm(quat)
    return robot.configuration(base_position=rng.normal(size=3), base_quat_wxyz=quat,
                               joints=joints)


@pytest.mark.parametrize("name", robot_params())
def test_mass_matrix_gravity_and_com_agree(name: str) -> None:
    """At 3 random configurations M, g (mapped by P = blkdiag(R^T, I, I)) and the CoM agree."""
    profile = builtin_profile(name)
    robot = RobotModel(profile)
    spec, _ = load_spec_with_torque_motors(profile.model_path())
    model = spec.compile()
    data = mujoco.MjData(model)
    assert model.nv == robot.model.nv
    rng = np.random.default_rng(7)
    for _ in range(3):
        q = _random_configuration(robot, rng)
        robot.update(q)
        data.qpos[:] = pinocchio_to_mujoco_qpos(q)
        data.qvel[:] = 0.0
        mujoco.mj_forward(model, data)
        p = velocity_map_mujoco_to_pinocchio(data.qpos[3:7], model.nv)
        m_mj = np.zeros((model.nv, model.nv))
        mujoco.mj_fullM(model, data, m_mj)
        np.testing.assert_allclose(p.T @ robot.mass_matrix() @ p, m_mj, atol=1e-9)
        np.testing.assert_allclose(p.T @ robot.gravity(), data.qfrc_bias, atol=1e-8)
        np.testing.assert_allclose(robot.com(), data.subtree_com[1], atol=1e-10)
        assert robot.mass == pytest.approx(float(np.sum(model.body_mass)), rel=1e-12)


@pytest.mark.parametrize("name", robot_params())
def test_torque_motors_keep_the_joint_limits(name: str) -> None:
    """Every actuator becomes a unit-gear motor whose ctrl range equals the joint's torque limit."""
    profile = builtin_profile(name)
    robot = RobotModel(profile)
    spec, limits = load_spec_with_torque_motors(profile.model_path())
    model = spec.compile()
    assert model.nu == robot.n_joints
    np.testing.assert_array_equal(model.actuator_gainprm[:, 0], 1.0)
    np.testing.assert_array_equal(model.actuator_biasprm[:, :3], 0.0)
    for k in range(model.nu):
        joint = model.joint(model.actuator_trnid[k, 0]).name
        assert model.actuator_ctrlrange[k, 1] == limits[joint]
        assert limits[joint] == robot.torque_limits[robot.joint_names.index(joint)]


def test_frame_velocity_conversion_matches_mujoco() -> None:
    """A frame's world twist from Pinocchio (converted v) equals MuJoCo's site/body velocity."""
    from balance.conventions import mujoco_to_pinocchio_q, mujoco_to_pinocchio_v

    profile = builtin_profile("g1")
    robot = RobotModel(profile)
    spec, _ = load_spec_with_torque_motors(profile.model_path())
    model = spec.compile()
    data = mujoco.MjData(model)
    rng = np.random.default_rng(3)
    data.qpos[:] = pinocchio_to_mujoco_qpos(_random_configuration(robot, rng))
    data.qvel[:] = rng.normal(size=model.nv)
    mujoco.mj_forward(model, data)
    robot.update(mujoco_to_pinocchio_q(data.qpos), mujoco_to_pinocchio_v(data.qpos, data.qvel))
    body = model.body("left_ankle_roll_link").id
    vel = np.zeros(6)
    mujoco.mj_objectVelocity(model, data, mujoco.mjtObj.mjOBJ_XBODY, body, vel, 0)
    # MuJoCo: (omega, v) of the body frame origin (XBODY) in world axes
    jac = pin.getFrameJacobian(robot.model, robot.data, robot.model.getFrameId(
        "left_ankle_roll_link"), pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
    twist = jac @ robot.v
    np.testing.assert_allclose(twist[:3], vel[3:], atol=1e-9)
    np.testing.assert_allclose(twist[3:], vel[:3], atol=1e-9)
