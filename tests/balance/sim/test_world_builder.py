"""World builder: a surface under every contact, oriented with it, scene friction, loads, soft."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from balance.dynamics.robot_model import RobotModel
from balance.posture.scene_posture import contact_frame_name, solve_scene_posture
from balance.robots import builtin_profile
from balance.sim.world_builder import AttachedMass, SoftGround, build_world
from scenes import load_library_scene
from scenes.g1_samples import hand_on_wall_scene
from scenes.scene import Scene
from tests.balance.mujoco_geoms import body_geoms


@pytest.fixture(scope="module")
def built():
    profile = builtin_profile("g1")
    robot = RobotModel(profile)
    scene = hand_on_wall_scene()
    posture = solve_scene_posture(scene, robot)
    frames = {c.name: contact_frame_name(c) for c in scene.contacts}
    world = build_world(scene, profile, posture.qpos, frame_of=frames,
                        soft={"left_foot": SoftGround(timeconst=0.05)},
                        attached=[AttachedMass("left_hand", 2.0)])
    return scene, world


def test_surfaces_lie_on_the_contact_planes(built) -> None:
    """Each surface box's top face contains the contact origin and its z axis is the normal."""
    scene, world = built
    for contact in scene.contacts:
        g = world.surface_geoms[contact.name]
        rotation = world.data.geom_xmat[g].reshape(3, 3)
        transform = contact.transform_contact_to_world
        np.testing.assert_allclose(rotation[:, 2], transform.rotation[:, 2], atol=1e-12)
        top = world.data.geom_xpos[g] + rotation[:, 2] * world.model.geom_size[g][2]
        np.testing.assert_allclose(top, transform.translation, atol=1e-12)


def test_friction_softness_and_loads(built) -> None:
    """Feet surfaces carry the scene's mu (priority over the robot's 0.6), the frictionless hand
    wall mu = 0 with condim 1 (no hidden friction), the feet condim 3; the soft foot surface has
    solref (0.05, 1); the load adds 2 kg."""
    scene, world = built
    model = world.model
    left = world.surface_geoms["left_foot"]
    assert model.geom_friction[left][0] == scene.contact("left_foot").friction
    foot_geom = next(g for g in range(model.ngeom) if model.geom_bodyid[g] == model.body(
        "left_ankle_roll_link").id and model.geom_type[g] == 2)  # a sole sphere
    assert model.geom_priority[left] > model.geom_priority[foot_geom]
    wall = world.surface_geoms["right_hand"]
    assert scene.contact("right_hand").friction == 0.0
    assert model.geom_friction[wall][0] == 0.0 and model.geom_condim[wall] == 1
    assert model.geom_condim[left] == 3
    np.testing.assert_allclose(model.geom_solref[left], [0.05, 1.0])
    robot_mass = RobotModel(builtin_profile("g1")).mass
    assert float(np.sum(model.body_mass)) == pytest.approx(robot_mass + 2.0, rel=1e-9)


def test_robot_starts_on_its_surfaces() -> None:
    """At the posture of flat double support, all 4 sole spheres of each foot touch the ground
    plane z = 0 (< 1 mm)."""
    profile = builtin_profile("g1")
    robot = RobotModel(profile)
    scene = load_library_scene("flat_double_support")
    posture = solve_scene_posture(scene, robot)
    world = build_world(scene, profile, posture.qpos,
                        frame_of={c.name: contact_frame_name(c) for c in scene.contacts})
    model, data = world.model, world.data
    for side in ("left", "right"):
        spheres = body_geoms(model, f"{side}_ankle_roll_link", mujoco.mjtGeom.mjGEOM_SPHERE)
        assert len(spheres) == 4
        bottoms = [data.geom_xpos[g][2] - model.geom_size[g][0] for g in spheres]
        np.testing.assert_allclose(bottoms, 0.0, atol=1e-3)


def test_feet_on_each_others_surfaces_are_credited_by_body() -> None:
    """Feet 0.12 m apart, CoM 3 cm towards the left foot: each sole also stands on the
    neighbour's (padded) surface, yet each foot's simulated normal force is the one the
    controller commanded, within 2 % of the weight (the force is credited to the body it
    touches, not to whichever surface MuJoCo reports; crediting surfaces was 45 N off)."""
    import dataclasses

    from balance.validate import ValidationSettings, validate_scene
    from scenes.g1_samples import G1_MASS, feet

    close = tuple(dataclasses.replace(c, position=(0.0, 0.06 if c.name == "left_foot" else -0.06,
                                                   0.0)) for c in feet())
    scene = Scene(name="g1-feet-close", contacts=close, mass=G1_MASS, com=(0.035, 0.03, 0.66),
                  robot="g1")
    report = validate_scene(scene, settings=ValidationSettings(duration=0.5))
    traj = report.trajectory
    later = traj.time > 0.2
    normal = np.einsum("tkj,kj->tk", traj.measured[later, :, :3], traj.normals).mean(axis=0)
    commanded = np.einsum("tkj,kj->tk", traj.commanded[later, :2, :3], traj.normals).mean(axis=0)
    weight = G1_MASS * 9.81
    np.testing.assert_allclose(normal, commanded, atol=0.02 * weight)
    assert normal.sum() == pytest.approx(weight, rel=0.02)
    assert normal[0] > normal[1] + 0.1 * weight  # the left foot carries more


def test_contact_forces_from_efc_equal_mj_contact_force() -> None:
    """The vectorised contact-frame forces equal MuJoCo's mj_contactForce on every contact of
    a hand-on-wall run (the wall made frictionless: condim 1; feet: condim 3), to 1e-12 N."""
    import mujoco

    from balance.sim.harness import contact_forces_local, run
    from balance.validate import ValidationSettings, prepare_validation

    prepared = prepare_validation(hand_on_wall_scene(), ValidationSettings())
    world = prepared.world
    model, data = world.model, world.data
    model.geom_condim[world.surface_geoms["right_hand"]] = 1
    run(world, prepared.controller, duration=0.05)
    assert data.ncon > 4 and set(data.contact.dim.tolist()) == {1, 3}
    rows = np.arange(data.ncon)
    expected = np.zeros((data.ncon, 3))
    local = np.zeros(6)
    for c in rows:
        mujoco.mj_contactForce(model, data, c, local)
        expected[c] = local[:3]
    np.testing.assert_allclose(contact_forces_local(model, data, rows), expected, atol=1e-12)
    assert np.abs(expected[:, 0]).sum() > 100.0  # the robot stands on them
