"""Profile of the Unitree G1 (29 joints, 33.3 kg) from the MuJoCo Menagerie (via the asset package).

Soles: each foot touches the ground with four 5 mm spheres at x in {-0.05, 0.12}, y = +-0.025 (heel)
and +-0.03 (toe), 30 mm below the ankle-roll body; the sole rectangle is the largest one inside
their hull, x in [-0.05, 0.12], y in [-0.025, 0.025] [m], in a frame 35 mm below the ankle.
Hands: a point 8 cm along the wrist-yaw body's x axis; z (into the robot) along the body's +y
(right) or -y (left), so the back of the hand presses on a wall beside the robot.
"""

from __future__ import annotations

from pathlib import Path

from balance.control.gains import McbGains
from balance.robots.profile import ContactFrame, RobotProfile

__all__ = ["G1_PROFILE"]

_S = 0.7071067811865476


def _model_path() -> Path:
    from scenes.robot_registry import resolve_robot

    return resolve_robot("g1")


def _sole(side: str) -> ContactFrame:
    return ContactFrame(name=f"{side}_foot", body=f"{side}_ankle_roll_link",
                        translation=(0.0, 0.0, -0.035), kind="rectangle",
                        extent_x=(-0.05, 0.12), extent_y=(-0.025, 0.025))


def _hand(side: str, name: str) -> ContactFrame:
    sign = 1.0 if side == "right" else -1.0
    return ContactFrame(name=name, body=f"{side}_wrist_yaw_link", translation=(0.08, 0.0, 0.0),
                        quat_wxyz=(_S, -sign * _S, 0.0, 0.0), kind="point")


def _knee(side: str) -> ContactFrame:
    # front of the shin, z (into the robot) along the body's -x
    return ContactFrame(name=f"{side}_knee", body=f"{side}_knee_link",
                        translation=(0.03, 0.0, -0.05), quat_wxyz=(_S, 0.0, -_S, 0.0), kind="point")


def _elbow(side: str) -> ContactFrame:
    return ContactFrame(name=f"{side}_elbow", body=f"{side}_elbow_link", kind="point",
                        quat_wxyz=(_S, 0.0, _S, 0.0))


_STANDING = {
    "left_hip_pitch_joint": -0.3, "left_knee_joint": 0.6, "left_ankle_pitch_joint": -0.3,
    "right_hip_pitch_joint": -0.3, "right_knee_joint": 0.6, "right_ankle_pitch_joint": -0.3,
    "left_shoulder_pitch_joint": 0.2, "left_shoulder_roll_joint": 0.2, "left_elbow_joint": 1.28,
    "right_shoulder_pitch_joint": 0.2, "right_shoulder_roll_joint": -0.2,
    "right_elbow_joint": 1.28,
}

G1_PROFILE = RobotProfile(
    name="g1",
    model_path=_model_path,
    base_body="pelvis",
    contact_frames=(
        _sole("left"), _sole("right"),
        _hand("left", "left_hand"), _hand("right", "right_hand"),
        _hand("left", "left_wrist_yaw_link"), _hand("right", "right_wrist_yaw_link"),
        _knee("left"), _knee("right"), _elbow("left"), _elbow("right"),
    ),
    standing_posture=_STANDING,
    base_height=0.76,
    gains=McbGains(),
)
"""The built-in ``g1`` robot (default robot of the library scenes)."""
