"""The scene's ``table:`` (a sliding table the hands push in validation): load, round trip,
one-line errors, and the MuJoCo body it becomes."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from scenes.exceptions import SceneError
from scenes.load import scene_from_text
from scenes.save import scene_to_yaml
from scenes.table_block import SceneTable
from tests.scenes.test_ground_block import SCENE as FEET  # both feet, robot g1

SCENE = FEET + """
loads:
  - {name: push_left, link: left_hand, point: [0.25, 0.15, 0.75], wrench: [0, 0, 0, 0, 0, 0]}
  - {name: push_right, link: right_hand, point: [0.25, -0.15, 0.75], wrench: [0, 0, 0, 0, 0, 0]}
  - {name: free, point: [0.2, 0.0, 1.0], wrench: [0, 0, 0, 0, 0, 0]}
"""


def test_table_loads_and_round_trips():
    text = SCENE + "table: {loads: [push_left, push_right], mass: 30.0, reach: 0.19}\n"
    scene = scene_from_text(text, file="t.yaml")
    assert scene.table == SceneTable(("push_left", "push_right"), 30.0, 50.0, 0.19, (0.3, 3.3))
    assert scene_from_text(scene_to_yaml(scene), file="again.yaml").table == scene.table
    assert scene.table.offset(0.3) == 0.0
    assert scene.table.offset(1.8) == pytest.approx(0.095)
    assert scene.table.offset(9.0) == pytest.approx(0.19)


BAD_TABLES = {  # entry -> the message's field path and words
    "{loads: [nobody]}": ("table.loads[0]", "not a load"),
    "{loads: [free]}": ("table.loads[0]", "names no `link`"),
    "{loads: [push_left, push_left]}": ("table.loads[1]", "named twice"),
    "{loads: [push_left], reach: 0.8}": ("table.reach", "within"),
    "{loads: [push_left], ramp: [2.0, 1.0]}": ("table.ramp", "start < end"),
    "{loads: [push_left], mass: -1.0}": ("table.mass", "must be > 0, got -1"),
    "{loads: [push_left], friction: -5.0}": ("table.friction", "must be >= 0, got -5"),
    "{loads: []}": ("table.loads", "at least 1"),
    "{loads: [push_left], height: 1.0}": ("table.height", "unknown key (valid keys: loads, mass"),
}


@pytest.mark.parametrize("entry", BAD_TABLES)
def test_bad_tables_are_one_line_errors(entry):
    """`bad.yaml: FIELD: PROBLEM`, one line."""
    field, words = BAD_TABLES[entry]
    with pytest.raises(SceneError, match=r"^bad\.yaml: [^\n]*$") as error:
        scene_from_text(f"{SCENE}table: {entry}\n", file="bad.yaml")
    assert error.value.field_path == field and words in error.value.problem


def test_the_table_is_a_sliding_body_touching_the_hands():
    """prepare_validation builds the table: a slide joint along x with the scene's friction as
    friction loss, its face 1 cm ahead of the foremost hand pad, at rest, touching nothing."""
    from balance.sim.table import PAD_RADIUS, TABLE, table_displacement, table_force
    from balance.validate import ValidationSettings, prepare_validation

    text = SCENE + "table: {loads: [push_left, push_right], friction: 42.0}\n"
    prepared = prepare_validation(scene_from_text(text, file="t.yaml"), ValidationSettings())
    model, data = prepared.world.model, prepared.world.data
    joint = model.joint(TABLE)
    assert joint.type[0] == mujoco.mjtJoint.mjJNT_SLIDE
    assert np.allclose(model.jnt_axis[joint.id], [1.0, 0.0, 0.0])
    assert model.dof_frictionloss[joint.dofadr[0]] == 42.0
    assert model.body_mass[model.body(TABLE).id] == 40.0
    geom = model.geom(TABLE).id
    face = data.geom_xpos[geom, 0] - model.geom_size[geom, 0]
    pads = [model.geom(f"table_pad:{side}_hand").id for side in ("left", "right")]
    assert face == pytest.approx(data.geom_xpos[pads, 0].max() + PAD_RADIUS, abs=1e-9)
    for side, pad in zip(("left", "right"), pads, strict=True):  # pads at the hand frames
        assert np.allclose(data.geom_xpos[pad], prepared.robot.frame_position(f"{side}_hand"),
                           atol=1e-6)
    assert prepared.world.table is not None
    assert prepared.world.table.pad_bodies == tuple(int(model.geom_bodyid[p]) for p in pads)
    assert table_displacement(model, data) == 0.0 and table_force(model, data) == 0.0
