"""`ValidationSettings` (what `validate` runs) and `Outcome` (how a run ended, with messages)."""

from __future__ import annotations

import dataclasses
import enum
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Literal

from balance.control.controller_protocol import BalanceController
from balance.control.gains import McbGains
from balance.control.mcb_pc_setup import GroundList, PcSettings
from balance.control.mpc_setup import ComStep
from balance.controller_names import CONTROLLERS
from balance.sim.base_estimation import ImuModel
from balance.sim.pushes import Push
from balance.sim.world_builder import SoftGround
from feasibility.exceptions import InvalidInputError
from scenes.scene import Scene

__all__ = ["MAX_DURATION", "Outcome", "ValidationSettings", "for_scene"]

MAX_DURATION = 3600.0
"""Longest validation [s] of simulated time (an hour; the default is 5 s)."""


class Outcome(enum.Enum):
    """How a validation run ended (an enum with a message table, like the feasibility verdict)."""

    PASSED = "passed"
    FELL = "fell"
    SLIPPED = "slipped"
    QP_INFEASIBLE = "qp_infeasible"

    @property
    def message(self) -> str:
        """One-line human explanation of the outcome."""
        return _OUTCOME_MESSAGES[self]


_OUTCOME_MESSAGES = {
    Outcome.PASSED: "passed: the robot held the stance, no contact slipped",
    Outcome.FELL: "fell: the CoM left its set point (or did not return to it)",
    Outcome.SLIPPED: "slipped: a support moved more than the slip tolerance",
    Outcome.QP_INFEASIBLE: "qp infeasible: the controller found no admissible contact wrenches",
}


@dataclass(frozen=True, kw_only=True)
class ValidationSettings:
    """Options of :func:`validate_scene`.

    Attributes:
        duration: simulated time [s].
        pushes: pushes to apply.
        robot: robot name overriding the scene's.
        gains: MCB gains (default: the robot profile's).
        com_target: CoM set point [m], world frame (default: the scene's / the robust point).
        soft_contacts: names of contacts whose surface is soft (``soft_ground``).
        soft_ground: the soft contact parameters.
        settle: time [s] excluded from the slip/force/CoM-max metrics.
        slip_tolerance: max support displacement [m] to pass.
        com_tolerance: max final CoM error [m] to pass.
        fall_distance: CoM error [m] that counts as a fall.
        timestep: simulator and control period [s] (1 kHz).
        schedule: schedule(t, controller) before each step (moving set points).
        sole_margin: the controller's rectangle contacts are shrunk by this [m] on each side
            (CoP kept off the sole's edge; see the module docstring).
        delta_c_limit: the balancing task counts as sacrificed (Assumption 6.1 violated) when
            |delta_c| (6.10) exceeds this fraction of the weight m|g| [N] in force, or of
            m|g| x 0.1 m [N·m] in torque, at any step after settling and before a fall.
        state: the base state the controller reads: "true" (the simulator's) or "estimated"
            (thesis 5.2: contact kinematics and an IMU, :mod:`balance.sim.base_estimation`).
        alpha_imu: with "estimated", the trust in the IMU's tilt and rate (Table 5.1: 1).
        imu: with "estimated", the simulated IMU's noise and yaw drift.
        controller: one of :data:`~balance.controller_names.CONTROLLERS` (docs/controllers.md),
            or None: the scene's ``controller.kind``, else "mcb" (:func:`for_scene`).
        com_step: a step in the CoM set point (the MPCs preview it over their horizon).
        disturbance_bodies: the robot bodies whose blind force directions (7.32) are reported
            (default: every body in contact with nothing).
        hierarchy: with hmcb (7.2), a Table 7.2 preset (default: the scene's levels, confined).
        ground: platforms added to the scene's ``ground:`` (``--ground``); pc: MCB-PC's options.
        friction_compensation: the model's joint dry friction f added to the torques
            (``--friction-compensation``), None for none:

            - "velocity": f tanh(qdot / v0) in the MCB's torques (mcb, mcb+, mcb-act, mcb-pc;
              :mod:`balance.control.friction_compensation`);
            - "acceleration": f tanh(qddot / a0), qddot predicted from the controller's own
              command (mcb, mcb+, hmcb; :mod:`balance.control.friction_feedforward`).

            Controllers a model does not apply to refuse it in one line.
    """

    duration: float = 5.0
    pushes: tuple[Push, ...] = ()
    robot: str | None = None
    gains: McbGains | None = None
    com_target: tuple[float, float, float] | None = None
    soft_contacts: tuple[str, ...] = ()
    soft_ground: SoftGround = SoftGround()
    settle: float = 0.2
    slip_tolerance: float = 0.01
    com_tolerance: float = 0.03
    fall_distance: float = 0.25
    timestep: float = 0.001
    sole_margin: float = 0.005
    delta_c_limit: float = 0.02
    state: Literal["true", "estimated"] = "true"
    alpha_imu: float = 1.0
    imu: ImuModel = ImuModel()
    schedule: Callable[[float, BalanceController], None] | None = field(default=None, compare=False)
    controller: str | None = None
    com_step: ComStep | None = None
    disturbance_bodies: tuple[str, ...] = ()
    hierarchy: str | None = None
    ground: GroundList = ()
    pc: PcSettings = PcSettings()
    friction_compensation: Literal["velocity", "acceleration"] | None = None

    def __post_init__(self) -> None:
        if self.controller is not None and self.controller not in CONTROLLERS:
            raise InvalidInputError(f"--controller must be one of {', '.join(CONTROLLERS)}, got "
                                    f"{self.controller!r}")
        if not 0.0 < self.duration <= MAX_DURATION:
            raise InvalidInputError(f"duration must be > 0 and at most {MAX_DURATION:g} s "
                                    f"(simulated), got {self.duration}")
        if not 0.0 < self.timestep <= 0.01:
            raise InvalidInputError(f"timestep must be in (0, 0.01] s, got {self.timestep}")
        if not 0.0 <= self.sole_margin < 0.05:
            raise InvalidInputError(f"sole_margin must be in [0, 0.05) m, got {self.sole_margin}")
        if self.state not in ("true", "estimated"):
            raise InvalidInputError(f"state must be 'true' or 'estimated', got {self.state!r}")
        if not 0.0 <= self.alpha_imu <= 1.0:
            raise InvalidInputError(f"alpha_imu must be in [0, 1], got {self.alpha_imu}")
        if self.friction_compensation not in (None, "velocity", "acceleration"):
            raise InvalidInputError(f"--friction-compensation must be velocity or acceleration, "
                                    f"got {self.friction_compensation!r}")
        if not self.delta_c_limit > 0.0:
            raise InvalidInputError(f"delta_c_limit must be > 0, got {self.delta_c_limit}")


def for_scene(settings: ValidationSettings, scene: Scene) -> ValidationSettings:
    """Return `settings` with its controller resolved (the scene is simulated as written).

    As given, else the scene's ``controller.kind``, else "mcb".
    """
    if settings.controller is not None:
        return settings
    block = scene.controller
    kind = block.kind if block is not None and block.kind is not None else "mcb"
    return dataclasses.replace(settings, controller=kind)
