"""The scene's `controller:` block: read, saved and read back; bad values are one line."""

from __future__ import annotations

import pytest

from scenes import SceneError, load_scene, save_scene, scene_json_schema

SCENE = """\
name: c
mass: 30.0
contacts:
  - {name: left_foot, type: rectangle, position: [0, 0.1, 0], size: [0.2, 0.07], friction: 0.7}
  - {name: right_foot, type: rectangle, position: [0, -0.1, 0], size: [0.2, 0.07], friction: 0.7}
controller:
  q_com: [10, 10, 10, 10, 10, 10]
  q_sup: {default: [0.001, 0.001, 0.001, 0.01, 0.01, 0.01], left_foot: [1, 1, 1, 1, 1, 1]}
  support_default: {left_foot: [0, 0, 200, 0, 0, 0]}
  com_stiffness: [1200, 1200, 1800]
  posture_stiffness: 30.0
  support_compliance: true
  sup_stiffness: [2000, 2000, 2000, 50, 50, 50]
  interactions:
    - {name: reach, frame: right_hand, position: [0.25, -0.2, 0.8],
       stiffness: [300, 300, 300, 10, 10, 10]}
"""


def test_the_block_round_trips(tmp_path) -> None:
    """Every key is read as written and survives save -> load."""
    path = tmp_path / "c.yaml"
    path.write_text(SCENE)
    scene = load_scene(path)
    block = scene.controller
    assert block.gain_overrides["com_stiffness"] == (1200.0, 1200.0, 1800.0)
    assert dict(block.q_sup)["left_foot"] == (1.0,) * 6
    assert dict(block.support_default)["left_foot"][2] == 200.0
    assert block.interactions[0].frame == "right_hand"
    assert block.support_compliance is True
    assert block.gain_overrides["sup_stiffness"] == (2000.0,) * 3 + (50.0,) * 3
    assert load_scene(save_scene(scene, tmp_path / "out.yaml")) == scene
    assert "controller" in scene_json_schema()["properties"]


@pytest.mark.parametrize(("old", "new", "message"), [
    ("left_foot: [1, 1, 1", "left_fot: [1, 1, 1",
     "controller.q_sup.left_fot: is not a contact of the scene (left_foot, right_foot)"),
    ("com_stiffness: [1200", "com_stiffness: [-1200",
     "controller.com_stiffness[0]: must be >= 0, got -1200"),
    ("support_default: {left_foot: [0, 0, 200, 0, 0, 0]}", "support_default: maybe",
     "controller.support_default"),
    ("q_com: [10, 10, 10, 10, 10, 10]", "q_com: [10, 0, 10, 10, 10, 10]",
     "controller.q_com[1]: must be > 0, got 0"),
    ("support_compliance: true", "support_compliance: often", "controller.support_compliance"),
])
def test_bad_values_are_one_line(tmp_path, old: str, new: str, message: str) -> None:
    """A wrong contact name, a negative gain, an unknown F^def mode, a zero weight: one line
    naming the file and the field."""
    path = tmp_path / "c.yaml"
    path.write_text(SCENE.replace(old, new))
    with pytest.raises(SceneError) as error:
        load_scene(path)
    assert message in str(error.value) and "\n" not in str(error.value)
