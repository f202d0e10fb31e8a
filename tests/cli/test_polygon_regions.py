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


def test_heights_add_the_sections_and_a_3d_view(run_cli, tmp_path):
    """--heights: each section is outlined with its area and the 3-D view names its vertices."""
    path = tmp_path / "heights.svg"
    result = run_cli("polygon", "stairs_with_handrail", "-o", path, "--method", "ray_shooting",
                     "--accel-box", "0.8", "--heights", "0.6:1.0:3")
    assert result.exit_code == 0, result.output
    svg = path.read_text()
    doc = json.loads(run_cli("check", "stairs_with_handrail", "--json", "--no-robustness",
                             "--method", "ray_shooting", "--accel-box", "0.8", "--heights",
                             "0.6:1.0:3").stdout)
    for section in doc["height_region"]["sections"]:
        assert f"section z = {section['height']:.2f} m: {section['area']:.4f}" in svg
    assert f"CoM region over heights: {len(doc['height_region']['vertices'])} vertices" in svg
