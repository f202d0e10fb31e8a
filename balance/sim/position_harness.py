"""The 1 kHz loop for the position-actuated robot under the LIPM MPC of thesis 8.1.

Unlike :func:`balance.sim.harness.run` (torque commands from (q, nu)), the 8.1 controller also
reads the sensors a position-controlled robot has: the actuators' torques and the feet's
wrenches (F/T sensors), both taken from the simulator each step.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

from balance.control.lipm_mpc_controller import LipmMpcController
from balance.exceptions import SimulationError
from balance.sim.harness import measured_contact_wrenches
from balance.sim.world_builder import World

__all__ = ["LipmTrajectory", "joint_torques", "run_lipm"]


@dataclass(frozen=True)
class LipmTrajectory:
    """Per-step records (T steps).

    Attributes:
        time: (T,) [s]; com: (T, 3) [m]; com_target: (T, 2) the legs' x_c,d [m].
        cop_desired, cop_measured: (T, 2) [m].
        estimated: (T, psi_int, 6) the observer's hand wrenches on the robot (world axes).
        measured: (T, psi_int, 6) the simulated surface wrenches on the hands (same axes).
        disturbance: (T, 2) e [N m].
    """

    time: np.ndarray
    com: np.ndarray
    com_target: np.ndarray
    cop_desired: np.ndarray
    cop_measured: np.ndarray
    estimated: np.ndarray
    measured: np.ndarray
    disturbance: np.ndarray


def joint_torques(model: mujoco.MjModel, data: mujoco.MjData, n_joints: int) -> np.ndarray:
    """Return the actuators' torques (n,) [N m] in joint order (the joint torque sensors)."""
    tau = np.zeros(n_joints)
    tau[_actuator_dofs(model)] = data.actuator_force
    return tau


def _actuator_dofs(model: mujoco.MjModel) -> np.ndarray:
    """Return each actuator's joint index among the n joints (its dof - 6)."""
    return model.jnt_dofadr[model.actuator_trnid[:, 0]] - 6


def run_lipm(world: World, controller: LipmMpcController, *, duration: float,
             feet: Sequence[str], hands: Sequence[str], foot_points: np.ndarray,
             hand_points: np.ndarray,
             schedule: Callable[[float, LipmMpcController], None] | None = None
             ) -> LipmTrajectory:
    """Simulate `duration` [s]; `feet` and `hands` name the scene contacts (their surfaces).

    The feet's wrenches are measured about `foot_points` (k, 3) (the foot frames, held), the
    hands' about `hand_points`.

    Raises:
        SimulationError: the state becomes non-finite.
    """
    model, data = world.model, world.data
    steps = int(round(duration / world.timestep))
    foot_ids, hand_ids = world.support_ids(feet), world.support_ids(hands)
    n = controller.robot.n_joints
    dofs = _actuator_dofs(model)
    records = {k: [] for k in ("time", "com", "target", "pd", "pm", "est", "meas", "e")}
    for _ in range(steps):
        t = data.time
        if schedule is not None:
            schedule(t, controller)
        wrenches = measured_contact_wrenches(world, foot_ids, foot_points)
        out = controller.step(data.qpos, data.qvel, joint_torques(model, data, n), wrenches)
        data.ctrl[:] = out.ctrl[dofs]
        records["meas"].append(measured_contact_wrenches(world, hand_ids, hand_points))
        mujoco.mj_step(model, data)
        if not np.all(np.isfinite(data.qpos)):
            raise SimulationError(f"the simulation diverged at t = {t:.3f} s")
        for key, value in (("time", t), ("com", out.com), ("target", out.com_target),
                           ("pd", out.cop_desired), ("pm", out.cop_measured),
                           ("est", out.hand_wrenches), ("e", out.disturbance)):
            records[key].append(value)
    r = {k: np.array(v) for k, v in records.items()}
    return LipmTrajectory(r["time"], r["com"], r["target"], r["pd"], r["pm"], r["est"],
                          r["meas"], r["e"])
