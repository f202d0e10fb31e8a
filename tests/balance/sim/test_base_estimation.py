"""Base-state estimation (thesis 5.2): exact on rigid contacts, yaw from kinematics, the soft
ground kick with the estimate, and the orientation error of alpha_IMU = 0."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from balance.conventions import mujoco_to_pinocchio_q, pinocchio_to_mujoco_qvel
from balance.sim.base_estimation import BaseStateEstimator, ImuModel, split_vertical
from balance.sim.pushes import Push
from balance.validate import ValidationSettings, prepare_validation, validate_scene
from feasibility.spatial import matrix_to_quat_wxyz, rpy_to_matrix
from scenes.g1_samples import flat_feet_scene


@pytest.fixture(scope="module")
def moving_state():
    """The G1's posture with its base turned (yaw 0.7, a 0.1 rad tilt) and a velocity that
    keeps both soles still (J_sup v = 0: a random v projected on the null space of the soles'
    Jacobians), as MuJoCo (qpos, qvel)."""
    prepared = prepare_validation(flat_feet_scene(0.02), ValidationSettings())
    robot = prepared.robot
    qpos = prepared.world.data.qpos.copy()
    qpos[3:7] = matrix_to_quat_wxyz(rpy_to_matrix([0.1, -0.05, 0.7]))
    frames = [s.frame for s in prepared.controller.supports]
    q = mujoco_to_pinocchio_q(qpos)
    robot.update(q)
    jacobians = np.vstack([robot.frame_state(f)[2] for f in frames])
    _, _, vt = np.linalg.svd(jacobians)
    null = vt[jacobians.shape[0]:].T
    v = null @ np.random.default_rng(2).normal(scale=0.3, size=null.shape[1])
    assert np.abs(jacobians @ v).max() < 1e-12
    return robot, frames, qpos, pinocchio_to_mujoco_qvel(q, v)


@pytest.mark.parametrize("alpha_imu", [0.0, 0.5, 1.0])
def test_rigid_contacts_and_no_noise_give_the_truth(moving_state, alpha_imu: float) -> None:
    """The contacts made at the state: the estimated base pose and twist equal the truth to
    1e-9 for any alpha_IMU (kinematics and the noise-free IMU agree)."""
    robot, frames, qpos, qvel = moving_state
    estimator = BaseStateEstimator(robot, frames, [0.5, 0.5], qpos, alpha_imu=alpha_imu)
    est_q, est_v = estimator.estimate(qpos, qvel, 0.0)
    np.testing.assert_allclose(est_q[:3], qpos[:3], atol=1e-9)
    assert min(np.abs(est_q[3:7] - qpos[3:7]).max(), np.abs(est_q[3:7] + qpos[3:7]).max()) < 1e-9
    np.testing.assert_allclose(est_v[:6], qvel[:6], atol=1e-9)
    np.testing.assert_array_equal(est_q[7:], qpos[7:])


def test_a_drifting_imu_yaw_comes_from_kinematics(moving_state) -> None:
    """The IMU's yaw drifts 0.05 rad/s (0.5 rad at t = 10 s) and alpha_IMU = 1: the estimated
    orientation is still the true one (1e-9): the IMU's R_ver is discarded."""
    robot, frames, qpos, qvel = moving_state
    estimator = BaseStateEstimator(robot, frames, [0.5, 0.5], qpos, alpha_imu=1.0,
                                   imu=ImuModel(yaw_drift=0.05))
    est_q, _ = estimator.estimate(qpos, qvel, 10.0)
    assert min(np.abs(est_q[3:7] - qpos[3:7]).max(), np.abs(est_q[3:7] + qpos[3:7]).max()) < 1e-9
    assert estimator.orientation_error_max < 1e-9


def test_split_vertical() -> None:
    """R = R_ver R_hor, R_ver about the world vertical, R_hor about a horizontal axis."""
    rotation = rpy_to_matrix([0.3, -0.2, 1.1])
    vertical, horizontal = split_vertical(rotation)
    np.testing.assert_allclose(vertical @ horizontal, rotation, atol=1e-12)
    np.testing.assert_allclose(vertical[:, 2], [0.0, 0.0, 1.0], atol=1e-12)
    axis = pin.log3(horizontal)
    assert abs(axis[2]) < 1e-12


@pytest.mark.parametrize("alpha_imu", [1.0, 0.0])
def test_soft_ground_kick_with_the_estimate(alpha_imu: float) -> None:
    """Exp. 3 analogue with the estimated base: soft ground, a 6 N·s kick. alpha_IMU = 1
    (Table 5.1) holds, the CoM back within 1.5 cm (measured 9.6 mm; 1 cm with the true state)
    and the orientation estimate within 0.01 rad (measured 1.9e-3); alpha_IMU = 0 (kinematics
    only, from soles that tilt in the soft ground) errs by more than 0.05 rad (the robot then
    falls): the error the thesis warns about."""
    kick = Push("torso_link", start=0.8, duration=0.1, impulse=[0.0, -6.0, 0.0])
    report = validate_scene(flat_feet_scene(0.02), settings=ValidationSettings(
        duration=2.5, soft_contacts=("left_foot", "right_foot"), pushes=(kick,),
        state="estimated", alpha_imu=alpha_imu))
    error = report.base_orientation_error_max
    if alpha_imu == 1.0:
        assert not report.metrics.fell and report.metrics.com_error_final < 0.015
        assert error < 0.01
    else:
        assert error > 0.05
