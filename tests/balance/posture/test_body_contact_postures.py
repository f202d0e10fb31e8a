"""The posture solver reaches contacts on body parts (shins, forearms, thighs; 7.3), and the
world builder puts their pads and surfaces where the frames are.

Scenes on forearms and thighs are made by the robot's own forward kinematics at a posture it
can take (so a posture exists); the solver starts from standing, as `validate` does.
"""

from __future__ import annotations

import numpy as np
import pytest

from balance.dynamics.robot_model import RobotModel
from balance.posture.scene_posture import solve_scene_posture
from balance.robots import builtin_profile
from balance.validate import Outcome, ValidationSettings, prepare_validation, validate_scene
from scenes.contacts import DEFAULT_PYRAMID, PointSceneContact, RectangleSceneContact
from scenes.scene import Scene

APOLLO_MASS = 80.9


def _apollo_kneeling() -> Scene:
    frame = builtin_profile("apollo").frame("left_shin")
    plates = tuple(RectangleSceneContact(
        name=f"{side}_shin", position=(0.0, y, 0.0), extent_x=frame.extent_x,
        extent_y=frame.extent_y, friction=0.5657, pyramid=DEFAULT_PYRAMID, model="thesis",
        fmin=50.0 * APOLLO_MASS / 76.4) for side, y in (("left", 0.11), ("right", -0.11)))
    return Scene(name="apollo-knees-only", contacts=plates, mass=APOLLO_MASS,
                 com=(0.0, 0.0, 0.55), robot="apollo")


@pytest.fixture(scope="module")
def apollo_kneeling():
    scene = _apollo_kneeling()
    return scene, prepare_validation(scene, ValidationSettings())


def test_apollo_kneels_on_its_shin_plates(apollo_kneeling) -> None:
    """Apollo's shin frames reach plates on a bench (1 mm), the CoM over their middle (3 mm).
    Each shin has a pad with the plate's outline (18.3 x 3.06 cm, 2 cm thick) whose face lies on
    its surface's top (0.5 mm), and the floor is below every robot geom (no other contact)."""
    scene, prepared = apollo_kneeling
    residuals = prepared.posture_residuals
    assert residuals["contact:left_shin"] < 1e-3 and residuals["contact:right_shin"] < 1e-3
    assert residuals["com"] < 3e-3
    model, data = prepared.world.model, prepared.world.data
    frame = prepared.profile.frame("left_shin")
    for contact in scene.contacts:
        pad = model.geom(f"contact_pad:{contact.name}")
        np.testing.assert_allclose(pad.size, [0.5 * (frame.extent_x[1] - frame.extent_x[0]),
                                              0.5 * (frame.extent_y[1] - frame.extent_y[0]),
                                              0.01], atol=1e-9)
        face = data.geom_xpos[pad.id] - 0.01 * data.geom_xmat[pad.id].reshape(3, 3)[:, 2]
        assert abs(face[2] - contact.position[2]) < 5e-4
    pairs = [{model.geom(data.contact[i].geom1).name, model.geom(data.contact[i].geom2).name}
             for i in range(data.ncon)]
    assert pairs and all(pair in ({"surface:left_shin", "contact_pad:left_shin"},
                                  {"surface:right_shin", "contact_pad:right_shin"})
                         for pair in pairs)


def test_apollo_balances_on_its_shins(apollo_kneeling) -> None:
    """1.5 s of MCB on Apollo (80.9 kg) kneeling: passed, shins slip < 1 mm, each carries half
    the weight (397 N of 794 N, 2 %), the CoM within 2 mm of its target."""
    scene, _ = apollo_kneeling
    report = validate_scene(scene, settings=ValidationSettings(duration=1.5))
    m = report.metrics
    assert report.outcome is Outcome.PASSED and max(m.slip.values()) < 1e-3
    half = 0.5 * APOLLO_MASS * 9.81
    for name in ("left_shin", "right_shin"):
        assert m.min_normal_force[name] == pytest.approx(half, rel=0.02)
    assert m.com_error_max < 2e-3


