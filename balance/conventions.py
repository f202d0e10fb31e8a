"""The one place where MuJoCo and Pinocchio conventions meet.

* Quaternions are (w, x, y, z) in files, APIs and MuJoCo; Pinocchio stores (x, y, z, w).
* Free joint velocity: MuJoCo ``qvel[:6]`` = (linear velocity of the base origin in **world** axes,
  angular velocity in **local** (base) axes); Pinocchio ``v[:6]`` = (linear velocity in **local**
  axes, angular velocity in local axes). Joint coordinates after the free joint are identical (the
  MJCF parser keeps MuJoCo's joint order, checked in ``tests/balance/test_models_agree.py``).
* Hence generalised velocities map as ``v_pin = P(R) v_mj`` with ``P = blkdiag(R^T, I, I)`` and
  generalised forces as ``tau_mj = P^T tau_pin``; mass matrices as ``M_mj = P^T M_pin P``.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

__all__ = [
    "mujoco_to_pinocchio_q",
    "mujoco_to_pinocchio_state",
    "mujoco_to_pinocchio_v",
    "pinocchio_to_mujoco_qpos",
    "pinocchio_to_mujoco_qvel",
    "quat_wxyz_to_matrix",
    "quat_wxyz_to_xyzw",
    "quat_xyzw_to_wxyz",
    "velocity_map_mujoco_to_pinocchio",
]


def quat_wxyz_to_matrix(quat_wxyz: npt.ArrayLike) -> np.ndarray:
    """Return the rotation (3, 3) of a unit quaternion (w, x, y, z) (no validation: hot path)."""
    w, x, y, z = np.asarray(quat_wxyz, dtype=float).tolist()  # Python floats: 10x faster here
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def quat_wxyz_to_xyzw(quat_wxyz: npt.ArrayLike) -> np.ndarray:
    """Return the quaternion (x, y, z, w), shape (4,), of a (w, x, y, z) quaternion."""
    q = np.asarray(quat_wxyz, dtype=float)
    return np.array([q[1], q[2], q[3], q[0]])


def quat_xyzw_to_wxyz(quat_xyzw: npt.ArrayLike) -> np.ndarray:
    """Return the quaternion (w, x, y, z), shape (4,), of an (x, y, z, w) quaternion."""
    q = np.asarray(quat_xyzw, dtype=float)
    return np.array([q[3], q[0], q[1], q[2]])


def mujoco_to_pinocchio_q(qpos: npt.ArrayLike) -> np.ndarray:
    """Return Pinocchio's q (nq,) of a MuJoCo qpos (x, y, z [m], w, x, y, z, joints [rad])."""
    q = np.array(qpos, dtype=float)
    q[3:7] = quat_wxyz_to_xyzw(q[3:7])
    return q


def pinocchio_to_mujoco_qpos(q: npt.ArrayLike) -> np.ndarray:
    """Return MuJoCo's qpos (nq,) of a Pinocchio free-flyer configuration (inverse of the above)."""
    qpos = np.array(q, dtype=float)
    qpos[3:7] = quat_xyzw_to_wxyz(qpos[3:7])
    return qpos


def velocity_map_mujoco_to_pinocchio(quat_wxyz: npt.ArrayLike, nv: int) -> np.ndarray:
    """Return P (nv, nv), v_pin = P v_mj: blkdiag(R^T, I3, I_n), R the base-to-world rotation."""
    p = np.eye(nv)
    p[:3, :3] = quat_wxyz_to_matrix(np.asarray(quat_wxyz, dtype=float)).T
    return p


def mujoco_to_pinocchio_v(qpos: npt.ArrayLike, qvel: npt.ArrayLike) -> np.ndarray:
    """Return Pinocchio's v (nv,): base linear velocity rotated from world into base axes [m/s]."""
    qpos = np.asarray(qpos, dtype=float)
    v = np.array(qvel, dtype=float)
    rotation = quat_wxyz_to_matrix(qpos[3:7])
    v[:3] = rotation.T @ v[:3]
    return v


def pinocchio_to_mujoco_qvel(q: npt.ArrayLike, v: npt.ArrayLike) -> np.ndarray:
    """Return MuJoCo's qvel (nv,): base linear velocity rotated from base into world axes [m/s]."""
    q = np.asarray(q, dtype=float)
    qvel = np.array(v, dtype=float)
    rotation = quat_wxyz_to_matrix(quat_xyzw_to_wxyz(q[3:7]))
    qvel[:3] = rotation @ qvel[:3]
    return qvel


def mujoco_to_pinocchio_state(qpos: np.ndarray, qvel: np.ndarray, q_out: np.ndarray,
                              v_out: np.ndarray) -> None:
    """Write Pinocchio's (q, v) of MuJoCo's (qpos, qvel) into `q_out`, `v_out` (in place).

    The same as :func:`mujoco_to_pinocchio_q` and :func:`mujoco_to_pinocchio_v` (the 1 kHz
    form: no allocations, the base rotation R^T v applied in Python floats).
    """
    q_out[:] = qpos
    q_out[3:6] = qpos[4:7]
    w, x, y, z = qpos[3:7].tolist()
    q_out[6] = w
    v_out[:] = qvel
    a, b, c = qvel[:3].tolist()
    v_out[:3] = ((1 - 2 * (y * y + z * z)) * a + 2 * (x * y + w * z) * b + 2 * (x * z - w * y) * c,
                 2 * (x * y - w * z) * a + (1 - 2 * (x * x + z * z)) * b + 2 * (y * z + w * x) * c,
                 2 * (x * z + w * y) * a + 2 * (y * z - w * x) * b + (1 - 2 * (x * x + y * y)) * c)
