"""Profile of PAL Talos (32 joints, 90.27 kg) from example-robot-data's ``talos_reduced_box.urdf``.

Installed by the optional extra ``talos`` (``pip install 'stancelab[talos]'``). MuJoCo and
Pinocchio both read the URDF (:mod:`balance.robots.urdf_model`); the torque motors carry the URDF's
``effort`` limits.

Soles: each foot's collision box (0.21 x 0.13 x 0.02 m, centred 0.1 m below the ankle-roll link
``leg_*_6_link``, axes those of the link); the sole frame is the centre of its bottom face, 0.11 m
below the ankle (the URDF's ``*_sole_link`` is 3 mm above it), so the rectangle is
x in [-0.105, 0.105], y in [-0.065, 0.065] [m].
Hands: a point at the end of the closed gripper's fingers (24.4 cm below ``arm_*_7_link``, the
lowest point of its collision meshes; MuJoCo fuses the gripper's fixed links into it), z (into the
robot) along the link's +z, up the forearm: the gripper pushes with its end.
Knees: the front of the knee collision mesh (x = 0.074 m, 4.5 cm below the knee axis), z along
the link's -x.
The standing posture is the SRDF's ``half_sitting``, whose base height 1.019 m puts the sole links
at z = 0 (so the sole frames, 3 mm lower, stand on z = 0 with the base at 1.022 m);
gains are G1's scaled by 90.27 / 33.34.
"""

from __future__ import annotations

from pathlib import Path

from balance.control.gains import McbGains
from balance.robots.profile import ContactFrame, RobotProfile

__all__ = ["TALOS_PROFILE", "TALOS_SOLE_EXTENT_X", "TALOS_SOLE_EXTENT_Y"]

_S = 0.7071067811865476
TALOS_SOLE_EXTENT_X = (-0.105, 0.105)
"""Sole rectangle x range [m] in the sole frame (the collision box's length 0.21 m)."""
TALOS_SOLE_EXTENT_Y = (-0.065, 0.065)
"""Sole rectangle y range [m] (the collision box's width 0.13 m)."""
_SOLE_BELOW_ANKLE = 0.11
_GRIPPER_END = 0.244
_MASS = 90.272192
_G1_MASS = 33.341142


def _model_path() -> Path:
    from scenes.robot_registry import resolve_robot

    return resolve_robot("talos")


def _sole(side: str) -> ContactFrame:
    return ContactFrame(name=f"{side}_foot", body=f"leg_{side}_6_link",
                        translation=(0.0, 0.0, -_SOLE_BELOW_ANKLE), kind="rectangle",
                        extent_x=TALOS_SOLE_EXTENT_X, extent_y=TALOS_SOLE_EXTENT_Y)


def _hand(side: str) -> ContactFrame:
    return ContactFrame(name=f"{side}_hand", body=f"arm_{side}_7_link",
                        translation=(0.0, 0.0, -_GRIPPER_END), kind="point")


def _knee(side: str) -> ContactFrame:
    return ContactFrame(name=f"{side}_knee", body=f"leg_{side}_4_link",
                        translation=(0.074, 0.0, -0.045), quat_wxyz=(_S, 0.0, -_S, 0.0),
                        kind="point")


_LEG = {"1": 0.0, "2": 0.0, "3": -0.411354, "4": 0.859395, "5": -0.448041, "6": -0.001708}
_STANDING = {
    **{f"leg_{side}_{k}_joint": v for side in ("left", "right") for k, v in _LEG.items()},
    "torso_2_joint": 0.006761,
    "arm_left_1_joint": 0.25847, "arm_left_2_joint": 0.173046, "arm_left_3_joint": -0.0002,
    "arm_left_4_joint": -0.525366, "arm_left_7_joint": 0.1,
    "arm_right_1_joint": -0.25847, "arm_right_2_joint": -0.173046, "arm_right_3_joint": 0.0002,
    "arm_right_4_joint": -0.525366, "arm_right_7_joint": 0.1,
}

TALOS_PROFILE = RobotProfile(
    name="talos",
    model_path=_model_path,
    base_body="base_link",
    contact_frames=(_sole("left"), _sole("right"), _hand("left"), _hand("right"),
                    _knee("left"), _knee("right")),
    standing_posture=_STANDING,
    base_height=1.01927 + _SOLE_BELOW_ANKLE - 0.107,  # half_sitting has the sole links at z = 0
    gains=McbGains().scaled(mass_ratio=_MASS / _G1_MASS),
)
"""The ``talos`` robot (needs the optional extra ``talos``)."""
