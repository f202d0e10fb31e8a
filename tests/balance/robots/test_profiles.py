"""Built-in profiles: frames on real bodies, soles matching the collision geometry, Apollo holds."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from balance.dynamics.robot_model import RobotModel
from balance.exceptions import RobotModelError
from balance.robots import builtin_profile
from balance.robots.torque_motors import load_spec_with_torque_motors
from balance.sim.pushes import Push
from balance.validate import Outcome, ValidationSettings, validate_scene
from scenes.contacts import DEFAULT_PYRAMID, RectangleSceneContact
from scenes.scene import Scene
from tests.balance.robot_params import robot_params
from tests.balance.robots.mesh_rays import last_exit, mesh_triangles_in_body


@pytest.mark.parametrize("name", robot_params())
def test_sole_corners_lie_on_the_collision_geometry(name: str) -> None:
    """Each sole rectangle's corners are within 2 mm (in height) of the lowest collision point
    of the foot at the standing posture, i.e. the rectangle matches the geometry that touches."""
    profile = builtin_profile(name)
    robot = RobotModel(profile)
    spec, _ = load_spec_with_torque_motors(profile.model_path())
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)  # zero configuration, MuJoCo and Pinocchio alike
    robot.update(robot.configuration(base_position=model.qpos0[:3], base_quat_wxyz=[1, 0, 0, 0],
                                     joints=model.qpos0[7:]))
    for side in ("left_foot", "right_foot"):
        frame = profile.frame(side)
        body = model.body(frame.body).id
        lowest = np.inf
        for g in range(model.ngeom):
            if model.geom_bodyid[g] != body or model.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH:
                continue
            if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_SPHERE:
                lowest = min(lowest, data.geom_xpos[g][2] - model.geom_size[g][0])
            else:  # box: lowest corner
                half = model.geom_size[g]
                corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1)
                                    for sz in (-1, 1)]) * half
                world = data.geom_xpos[g] + corners @ data.geom_xmat[g].reshape(3, 3).T
                lowest = min(lowest, world[:, 2].min())
        pose = robot.frame_transform(side)
        for x in frame.extent_x:
            for y in frame.extent_y:
                corner = pose.apply(np.array([[x, y, 0.0]]))[0]
                assert abs(corner[2] - lowest) < 2e-3, (name, side, corner, lowest)


def test_unknown_frames_and_robots_are_reported() -> None:
    """An unknown frame or robot raises RobotModelError listing what exists."""
    with pytest.raises(RobotModelError, match="left_foot"):
        builtin_profile("g1").frame("nose")
    with pytest.raises(RobotModelError, match="apollo, g1"):
        builtin_profile("nao")


def test_apollo_holds_flat_double_support_with_a_push() -> None:
    """Apollo (80.9 kg) stands on its soles 0.2 m apart and absorbs a 10 N·s lateral push."""
    feet = tuple(RectangleSceneContact(name=f"{side}_foot", link=f"{side}_foot",
                              position=(0.0, y, 0.0), extent_x=(-0.1, 0.1),
                              extent_y=(-0.0425, 0.0425), friction=0.7, pyramid=DEFAULT_PYRAMID,
                              model="thesis")
                 for side, y in (("left", 0.1), ("right", -0.1)))
    scene = Scene(name="apollo-feet", contacts=feet, mass=80.9, com=(0.0, 0.0, 0.9),
                  robot="apollo")
    push = Push("torso_link", start=0.5, duration=0.1, impulse=[0.0, 10.0, 0.0])
    report = validate_scene(scene, settings=ValidationSettings(duration=1.5, pushes=(push,)))
    assert report.outcome is Outcome.PASSED
    assert report.metrics.com_error_final < 0.01


@pytest.mark.parametrize(("frame_name", "mesh"), [
    ("left_hand", "left_rubber_hand"), ("right_hand", "right_rubber_hand"),
    ("left_palm", "left_rubber_hand"), ("right_palm", "right_rubber_hand"),
    ("left_knee", "left_knee_link"), ("right_knee", "right_knee_link"),
    ("left_thigh", "left_hip_yaw_link"), ("right_thigh", "right_hip_yaw_link"),
    ("left_forearm", "left_elbow_link"), ("right_forearm", "right_elbow_link"),
])
def test_g1_point_frames_lie_on_the_surface_with_z_into_the_body(frame_name: str,
                                                                  mesh: str) -> None:
    """A ray from 1 cm inside the body (along the frame's +z, into the robot) back along -z
    leaves the G1 mesh at the frame origin (1.5 mm), through a face whose outward normal is
    the frame's -z within 10 degrees: hands, palms, knees, thighs and forearms touch where the
    robot's surface is, pushed on along its normal."""
    profile = builtin_profile("g1")
    frame = profile.frame(frame_name)
    model = mujoco.MjModel.from_xml_path(str(profile.model_path()))
    triangles = mesh_triangles_in_body(model, frame.body, mesh)
    to_body = frame.transform_frame_to_body
    z = to_body.rotation[:, 2]
    inside = np.array(frame.translation) + 0.01 * z
    distance, normal = last_exit(triangles, inside, -z)
    assert distance == pytest.approx(0.01, abs=1.5e-3)
    assert abs(normal @ z) > np.cos(np.radians(10.0))
