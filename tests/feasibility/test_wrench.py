"""Tests of the wrench adjoints (thesis Def. 3.2, (3.5), (3.8))."""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.exceptions import InvalidInputError
from feasibility.spatial import Transform, rpy_to_matrix, skew
from feasibility.wrench import (
    adjoint,
    shift_wrench,
    wrench_to_contact_matrix,
    wrench_to_world_matrix,
)

POSE = Transform.from_rpy(translation=[0.4, -0.3, 0.8], rpy=[0.3, 1.1, -2.0])


def test_adjoint_blocks_and_inverse() -> None:
    """Ad(R, x) = [[R, S(x) R], [0, R]] and Ad(R, x)^{-1} = Ad(R^T, -R^T x) (Def. 3.2)."""
    r, x = POSE.rotation, POSE.translation
    ad = adjoint(r, x)
    assert np.array_equal(ad[:3, :3], r) and np.array_equal(ad[3:, 3:], r)
    assert np.array_equal(ad[:3, 3:], skew(x) @ r) and not np.any(ad[3:, :3])
    assert np.allclose(ad @ adjoint(r.T, -r.T @ x), np.eye(6), atol=1e-15)


def test_world_matrix_maps_a_point_force_physically() -> None:
    """A force f at contact point r, i.e. local wrench (f, r x f), maps to (R f, p x R f) with
    p = R r + t the point in the world (3.5)."""
    f, r_local = np.array([3.0, -1.0, 20.0]), np.array([0.13, -0.045, 0.0])
    local = np.concatenate([f, np.cross(r_local, f)])
    p_world = POSE.apply(r_local)
    f_world = POSE.rotation @ f
    expected = np.concatenate([f_world, np.cross(p_world, f_world)])
    assert np.allclose(wrench_to_world_matrix(POSE) @ local, expected, atol=1e-14)


def test_world_and_contact_matrices_are_inverse_and_the_adjoint() -> None:
    """wrench_to_world_matrix = Ad^{-T}, wrench_to_contact_matrix = Ad^T, and they invert."""
    ad = adjoint(POSE.rotation, POSE.translation)
    to_world, to_contact = wrench_to_world_matrix(POSE), wrench_to_contact_matrix(POSE)
    assert np.allclose(to_world, np.linalg.inv(ad).T, atol=1e-14)
    assert np.array_equal(to_contact, ad.T)
    assert np.allclose(to_world @ to_contact, np.eye(6), atol=1e-14)


def test_power_is_frame_independent() -> None:
    """Twists map by Ad and wrenches by Ad^T, so v_B . (Ad^T F_A) = (Ad v_B) . F_A (3.4-3.5)."""
    rng = np.random.default_rng(0)
    ad = adjoint(rpy_to_matrix([0.2, -0.4, 0.9]), [0.1, 0.5, -0.2])
    v_b, f_a = rng.normal(size=6), rng.normal(size=6)
    assert np.isclose(v_b @ (ad.T @ f_a), (ad @ v_b) @ f_a, rtol=1e-14)


def test_shift_wrench_moves_the_torque() -> None:
    """f = (0, 0, 10) about (1, 0, 0), moved to the origin: tau = (1, 0, 0) x f = (0, -10, 0);
    moving back restores it, and the force is unchanged (3.8)."""
    w = np.array([0.0, 0.0, 10.0, 0.5, 0.0, 0.0])
    moved = shift_wrench(w, [1.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    assert np.array_equal(moved, [0.0, 0.0, 10.0, 0.5, -10.0, 0.0])
    assert np.allclose(shift_wrench(moved, [0.0, 0.0, 0.0], [1.0, 0.0, 0.0]), w)


def test_shift_equals_world_matrix_with_identity_rotation() -> None:
    """shift_wrench(w, x, 0) equals wrench_to_world_matrix of the pose (I, x) applied to w."""
    x = np.array([0.3, -0.2, 0.7])
    w = np.array([1.0, 2.0, 3.0, -0.1, 0.2, 0.3])
    pose = Transform(np.eye(3), x)
    assert np.allclose(shift_wrench(w, x, np.zeros(3)), wrench_to_world_matrix(pose) @ w)


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: adjoint(np.eye(2), np.zeros(3)),
         "Expected rotation to have shape (3, 3) but got (2, 2)"),
        (lambda: adjoint(np.eye(3), [0, 0]),
         "Expected translation to have shape (3,) but got (2,)"),
        (lambda: shift_wrench(np.zeros(5), np.zeros(3), np.zeros(3)),
         "Expected wrench to have shape (6,) but got (5,)"),
        (lambda: shift_wrench(np.zeros(6), [np.nan, 0, 0], np.zeros(3)),
         "from_point must be finite, got [nan, 0.0, 0.0]"),
    ],
)
def test_bad_shapes_are_named(call, message) -> None:
    """Shape and finiteness errors name the argument, the expected and the actual shape."""
    with pytest.raises(InvalidInputError) as err:
        call()
    assert str(err.value) == message
