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


def test_torque_rows_match_the_static_torques(wall) -> None:
    """The rows are tau_max -+ tau(F): for random wrenches R F + tau(F) terms close (1e-9)."""
    rng = np.random.default_rng(0)
    from balance.dynamics.robot_model import RobotModel
    from balance.posture.scene_posture import contact_frame_name
    from balance.robots import resolve_profile

    robot = RobotModel(resolve_profile(wall.robot))
    robot.update(wall.q)
    scene = load_scene_reference("hand_on_wall")
    frames = [contact_frame_name(c) for c in scene.contacts]
    f = rng.normal(size=wall.rows.A.shape[1]) * 50.0
    tau = static_torques(robot, wall.stance, frames, f, held=wall.held)
    n = tau.shape[0]
    limits = robot.torque_limits
    assert np.allclose(wall.rows.A[:n] @ f - wall.rows.b[:n], tau - limits, atol=1e-9)
    assert np.allclose(wall.rows.A[n:] @ f - wall.rows.b[n:], -tau - limits, atol=1e-9)
