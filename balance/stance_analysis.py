"""A validated stance's support rank and blind force directions at its posture (7.31)-(7.32)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from balance.control.controller_protocol import BalanceController, fixed_surface_rotations
from balance.dynamics.com_jacobian_workspace import ComJacobianWorkspace
from balance.dynamics.robot_model import RobotModel
from balance.dynamics.support_rank import (
    BlindDirections,
    SupportRank,
    blind_directions,
    constrained_rows,
    support_rank,
)
from balance.exceptions import RobotModelError
from balance.robots.profile import RobotProfile

__all__ = ["stance_analysis"]


def stance_analysis(robot: RobotModel, controller: BalanceController, profile: RobotProfile,
                    disturbance_bodies: Sequence[str] | None = None
                    ) -> tuple[SupportRank, list[BlindDirections]]:
    """Return rank(J_sup), rank(J'_sup) and the blind force directions at the posture.

    (7.31)-(7.32), :mod:`balance.dynamics.support_rank`, for any controller: its supports at
    its posture q_d, each surface's axes its frame's there. `disturbance_bodies` default:
    every robot body that carries no support.

    Raises:
        RobotModelError: a named disturbance body is not a body of the robot, or carries a
            support.
    """
    q = np.concatenate([robot.q[:7], controller.joint_targets])
    robot.update(q)
    robot.update_dynamics(q, np.zeros(robot.model.nv))
    names = [s.frame for s in controller.supports]
    kin = ComJacobianWorkspace(robot, names)
    kin.update()
    bases = [s.reduction().basis for s in controller.supports]
    rotations = fixed_surface_rotations(controller.supports, robot)  # R_S at the posture
    joint = kin.joint.reshape(len(names), 6, -1)
    rank = support_rank([s.name for s in controller.supports], bases, rotations,
                        kin.frame_jacobians, joint)
    j_sup = np.vstack(constrained_rows(bases, rotations, kin.frame_jacobians))
    carrying = {profile.frame(name).body for name in names}
    known = robot.body_names()
    for body in disturbance_bodies or ():
        if body not in known or body == "universe":
            raise RobotModelError(f"--disturbance: {body!r} is not a body of robot "
                                  f"{profile.name} (bodies: {', '.join(known[1:])})")
        if body in carrying:
            raise RobotModelError(f"--disturbance: {body!r} carries a support; name a body in "
                                  "contact with nothing")
    bodies = [b for b in (disturbance_bodies or known) if b not in carrying
              and b != "universe"]
    robot.update(q)
    disturbances = {b: robot.body_linear_jacobian(b) for b in bodies}
    return rank, blind_directions(j_sup, robot.mass_matrix_view(), disturbances)
