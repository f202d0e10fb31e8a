"""Tests of rotations, quaternions (w, x, y, z), rpy (Rz Ry Rx) and Transform."""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.exceptions import InvalidInputError
from feasibility.spatial import (
    ReferenceFrame,
    Transform,
    matrix_to_quat_wxyz,
    quat_wxyz_to_matrix,
    rpy_to_matrix,
    skew,
)

S = np.sqrt(0.5)


def test_skew_is_the_cross_product() -> None:
    """S(a) b = a x b and S is antisymmetric (Def. 3.1)."""
    a, b = np.array([0.3, -1.2, 2.0]), np.array([-0.7, 0.1, 0.4])
    assert np.allclose(skew(a) @ b, np.cross(a, b), atol=1e-15)
    assert np.array_equal(skew(a), -skew(a).T)


def test_quaternion_quarter_turn_about_z() -> None:
    """(w, x, y, z) = (cos 45°, 0, 0, sin 45°) maps x to y and y to -x."""
    r = quat_wxyz_to_matrix([S, 0.0, 0.0, S])
    assert np.allclose(r, [[0, -1, 0], [1, 0, 0], [0, 0, 1]], atol=1e-15)


def test_quaternion_order_is_w_first() -> None:
    """(0, 1, 0, 0) is a half turn about x (w first), not the identity."""
    assert np.allclose(quat_wxyz_to_matrix([0.0, 1.0, 0.0, 0.0]), np.diag([1, -1, -1]))
    assert np.array_equal(quat_wxyz_to_matrix([1.0, 0.0, 0.0, 0.0]), np.eye(3))


def test_rpy_is_rz_ry_rx() -> None:
    """rpy_to_matrix(r, p, y) = Rz(y) Ry(p) Rx(r), checked with single-axis quarter turns."""
    rx = rpy_to_matrix([np.pi / 2, 0, 0])
    ry = rpy_to_matrix([0, np.pi / 2, 0])
    rz = rpy_to_matrix([0, 0, np.pi / 2])
    assert np.allclose(rx, [[1, 0, 0], [0, 0, -1], [0, 1, 0]], atol=1e-15)
    assert np.allclose(ry, [[0, 0, 1], [0, 1, 0], [-1, 0, 0]], atol=1e-15)
    assert np.allclose(rz, [[0, -1, 0], [1, 0, 0], [0, 0, 1]], atol=1e-15)
    assert np.allclose(rpy_to_matrix([np.pi / 2] * 3), rz @ ry @ rx, atol=1e-15)


@pytest.mark.parametrize("rpy", [[0.1, 0.2, 0.3], [3.0, -1.2, 2.5], [0.0, np.pi, 0.0],
                                 [np.pi, 0.0, 0.0], [0.0, 0.0, -np.pi]])
def test_quaternion_matrix_round_trip(rpy) -> None:
    """matrix -> quaternion -> matrix is the identity, the quaternion is unit with w >= 0."""
    r = rpy_to_matrix(rpy)
    q = matrix_to_quat_wxyz(r)
    assert np.isclose(np.linalg.norm(q), 1.0, rtol=1e-15) and q[0] >= 0
    assert np.allclose(quat_wxyz_to_matrix(q), r, atol=1e-14)


def test_quaternion_and_rpy_transforms_agree() -> None:
    """from_quat_wxyz and from_rpy give the same pose for a yaw of 90°."""
    a = Transform.from_quat_wxyz(translation=[1, 2, 3], quat_wxyz=[S, 0, 0, S])
    b = Transform.from_rpy(translation=[1, 2, 3], rpy=[0, 0, np.pi / 2])
    assert np.allclose(a.rotation, b.rotation, atol=1e-15)
    assert np.allclose(a.quat_wxyz, [S, 0, 0, S], atol=1e-15)


def test_transform_apply_compose_inverse() -> None:
    """apply is R p + t; (a ∘ b)(p) = a(b(p)); T^{-1}(T(p)) = p; identity leaves points."""
    a = Transform.from_rpy(translation=[0.5, -0.2, 1.0], rpy=[0.3, -0.4, 1.2])
    b = Transform.from_rpy(translation=[-1.0, 0.7, 0.1], rpy=[-1.1, 0.2, 0.5])
    p = np.array([[0.1, 0.2, 0.3], [-1.0, 0.0, 2.0]])
    assert np.allclose(a.apply(p[0]), a.rotation @ p[0] + a.translation)
    assert np.allclose(a.compose(b).apply(p), a.apply(b.apply(p)), atol=1e-14)
    assert np.allclose(a.inverse().apply(a.apply(p)), p, atol=1e-14)
    assert np.array_equal(Transform.identity().apply(p), p)
    assert a.apply(p).shape == (2, 3) and a.apply(p[0]).shape == (3,)


def test_transform_stores_read_only_copies() -> None:
    """Mutating the input arrays does not move the transform; its arrays are read-only."""
    r, t = np.eye(3), np.array([1.0, 2.0, 3.0])
    tf = Transform(r, t)
    r[0, 0], t[0] = -1.0, 9.0
    assert np.array_equal(tf.rotation, np.eye(3)) and np.array_equal(tf.translation, [1, 2, 3])
    with pytest.raises(ValueError, match="read-only"):
        tf.translation[0] = 0.0


def test_reference_frame_members() -> None:
    """The frame enum has exactly CONTACT and WORLD."""
    assert [f.name for f in ReferenceFrame] == ["CONTACT", "WORLD"]


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: quat_wxyz_to_matrix([1.0, 1.0, 0.0, 0.0]),
         "quat_wxyz must have unit norm (within 1e-06), got norm 1.41421356"),
        (lambda: quat_wxyz_to_matrix([1.0, 0.0, 0.0]),
         "Expected quat_wxyz to have shape (4,) but got (3,)"),
        (lambda: Transform(np.diag([1.0, 1.0, -1.0]), np.zeros(3)),
         "rotation must have determinant +1, got -1"),
        (lambda: Transform(2 * np.eye(3), np.zeros(3)),
         "rotation must be orthonormal (max |R^T R - I| <= 1e-06), got 3"),
        (lambda: Transform(np.eye(3), [0.0, np.inf, 0.0]),
         "translation must be finite, got [0.0, inf, 0.0]"),
        (lambda: Transform.identity().apply(np.zeros((2, 2))),
         "Expected points to have shape (3,) or (n, 3) but got (2, 2)"),
        (lambda: rpy_to_matrix([0.0, 0.0]), "Expected rpy to have shape (3,) but got (2,)"),
    ],
)
def test_bad_input_is_named(call, message) -> None:
    """Wrong shapes, non-unit quaternions and non-rotations fail with the exact message."""
    with pytest.raises(InvalidInputError) as err:
        call()
    assert str(err.value) == message
