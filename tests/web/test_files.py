"""Load and save-as stay inside one folder, never overwrite a non-scene, never echo contents."""

from __future__ import annotations

import os
import stat

import pytest

from feasibility.exceptions import InvalidInputError
from scenes import load_scene, load_scene_reference
from web.files import check_name, default_save_name, load_in_folder, save_as, save_folder


@pytest.fixture()
def scene():
    return load_scene_reference("flat_double_support")


def test_save_as_round_trips_and_refuses_existing(tmp_path, scene) -> None:
    """A new file is written and reloads equal; an existing one needs overwrite=True."""
    target = tmp_path / "edited.yaml"
    assert save_as(scene, tmp_path, "edited.yaml", overwrite=False) == (True, f"saved {target}")
    assert load_scene(target) == scene
    before = target.read_text()
    assert save_as(scene.with_com((0.0, 0.0, 0.9)), tmp_path, "edited.yaml",
                   overwrite=False) == (False, "edited.yaml exists; tick 'Overwrite' to replace it")
    assert target.read_text() == before
    saved, _ = save_as(scene.with_com((0.0, 0.0, 0.9)), tmp_path, "edited.yaml", overwrite=True)
    assert saved and load_scene(target).com == (0.0, 0.0, 0.9)


def test_save_as_json_is_json_and_reloads(tmp_path, scene) -> None:
    """A .json name is written as JSON that loads back to the same scene."""
    import json

    assert save_as(scene, tmp_path, "s.json", overwrite=False)[0]
    assert json.loads((tmp_path / "s.json").read_text())["name"] == scene.name
    assert load_scene(tmp_path / "s.json").contacts == scene.contacts


@pytest.mark.parametrize("name", ["/tmp/x.yaml", "../x.yaml", "sub/x.yaml", "x.txt", ".x.yaml",
                                  "x.yaml\0", "..", "  "])
def test_save_as_refuses_names_outside_the_folder(tmp_path, scene, name) -> None:
    """Absolute paths, '..', folders, other extensions and hidden names are refused."""
    saved, message = save_as(scene, tmp_path, name, overwrite=True)
    assert not saved and message.startswith("save as: ")
    assert list(tmp_path.iterdir()) == []


def test_save_as_never_replaces_a_file_that_is_not_a_scene(tmp_path, scene) -> None:
    """With Overwrite ticked, a text file of the same name is left as it was, mode included."""
    other = tmp_path / "notes.yaml"
    other.write_text("shopping: [milk]\n")
    other.chmod(0o644)
    saved, message = save_as(scene, tmp_path, "notes.yaml", overwrite=True)
    assert (saved, message) == (False, "save as: notes.yaml exists and is not a scene file; "
                                       "it is left as it is")
    assert other.read_text() == "shopping: [milk]\n"


def test_save_as_keeps_the_file_mode(tmp_path, scene) -> None:
    """A replaced scene keeps its mode; a new file gets 0666 & ~umask, not mkstemp's 0600."""
    assert save_as(scene, tmp_path, "a.yaml", overwrite=False)[0]
    umask = os.umask(0o022)
    os.umask(umask)
    assert stat.S_IMODE((tmp_path / "a.yaml").stat().st_mode) == 0o666 & ~umask
    (tmp_path / "a.yaml").chmod(0o640)
    assert save_as(scene, tmp_path, "a.yaml", overwrite=True)[0]
    assert stat.S_IMODE((tmp_path / "a.yaml").stat().st_mode) == 0o640


def test_save_as_does_not_write_through_a_link(tmp_path, scene) -> None:
    """A link in the folder (e.g. to a file elsewhere) is never written through."""
    outside = tmp_path / "outside"
    outside.mkdir()
    victim = outside / "victim.yaml"
    victim.write_text("contacts: []\n")
    folder = tmp_path / "scenes"
    folder.mkdir()
    (folder / "link.yaml").symlink_to(victim)
    assert save_as(scene, folder, "link.yaml", overwrite=True)[0] is False
    assert victim.read_text() == "contacts: []\n"


def test_default_name_and_folder(tmp_path, scene, monkeypatch) -> None:
    """A built-in scene saves to the working directory; a user's file beside itself."""
    monkeypatch.chdir(tmp_path)
    assert default_save_name(scene) == "flat-double-support_edited.yaml"
    assert save_folder(scene, None) == tmp_path.resolve()
    save_as(scene, tmp_path, "mine.yaml", overwrite=False)
    mine = load_scene(tmp_path / "mine.yaml")
    assert default_save_name(mine) == "mine_edited.yaml"
    assert save_folder(mine, None) == tmp_path.resolve()
    assert save_folder(mine, str(tmp_path / "..")) == tmp_path.parent.resolve()
    with pytest.raises(InvalidInputError, match="not an existing folder"):
        save_folder(scene, str(tmp_path / "missing"))


def test_load_is_confined_and_never_echoes_contents(tmp_path) -> None:
    """Only names in the folder (or built-ins) load; a bad file's message has no contents."""
    (tmp_path / "passwd.yaml").write_text("root:x:0:0:root:/root:/bin/bash\n")
    message = load_in_folder("passwd.yaml", tmp_path)
    assert message.startswith("passwd.yaml: ")
    assert "root" not in message.replace("passwd.yaml", "")
    assert load_in_folder("/etc/passwd", tmp_path).startswith("load: '/etc/passwd': a plain")
    assert load_in_folder("../x.yaml", tmp_path).startswith("load: ")
    assert load_in_folder("hand_on_wall", tmp_path).name == "hand-on-wall"
    assert load_in_folder("missing.yaml", tmp_path) == "missing.yaml: file not found"


def test_check_name() -> None:
    """Plain .yaml/.yml/.json names pass."""
    assert check_name("a.yml") is None and check_name("B_2.JSON") is None
    assert check_name("a.yaml/") is not None
