"""YAML robot profiles: the Booster T1 example balances; bad files give one-line errors."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import pytest

from balance.robots import resolve_profile
from balance.robots.profile_file import ProfileFileError, load_profile_file
from balance.sim.pushes import Push
from balance.validate import ValidationSettings, validate_scene
from scenes import load_scene
from scenes.robot_registry import read_robot_model, resolve_robot
from tests.balance.mujoco_geoms import body_geoms
from tests.balance.robot_params import assert_holds_double_support

REPO = Path(__file__).resolve().parents[3]
T1_PROFILE = REPO / "docs" / "examples" / "booster_t1.profile.yaml"


def test_t1_example_soles_are_the_bottom_faces_of_the_foot_boxes() -> None:
    """Each sole frame lies on the bottom face of its foot's collision box, and the rectangle
    is that face (x and y extents), read from the MuJoCo model itself."""
    profile = load_profile_file(T1_PROFILE)
    model = mujoco.MjModel.from_xml_path(str(resolve_robot("t1")))
    for side in ("left", "right"):
        frame = profile.frame(f"{side}_foot")
        boxes = body_geoms(model, frame.body, mujoco.mjtGeom.mjGEOM_BOX)
        assert len(boxes) == 1
        half, centre = model.geom_size[boxes[0]], model.geom_pos[boxes[0]]
        np.testing.assert_allclose(frame.translation[2], centre[2] - half[2], atol=1e-12)
        np.testing.assert_allclose(frame.extent_x, [centre[0] - half[0], centre[0] + half[0]],
                                   atol=1e-12)
        np.testing.assert_allclose(frame.extent_y, [centre[1] - half[1], centre[1] + half[1]],
                                   atol=1e-12)


def _t1_scene(tmp_path: Path) -> Path:
    mass = read_robot_model(resolve_robot("t1")).mass
    path = tmp_path / "t1_double_support.yaml"
    feet = "\n".join(
        f"  - {{name: {side}_foot, link: {side}_foot, type: rectangle, position: [0.01, {y}, 0],"
        f" size: [0.2, 0.09], friction: 0.7}}" for side, y in (("left", 0.1), ("right", -0.1)))
    path.write_text(f"name: t1-double-support\nmass: {mass}\ncontacts:\n{feet}\n")
    return path


def test_t1_profile_balances_in_double_support_with_a_push(tmp_path: Path) -> None:
    """A robot that has no built-in profile, from its YAML profile alone: the posture puts the
    soles on the scene's feet, each carries half the weight, a 5 N·s push is absorbed."""
    scene = load_scene(_t1_scene(tmp_path))
    push = Push("Trunk", start=0.5, duration=0.1, impulse=[0.0, 5.0, 0.0])
    report = validate_scene(scene, settings=ValidationSettings(robot=str(T1_PROFILE),
                                                               duration=1.5, pushes=(push,)))
    assert report.robot == "booster_t1"
    assert_holds_double_support(report, scene.mass * 9.81, before=0.5)


_GOOD = T1_PROFILE.read_text()


@pytest.mark.parametrize(("edit", "field", "problem"), [
    (lambda t: t.replace("base_body: Trunk\n", ""), "base_body", "required"),
    (lambda t: t.replace("base_height: 0.68", "base_hieght: 0.68"), "base_hieght",
     "base_height"),
    (lambda t: t.replace("model: t1 ", "model: no_such_robot.xml "), "model", "not found"),
    (lambda t: t.replace("hand_frames: [left_hand, right_hand]", "hand_frames: [left_palm, "
                         "right_hand]"), "hand_frames[0]", "left_palm"),
    (lambda t: t.replace("extent_x: [-0.1015, 0.1215], extent_y: [-0.05, 0.05]}",
                         "extent_y: [-0.05, 0.05]}", 1), "contact_frames[0]", "extent_x"),
    (lambda t: t.replace("extent_y: [-0.05, 0.05]}", "extent_y: [0.05, -0.05]}", 1),
     "contact_frames[0].extent_y", "min < max"),
    (lambda t: t.replace("mass_ratio: 0.9", "mass_ratio: -1"), "gains.mass_ratio", "0"),
    (lambda t: t.replace("contact_frames:", "contact_frames: [", 1), "line", "invalid YAML"),
])
def test_bad_profile_files_name_the_field(tmp_path: Path, edit, field: str,
                                          problem: str) -> None:
    """Every bad profile gives one line: the file, the field and what is wrong."""
    path = tmp_path / "bad.profile.yaml"
    path.write_text(edit(_GOOD))
    with pytest.raises(ProfileFileError) as info:
        resolve_profile(str(path))
    message = str(info.value)
    assert "\n" not in message
    assert message.startswith(f"{path}: {field}")
    assert problem in message


def test_validate_with_a_bad_profile_exits_2_with_one_line(tmp_path: Path) -> None:
    """`stancelab validate SCENE --robot bad.yaml`: exit 2, one line naming file and field."""
    from typer.testing import CliRunner

    from cli.main import app

    bad = tmp_path / "bad.profile.yaml"
    bad.write_text(_GOOD.replace("base_body: Trunk\n", ""))
    result = CliRunner().invoke(app, ["validate", str(_t1_scene(tmp_path)), "--robot", str(bad)],
                                env={"COLUMNS": "200", "NO_COLOR": "1"})
    assert result.exit_code == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and f"{bad}: base_body" in lines[0]
