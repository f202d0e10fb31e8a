"""Quaternion order and free-joint velocity conversions between MuJoCo and Pinocchio."""

from __future__ import annotations

import numpy as np

from balance.conventions import (
    mujoco_to_pinocchio_q,
    mujoco_to_pinocchio_state,
    mujoco_to_pinocchio_v,
    pinocchio_to_mujoco_qpos,
    pinocchio_to_mujoco_qvel,
    quat_wxyz_to_xyzw,
    quat_xyzw_to_wxyz,
    velocity_map_mujoco_to_pinocchio,
)
from feasibility.spatial import quat_wxyz_to_matrix


def test_round_trips() -> None:
    """(w, x, y, z) -> (x, y, z, w) -> back, and qpos/qvel -> Pinocchio -> back are identities."""
    quat = np.array([0.9, 0.1, -0.3, 0.2])
    quat /= np.linalg.norm(quat)
    np.testing.assert_array_equal(quat_wxyz_to_xyzw(quat), quat[[1, 2, 3, 0]])
    np.testing.assert_array_equal(quat_xyzw_to_wxyz(quat_wxyz_to_xyzw(quat)), quat)
    qpos = np.concatenate([[0.1, 0.2, 0.3], quat, [0.5, -0.5]])
    qvel = np.arange(8.0)
    q = mujoco_to_pinocchio_q(qpos)
    np.testing.assert_array_equal(pinocchio_to_mujoco_qpos(q), qpos)
    np.testing.assert_allclose(pinocchio_to_mujoco_qvel(q, mujoco_to_pinocchio_v(qpos, qvel)),
                               qvel, atol=1e-12)


def test_linear_velocity_is_rotated_into_base_axes() -> None:
    """v_pin[:3] = R^T v_mj[:3]; angular and joint parts unchanged; P matches."""
    quat = np.array([np.cos(0.4), 0.0, 0.0, np.sin(0.4)])  # yaw 0.8 rad
    qpos = np.concatenate([[0.0, 0.0, 1.0], quat])
    qvel = np.array([1.0, 0.0, 0.0, 0.1, 0.2, 0.3])
    v = mujoco_to_pinocchio_v(qpos, qvel)
    np.testing.assert_allclose(v[:3], [np.cos(0.8), -np.sin(0.8), 0.0], atol=1e-12)
    np.testing.assert_array_equal(v[3:], qvel[3:])
    p = velocity_map_mujoco_to_pinocchio(quat, 6)
    np.testing.assert_allclose(p @ qvel, v, atol=1e-12)
    np.testing.assert_allclose(p[:3, :3], quat_wxyz_to_matrix(quat).T)


def test_fast_rotation_matches_the_spatial_module() -> None:
    """The hot-path quaternion -> matrix equals feasibility.spatial's (validated) version."""
    from balance.conventions import quat_wxyz_to_matrix as fast

    rng = np.random.default_rng(0)
    for _ in range(10):
        quat = rng.normal(size=4)
        quat /= np.linalg.norm(quat)
        np.testing.assert_allclose(fast(quat), quat_wxyz_to_matrix(quat), atol=1e-14)


def test_in_place_state_conversion_equals_the_allocating_ones() -> None:
    """mujoco_to_pinocchio_state (the controller's) writes mujoco_to_pinocchio_q and _v."""
    rng = np.random.default_rng(3)
    q_out, v_out = np.full(10, np.nan), np.full(9, np.nan)
    for _ in range(10):
        quat = rng.normal(size=4)
        quat /= np.linalg.norm(quat)
        qpos = np.concatenate([rng.normal(size=3), quat, rng.normal(size=3)])
        qvel = rng.normal(size=9)
        mujoco_to_pinocchio_state(qpos, qvel, q_out, v_out)
        np.testing.assert_array_equal(q_out, mujoco_to_pinocchio_q(qpos))
        np.testing.assert_allclose(v_out, mujoco_to_pinocchio_v(qpos, qvel), atol=1e-14)
