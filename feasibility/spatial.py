"""Rigid transforms: rotations from wxyz quaternions and rpy angles, poses, frames (thesis 3.1).

Conventions (house rules): quaternions are ordered (w, x, y, z); roll-pitch-yaw angles give
R = Rz(yaw) Ry(pitch) Rx(roll); a pose ``transform_a_to_b`` maps coordinates in frame a to
coordinates in frame b: p_b = R p_a + t, so R's columns are a's axes written in b.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from feasibility.exceptions import InvalidInputError

__all__ = [
    "ReferenceFrame",
    "Transform",
    "matrix_to_quat_wxyz",
    "quat_wxyz_to_matrix",
    "rpy_to_matrix",
    "skew",
]

UNIT_QUATERNION_TOL = 1e-6
"""Largest accepted deviation of a quaternion's norm from 1 (dimensionless)."""

ROTATION_TOL = 1e-6
"""Largest accepted entry of |R^T R - I| for a rotation matrix (dimensionless)."""


class ReferenceFrame(enum.Enum):
    """The frame a contact's wrench set is written in.

    CONTACT: wrench about the contact-frame origin, in contact axes (z = surface normal into
    the robot). WORLD: wrench about the world origin, in world axes (z up).
    """

    CONTACT = "contact"
    WORLD = "world"


