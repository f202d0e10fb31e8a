"""The torque-limited region against MuJoCo: a G1 whose joints deliver a fifth of their rated
torque (motors clamped at 0.2 tau_max, the controller's torque rows (6.14) at 0.95 of that)
stands with its CoM 2 cm inside the region at fraction 0.2 and fails with it inside the static
polygon but outside that region (the ankle pitch and hip joints saturate)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from balance.regions import scene_torque_region
from balance.robots import resolve_profile
from balance.sim.harness import run
from balance.sim.metrics import compute_metrics
from balance.validate import ValidationSettings, prepare_validation
from scenes import load_scene_reference

FRACTION = 0.2
DURATION = 2.0


def _weak_g1_run(scene):
    """Simulate `scene` on a G1 with every joint limited to FRACTION of its rated torque."""
    gains = dataclasses.replace(resolve_profile("g1").gains,
                                torque_limit_fraction=0.95 * FRACTION)
    prepared = prepare_validation(scene, ValidationSettings(duration=DURATION, gains=gains))
    prepared.robot.torque_limits *= FRACTION  # the controller's output clamp reads these
    prepared.controller._neg_torque_limits *= FRACTION  # noqa: SLF001 (its lower clamp)
    trajectory = run(prepared.world, prepared.controller, duration=DURATION,
                     pushes=getattr(prepared, "extra_pushes", ()))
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
