"""`ContactLog`: a run's measured support wrenches computed at the end equal the per-step ones."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from balance.sim.contact_log import ContactLog
from balance.sim.harness import measured_contact_wrenches
from balance.validate import ValidationSettings, prepare_validation
from scenes.g1_samples import hand_on_wall_scene, lift_box_scene


@pytest.mark.parametrize("scene", [hand_on_wall_scene(), lift_box_scene()],
                         ids=["hand-on-wall", "lift-box"])
def test_logged_wrenches_equal_the_per_step_ones(scene) -> None:
    """Over 60 controlled steps (contacts appear, the box-holding hands touch no surface), the
    logged run gives each step's `measured_contact_wrenches` to 1e-9 N, N·m; the feet carry the
    weight (sum of normal forces > 100 N)."""
    prepared = prepare_validation(scene, ValidationSettings())
    world, controller = prepared.world, prepared.controller
    model, data = world.model, world.data
    names = tuple(s.name for s in controller.supports)
    ids = world.support_ids(names)
    log = ContactLog(model)
    points, expected = [], []
    for k in range(60):
        out = controller.step(data.qpos, data.qvel)
        data.ctrl[:] = out.torques
        mujoco.mj_step(model, data)
        positions = controller.kinematics.positions[:len(names)].copy()
        points.append(positions)
        expected.append(measured_contact_wrenches(world, ids, positions))
        log.record(k, data)
    logged = log.wrenches(ids, np.array(points))
    np.testing.assert_allclose(logged, np.array(expected), rtol=0.0, atol=1e-9)
    assert logged[-1, :, 2].sum() > 100.0
