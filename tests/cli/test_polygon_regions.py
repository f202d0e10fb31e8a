"""`stancelab polygon -o` with region options draws the nested regions with their areas."""

from __future__ import annotations

import json


def test_polygon_figure_outlines_the_regions(run_cli, tmp_path):
    """The SVG carries each region's legend entry with the area `check --json` reports."""
    path = tmp_path / "regions.svg"
    result = run_cli("polygon", "hand_on_wall", "-o", path, "--accel-box", "0.5",
                     "--torque-limits", "--torque-fraction", "0.5")
    assert result.exit_code == 0, result.output
    svg = path.read_text()
    doc = json.loads(run_cli("check", "hand_on_wall", "--json", "--no-robustness",
                             "--accel-box", "0.5", "--torque-limits", "--torque-fraction",
                             "0.5").stdout)
    for key, label in (("robust_region", "robust"), ("torque_region", "torque-limited")):
        assert f"{label}" in svg
        assert f"{doc[key]['area']:.4f}" in svg
    assert "wrist_yaw" in svg  # the torque-limited edges name their joints
