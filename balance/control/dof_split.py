"""Support/compliance split of a contact frame's degrees of freedom (thesis 9.1.2, toe-off).

A frame whose profile lists ``compliant_axes`` (the toe-off frames: all but z) is a support for
the directions its contact model transmits and a Cartesian compliance (6.3) for the rest: its
support task takes the wrench rows of the contact (a frictionless point: the normal force only),
and an :class:`~balance.control.mcb_controller.InteractionTask` on the same frame holds the
posture's pose with the interaction stiffness on every compliant world axis and none on the
axes the support carries. The compliance's stiffness is a diagonal in world axes (as every MCB
compliance), so the supported directions must lie along world axes (a level floor's normal).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from balance.control.gains import McbGains
from balance.control.mcb_controller import InteractionTask, SupportTask
from balance.dynamics.robot_model import RobotModel
from balance.robots.profile import RobotProfile
from feasibility.exceptions import InvalidInputError

__all__ = ["ALIGNMENT_TOLERANCE", "split_compliances", "supported_world_axes"]

ALIGNMENT_TOLERANCE = 1e-3
"""A supported direction counts as a world axis when its projection on it is 1 within this."""


def supported_world_axes(support: SupportTask) -> np.ndarray:
    """Return a (6,) bool mask: the world axes (f_x..tau_z) along which `support` transmits.

    The transmitted directions are the columns of the support's reduced basis N (6, k) in its
    surface axes, rotated to world axes. Raises InvalidInputError when one of them is not along
    a world axis (the compliance's diagonal stiffness could not leave it to the support).
    """
    rotation = np.eye(3) if support.surface_rotation is None else support.surface_rotation
    basis = support.reduction().basis
    mask = np.zeros(6, dtype=bool)
    for part in (0, 1):  # forces, torques
        directions = rotation @ basis[3 * part:3 * part + 3]
        if not np.any(directions):
            continue
        span, sigma, _ = np.linalg.svd(directions, full_matrices=False)
        span = span[:, sigma > 1e-9]
        projection = np.linalg.norm(span.T, axis=0)  # |P e_j| for each world axis j
        if np.any((projection > ALIGNMENT_TOLERANCE) & (projection < 1 - ALIGNMENT_TOLERANCE)):
            raise InvalidInputError(
                f"contact {support.name!r}: its support/compliance split needs the supported "
                "directions along world axes (a level floor); this surface is inclined")
        mask[3 * part:3 * part + 3] = projection >= 1 - ALIGNMENT_TOLERANCE
    return mask


def split_compliances(supports: Sequence[SupportTask], profile: RobotProfile,
                      robot: RobotModel, gains: McbGains) -> list[InteractionTask]:
    """Return one compliance per support on a frame with ``compliant_axes`` (9.1.2).

    Each holds its frame at the robot's current pose (the posture), stiffness and damping the
    gains' ``int_stiffness``/``int_damping`` on every world axis its support does not transmit,
    zero on those it does (:func:`supported_world_axes`); none where the support transmits all
    six (a rectangle on the frame). Named ``"<contact>:compliance"``.
    """
    tasks = []
    for support in supports:
        frame = profile.frame(support.frame)
        if not frame.compliant_axes:
            continue
        free = ~supported_world_axes(support)
        if not free.any():  # a 6-D contact on the frame: nothing left to a compliance
            continue
        stiffness = np.where(free, np.asarray(gains.int_stiffness, float), 0.0)
        damping = np.where(free, np.asarray(gains.int_damping, float), 0.0)
        tasks.append(InteractionTask(f"{support.name}:compliance", support.frame,
                                     robot.frame_transform(support.frame),
                                     stiffness=stiffness, damping=damping))
    return tasks
