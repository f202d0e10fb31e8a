"""Profile of the Unitree G1 (29 joints, 33.3 kg) from the MuJoCo Menagerie (via the asset package).

Contact frames are placed on the model's geometry (body frames of ``g1.xml``; the surface points
are where a ray from inside the mesh leaves it, tests/balance/robots):

* Soles: each foot touches the ground with four 5 mm spheres at x in {-0.05, 0.12},
  y = +-0.025 (heel) and +-0.03 (toe), 30 mm below the ankle-roll body; the sole rectangle is the
  largest one inside their hull, x in [-0.05, 0.12], y in [-0.025, 0.025] [m], in a frame 35 mm
  below the ankle (the bottom of the spheres and of the ankle-roll mesh).
* Hands (``*_hand``, ``*_wrist_yaw_link``): the back of the rubber hand, 8 cm along the
  wrist-yaw body's x axis, where the hand's outer side is 21 mm from the body's x axis; z (into
  the robot) along the body's +y (right) or -y (left), so the back of the hand presses on a wall
  beside the robot.
* Palms (``*_palm``): the inner side of the rubber hand at the same x, 6 mm from the x axis;
  z along the body's -y (right) or +y (left).
* Knees: the front of the shin 5 cm below the knee axis, 61 mm in front of it on the knee-link
  mesh (whose outward normal there is the body's +x within 3 degrees); z along the body's -x.
* Shins (``*_shin``): 6-D rectangles on the flat front of the knee-link mesh, TORO's 3 x 18 cm
  plate (7.3.2 E4) scaled by (33.3 / 76.4)^(1/3) to 2.3 x 13.6 cm, from 1.2 cm below the knee
  axis down; the plane fitted to the mesh (it tilts 3.8 degrees from the body's z) through its
  outermost point, so the mesh lies at most 2.3 mm behind it; x up the shin.
* Thighs (``*_thigh``): the front of the hip-yaw (thigh) mesh 7 cm below its origin, whose
  outward normal there leans 17.5 degrees down; z against it, x up the thigh.
* Forearms (``*_forearm``): the underside (body -z) of the elbow-link mesh 8 cm along the
  forearm; x along the forearm.
* Toes (``*_toe``): the toe-off frames (9.1.2) of the soles, d_toe = 0.12 m (the sole's front
  edge), beta_toe = 20 degrees; z supported, the other 5 DoF compliant.
"""

from __future__ import annotations

import math
from pathlib import Path

from balance.control.gains import McbGains
from balance.robots.body_frames import frame_on_surface, shin_plate_extent, toe_off_frame
from balance.robots.profile import ContactFrame, RobotProfile

__all__ = ["G1_PROFILE", "TOE_BETA"]

_S = 0.7071067811865476
_HAND_X = 0.08
"""Distance [m] of the hand and palm frames along the wrist-yaw body's x axis."""
_HAND_BACK = 0.021
"""Distance [m] of the back of the rubber hand from the wrist-yaw x axis (mesh, at x = 0.08)."""
_PALM = 0.006
"""Distance [m] of the inner side (palm) of the rubber hand from that axis (mesh, x = 0.08)."""
_KNEE_FRONT = (0.061, 0.0, -0.05)
"""Front of the knee-link mesh [m] 5 cm below the knee axis, in the knee-link body frame."""
_MASS = 33.3
_SHIN_PLATE = frame_on_surface((0.059644, 0.0, -0.080238), (0.997823, 0.0, -0.065945),
                               (0.0, 0.0, 1.0))
"""Centre and axes of the shin plate in the knee-link frame (plane fitted to the mesh)."""
_THIGH = frame_on_surface((0.0365, 0.0, -0.07), (0.953, 0.0, -0.301), (0.0, 0.0, 1.0))
_FOREARM = frame_on_surface((0.08, 0.0, -0.039), (0.0, 0.0, -1.0), (1.0, 0.0, 0.0))
TOE_BETA = math.radians(20.0)
"""beta_toe [rad] of the G1's toe-off frames (heel lifted 20 degrees)."""


def _model_path() -> Path:
    from scenes.robot_registry import resolve_robot

    return resolve_robot("g1")


def _sole(side: str) -> ContactFrame:
    return ContactFrame(name=f"{side}_foot", body=f"{side}_ankle_roll_link",
                        translation=(0.0, 0.0, -0.035), kind="rectangle",
                        extent_x=(-0.05, 0.12), extent_y=(-0.025, 0.025))


def _hand(side: str, name: str) -> ContactFrame:
    """Back of the hand: the right hand's back faces the body's -y, the left hand's +y."""
    sign = 1.0 if side == "right" else -1.0
    return ContactFrame(name=name, body=f"{side}_wrist_yaw_link",
                        translation=(_HAND_X, -sign * _HAND_BACK, 0.0),
                        quat_wxyz=(_S, -sign * _S, 0.0, 0.0), kind="point")


def _palm(side: str) -> ContactFrame:
    """Inner side of the hand, facing the body's +y (right hand) or -y (left hand)."""
    sign = 1.0 if side == "right" else -1.0
    return ContactFrame(name=f"{side}_palm", body=f"{side}_wrist_yaw_link",
                        translation=(_HAND_X, sign * _PALM, 0.0),
                        quat_wxyz=(_S, sign * _S, 0.0, 0.0), kind="point")


def _knee(side: str) -> ContactFrame:
    """Front of the shin below the knee; z (into the robot) along the body's -x."""
    return ContactFrame(name=f"{side}_knee", body=f"{side}_knee_link",
                        translation=_KNEE_FRONT, quat_wxyz=(_S, 0.0, -_S, 0.0), kind="point")


def _shin(side: str) -> ContactFrame:
    extent_x, extent_y = shin_plate_extent(_MASS)
    return ContactFrame(name=f"{side}_shin", body=f"{side}_knee_link",
                        translation=_SHIN_PLATE[0], quat_wxyz=_SHIN_PLATE[1], kind="rectangle",
                        extent_x=extent_x, extent_y=extent_y, pad=True)


def _on(name: str, body: str, surface: tuple) -> ContactFrame:
    return ContactFrame(name=name, body=body, translation=surface[0], quat_wxyz=surface[1],
                        kind="point")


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
        _palm("left"), _palm("right"),
        _knee("left"), _knee("right"), _elbow("left"), _elbow("right"),
        _shin("left"), _shin("right"),
        _on("left_thigh", "left_hip_yaw_link", _THIGH),
        _on("right_thigh", "right_hip_yaw_link", _THIGH),
        _on("left_forearm", "left_elbow_link", _FOREARM),
        _on("right_forearm", "right_elbow_link", _FOREARM),
        toe_off_frame(_sole("left"), name="left_toe", d_toe=0.12, beta_toe=TOE_BETA),
        toe_off_frame(_sole("right"), name="right_toe", d_toe=0.12, beta_toe=TOE_BETA),
    ),
    standing_posture=_STANDING,
    base_height=0.76,
    gains=McbGains(),
)
"""The built-in ``g1`` robot (default robot of the library scenes)."""
