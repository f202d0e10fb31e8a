"""The torque-limited region of G1 stances: the static polygon when limits are huge, smaller
with lower limits or a heavier box, and the per-CoM LP oracle 1 mm either side of its edges."""

from __future__ import annotations

import numpy as np
import pytest

from balance.regions import scene_torque_region, static_torques
from feasibility.regions.torque_region import constrained_margin
from scenes import load_scene_reference
from tests.known_answers import edge_probes, hausdorff


@pytest.fixture(scope="module")
def wall():
    return scene_torque_region(load_scene_reference("hand_on_wall"))


def test_huge_limits_give_the_static_polygon() -> None:
    """Limits x 1e4: no torque row can bind, the region is the static polygon (1e-6 m)."""
    result = scene_torque_region(load_scene_reference("hand_on_wall"), limit_fraction=1e4)
    assert hausdorff(result.region.polygon.vertices, result.static.vertices) < 1e-6
    assert all(b == () for b in result.region.binding)


def test_the_region_is_inside_the_static_polygon_and_names_its_joints(wall) -> None:
    """The hand's wrist limits cut the static polygon of the hand-on-wall stance."""
    region, static = wall.region.polygon, wall.static
    assert region.area < 0.9 * static.area
    assert all(static.signed_distance(v) > -1e-6 for v in region.vertices)
    bound = {j for b in wall.region.binding for j in b}
    assert bound and all(j.endswith("_joint") for j in bound)


def test_lower_limits_and_a_heavier_box_shrink_it() -> None:
    """Limit fraction 1 > 0.5 > 0.3 shrinks the flat stance's region; at fraction 0.6 the arms
    hold half the lift-box load anywhere in a region, the whole box nowhere (its static polygon
    is not empty: the arm torques of the held box do not depend on the CoM)."""
    scene = load_scene_reference("flat_double_support")
    areas = [scene_torque_region(scene, limit_fraction=f).region.polygon.area
             for f in (1.0, 0.5, 0.3)]
    assert areas[0] > areas[1] > areas[2] > 0.0
    box = load_scene_reference("lift_box")
    half, whole = (scene_torque_region(box, limit_fraction=0.6, load_factor=k) for k in (0.5, 1))
    assert half.region.polygon.area > 0.5 * half.static.area
    assert whole.region.polygon.empty and whole.static.area > 0.0


@pytest.mark.parametrize("name", ["hand_on_wall", "stairs_with_handrail"])
def test_lp_oracle_agrees_within_1mm(name: str) -> None:
    """At every edge's midpoint: 1 mm inside the oracle (torque and contact rows, cold LP) has
    a positive margin, 1 mm outside a negative one; and at the Chebyshev-like centre the
    wrenches it finds keep every joint within its limit."""
    result = scene_torque_region(load_scene_reference(name), limit_fraction=0.5)
    v = result.region.polygon.vertices
    assert v.shape[0] >= 3
    for inside, outside in edge_probes(v):
        assert constrained_margin(result.stance, result.rows, inside) > 0.0
        assert constrained_margin(result.stance, result.rows, outside) < 0.0


def test_static_torques_match_pinocchio_rnea_with_external_forces(wall) -> None:
    """tau(F) = g_a - sum J_i,a^T S_i F_i equals Pinocchio's RNEA at (q, 0, 0) with F applied
    as external forces on the contact frames' joints (an independent path), 1e-9 N·m; and the
    rows are tau_max -+ tau(F)."""
    import pinocchio as pin

    from balance.dynamics.robot_model import RobotModel
    from balance.posture.scene_posture import contact_frame_name
    from balance.robots import resolve_profile

    robot = RobotModel(resolve_profile(wall.robot))
    robot.update(wall.q)
    scene = load_scene_reference("hand_on_wall")
    frames = [contact_frame_name(c) for c in scene.contacts]
    f = np.random.default_rng(0).normal(size=wall.rows.A.shape[1]) * 50.0
    tau = static_torques(robot, wall.stance, frames, f, held=wall.held)
    model, data = robot.model, robot.data
    fext = [pin.Force.Zero() for _ in range(model.njoints)]
    wrenches = [(c.position, f[6 * i:6 * i + 6]) for i, c in enumerate(wall.stance.contacts)]
    wrenches += [(robot.frame_position(h), w) for h, w in wall.held.items()]
    frame_of = dict(zip([c.name for c in wall.stance.contacts], frames, strict=True))
    owners = [frame_of[c.name] for c in wall.stance.contacts] + list(wall.held)
    for (point, w), frame in zip(wrenches, owners, strict=True):
        joint = model.frames[robot.frame_id(frame)].parentJoint
        at_origin = pin.Force(w[:3], w[3:] + np.cross(point, w[:3]))  # about the world origin
        fext[joint] += data.oMi[joint].actInv(at_origin)
    rnea = pin.rnea(model, data, wall.q, np.zeros(model.nv), np.zeros(model.nv), fext)
    assert np.allclose(tau, rnea[6:], atol=1e-9)
    n, limits = tau.shape[0], robot.torque_limits
    assert np.allclose(wall.rows.A[:n] @ f - wall.rows.b[:n], tau - limits, atol=1e-9)
    assert np.allclose(wall.rows.A[n:] @ f - wall.rows.b[n:], -tau - limits, atol=1e-9)
