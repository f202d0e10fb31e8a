"""Saving scenes: round trip load -> save -> load, explicit pyramids, no silent overwrite."""

from __future__ import annotations

import pytest
import yaml

from scenes import SceneError, list_library, load_scene, save_scene, scene_to_yaml


@pytest.mark.parametrize("entry", list_library(), ids=lambda e: e.name)
def test_round_trip_gives_an_equal_scene(tmp_path, entry):
    """For every library scene, load -> save -> load gives an equal Scene."""
    scene = load_scene(entry.file)
    saved = save_scene(scene, tmp_path / "copy.yaml")
    again = load_scene(saved)
    assert again == scene
    assert scene_to_yaml(again) == scene_to_yaml(scene)


def test_saved_file_states_every_pyramid(tmp_path):
    """A scene that relied on the default pyramid is saved with the pyramid written out."""
    path = tmp_path / "s.yaml"
    path.write_text("name: s\nmass: 10\ncontacts:\n  - {name: p, type: point, "
                    "position: [0, 0, 0], friction: 0.5}\n")
    scene = load_scene(path)
    data = yaml.safe_load(scene_to_yaml(scene))
    assert data["contacts"][0]["pyramid"] == {"kind": "inner", "edges": 4}
    assert load_scene(save_scene(scene, tmp_path / "out.yaml")).contacts[0].pyramid_is_default \
        is False


def test_mass_from_the_robot_is_not_written():
    """The robot's mass is not frozen into the saved file (it follows the model)."""
    scene = list_library()[0]
    data = yaml.safe_load(scene_to_yaml(load_scene(scene.file)))
    assert data["robot"] == "g1" and "mass" not in data


def test_save_refuses_to_overwrite(tmp_path):
    """An existing file is not replaced unless overwrite=True; its bytes stay the same."""
    scene = load_scene(list_library()[0].file)
    path = tmp_path / "s.yaml"
    path.write_text("keep me")
    with pytest.raises(SceneError) as info:
        save_scene(scene, path)
    assert str(info.value) == f"{path}: already exists; refusing to overwrite it"
    assert path.read_text() == "keep me"
    save_scene(scene, path, overwrite=True)
    assert load_scene(path) == scene
    assert [p.name for p in tmp_path.iterdir()] == ["s.yaml"]  # no temporary file left


def test_a_load_link_survives_the_round_trip(tmp_path):
    """A load's optional `link` is read, saved and read back; a load without one saves none."""
    path = tmp_path / "s.yaml"
    path.write_text("name: s\nrobot: g1\ncontacts:\n  - {name: left_foot, type: point, "
                    "position: [0, 0, 0], friction: 0.5}\nloads:\n"
                    "  - {name: a, point: [0.3, -0.2, 0.9], wrench: [-10, 0, 0, 0, 0, 0], "
                    "link: right_hand}\n"
                    "  - {name: b, point: [0.3, 0.2, 0.9], wrench: [-5, 0, 0, 0, 0, 0]}\n")
    scene = load_scene(path)
    assert [ld.link for ld in scene.loads] == ["right_hand", None]
    data = yaml.safe_load(scene_to_yaml(scene))
    assert data["loads"][0]["link"] == "right_hand" and "link" not in data["loads"][1]
    assert load_scene(save_scene(scene, tmp_path / "out.yaml")) == scene
