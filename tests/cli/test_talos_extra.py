"""Without the optional extra ``talos``, naming the robot fails in one line that says how to
install it (exit 2), from the CLI and from a scene file."""

from __future__ import annotations

from types import MappingProxyType

import pytest

import scenes.robot_registry as registry
from feasibility.exceptions import InvalidInputError


@pytest.fixture
def talos_missing(monkeypatch):
    """Pretend example-robot-data is not installed (a distribution that does not exist)."""
    extra = registry.ExtraRobot("stancelab-test-no-such-distribution",
                                registry.EXTRA_ROBOTS["talos"].file, "talos")
    monkeypatch.setattr(registry, "EXTRA_ROBOTS", MappingProxyType({"talos": extra}))


def test_resolve_names_the_extra(talos_missing) -> None:
    with pytest.raises(InvalidInputError, match=r"pip install 'stancelab\[talos\]'"):
        registry.resolve_robot("talos")


def test_validate_with_robot_talos_exits_2_with_the_install_line(talos_missing, run_cli) -> None:
    result = run_cli("validate", "flat_double_support", "--robot", "talos", "--duration", "0.1")
    assert result.exit_code == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1
    assert "robot 'talos' needs the optional extra 'talos'" in lines[0]
    assert "pip install 'stancelab[talos]'" in lines[0]
    assert "Traceback" not in result.output


def test_scene_naming_talos_exits_2_naming_the_field(talos_missing, run_cli, tmp_path) -> None:
    scene = tmp_path / "talos.yaml"
    scene.write_text("name: t\nrobot: talos\ncom: [0, 0, 0.9]\ncontacts:\n"
                     "  - {name: left_foot, type: rectangle, position: [0, 0.1, 0],"
                     " size: [0.2, 0.1], friction: 0.7}\n")
    result = run_cli("check", scene)
    assert result.exit_code == 2
    assert "robot" in result.stderr and "stancelab[talos]" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


def test_robot_listing_marks_talos_not_installed(talos_missing, run_cli) -> None:
    import json

    document = json.loads(run_cli("scenes", "--robots", "--json").stdout)
    rows = {r["name"]: r for r in document["robots"]}
    assert rows["talos"]["mass"] is None
    assert "stancelab[talos]" in rows["talos"]["not_installed"]
    assert abs(rows["g1"]["mass"] - 33.341142) < 1e-9
