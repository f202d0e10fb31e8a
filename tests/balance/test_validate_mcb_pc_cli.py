"""`stancelab validate --controller mcb-pc` end to end: the scene's ground:, --ground, the energy
and tank keys in --json, the energy row in --plot, one-line errors with exit 2."""

from __future__ import annotations

import json

import numpy as np
from typer.testing import CliRunner

from cli.main import app
from scenes.g1_samples import flat_feet_scene
from scenes.save import scene_to_yaml

SCENE = scene_to_yaml(flat_feet_scene(0.02)) + """ground:
  - {contact: left_foot, kind: moving, amplitude: 0.02, period: 0.4, cycles: 1, start: 0.0}
"""


def test_mcb_pc_json_and_plot_from_the_scene_ground(tmp_path):
    """A 0.5 s run on the scene's platform (2 cm up and down in 0.4 s, no tanks): the JSON has
    E and the tanks; the set point went down about half the foot's 2 cm; the plot is a PNG."""
    scene = tmp_path / "platform.yaml"
    scene.write_text(SCENE)
    plot = tmp_path / "run.png"
    result = CliRunner().invoke(app, ["validate", str(scene), "--controller", "mcb-pc",
                                      "--duration", "0.5", "--pc-tanks", "0,0,0", "--json",
                                      "--plot", str(plot)])
    assert result.exit_code == 0, result.output
    document = json.loads(result.stdout)
    pc = document["pc"]
    assert pc["tank_capacity"] == [0.0, 0.0, 0.0]
    assert np.isfinite(document["joint_energy"]) and document["joint_energy"] < 0.0
    assert 0.007 < pc["set_point_offset_max"][2] < 0.012  # about 1 cm = half of 2 cm
    assert pc["guard_steps"] == 0 and pc["polygon_edge_time"] is None
    assert any("mcb-pc" in note for note in document["notes"])
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_bad_ground_and_pc_options_exit_2_with_one_line():
    runner = CliRunner()
    for args in (["--ground", "moving:left_hand:0.02:1"], ["--ground", "compliant:left_foot:1"],
                 ["--pc-tanks", "1,2"], ["--pc-margin", "wide"], ["--pc-tanks", "1,-2,3"],
                 ["--ground", "moving:left_foot:0.02:1", "--controller", "lipm-mpc"],
                 ["--ground", "moving:left_foot:0.02:1", "--state", "estimated"],
                 ["--com-step", "0.02,0,0@0.05"]):
        result = runner.invoke(app, ["validate", "flat_double_support", "--duration", "0.1",
                                     "--controller", "mcb-pc", *args])
        assert result.exit_code == 2, (args, result.output)
        lines = [line for line in result.output.splitlines() if line.strip()]
        assert len(lines) == 1 and "Traceback" not in result.output, result.output
