"""Robot registry: built-in names -> Menagerie files (or an extra's URDF), masses, frames."""

from __future__ import annotations

import pytest

from feasibility.exceptions import InvalidInputError
from scenes.robot_registry import (
    EXTRA_ROBOTS,
    ROBOTS,
    read_robot_model,
    resolve_robot,
    robot_names,
)
from tests.balance.robot_params import require_robot


def test_every_built_in_robot_file_exists_and_has_mass():
    """Each registered model file is shipped by the asset package and lists a positive mass."""
    for name in ROBOTS:
        info = read_robot_model(resolve_robot(name))
        assert info.path.is_file() and info.format == "mjcf"
        assert info.mass > 0


def test_talos_is_the_extra_urdf_with_its_mass_and_links():
    """talos resolves to example-robot-data's talos_reduced_box.urdf: 90.272192 kg, ankle links."""
    require_robot("talos")
    info = read_robot_model(resolve_robot("talos"))
    assert info.path.name == "talos_reduced_box.urdf" and info.format == "urdf"
    assert info.mass == pytest.approx(90.272192, abs=1e-9)
    assert {"base_link", "leg_left_6_link", "arm_right_7_link"} <= info.frames


def test_g1_mass_and_frames():
    """G1 (g1.xml) sums to 33.341142 kg and has the foot sites and wrist links used by scenes."""
    info = read_robot_model(resolve_robot("g1"))
    assert info.path.name == "g1.xml" and info.path.parent.name == "unitree_g1"
    assert info.mass == pytest.approx(33.341142, abs=1e-9)
    assert {"left_foot", "right_foot", "left_wrist_yaw_link", "pelvis"} <= info.frames


def test_mjcf_includes_and_geom_masses(tmp_path):
    """An included file's bodies count, and a body without <inertial> counts its geom masses."""
    (tmp_path / "part.xml").write_text(
        '<mujoco><worldbody><body name="arm"><inertial mass="1.5" pos="0 0 0"/></body>'
        '</worldbody></mujoco>')
    (tmp_path / "robot.xml").write_text(
        '<mujoco><include file="part.xml"/><worldbody><body name="base">'
        '<geom mass="2.0" size="0.1"/><geom mass="0.25" size="0.1"/><site name="tip"/></body>'
        '</worldbody></mujoco>')
    info = read_robot_model(tmp_path / "robot.xml")
    assert info.mass == pytest.approx(3.75)
    assert info.frames == frozenset({"arm", "base", "tip"})


def test_unknown_names_and_bad_files_raise_with_the_choices(tmp_path):
    """Unknown names list the built-in robots; a non-model XML root is named."""
    with pytest.raises(InvalidInputError, match="built-in robots are apollo, "):
        resolve_robot("r2d2")
    bad = tmp_path / "x.xml"
    bad.write_text("<svg/>")
    with pytest.raises(InvalidInputError, match=r"neither MJCF \(<mujoco>\) nor URDF"):
        read_robot_model(bad)
    assert {*ROBOTS, *EXTRA_ROBOTS} == set(robot_names())
