"""Talos (optional extra ``talos``): URDF mass, soles on the foot boxes, and it stands when pushed.

Skipped, with the install line, when ``example-robot-data`` is missing; ``make test`` installs it.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import mujoco
import numpy as np
import pytest

from balance.dynamics.robot_model import RobotModel
from balance.robots import builtin_profile
from balance.robots.torque_motors import load_spec_with_torque_motors
from balance.sim.pushes import Push
from balance.validate import Outcome, ValidationSettings, validate_scene
from scenes.contacts import DEFAULT_PYRAMID, PointSceneContact, RectangleSceneContact
from scenes.load import load_scene
from scenes.robot_registry import resolve_robot
from scenes.scene import Scene
from tests.balance.mujoco_geoms import body_geoms
from tests.balance.robot_params import assert_holds_double_support, require_robot
from tests.conftest import REPO


@pytest.fixture(scope="module")
def talos():
    """(profile, Pinocchio model, compiled MuJoCo model) of Talos."""
    require_robot("talos")
    profile = builtin_profile("talos")
    spec, _ = load_spec_with_torque_motors(profile.model_path())
    return profile, RobotModel(profile), spec.compile()


def test_total_mass_is_the_urdf_sum(talos) -> None:
    """Pinocchio's and MuJoCo's total mass equal the sum of the URDF's <mass value=...>."""
    _, robot, model = talos
    root = ET.parse(resolve_robot("talos")).getroot()
    urdf_sum = sum(float(m.get("value")) for m in root.findall("link/inertial/mass"))
    assert urdf_sum == pytest.approx(90.272192, abs=1e-9)
    assert robot.mass == pytest.approx(urdf_sum, rel=1e-12)
    assert float(np.sum(model.body_mass)) == pytest.approx(urdf_sum, rel=1e-12)
    assert robot.n_joints == model.nu == 32


def test_sole_rectangle_is_the_bottom_of_the_foot_box(talos) -> None:
    """The sole rectangle's corners are the corners of the bottom face of the foot's collision
    box (URDF <box size="0.21 0.13 0.02"/> 0.1 m below the ankle), in the ankle link, to 1e-12."""
    profile, _, model = talos
    root = ET.parse(resolve_robot("talos")).getroot()
    for side in ("left", "right"):
        frame = profile.frame(f"{side}_foot")
        link = root.find(f"link[@name='{frame.body}']")
        box = link.find("collision/geometry/box")
        size = np.array([float(v) for v in box.get("size").split()])
        centre = np.array([float(v) for v in link.find("collision/origin").get("xyz").split()])
        urdf_corners = np.array([centre + 0.5 * size * [sx, sy, -1.0]
                                 for sx in (-1, 1) for sy in (-1, 1)])
        to_body = frame.transform_frame_to_body
        corners = to_body.apply(np.array([[x, y, 0.0] for x in frame.extent_x
                                          for y in frame.extent_y]))
        np.testing.assert_allclose(corners, urdf_corners, atol=1e-12)
        # MuJoCo compiled the same box on the same body
        boxes = body_geoms(model, frame.body, mujoco.mjtGeom.mjGEOM_BOX)
        assert len(boxes) == 1
        np.testing.assert_allclose(model.geom_size[boxes[0]], 0.5 * size, atol=1e-12)
        np.testing.assert_allclose(model.geom_pos[boxes[0]], centre, atol=1e-12)


def test_standing_posture_puts_the_soles_on_the_ground(talos) -> None:
    """At the profile's standing posture and base height both soles are level at z = 0."""
    profile, robot, _ = talos
    robot.update(robot.configuration(base_position=[0, 0, profile.base_height],
                                     base_quat_wxyz=[1, 0, 0, 0],
                                     joints=profile.standing_vector(robot.joint_names)))
    for side in ("left_foot", "right_foot"):
        assert abs(robot.frame_position(side)[2]) < 2e-4
        assert robot.frame_rotation(side)[2, 2] > 1 - 1e-5
    assert robot.com()[2] == pytest.approx(0.88, abs=0.01)


