"""Rewrite a model's actuators as torque motors (MjSpec), keeping its torque limits.

Menagerie humanoids ship position servos (``<position kp=...>``). The MCB controller commands joint
torques, so each actuator becomes ``<motor gear="1">`` on the same joint, with ``ctrlrange`` and
``forcerange`` set to the joint's ``actuatorfrcrange`` (or the servo's own ``forcerange``).
A URDF has no actuators: every joint but the free one gets a motor, limited by the URDF's
``effort`` (see :mod:`balance.robots.urdf_model`).
"""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np

from balance.exceptions import RobotModelError

__all__ = ["add_joint_actuators", "load_spec_with_torque_motors", "torque_motors_in_place"]


def torque_motors_in_place(spec: mujoco.MjSpec) -> dict[str, float]:
    """Turn every joint actuator of `spec` into a torque motor; return joint -> limit [N·m].

    Raises:
        RobotModelError: an actuator drives something other than a joint, or its joint has no
            torque limit.
    """
    limits: dict[str, float] = {}
    for actuator in spec.actuators:
        if actuator.trntype != mujoco.mjtTrn.mjTRN_JOINT:
            raise RobotModelError(f"actuator {actuator.name!r} does not drive a joint")
        joint = spec.joint(actuator.target)
        if joint is None:
            raise RobotModelError(f"actuator {actuator.name!r}: no joint {actuator.target!r}")
        limit = float(np.max(np.abs(joint.actfrcrange)))
        if limit == 0.0:
            limit = float(np.max(np.abs(actuator.forcerange)))
        if limit == 0.0:
            raise RobotModelError(f"joint {actuator.target!r} has no torque limit "
                                  "(actuatorfrcrange or forcerange)")
        actuator.set_to_motor()
        actuator.gear = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0]
        actuator.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
        actuator.ctrlrange = [-limit, limit]
        actuator.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
        actuator.forcerange = [-limit, limit]
        actuator.inheritrange = 0.0
        limits[actuator.target] = limit
    return limits


def add_joint_actuators(spec: mujoco.MjSpec) -> None:
    """Add an actuator (named after its joint) on every hinge and slide joint of `spec`."""
    for joint in spec.joints:
        if joint.type in (mujoco.mjtJoint.mjJNT_HINGE, mujoco.mjtJoint.mjJNT_SLIDE):
            actuator = spec.add_actuator()
            actuator.name = joint.name
            actuator.trntype = mujoco.mjtTrn.mjTRN_JOINT
            actuator.target = joint.name


def load_spec_with_torque_motors(path: Path) -> tuple[mujoco.MjSpec, dict[str, float]]:
    """Read the MJCF or URDF at `path` with torque motors; return (spec, joint -> limit [N·m]).

    Raises:
        RobotModelError: the file cannot be read or an actuator cannot be rewritten.
    """
    if path.suffix.lower() == ".urdf":
        from balance.robots.urdf_model import load_urdf_spec

        spec = load_urdf_spec(path)
        add_joint_actuators(spec)
        return spec, torque_motors_in_place(spec)
    try:
        spec = mujoco.MjSpec.from_file(str(path))
    except ValueError as exc:  # MuJoCo's parser message
        raise RobotModelError(f"cannot read robot model {path}: {exc}") from exc
    return spec, torque_motors_in_place(spec)