def _finite_array(value: npt.ArrayLike, name: str, shape: tuple[int, ...]) -> np.ndarray:
    """Return a float64 copy of `value` with the given shape, or raise naming `name`."""
    arr = np.array(value, dtype=float, copy=True)
    if arr.shape != shape:
        raise InvalidInputError(f"Expected {name} to have shape {shape} but got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise InvalidInputError(f"{name} must be finite, got {arr.tolist()}")
    return arr


def skew(vector: npt.ArrayLike) -> np.ndarray:
    """Return the cross-product matrix S(v) of thesis Def. 3.1, so that S(a) b = a x b.

    Args:
        vector: v, shape (3,), in any frame (units carried over to the result).

    Returns:
        S(v) = [[0, -v_z, v_y], [v_z, 0, -v_x], [-v_y, v_x, 0]], shape (3, 3), float64.
    """
    x, y, z = _finite_array(vector, "vector", (3,))
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def quat_wxyz_to_matrix(quat_wxyz: npt.ArrayLike) -> np.ndarray:
    """Return the rotation matrix of a unit quaternion ordered (w, x, y, z).

    Args:
        quat_wxyz: (w, x, y, z), shape (4,); its norm must be 1 within ``UNIT_QUATERNION_TOL``
            (it is then normalised exactly). q and -q give the same matrix.

    Returns:
        R, shape (3, 3): for a quaternion describing frame a in frame b, p_b = R p_a.

    Raises:
        InvalidInputError: wrong shape, non-finite entries or a non-unit norm.
    """
    q = _finite_array(quat_wxyz, "quat_wxyz", (4,))
    norm = float(np.linalg.norm(q))
    if abs(norm - 1.0) > UNIT_QUATERNION_TOL:
        raise InvalidInputError(
            f"quat_wxyz must have unit norm (within {UNIT_QUATERNION_TOL:g}), got norm {norm:.9g}"
        )
    w, x, y, z = q / norm
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def matrix_to_quat_wxyz(rotation: npt.ArrayLike) -> np.ndarray:
    """Return the unit quaternion (w, x, y, z) of a rotation matrix, with w >= 0.

    Args:
        rotation: R, shape (3, 3), orthonormal with det +1 (within ``ROTATION_TOL``).

    Returns:
        (w, x, y, z), shape (4,), unit norm, the inverse of :func:`quat_wxyz_to_matrix`
        (Shepperd's method: the largest of w, x, y, z is computed from the diagonal).
    """
    r = _rotation(rotation, "rotation")
    trace = float(np.trace(r))
    diag = np.diag(r)
    k = int(np.argmax([trace, *diag]))
    if k == 0:
        w = 0.5 * np.sqrt(1.0 + trace)
        q = np.array([w, (r[2, 1] - r[1, 2]) / (4 * w), (r[0, 2] - r[2, 0]) / (4 * w),
                      (r[1, 0] - r[0, 1]) / (4 * w)])
    else:
        i = k - 1
        j, m = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * np.sqrt(1.0 + r[i, i] - r[j, j] - r[m, m])  # s = 4 |q_i|
        q = np.zeros(4)
        q[0] = (r[m, j] - r[j, m]) / s
        q[1 + i] = s / 4
        q[1 + j] = (r[j, i] + r[i, j]) / s
        q[1 + m] = (r[m, i] + r[i, m]) / s
    if q[0] < 0:
        q = -q
    return q / np.linalg.norm(q)


def rpy_to_matrix(rpy: npt.ArrayLike) -> np.ndarray:
    """Return R = Rz(yaw) Ry(pitch) Rx(roll) for angles (roll, pitch, yaw) [rad].

    Args:
        rpy: (roll, pitch, yaw) [rad], shape (3,): rotations about the fixed x, y and z axes,
            applied in that order.

    Returns:
        R, shape (3, 3).
    """
    roll, pitch, yaw = _finite_array(rpy, "rpy", (3,))
    cr, sr = np.cos(roll), np.sin(roll)
    cp, sp = np.cos(pitch), np.sin(pitch)
    cy, sy = np.cos(yaw), np.sin(yaw)
    rx = np.array([[1.0, 0.0, 0.0], [0.0, cr, -sr], [0.0, sr, cr]])
    ry = np.array([[cp, 0.0, sp], [0.0, 1.0, 0.0], [-sp, 0.0, cp]])
    rz = np.array([[cy, -sy, 0.0], [sy, cy, 0.0], [0.0, 0.0, 1.0]])
    return rz @ ry @ rx


def _rotation(value: npt.ArrayLike, name: str) -> np.ndarray:
    """Return a float64 copy of a rotation matrix, or raise naming `name`."""
    r = _finite_array(value, name, (3, 3))
    error = float(np.max(np.abs(r.T @ r - np.eye(3))))
    if error > ROTATION_TOL:
        raise InvalidInputError(
            f"{name} must be orthonormal (max |R^T R - I| <= {ROTATION_TOL:g}), got {error:.3g}"
        )
    det = float(np.linalg.det(r))
    if det < 0:
        raise InvalidInputError(f"{name} must have determinant +1, got {det:.9g}")
    return r


@dataclass(frozen=True, init=False, eq=False)
class Transform:
    """A rigid transform from frame a to frame b: p_b = R p_a + t (thesis 3.1, pose (x, R)).

    Named ``transform_<a>_to_<b>`` where it is stored, e.g. ``transform_contact_to_world``:
    then R's columns are the contact axes in world axes and t is the contact origin [m] in the
    world frame. Arrays are read-only float64 copies. Equality is identity (compare the
    arrays to compare poses).

    Attributes:
        rotation: R, shape (3, 3), orthonormal with det +1.
        translation: t [m], shape (3,), the origin of frame a written in frame b.
    """

    rotation: np.ndarray
    translation: np.ndarray

    def __init__(self, rotation: npt.ArrayLike, translation: npt.ArrayLike) -> None:
        r = _rotation(rotation, "rotation")
        t = _finite_array(translation, "translation", (3,))
        r.setflags(write=False)
        t.setflags(write=False)
        object.__setattr__(self, "rotation", r)
        object.__setattr__(self, "translation", t)

    @classmethod
    def identity(cls) -> Transform:
        """Return the identity transform (frame a coincides with frame b)."""
        return cls(np.eye(3), np.zeros(3))

    @classmethod
    def from_quat_wxyz(cls, *, translation: npt.ArrayLike, quat_wxyz: npt.ArrayLike) -> Transform:
        """Return the transform with t = `translation` [m] and R from a (w, x, y, z) quaternion."""
        return cls(quat_wxyz_to_matrix(quat_wxyz), translation)

    @classmethod
    def from_rpy(cls, *, translation: npt.ArrayLike, rpy: npt.ArrayLike) -> Transform:
        """Return the transform with t = `translation` [m] and R = Rz(y) Ry(p) Rx(r) [rad]."""
        return cls(rpy_to_matrix(rpy), translation)

    @property
    def quat_wxyz(self) -> np.ndarray:
        """The rotation as a unit quaternion (w, x, y, z) with w >= 0, shape (4,)."""
        return matrix_to_quat_wxyz(self.rotation)

    def compose(self, other: Transform) -> Transform:
        """Return self ∘ other: ``transform_b_to_c.compose(transform_a_to_b)`` is a -> c.

        R = R_self R_other and t = R_self t_other + t_self, so
        ``self.compose(other).apply(p) == self.apply(other.apply(p))``.
        """
        return Transform(self.rotation @ other.rotation,
                         self.rotation @ other.translation + self.translation)

    def inverse(self) -> Transform:
        """Return the transform b -> a: R^T and -R^T t."""
        return Transform(self.rotation.T, -self.rotation.T @ self.translation)

    def apply(self, points: npt.ArrayLike) -> np.ndarray:
        """Map points [m] from frame a to frame b: R p + t.

        Args:
            points: shape (3,) or (n, 3), coordinates in frame a.

        Returns:
            The same shape, coordinates in frame b, float64.
        """
        p = np.asarray(points, dtype=float)
        if p.shape == (3,):
            return self.rotation @ p + self.translation
        if p.ndim != 2 or p.shape[1] != 3:
            raise InvalidInputError(
                f"Expected points to have shape (3,) or (n, 3) but got {p.shape}"
            )
        return p @ self.rotation.T + self.translation

    def __repr__(self) -> str:
        q = np.round(self.quat_wxyz, 6).tolist()
        t = np.round(self.translation, 6).tolist()
        return f"Transform(translation={t}, quat_wxyz={q})"
