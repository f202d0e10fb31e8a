"""The position-actuated variant of a robot model (MjSpec): chosen joints on position servos.

Thesis 8.1 drives the lower body through position control. From the same file as the torque
variant (:func:`~balance.robots.torque_motors.load_spec_with_torque_motors`), every actuator
first becomes a torque motor with the joint's torque limit, then the actuators of the chosen
joints become position servos ``<position kp kv>`` (ctrl = desired joint angle [rad], limited to
the joint's range; force still limited to the torque limit). The others stay torque motors.
"""

from __future__ import annotations

from collections.abc import Callable, Collection
from pathlib import Path

import mujoco

from balance.exceptions import RobotModelError
from balance.robots.torque_motors import load_spec_with_torque_motors

__all__ = ["load_spec_with_position_servos", "position_servo_loader"]


def load_spec_with_position_servos(path: Path, joints: Collection[str], *, kp: float,
                                   kv: float) -> tuple[mujoco.MjSpec, dict[str, float]]:
    """Read `path` with `joints` on position servos (gains kp [N m/rad], kv [N m s/rad]).

    Returns (spec, joint -> torque limit [N m]) like the torque variant.

    Raises:
        RobotModelError: a joint has no actuator, or the model cannot be read.
    """
    if not (kp > 0.0 and kv >= 0.0):
        raise RobotModelError(f"position servo gains must be kp > 0, kv >= 0 (got {kp}, {kv})")
    spec, limits = load_spec_with_torque_motors(path)
    missing = set(joints) - set(limits)
    if missing:
        raise RobotModelError(f"joints {sorted(missing)} have no actuator to make a servo")
    for actuator in spec.actuators:
        if actuator.target in joints:
            joint = spec.joint(actuator.target)
            actuator.set_to_position(kp=kp, kv=kv)
            actuator.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
            actuator.ctrlrange = list(joint.range)
            actuator.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
            actuator.forcerange = [-limits[actuator.target], limits[actuator.target]]
    return spec, limits


def position_servo_loader(joints: Collection[str], *, kp: float, kv: float
                          ) -> Callable[[Path], tuple[mujoco.MjSpec, dict[str, float]]]:
    """Return path -> (spec, limits) with `joints` on position servos (for ``build_world``)."""
    def load(path: Path) -> tuple[mujoco.MjSpec, dict[str, float]]:
        return load_spec_with_position_servos(path, joints, kp=kp, kv=kv)

    return load
