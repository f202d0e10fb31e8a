"""The API reference builds offline from the docstrings, without a warning, door names included."""

from __future__ import annotations

import subprocess
import sys

from tests.conftest import REPO


def test_api_reference_builds_without_warnings(tmp_path) -> None:
    """docs/build_api.py writes a page per package; stderr stays empty (warnings are errors)."""
    result = subprocess.run([sys.executable, str(REPO / "docs" / "build_api.py"), str(tmp_path)],
                            cwd=REPO, capture_output=True, text=True, timeout=600, check=False)
    assert result.returncode == 0, result.stderr
    assert result.stderr == ""
    scenes = (tmp_path / "scenes.html").read_text()
    assert "analyse" in scenes and "AnalysisOptions" in scenes and "load_scene" in scenes
    feasibility = (tmp_path / "feasibility.html").read_text()
    for name in ("compute_support_polygon", "build_stance_wrench_set", "h_to_v", "v_to_h",
                 "Stance", "RectangleContact"):
        assert name in feasibility, name
    assert "validate_scene" in (tmp_path / "balance.html").read_text()
    assert (tmp_path / "feasibility" / "polyhedra.html").is_file()
