"""`stancelab check`, a report's job and the web app run one analysis: identical numbers.

The scene is flat double support with the CoM moved to just inside, on and just beyond the front
edge of the polygon (x = 0.1 m), where a second verdict rule would disagree first.
"""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from cli.json_output import evaluation_to_json
from cli.main import app
from cli.report.scene_job import JobSettings, SceneJob, run_scene_job
from scenes import load_library_scene
from web.live_analysis import LiveAnalyzer

ENV = {"COLUMNS": "80", "NO_COLOR": "1", "TERM": "dumb"}


def _without_timings(document: dict) -> dict:
    return {k: v for k, v in document.items() if k != "timings"}


@pytest.mark.parametrize("com_x", [0.1 - 1e-4, 0.1, 0.1 + 1e-4])
def test_check_report_and_web_give_one_analysis(tmp_path, com_x: float) -> None:
    """One scene through the three front ends: the same verdict, margins and polygon."""
    scene = load_library_scene("flat-double-support").with_com((com_x, 0.0, 0.7))
    path = tmp_path / "edge.yaml"
    from scenes import save_scene

    save_scene(scene, path)
    result = CliRunner().invoke(app, ["check", str(path), "--json", "--no-robustness",
                                      "--method", "ray_shooting"], env=ENV)
    assert result.exit_code in (0, 1), result.stderr
    from_check = _without_timings(json.loads(result.stdout))

    settings = JobSettings(method="ray_shooting", robustness=False, posture_image=False)
    record = run_scene_job(SceneJob("edge", str(path), {}, scene, settings)).record
    from_report = _without_timings(json.loads(json.dumps(record["check"])))

    live = LiveAnalyzer(method="ray_shooting").analyse(scene)
    from_web = _without_timings(json.loads(json.dumps(evaluation_to_json(live.evaluation))))

    assert from_check["scene"] == "flat-double-support"
    assert from_check == from_report == from_web
    assert live.verdict.value == from_check["verdict"]
    assert live.margin.distance == pytest.approx(from_check["com_margin"], abs=1e-6)
    assert from_check["com_margin"] == pytest.approx(0.1 - com_x, abs=1e-9)
