"""Joint friction compensation: a smoothed Coulomb feedforward added to the MCB's torques.

The robot models carry static joint friction (MuJoCo ``frictionloss``; the G1: 0.3 N·m per
joint) that the thesis's TORO compensated in its joint torque control (Ch. 5). Uncompensated,
it carries part of a slow load: under 2 x 30 N ramped onto the hands the realised hand
deflections, hence the commanded F_int^cpl that MCB-ACT's V_P sees, stay small, and the CoM
drifts 1 cm from its set point. The compensation adds

    tau_f,j = f_j tanh(qdot_j / v0)

per joint (f_j the joint's Coulomb friction [N·m], v0 [rad/s] the smoothing velocity), which
cancels the friction once a joint moves faster than a few v0. It cannot cancel sticking (a
joint at rest feels no compensation), so a slowly ramped load still sticks and slips: the
final state is right, the transient is not as smooth as without friction.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

__all__ = ["FRICTION_VELOCITY", "FrictionCompensation"]

FRICTION_VELOCITY = 0.01
"""Default v0 [rad/s]. E-ACT1 on the G1 with its 0.3 N·m joint friction (MCB-ACT), v0 = 0.003 /
0.01 / 0.03: CoM -3.86 / -3.74 / -3.44 cm (3.9 expected), final CoP shift -0.2 / +1.7 / +1.2 mm,
largest CoP excursion during the ramp 3.3 / 2.4 / 3.1 cm (1.0 cm without friction); MCB's CoM
drift 4.6 / 2.2 / 4.2 mm (0.01 mm without friction, 10 mm uncompensated)."""


@dataclass(frozen=True)
class FrictionCompensation:
    """tau_f = f tanh(qdot / v0) per actuated joint.

    Attributes:
        friction: f (n,) [N·m], the joints' Coulomb friction, in the controller's joint order.
        velocity: v0 [rad/s] > 0.
    """

    friction: np.ndarray
    velocity: float = FRICTION_VELOCITY

    def __post_init__(self) -> None:
        if not self.velocity > 0.0:
            raise ValueError(f"friction compensation velocity must be > 0 rad/s, got "
                             f"{self.velocity}")

    def torque(self, joint_velocity: npt.ArrayLike) -> np.ndarray:
        """Return tau_f (n,) [N·m] for joint velocities qdot (n,) [rad/s]."""
        return self.friction * np.tanh(np.asarray(joint_velocity, float) / self.velocity)
