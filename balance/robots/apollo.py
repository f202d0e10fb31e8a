"""Profile of the Apptronik Apollo (32 joints, 80.9 kg, human-sized) from the MuJoCo Menagerie.

Soles: each foot's collision box (half sizes 0.1 x 0.0425 x 0.009 m, tilted in the foot body);
the sole frame is the centre of the box's bottom face, axes those of the box, so the rectangle is
x in [-0.1, 0.1], y in [-0.0425, 0.0425] [m]. Hands: a point on the wrist-pitch body.
The standing posture is the model's ``stand`` keyframe; gains are G1's scaled by 80.9 / 33.3.

Body frames, on the model's meshes (a ray from inside leaves the mesh at the origin; mirrored in
y for the right side):

* Knees (``*_knee``): point on the front of the knee mesh 6 cm below the knee axis.
* Shins (``*_shin``): 6-D rectangle on the flat front plate of the knee mesh (flat from 14 to
  34 cm below the knee axis, y in [-0.012, 0.02] m, tilted 7.5 degrees), TORO's 3 x 18 cm
  scaled by (80.9 / 76.4)^(1/3) to 3.06 x 18.3 cm, centred 24 cm below the knee axis.
* Thighs (``*_thigh``): point on the front of the thigh mesh 21.5 cm below the hip.
* Elbows (``*_elbow``): point on the back of the elbow mesh at the joint; z along the body's +x.
* Forearms (``*_forearm``): point on the forearm's collision cylinder (radius 47.6 mm) 10 cm
  below the wrist-roll origin, on the side that faces down when the elbow is bent 90 degrees.
* Toes (``*_toe``): the toe-off frames (9.1.2) of the soles, d_toe = 0.1 m (the sole's front
  edge), beta_toe = 20 degrees; z supported, the other 5 DoF compliant.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from balance.control.gains import McbGains
from balance.robots.body_frames import frame_on_surface, shin_plate_extent, toe_off_frame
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


_MASS = 80.9
_UP = (0.0, 0.0, 1.0)
_BODY_POINTS = {  # name -> (body, point [m], outward normal) on the left side
    "knee": ("knee_fe_link", (0.1201, 0.0061, -0.06), (1.0, 0.0, -0.05)),
    "thigh": ("hip_fe_link", (0.1144, 0.005, -0.215), (0.99, 0.0, -0.14)),
    "elbow": ("elbow_fe_link", (-0.0832, 0.0, 0.0), (-1.0, 0.0, 0.07)),
    "forearm": ("wrist_roll_link", (-0.0476, 0.0, -0.1), (-1.0, 0.0, 0.0)),
}
_SHIN_PLATE = ((0.0953, 0.004, -0.24), (0.99145, 0.0, -0.13038))
"""Centre [m] and outward normal of the left shin plate in the knee-link frame (mesh)."""


def _mirror(vector: tuple[float, float, float], side: str) -> tuple[float, float, float]:
    return (vector[0], -vector[1], vector[2]) if side == "r" else vector


def _body_point(side: str, part: str) -> ContactFrame:
    body, point, outward = _BODY_POINTS[part]
    translation, quat = frame_on_surface(_mirror(point, side), _mirror(outward, side), _UP)
    return ContactFrame(name=f"{'left' if side == 'l' else 'right'}_{part}",
                        body=f"{side}_{body}", translation=translation, quat_wxyz=quat,
                        kind="point")


def _shin(side: str) -> ContactFrame:
    translation, quat = frame_on_surface(_mirror(_SHIN_PLATE[0], side),
                                         _mirror(_SHIN_PLATE[1], side), _UP)
    extent_x, extent_y = shin_plate_extent(_MASS)
    return ContactFrame(name=f"{'left' if side == 'l' else 'right'}_shin",
                        body=f"{side}_knee_fe_link", translation=translation, quat_wxyz=quat,
                        kind="rectangle", extent_x=extent_x, extent_y=extent_y, pad=True)


def _body_frames() -> tuple[ContactFrame, ...]:
    frames = [_body_point(side, part) for part in _BODY_POINTS for side in ("l", "r")]
    frames += [_shin("l"), _shin("r")]
    frames += [toe_off_frame(_sole(side, f"{name}_foot"), name=f"{name}_toe", d_toe=0.1,
                             beta_toe=math.radians(20.0))
               for side, name in (("l", "left"), ("r", "right"))]
    return tuple(frames)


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
                    _hand("l", "left_hand"), _hand("r", "right_hand"), *_body_frames()),
    standing_posture=_STANDING,
    base_height=1.0,
    gains=McbGains().scaled(mass_ratio=80.9 / 33.3),
    collision_geoms=("collision_l_sole", "collision_r_sole"),
)
"""The built-in ``apollo`` robot."""
