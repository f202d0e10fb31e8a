"""Body contact frames (7.3.2, 9.1.2): shin plates on the meshes, Apollo's points, toe-off.

Every frame is checked against the model itself: a ray from inside the body back along the
frame's -z leaves the mesh where the frame says (a point) or just behind the plate (a plate).
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from balance.robots import builtin_profile
from balance.robots.body_frames import (
    TOE_OFF_COMPLIANT_AXES,
    length_scale,
    shin_plate_extent,
    toe_off_frame,
)
from feasibility.spatial import Transform
from tests.balance.robots.mesh_rays import last_exit, mesh_triangles_in_body


def _model(profile) -> mujoco.MjModel:
    return mujoco.MjModel.from_xml_path(str(profile.model_path()))


def test_the_shin_plate_is_toros_3_by_18_cm_scaled_by_the_length_ratio() -> None:
    """TORO (76.4 kg): 18 x 3 cm. G1 (33.3 kg): x 0.7582 -> 13.65 x 2.27 cm. Apollo (80.9 kg):
    x 1.0193 -> 18.35 x 3.06 cm; the profiles' shin frames carry these extents."""
    assert shin_plate_extent(76.4) == (pytest.approx((-0.09, 0.09)),
                                       pytest.approx((-0.015, 0.015)))
    assert length_scale(33.3) == pytest.approx(0.75820, abs=1e-5)
    for robot, mass, length, width in (("g1", 33.3, 0.13648, 0.022746),
                                       ("apollo", 80.9, 0.18347, 0.030579)):
        frame = builtin_profile(robot).frame("left_shin")
        assert frame.kind == "rectangle" and frame.needs_pad
        assert frame.extent_x[1] - frame.extent_x[0] == pytest.approx(length, abs=1e-5)
        assert frame.extent_y[1] - frame.extent_y[0] == pytest.approx(width, abs=1e-5)
        assert shin_plate_extent(mass) == (frame.extent_x, frame.extent_y)


@pytest.mark.parametrize(("robot", "side", "mesh", "behind"), [
    ("g1", "left", "left_knee_link", 2.5e-3), ("g1", "right", "right_knee_link", 2.5e-3),
    ("apollo", "left", "l_knee_fe_link", 1.5e-3), ("apollo", "right", "r_knee_fe_link", 1.5e-3),
])
def test_shin_plates_lie_on_the_shin_mesh(robot: str, side: str, mesh: str,
                                          behind: float) -> None:
    """Over a 5 x 3 grid of the plate (corners included), the shin mesh is at most `behind`
    behind the plate's plane and never more than 0.5 mm in front of it (G1: a plane fitted to a
    slightly curved shin; Apollo: a flat plate, its lower corner rounded by 1 mm); along its
    middle line the mesh's normal is the plate's -z within 12 degrees."""
    profile = builtin_profile(robot)
    frame = profile.frame(f"{side}_shin")
    triangles = mesh_triangles_in_body(_model(profile), frame.body, mesh)
    to_body = frame.transform_frame_to_body
    z = to_body.rotation[:, 2]
    for x in np.linspace(*frame.extent_x, 5):
        for y in np.linspace(*frame.extent_y, 3):
            on_plate = to_body.apply(np.array([x, y, 0.0]))
            distance, normal = last_exit(triangles, on_plate + 0.02 * z, -z)
            assert -0.5e-3 <= 0.02 - distance <= behind, (x, y, 0.02 - distance)
            if y == 0.0:  # along the middle line (edges are rounded)
                assert normal @ -z > math.cos(math.radians(12.0))


@pytest.mark.parametrize(("frame_name", "mesh"), [
    ("left_knee", "l_knee_fe_link"), ("right_knee", "r_knee_fe_link"),
    ("left_thigh", "l_hip_fe_link"), ("right_thigh", "r_hip_fe_link"),
    ("left_elbow", "l_elbow_fe_link"), ("right_elbow", "r_elbow_fe_link"),
])
def test_apollo_points_lie_on_the_mesh_with_z_into_the_body(frame_name: str, mesh: str) -> None:
    """As for the G1 (test_profiles): the ray from 1 cm inside leaves the mesh at the frame
    origin (1.5 mm) through a face whose outward normal is the frame's -z within 10 degrees."""
    profile = builtin_profile("apollo")
    frame = profile.frame(frame_name)
    triangles = mesh_triangles_in_body(_model(profile), frame.body, mesh)
    z = frame.transform_frame_to_body.rotation[:, 2]
    distance, normal = last_exit(triangles, np.array(frame.translation) + 0.01 * z, -z)
    assert distance == pytest.approx(0.01, abs=1.5e-3)
    assert normal @ -z > math.cos(math.radians(10.0))


@pytest.mark.parametrize("side", ["l", "r"])
def test_apollo_forearm_point_is_on_the_collision_cylinder(side: str) -> None:
    """The forearm point is on the wrist-roll link's collision cylinder (radius 47.6 mm from its
    axis, 1e-4 m) with z pointing at the axis."""
    profile = builtin_profile("apollo")
    frame = profile.frame(f"{'left' if side == 'l' else 'right'}_forearm")
    model = _model(profile)
    geom = model.geom(f"collision_cylinder_{side}_arm")
    assert model.body(geom.bodyid[0]).name == frame.body
    radius = float(geom.size[0])
    offset = np.array(frame.translation) - geom.pos
    axis = np.zeros(9)
    mujoco.mju_quat2Mat(axis, geom.quat)
    axis = axis.reshape(3, 3)[:, 2]
    radial = offset - (offset @ axis) * axis
    assert np.linalg.norm(radial) == pytest.approx(radius, abs=1e-4)
    z = frame.transform_frame_to_body.rotation[:, 2]
    np.testing.assert_allclose(z, -radial / np.linalg.norm(radial), atol=1e-9)


@pytest.mark.parametrize("robot", ["g1", "apollo"])
def test_toe_off_frame_is_the_sole_shifted_and_tilted(robot: str) -> None:
    """9.1.2: the toe frame's origin is the sole frame's moved d_toe (the sole's front edge)
    along its x; with the foot pitched toe-down by beta_toe = 20 deg about the toe, the toe
    frame's z is the floor normal (1e-12) and its origin stays on the floor. Only z is
    supported: the compliant axes are x, y and the rotations."""
    profile = builtin_profile(robot)
    for side in ("left", "right"):
        sole, toe = profile.frame(f"{side}_foot"), profile.frame(f"{side}_toe")
        assert toe == toe_off_frame(sole, name=toe.name, d_toe=sole.extent_x[1],
                                    beta_toe=math.radians(20.0))
        assert toe.compliant_axes == TOE_OFF_COMPLIANT_AXES == (0, 1, 3, 4, 5)
        assert toe.kind == "point" and toe.body == sole.body
        sole_in_body = sole.transform_frame_to_body
        in_sole = sole_in_body.inverse().compose(toe.transform_frame_to_body)
        np.testing.assert_allclose(in_sole.translation, [sole.extent_x[1], 0.0, 0.0],
                                   atol=1e-12)
        beta = math.radians(20.0)
        c, s = math.cos(beta), math.sin(beta)
        pitched = Transform(np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]),
                            np.zeros(3))  # the sole toe-down by beta (R_y(beta))
        toe_in_world = pitched.compose(in_sole)
        np.testing.assert_allclose(toe_in_world.rotation[:, 2], [0.0, 0.0, 1.0], atol=1e-12)
        assert toe_in_world.translation[2] == pytest.approx(-s * sole.extent_x[1], abs=1e-12)
