"""Save-as never overwrites without asking; loading reports errors as one line."""

from __future__ import annotations

from scenes import load_scene, load_scene_reference
from web.files import default_save_path, load_reference, save_as


def test_save_as_round_trips_and_refuses_existing(tmp_path) -> None:
    """A new file is written and reloads equal; an existing one needs overwrite=True."""
    scene = load_scene_reference("flat_double_support")
    target = tmp_path / "edited.yaml"
    assert save_as(scene, str(target), overwrite=False) == (True, f"saved {target}")
    assert load_scene(target) == scene
    before = target.read_text()
    assert save_as(scene.with_com((0.0, 0.0, 0.9)), str(target), overwrite=False) == (
        False, f"{target} exists; tick 'Overwrite' to replace it")
    assert target.read_text() == before
    saved, _ = save_as(scene.with_com((0.0, 0.0, 0.9)), str(target), overwrite=True)
    assert saved and load_scene(target).com == (0.0, 0.0, 0.9)


def test_save_as_needs_a_name() -> None:
    """An empty file name is refused."""
    scene = load_scene_reference("flat_double_support")
    assert save_as(scene, "  ", overwrite=False) == (False, "save as: give a file name")


def test_default_save_path_is_a_new_name(tmp_path) -> None:
    """The default target is beside a user's file with an _edited suffix, never the file itself."""
    scene = load_scene_reference("flat_double_support")
    assert default_save_path(scene) == "flat-double-support_edited.yaml"
    mine = tmp_path / "mine.yaml"
    save_as(scene, str(mine), overwrite=False)
    assert default_save_path(load_scene(mine)) == str(tmp_path / "mine_edited.yaml")


def test_load_reference_errors_are_one_line() -> None:
    """A bad reference gives the scene layer's message instead of raising."""
    assert load_reference("no_such_scene") == (
        "no_such_scene: file not found, and no built-in scene has that name "
        "(`stancelab scenes` lists them)")
    assert load_reference("hand_on_wall").name == "hand-on-wall"