def test_talos_holds_flat_double_support_with_a_push(talos) -> None:
    """The library's flat double support (feet 0.2 m apart) on Talos: the posture puts the soles
    on the scene's feet, each carries half the weight, and a 20 N·s lateral push is absorbed."""
    profile, robot, _ = talos
    scene = load_scene(REPO / "scenes" / "library" / "flat_double_support.yaml")
    push = Push("base_link", start=0.5, duration=0.1, impulse=[0.0, 20.0, 0.0])
    report = validate_scene(scene, settings=ValidationSettings(robot="talos", duration=2.0,
                                                               pushes=(push,)))
    assert report.robot == "talos"
    assert_holds_double_support(report, robot.mass * 9.81, before=0.5)


def _mesh_vertices(model, g: int) -> np.ndarray:
    """Vertices [m] of mesh geom `g` in its body's frame, shape (k, 3)."""
    mesh = model.geom_dataid[g]
    start, count = model.mesh_vertadr[mesh], model.mesh_vertnum[mesh]
    rotation = np.zeros(9)
    mujoco.mju_quat2Mat(rotation, model.geom_quat[g])
    return model.geom_pos[g] + model.mesh_vert[start:start + count] @ rotation.reshape(3, 3).T


def test_hand_point_is_the_end_of_the_gripper(talos) -> None:
    """The hand point is the lowest point (along the forearm) of the collision meshes MuJoCo fused
    into ``arm_*_7_link`` (the closed gripper's fingers), to 0.5 mm."""
    profile, _, model = talos
    for side in ("left", "right"):
        frame = profile.frame(f"{side}_hand")
        lowest = [_mesh_vertices(model, g)[:, 2].min()
                  for g in body_geoms(model, frame.body, mujoco.mjtGeom.mjGEOM_MESH)]
        assert frame.translation[2] == pytest.approx(min(lowest), abs=5e-4)


def test_knee_point_is_the_front_of_the_knee_mesh(talos) -> None:
    """The knee point is on the front (max x) of the knee collision mesh at its height, to 1 mm."""
    profile, _, model = talos
    for side in ("left", "right"):
        frame = profile.frame(f"{side}_knee")
        meshes = body_geoms(model, frame.body, mujoco.mjtGeom.mjGEOM_MESH)
        assert len(meshes) == 1
        vertices = _mesh_vertices(model, meshes[0])
        near = vertices[np.abs(vertices[:, 2] - frame.translation[2]) < 0.015]
        assert frame.translation[0] == pytest.approx(near[:, 0].max(), abs=1e-3)


def test_talos_leans_on_a_wall_with_its_gripper() -> None:
    """Feet 0.2 m apart, the CoM 12 cm to the right, the right gripper's end on a wall 0.6 m to
    the right at 1 m height with f_min = 20 N: Talos holds for 1 s with the hand pressing
    >= 20 N and neither hand nor feet slipping."""
    require_robot("talos")
    feet = tuple(RectangleSceneContact(name=f"{side}_foot", link=f"{side}_foot",
                              position=(0.0, y, 0.0), extent_x=(-0.105, 0.105),
                              extent_y=(-0.065, 0.065), friction=0.7, pyramid=DEFAULT_PYRAMID,
                              model="thesis")
                 for side, y in (("left", 0.1), ("right", -0.1)))
    hand = PointSceneContact(name="right_hand", link="right_hand",
                        position=(0.0, -0.6, 1.0), rpy=(-np.pi / 2, 0.0, 0.0), friction=0.0,
                        pyramid=DEFAULT_PYRAMID, fmin=20.0)
    scene = Scene(name="talos-hand-on-wall", contacts=(*feet, hand), mass=90.272192,
                  com=(0.0, -0.12, 0.85), robot="talos")
    report = validate_scene(scene, settings=ValidationSettings(duration=1.0))
    assert report.outcome is Outcome.PASSED, report.notes
    m = report.metrics
    assert m.min_normal_force["right_hand"] >= 20.0
    assert m.slip["right_hand"] < 1e-3 and m.slip_max < 0.005
