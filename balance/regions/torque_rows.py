r"""Joint torque limits at a fixed posture as linear rows on the contact wrenches (thesis (6.14)).

At the solved posture q the static joint torques are

.. math:: \tau = g_a(q) - \sum_h J_{h,a}(q)^T w_h - \sum_i J_{i,a}(q)^T S_i F_i

with g_a the actuated rows of the generalised gravity, J_{i,a} the actuated columns of contact
frame i's Jacobian (LOCAL_WORLD_ALIGNED: twist at the frame origin o_i, world axes), S_i the
shift of F_i from the stance contact's position x_i to o_i (tau + (x_i - o_i) x f), and w_h the
wrenches of held loads at their hand frames. The limits -tau_max <= tau <= tau_max become
2 n_a rows R F <= r. The linearisation (as jet-leg's feasible region): when the region moves
the CoM, the robot is imagined shifted rigidly with its posture fixed, so g_a and J stay those
of q (a rigid translation changes neither) and only the balance rows G F = w(c) see the CoM.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from balance.dynamics.robot_model import RobotModel
from feasibility.exceptions import InvalidInputError
from feasibility.regions.torque_region import WrenchRows
from feasibility.spatial import skew
from feasibility.stance.stance import Stance

__all__ = ["static_torque_rows", "static_torques"]


def _torque_map(robot: RobotModel, stance: Stance, frames: Sequence[str]) -> np.ndarray:
    """M (n_a, 6n): the joint torques -M F of the stacked contact wrenches F (about x_i)."""
    if len(frames) != len(stance.contacts):
        raise InvalidInputError(f"{len(frames)} frames for {len(stance.contacts)} contacts")
    blocks = []
    for frame, contact in zip(frames, stance.contacts, strict=True):
        origin, _, jacobian = robot.frame_state(frame)
        shift = np.eye(6)
        shift[3:, :3] = skew(np.asarray(contact.position) - np.asarray(origin))
        blocks.append(np.asarray(jacobian)[:, 6:].T @ shift)
    return np.hstack(blocks)


def _free_torques(robot: RobotModel, held: Mapping[str, np.ndarray]) -> np.ndarray:
    """g_a(q) - sum_h J_h,a^T w_h [N·m], shape (n_a,)."""
    c = robot.gravity()[6:].copy()
    for frame, wrench in held.items():
        _, _, jacobian = robot.frame_state(frame)
        c -= np.asarray(jacobian)[:, 6:].T @ np.asarray(wrench, dtype=float)
    return c


def static_torques(robot: RobotModel, stance: Stance, frames: Sequence[str],
                   wrenches: np.ndarray, *, held: Mapping[str, np.ndarray] | None = None
                   ) -> np.ndarray:
    """Joint torques tau (n_a,) [N·m] holding the stacked contact wrenches (module docstring)."""
    m = _torque_map(robot, stance, frames)
    return _free_torques(robot, held or {}) - m @ np.asarray(wrenches, dtype=float)


def static_torque_rows(robot: RobotModel, stance: Stance, frames: Sequence[str], *,
                       held: Mapping[str, np.ndarray] | None = None,
                       limit_fraction: float = 1.0) -> WrenchRows:
    """The rows -tau_max <= tau(F) <= tau_max at the robot's last update (module docstring).

    Args:
        robot: the robot, updated at the posture (``robot.update(q)``).
        stance: the stance whose stacked wrenches the rows act on (contact order).
        frames: the robot frame of each stance contact.
        held: hand frame -> wrench (f [N], tau [N·m]) on the robot about its origin, world axes.
        limit_fraction: fraction of each joint's model limit allowed, in (0, inf).

    Returns:
        :class:`WrenchRows` on the 6n stacked wrenches (about each contact's position, world
        axes); labels ``"<joint> <= +tau_max"`` / ``"<joint> >= -tau_max"``, grouped by joint.
        Joints without a positive finite limit get no row.
    """
    if not limit_fraction > 0:
        raise InvalidInputError(f"limit_fraction must be > 0, got {limit_fraction}")
    m = _torque_map(robot, stance, frames)
    c = _free_torques(robot, held or {})
    limits = limit_fraction * np.asarray(robot.torque_limits, dtype=float)
    limited = np.flatnonzero(np.isfinite(limits) & (limits > 0))
    names = [robot.joint_names[j] for j in limited]
    a = np.vstack([-m[limited], m[limited]])  # tau <= L: -M F <= L - c;  tau >= -L: M F <= L + c
    b = np.concatenate([limits[limited] - c[limited], limits[limited] + c[limited]])
    labels = tuple(f"{n} <= +tau_max" for n in names) + tuple(f"{n} >= -tau_max" for n in names)
    return WrenchRows(a, b, labels, tuple(names) * 2)
