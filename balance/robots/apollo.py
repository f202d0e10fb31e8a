"""Profile of the Apptronik Apollo (32 joints, 80.9 kg, human-sized) from the MuJoCo Menagerie.

Soles: each foot's collision box (half sizes 0.1 x 0.0425 x 0.009 m, tilted in the foot body);
the sole frame is the centre of the box's bottom face, axes those of the box, so the rectangle is
x in [-0.1, 0.1], y in [-0.0425, 0.0425] [m]. Hands: a point on the wrist-pitch body.
The standing posture is the model's ``stand`` keyframe; gains are G1's scaled by 80.9 / 33.3.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from balance.control.gains import McbGains
from balance.robots.profile import ContactFrame, RobotProfile
from feasibility.spatial import quat_wxyz_to_matrix

__all__ = ["APOLLO_PROFILE"]

_SOLE_QUAT = {"l": (0.987443, -0.0797175, -0.132426, -0.0326442),
              "r": (0.987443, 0.0797175, -0.132426, 0.0326442)}
_SOLE_POS = {"l": (0.0646931, -0.00550529, -0.03843), "r": (0.0646931, 0.00550529, -0.03843)}
_S = 0.7071067811865476


def _model_path() -> Path:
    from scenes.robot_registry import resolve_robot

    return resolve_robot("apollo")


def _sole(side: str, name: str) -> ContactFrame:
    quat = np.array(_SOLE_QUAT[side])
    quat /= np.linalg.norm(quat)
    bottom = np.array(_SOLE_POS[side]) + quat_wxyz_to_matrix(quat) @ np.array([0.0, 0.0, -0.009])
    return ContactFrame(name=name, body=f"{side}_foot_link",
                        translation=tuple(float(v) for v in bottom),
                        quat_wxyz=tuple(float(v) for v in quat), kind="rectangle",
                        extent_x=(-0.1, 0.1), extent_y=(-0.0425, 0.0425))


def _hand(side: str, name: str) -> ContactFrame:
    sign = 1.0 if side == "r" else -1.0
    return ContactFrame(name=name, body=f"{side}_wrist_pitch_link",
                        translation=(0.0, 0.0, -0.1), quat_wxyz=(_S, -sign * _S, 0.0, 0.0),
                        kind="point")


_STANDING = {
    "l_shoulder_aa": 0.2, "l_shoulder_fe": 0.1, "l_elbow_fe": -0.4, "r_shoulder_aa": -0.2,
    "r_shoulder_fe": 0.1, "r_elbow_fe": -0.4, "l_hip_ie": 0.08, "l_hip_aa": 0.1,
    "l_hip_fe": -0.477, "l_knee_fe": 1.033, "l_ankle_ie": -0.03, "l_ankle_pd": -0.58,
    "r_hip_ie": -0.08, "r_hip_aa": -0.1, "r_hip_fe": -0.477, "r_knee_fe": 1.033,
    "r_ankle_ie": 0.03, "r_ankle_pd": -0.58,
}

APOLLO_PROFILE = RobotProfile(
    name="apollo",
    model_path=_model_path,
    base_body="base_link",
    contact_frames=(_sole("l", "left_foot"), _sole("r", "right_foot"),
                    _hand("l", "left_hand"), _hand("r", "right_hand")),
    standing_posture=_STANDING,
    base_height=1.0,
    gains=McbGains().scaled(mass_ratio=80.9 / 33.3),
    collision_geoms=("collision_l_sole", "collision_r_sole"),
)
"""The built-in ``apollo`` robot."""
