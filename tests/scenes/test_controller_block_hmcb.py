"""The controller block's HMCB keys (kind, levels): read, saved, read back; bad ones: one line."""

from __future__ import annotations

import pytest

from scenes import SceneError, load_scene, save_scene

SCENE = """\
name: c
mass: 30.0
contacts:
  - {name: left_foot, type: rectangle, position: [0, 0.1, 0], size: [0.2, 0.07], friction: 0.7}
  - {name: right_foot, type: rectangle, position: [0, -0.1, 0], size: [0.2, 0.07], friction: 0.7}
controller:
  kind: hmcb
  levels: [[support], [com, interaction], [posture]]
"""


def test_kind_and_levels_round_trip(tmp_path) -> None:
    """kind and levels are read as written and survive save -> load."""
    path = tmp_path / "c.yaml"
    path.write_text(SCENE)
    scene = load_scene(path)
    assert scene.controller.kind == "hmcb"
    assert scene.controller.levels == (("support",), ("com", "interaction"), ("posture",))
    assert load_scene(save_scene(scene, tmp_path / "out.yaml")) == scene


@pytest.mark.parametrize(("old", "new", "message"), [
    ("[[support], [com, interaction]", "[[com], [support, interaction]",
     "controller.levels: the support task must be at level 1"),
    ("[[support], [com, interaction]", "[[support], [interaction]",
     "controller.levels: the com task is missing"),
    ("[posture]]", "[posture, com]]", "controller.levels[2]: task 'com' appears twice"),
    ("[posture]]", "[elbow]]", "controller.levels"),
    ("kind: hmcb", "kind: pid", "controller.kind"),
])
def test_bad_levels_are_one_line(tmp_path, old: str, new: str, message: str) -> None:
    """Support below level 1, no com task, a repeated or unknown task, an unknown kind."""
    path = tmp_path / "c.yaml"
    path.write_text(SCENE.replace(old, new))
    with pytest.raises(SceneError) as error:
        load_scene(path)
    assert message in str(error.value) and "\n" not in str(error.value)
    assert "c.yaml" in str(error.value)
