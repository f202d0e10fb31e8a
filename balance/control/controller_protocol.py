"""`BalanceController`: what the harness and validation ask of every balancing controller.

Every controller of :data:`balance.controller_names.CONTROLLERS` satisfies it (MCB, MCB+,
MCB-PC, MCB-ACT, HMCB, the 8.2 MPCs, the 8.1 LIPM MPC's harness adapter), so the simulation
loop (:func:`balance.sim.harness.run`), the stance analysis (7.31)-(7.32), ``--state
estimated``, pushes, loads and ``--com-step`` treat them alike; what a controller cannot do
is refused in one line by :func:`refusal` (controller and reason), never skipped silently.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Protocol, runtime_checkable

import numpy as np
import numpy.typing as npt

from feasibility.exceptions import InvalidInputError

if TYPE_CHECKING:
    from balance.control.mcb_controller import McbController
    from balance.control.mcb_tasks import SupportTask
    from balance.control.qp_status import QpStatus
    from balance.dynamics.com_jacobian_workspace import ComJacobianWorkspace
    from balance.dynamics.robot_model import RobotModel

__all__ = ["BalanceController", "ControllerStep", "StandaloneController",
           "fixed_surface_rotations", "refusal", "refuse"]


@runtime_checkable
class ControllerStep(Protocol):
    """One control step as the harness records it.

    Attributes:
        torques: tau (n,) [N·m] (a position-actuated robot: its measured joint torques).
        wrenches: (psi, 6) [N, N·m], world axes about each task frame, supports first.
        qp_status: the step's solver status (a :class:`QpStatus`, or the adapter's name).
        qp_solved: whether ``wrenches`` are this step's solution.
        energy: the compliances' potential energy [J] (6.23); 0 where the controller has none.
        delta_c: Ad^T F - w (6,) (6.10), or None where the controller has no CoM wrench.
        time_dynamics, time_qp: [s] of this step's work.
        ctrl: MuJoCo's ctrl (servo angles) of a position-actuated robot; None: ``torques``.
    """

    torques: np.ndarray
    wrenches: np.ndarray
    qp_status: QpStatus | str
    qp_solved: bool
    energy: float
    delta_c: np.ndarray | None
    time_dynamics: float
    time_qp: float
    ctrl: np.ndarray | None


@runtime_checkable
class BalanceController(Protocol):
    """A balancing controller as the harness and validation drive it.

    Attributes:
        robot: the Pinocchio model it controls.
        supports: its support tasks (the scene's contacts, in the scene's order).
        frames: the task frames, supports first.
        joint_targets: q_d (n,) [rad], the posture it holds (the stance analysis's posture).
        mcb: the MCB it wraps or is built on (6.1), or None.
    """

    robot: RobotModel
    supports: Sequence[SupportTask]
    frames: list[str]
    joint_targets: np.ndarray
    mcb: McbController | None

    @property
    def kinematics(self) -> ComJacobianWorkspace:
        """The frames' poses and the CoM at the last step's state."""
        ...

    @property
    def com_target(self) -> np.ndarray:
        """x_c,d (3,) [m], world frame."""
        ...

    @property
    def surface_rotations(self) -> np.ndarray:
        """R_S (psi_sup, 3, 3): each support's fixed contact axes to world."""
        ...

    def set_com_target(self, com_target: npt.ArrayLike) -> None:
        """Move the CoM set point x_c,d [m], world frame."""
        ...

    def storage_terms(self) -> tuple[float, float, float] | None:
        """(kinetic energy [J], dissipation [W], support power [W]) (6.23), (6.27), or None."""
        ...

    def step(self, qpos: npt.ArrayLike, qvel: npt.ArrayLike) -> ControllerStep:
        """Return the command for MuJoCo state (qpos, qvel) (the robot's part)."""
        ...


def fixed_surface_rotations(supports: Sequence[SupportTask], robot: RobotModel) -> np.ndarray:
    """Return R_S (psi_sup, 3, 3): each support's surface axes, else its frame's at the posture.

    The robot's frames must be updated at the posture (Assumption 3.2: surfaces are fixed).
    """
    return np.stack([robot.frame_transform(s.frame).rotation if s.surface_rotation is None
                     else np.asarray(s.surface_rotation, float) for s in supports])


class StandaloneController:
    """Mixin of the protocol's defaults for a controller that runs no MCB (HMCB, the MPCs).

    ``mcb`` is None, there is no storage function (6.23) (``storage_terms()`` is None), and
    R_S are the supports' frames when first read (the harness reads them after the first step,
    the stance analysis at the posture), then fixed (Assumption 3.2). Needs ``supports`` and
    ``robot``; a class with its own R_S overrides ``surface_rotations``.
    """

    robot: RobotModel
    supports: Sequence[SupportTask]
    mcb = None
    _surface_rotations: np.ndarray | None = None

    @property
    def surface_rotations(self) -> np.ndarray:
        """R_S (psi_sup, 3, 3): the supports' frames when first read, fixed (a copy)."""
        if self._surface_rotations is None:
            self._surface_rotations = fixed_surface_rotations(self.supports, self.robot)
        return self._surface_rotations.copy()

    def storage_terms(self) -> None:
        """None: no compliance storage (6.23) is computed."""
        return None


_REFUSALS = {
    ("mcb-pc", "com_step"): "its set points move with the supports (thesis 6.4)",
    ("mcb-act", "com_step"): "MCB-ACT sets the CoM set point's x, y to argmin V_P itself "
                             "(thesis 6.5); there is no set point to step",
    **{(name, "friction_velocity"): "it sends its own torques, not the MCB's (velocity "
       "compensation applies to mcb, mcb+, mcb-act, mcb-pc)"
       for name in ("hmcb", "li-mpc", "li-mpc-reduced", "lipm-mpc")},
    **{(name, "friction_acceleration"): "acceleration compensation predicts the joints from "
       "the MCB's or the HMCB's own command (mcb, mcb+, hmcb)"
       for name in ("mcb-act", "mcb-pc", "li-mpc", "li-mpc-reduced", "lipm-mpc")},
}
"""(controller, feature) -> why the controller cannot run the feature."""

_FEATURES = {"com_step": "--com-step",
             "friction_velocity": "--friction-compensation velocity",
             "friction_acceleration": "--friction-compensation acceleration"}


def refusal(controller: str, feature: str) -> str | None:
    """Return the one-line reason `controller` refuses validation `feature`, or None."""
    reason = _REFUSALS.get((controller, feature))
    return None if reason is None else (f"{_FEATURES.get(feature, feature)} does not apply to "
                                        f"--controller {controller}: {reason}")


def refuse(controller: str, feature: str) -> None:
    """Raise the one-line error of :func:`refusal` when `controller` refuses `feature`.

    Raises:
        InvalidInputError: naming the controller and the reason (exit 2).
    """
    reason = refusal(controller, feature)
    if reason is not None:
        raise InvalidInputError(reason)