def _scene_at(robot: RobotModel, joints: dict[str, float], points: tuple[str, ...]) -> Scene:
    """Feet flat and point contacts on `points` where the robot puts them with `joints`."""
    profile = robot.profile
    posture = dict(profile.standing_posture) | joints
    robot.update(robot.configuration(base_position=[0, 0, profile.base_height],
                                     base_quat_wxyz=[1, 0, 0, 0],
                                     joints=[posture.get(n, 0.0) for n in robot.joint_names]))
    contacts = []
    for side in ("left", "right"):
        pose = robot.frame_transform(f"{side}_foot")
        contacts.append(RectangleSceneContact(
            name=f"{side}_foot", link=f"{side}_foot", position=tuple(pose.translation),
            quat_wxyz=tuple(pose.quat_wxyz), extent_x=(-0.05, 0.12), extent_y=(-0.025, 0.025),
            friction=0.7, pyramid=DEFAULT_PYRAMID, model="thesis"))
    for name in points:
        pose = robot.frame_transform(name)
        contacts.append(PointSceneContact(name=name, position=tuple(pose.translation),
                                          quat_wxyz=tuple(pose.quat_wxyz), friction=0.5,
                                          pyramid=DEFAULT_PYRAMID))
    return Scene(name="fk", contacts=tuple(contacts), mass=33.3, com=tuple(robot.com()),
                 robot="g1")


@pytest.mark.parametrize(("joints", "points"), [
    ({"left_shoulder_pitch_joint": -0.6, "right_shoulder_pitch_joint": -0.6,
      "left_elbow_joint": 0.6, "right_elbow_joint": 0.6, "waist_pitch_joint": 0.3},
     ("left_forearm", "right_forearm")),
    ({"left_hip_pitch_joint": -0.6, "left_knee_joint": 1.1, "left_ankle_pitch_joint": -0.5,
      "right_hip_pitch_joint": -0.6, "right_knee_joint": 1.1, "right_ankle_pitch_joint": -0.5},
     ("left_thigh", "right_thigh")),
], ids=["forearms-on-a-table", "thighs-against-a-bar"])
def test_the_g1_reaches_forearm_and_thigh_contacts(joints, points) -> None:
    """Feet plus forearm (thigh) points placed by the G1's forward kinematics: from standing the
    solver puts every frame on its pose (1 mm, the points' normals 0.01 rad) and the CoM on its
    target (3 mm)."""
    robot = RobotModel(builtin_profile("g1"))
    scene = _scene_at(robot, joints, points)
    result = solve_scene_posture(scene, RobotModel(builtin_profile("g1")))
    assert result.converged
    for contact in scene.contacts:
        assert result.residuals[f"contact:{contact.name}"] < 1e-3, contact.name
    assert result.residuals["com"] < 3e-3


def test_the_floor_goes_below_hanging_feet_and_stays_under_standing_ones() -> None:
    """knees-only: the G1's feet hang below the bench, so the floor drops to 5 cm below their
    lowest collision box (not 5 cm below the bench, where the feet would stand on it) and at
    the start only shin pads touch (their surfaces; within the posture's 1 mm a pad may
    hover). flat-double-support: 5 cm below the
    soles' surfaces, as before."""
    from scenes import load_library_scene

    kneeling = prepare_validation(load_library_scene("knees_only"), ValidationSettings())
    model, data = kneeling.world.model, kneeling.world.data
    assert model.geom("floor").pos[2] < -0.1
    names = {frozenset((model.geom(data.contact[i].geom1).name,
                        model.geom(data.contact[i].geom2).name)) for i in range(data.ncon)}
    assert names and names <= {frozenset(("surface:left_shin", "contact_pad:left_shin")),
                               frozenset(("surface:right_shin", "contact_pad:right_shin"))}
    standing = prepare_validation(load_library_scene("flat_double_support"),
                                  ValidationSettings())
    assert standing.world.model.geom("floor").pos[2] == pytest.approx(-0.05)
