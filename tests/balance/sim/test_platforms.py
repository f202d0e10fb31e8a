"""Moving and compliant platforms in the world builder: joints, springs, servo law, collisions."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from balance.dynamics.robot_model import RobotModel
from balance.posture.scene_posture import contact_frame_name, solve_scene_posture
from balance.robots import builtin_profile
from balance.sim.platforms import MOVING_MASS, SERVO_STIFFNESS
from balance.sim.world_builder import build_world
from scenes.g1_samples import flat_feet_scene
from scenes.ground_block import CompliantGround, MovingGround

MOVING = MovingGround("left_foot", 0.04, 1.5, cycles=2, start=0.5)
MATS = CompliantGround("right_foot", 3.0e4, 100.0)


@pytest.fixture(scope="module")
def world():
    profile = builtin_profile("g1")
    robot = RobotModel(profile)
    scene = flat_feet_scene(0.02)
    posture = solve_scene_posture(scene, robot)
    frames = {c.name: contact_frame_name(c) for c in scene.contacts}
    return build_world(scene, profile, posture.qpos, frame_of=frames, ground=(MOVING, MATS)), \
        robot


def test_platform_joints_follow_the_robot_and_carry_the_surfaces(world):
    built, robot = world
    model = built.model
    assert model.nq == robot.model.nq + 3 and model.nv == robot.model.nv + 3  # 2 slides, 1 hinge
    slide = model.joint("platform:left_foot")
    assert slide.type[0] == mujoco.mjtJoint.mjJNT_SLIDE and slide.qposadr[0] == robot.model.nq
    np.testing.assert_allclose(model.jnt_axis[slide.id], [0, 0, 1])  # contact z = world z
    surface = built.surface_geoms["left_foot"]
    assert model.geom_bodyid[surface] == model.body("platform:left_foot").id
    assert model.body_gravcomp[model.body("platform:left_foot").id] == 1.0
    assert model.body("platform:left_foot").mass[0] == MOVING_MASS
    # the passive platform: the spring and damper, and the pitch spring k L^2 / 12 (L = 0.17 m)
    spring = model.joint("platform:right_foot")
    pitch = model.joint("platform_pitch:right_foot")
    assert model.jnt_stiffness[spring.id] == pytest.approx(3.0e4)
    assert model.dof_damping[spring.dofadr[0]] == pytest.approx(100.0)
    assert model.jnt_stiffness[pitch.id] == pytest.approx(3.0e4 * 0.17**2 / 12)
    assert model.dof_damping[pitch.dofadr[0]] == pytest.approx(100.0 * 0.17**2 / 12)
    np.testing.assert_allclose(model.jnt_pos[pitch.id], [0.035, 0.0, 0.02], atol=1e-12)


def test_servo_force_and_path(world):
    """The servo's generalised force: k (d(t) - q) + c (d'(t) - q'), c critical for 200 kg."""
    built, _ = world
    servo, = built.drives
    data = mujoco.MjData(built.model)
    data.qpos[servo.qpos_address] = 0.01
    data.qvel[servo.dof_address] = 0.02
    servo(0.875, data)  # a quarter period in: d = A / 2, d' = pi A / T
    damping = 2 * math.sqrt(SERVO_STIFFNESS * MOVING_MASS)
    expected = SERVO_STIFFNESS * (0.02 - 0.01) + damping * (math.pi * 0.04 / 1.5 - 0.02)
    assert data.qfrc_applied[servo.dof_address] == pytest.approx(expected)


def test_platforms_touch_only_the_robot(world):
    """At the posture no contact pairs a platform with the floor or another surface."""
    built, _ = world
    model, data = built.model, built.data
    mujoco.mj_forward(model, data)
    platforms = {model.body(f"platform:{name}").id for name in ("left_foot", "right_foot")}
    for k in range(data.ncon):
        bodies = {int(model.geom_bodyid[data.contact.geom1[k]]),
                  int(model.geom_bodyid[data.contact.geom2[k]])}
        if bodies & platforms:
            assert 0 not in bodies  # the world body: the floor and the static surfaces
