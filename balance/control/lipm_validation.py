"""`LipmValidationController`: the thesis 8.1 controller behind `validate --controller lipm-mpc`.

The harness (:func:`balance.sim.harness.run`) drives controllers through ``step(qpos, qvel)``;
this adapter adds the sensors a position-controlled robot reads (the actuators' torques, the
feet's wrenches from the simulator), returns MuJoCo's ctrl (servo angles and arm torques) as
``ctrl`` and, for the metrics, the measured joint torques as ``torques``. Its "commanded"
wrenches are what the controller acts on: the feet's measured wrenches and the observer's
estimate at the hands. The stance must be the LIPM's (8.1): feet flat on one horizontal floor;
every other contact on a hand becomes a compliance task held relative to the hip.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from balance.control.controller_protocol import StandaloneController
from balance.control.lipm_mpc_controller import LipmMpcController
from balance.control.lipm_setup import LipmSettings, lipm_setup
from balance.control.mcb_controller import McbController
from balance.conventions import mujoco_to_pinocchio_state
from balance.dynamics.com_jacobian_workspace import ComJacobianWorkspace
from balance.sim.harness import measured_contact_wrenches
from balance.sim.position_harness import joint_torques
from balance.sim.world_builder import World
from feasibility.exceptions import InvalidInputError
from scenes.contacts import RectangleSceneContact

__all__ = ["LipmHarnessStep", "LipmValidationController", "lipm_validation_controller"]


@dataclass(slots=True)
class LipmHarnessStep:
    """One step, in the fields the harness records (see the module docstring)."""

    torques: np.ndarray
    ctrl: np.ndarray
    wrenches: np.ndarray
    qp_status: str
    qp_solved: bool
    time_dynamics: float
    time_qp: float
    energy: float = 0.0
    delta_c: np.ndarray | None = None


class LipmValidationController(StandaloneController):
    """The harness-facing 8.1 controller on `world` (see the module docstring).

    Args:
        controller: the LIPM MPC controller.
        world: the position-actuated world it runs in (its sensors are read).
        supports: the scene's support tasks (feet first; recorded like the MCB's).
        feet: how many of `supports` are feet.
        joint_targets: the posture q_d (n,) [rad] it starts from (the stance analysis's).
    """

    def __init__(self, controller: LipmMpcController, world: World,
                 supports: Sequence, feet: int, joint_targets: npt.ArrayLike) -> None:
        self.controller = controller
        self.world = world
        self.robot = controller.robot
        self.supports = tuple(supports)
        self.frames = [s.frame for s in self.supports]
        self.interactions: list = []
        self.joint_targets = np.asarray(joint_targets, float)
        self._feet = feet
        self._foot_ids = world.support_ids([s.name for s in self.supports[:feet]])
        self._kinematics = ComJacobianWorkspace(self.robot, self.frames)
        self._dofs = world.model.jnt_dofadr[world.model.actuator_trnid[:, 0]] - 6
        self._q = np.zeros(self.robot.model.nq)
        self._v = np.zeros(self.robot.model.nv)

    @property
    def kinematics(self) -> ComJacobianWorkspace:
        """The frames' poses and the CoM at the last step's state."""
        return self._kinematics

    @property
    def com_target(self) -> np.ndarray:
        """The MPC's CoM set point x_c,d (3,) [m]."""
        return self.controller.com_setpoint

    def set_com_target(self, com_target: npt.ArrayLike) -> None:
        """Move the MPC's set point (and W's origin under it)."""
        target = np.array(com_target, float)
        self.controller.com_setpoint[:] = target
        self.controller.origin[:2] = target[:2]

    def step(self, qpos: npt.ArrayLike, qvel: npt.ArrayLike) -> LipmHarnessStep:
        """Return the ctrl for the simulator's current state (qpos, qvel are its own)."""
        start = time.perf_counter()
        model, data = self.world.model, self.world.data
        robot, kin = self.robot, self._kinematics
        mujoco_to_pinocchio_state(qpos, qvel, self._q, self._v)
        robot.update_dynamics(self._q, self._v)
        kin.update()
        feet = measured_contact_wrenches(self.world, self._foot_ids,
                                         kin.positions[:self._feet])
        torques = joint_torques(model, data, robot.n_joints)
        out = self.controller.step(qpos, qvel, torques, feet)
        wrenches = np.vstack([feet, out.hand_wrenches])[:len(self.supports)]
        elapsed = time.perf_counter() - start
        return LipmHarnessStep(torques, out.ctrl[self._dofs], wrenches, "LIPM",
                               qp_solved=True, time_dynamics=elapsed, time_qp=0.0)


def lipm_validation_controller(prepared, template: McbController,
                               settings: LipmSettings | None = None
                               ) -> tuple[World, LipmValidationController]:
    """Return (position-actuated world, harness-facing controller) for a :class:`PreparedRun`.

    Raises:
        InvalidInputError: the stance is not the LIPM's (feet flat on one floor, hands only).
    """
    feet, hands = [], []
    hand_frames = set(prepared.profile.hand_frames)
    for support, contact in zip(template.supports, prepared.scene.contacts, strict=True):
        normal = contact.transform_contact_to_world.rotation[:, 2]
        if isinstance(contact, RectangleSceneContact) and normal[2] > 0.999:
            feet.append(support)
        elif support.frame in hand_frames:
            hands.append(support)
        else:
            raise InvalidInputError(f"--controller lipm-mpc: contact {contact.name!r} is neither "
                                    "a flat foot nor a hand (thesis 8.1: feet on a horizontal "
                                    "floor, hands on compliance)")
    heights = {round(float(c.position[2]), 3) for c, s in zip(prepared.scene.contacts,
                                                               template.supports, strict=True)
               if s in feet}
    if len(feet) != 2 or len(heights) != 1:
        raise InvalidInputError("--controller lipm-mpc needs both feet flat on one horizontal "
                                "floor (thesis 8.1's LIPM)")
    if template.supports[:2] != tuple(feet):
        raise InvalidInputError("--controller lipm-mpc: list the feet first in the scene")
    world, controller = lipm_setup(prepared, feet=tuple(f.frame for f in feet),
                                   hands=tuple(h.frame for h in hands),
                                   settings=settings or LipmSettings())
    return world, LipmValidationController(controller, world, template.supports, len(feet),
                                                 template.joint_targets)
