"""The torque-limited region against MuJoCo.

- A G1 whose joints deliver a fifth of their rated torque (motors clamped at 0.2 tau_max, the
  controller's torque rows (6.14) at 0.95 of that) stands with its CoM 2 cm inside the region at
  fraction 0.2 and fails with it inside the static polygon but outside that region (the ankle
  pitch and hip joints saturate).
- The real G1 holding the lift-box load x 1 (region = static polygon) holds; x 1.6 (region
  empty, static margin 7 cm) saturates a joint and falls.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from balance.regions import scene_torque_region
from balance.robots import resolve_profile
from balance.sim.harness import run
from balance.sim.metrics import compute_metrics
from balance.validate import ValidationSettings, prepare_validation, validate_scene
from scenes import load_scene_reference

FRACTION = 0.2
DURATION = 2.0


def _weak_g1_run(scene):
    """Simulate `scene` on a G1 with every joint limited to FRACTION of its rated torque."""
    gains = dataclasses.replace(resolve_profile("g1").gains,
                                torque_limit_fraction=0.95 * FRACTION)
    prepared = prepare_validation(scene, ValidationSettings(duration=DURATION, gains=gains))
    prepared.robot.torque_limits *= FRACTION  # the controller's output clamp reads these
    trajectory = run(prepared.world, prepared.controller, duration=DURATION,
                     loads=prepared.loads)  # as validate_scene runs it
    return trajectory, compute_metrics(trajectory, settle=0.2, fall_distance=0.25)


@pytest.mark.parametrize(("x", "holds"), [(0.04, True), (0.08, False)])
def test_weak_joints_fail_outside_the_torque_region_and_hold_inside(x: float, holds: bool):
    scene = load_scene_reference("flat_double_support")
    scene = scene.with_com((x, 0.0, scene.com[2]))
    region = scene_torque_region(scene, limit_fraction=FRACTION)
    com = np.array([x, 0.0])
    static_margin = region.static.signed_distance(com)
    torque_margin = region.region.polygon.signed_distance(com)
    assert static_margin >= 0.019  # both CoMs are well inside the static polygon
    if holds:
        assert torque_margin >= 0.02
    else:
        assert torque_margin <= -0.01
    trajectory, metrics = _weak_g1_run(scene)
    # the recorded limits are the reduced ones (the harness copies the controller's)
    saturated = float(np.max(np.abs(trajectory.torques) / trajectory.torque_limits))
    failed = metrics.fell or metrics.qp_failures > 0 or metrics.com_error_final > 0.03
    assert failed is not holds, (metrics.fell, metrics.qp_failures, metrics.com_error_final)
    if holds:
        assert saturated < 0.95  # every joint keeps a reserve
    else:
        assert saturated >= 0.999  # some joint sits at its (reduced) limit


@pytest.mark.parametrize(("factor", "holds"), [(1.0, True), (1.6, False)])
def test_a_box_the_arms_cannot_hold_falls_with_the_com_inside_the_static_polygon(factor, holds):
    """Real G1 limits, the lift-box scene with its box x 1 and x 1.6: the static polygon keeps
    the CoM inside by > 7 cm either way, the torque-limited region is the static polygon at x 1
    and empty at x 1.6 (the held box alone saturates the arms); x 1 holds, x 1.6 saturates a
    joint and falls."""
    base = load_scene_reference("lift_box")
    loads = tuple(dataclasses.replace(ld, wrench=tuple((factor * np.array(ld.wrench)).tolist()))
                  for ld in base.loads)
    scene = dataclasses.replace(base, loads=loads)
    region = scene_torque_region(scene)
    com = np.array(scene.com[:2])
    assert region.static.signed_distance(com) > 0.07
    assert region.region.polygon.empty is not holds
    if holds:
        assert region.region.polygon.signed_distance(com) > 0.07
    report = validate_scene(scene, settings=ValidationSettings(duration=DURATION))
    saturated = float(np.max(np.abs(report.trajectory.torques)
                             / report.trajectory.torque_limits))
    assert report.passed is holds, report.outcome
    if not holds:
        assert saturated >= 0.999
