"""`stancelab check` region options: documented --json keys with real regions, text rows, and
one-line errors (exit 2) for bad values."""

from __future__ import annotations

import json

import numpy as np
import pytest

from feasibility.regions import acceleration_region
from scenes import load_scene_reference
from scenes.to_stance import scene_to_stance
from tests.known_answers import hausdorff


def test_region_keys_and_their_nesting(run_cli):
    """flat-double-support: robust and one-acceleration regions, sections and the torque
    region come back under their keys; the one-acceleration region is the library's at the
    scene's CoM height and the robust region is smaller than the static polygon."""
    result = run_cli("check", "flat_double_support", "--json", "--no-robustness",
                     "--acceleration", "0.5,0,0", "--accel-box", "0.3", "--heights",
                     "0.6:1.0:3", "--zmp", "--torque-limits")
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    for key in ("acceleration_region", "robust_region", "height_region", "zmp_area",
                "torque_region"):
        assert key in doc
    scene = load_scene_reference("flat_double_support")
    expected = acceleration_region(scene_to_stance(scene), (0.5, 0, 0), height=scene.com[2])
    assert doc["acceleration_region"]["height"] == scene.com[2]
    assert hausdorff(np.array(doc["acceleration_region"]["vertices"]), expected.vertices) < 1e-9
    robust = doc["robust_region"]
    assert 0.0 < robust["area"] < doc["support_polygon"]["area"]
    assert len(robust["binding_acceleration"]) == len(robust["vertices"])
    heights = doc["height_region"]
    assert [s["height"] for s in heights["sections"]] == [0.6, 0.8, 1.0]
    assert heights["vertices_error"] is None and len(heights["vertices"]) >= 8
    z = np.array(heights["vertices"])[:, 2]
    assert z.min() == pytest.approx(0.6) and z.max() == pytest.approx(1.0)
    torque = doc["torque_region"]
    assert torque["robot"] == "g1" and len(torque["edges"]) == len(torque["vertices"])
    assert torque["area"] <= torque["static_area"] + 1e-9


def test_text_output_has_a_regions_table(run_cli):
    result = run_cli("check", "lift_box", "--no-robustness", "--accel-box", "0.5")
    assert result.exit_code == 0, result.output
    assert "Regions" in result.stdout and "robust" in result.stdout


@pytest.mark.parametrize(("args", "what"), [
    (("--acceleration", "1,2"), "--acceleration"),
    (("--accel-box", "-1"), "--accel-box"),
    (("--heights", "1.0:0.5"), "--heights"),
    (("--torque-limits", "--torque-fraction", "0"), "--torque-fraction"),
])
def test_bad_region_values_exit_2_with_one_line(run_cli, args, what):
    result = run_cli("check", "flat_double_support", *args)
    assert result.exit_code == 2
    assert what in result.stderr and len(result.stderr.strip().splitlines()) == 1
    assert "Traceback" not in result.output


def test_an_unreachable_posture_leaves_the_static_results(run_cli):
    """hand-on-wall with the CoM 30 cm toward the wall: the G1 cannot reach that posture; the
    torque region is an error line, the static analysis and its exit status stand."""
    result = run_cli("check", "hand_on_wall", "--json", "--no-robustness", "--com",
                     "0.03,-0.3,0.66", "--torque-limits")
    doc = json.loads(result.stdout)
    assert result.exit_code == (0 if doc["feasible"] else 1)
    assert "posture unreachable" in doc["torque_region"]["error"]
    assert "vertices" not in doc["torque_region"]
