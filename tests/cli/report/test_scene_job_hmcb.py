"""`report --validate --controller hmcb --hierarchy NAME`: the record and the scene page carry
the HMCB's task residuals; a hierarchy without hmcb is refused when the settings are made."""

from __future__ import annotations

import pytest

from cli.report.html_report import scene_page
from cli.report.scene_job import JobSettings, SceneJob, run_scene_job
from scenes import load_library_scene


def test_hmcb_validation_record_and_page_show_the_task_residuals():
    """knees-confined-space, 0.2 s under 'com-over-int': the note names the hierarchy, the
    record has each task's level and residual, the page a residuals table with those rows."""
    settings = JobSettings(robustness=False, posture_image=False, validate=True, duration=0.2,
                           controller="hmcb", hierarchy="com-over-int")
    scene = load_library_scene("knees_confined_space")
    outcome = run_scene_job(SceneJob("knees", "knees.yaml", {}, scene, settings))
    validation = outcome.record["validation"]
    assert outcome.record["status"] == "ok", outcome.record
    assert any("hierarchy com-over-int: support > com > posture" in n
               for n in validation["notes"])
    residuals = validation["task_residuals"]
    assert [residuals[t]["level"] for t in ("com", "posture")] == [2, 3]
    page = scene_page(outcome.record)
    assert "Task residuals (HMCB)" in page
    assert "<td class=\"text\">com</td><td class=\"text\">2</td>" in page


@pytest.mark.parametrize(("controller", "hierarchy"), [("mcb", "confined"), ("hmcb", "nope")])
def test_a_bad_hierarchy_is_refused(controller, hierarchy):
    """--hierarchy with another controller, or an unknown preset: one line."""
    with pytest.raises(ValueError, match="--hierarchy needs --controller hmcb and one of "
                                         "confined, com-over-int, int-over-com, mcb-equivalent"):
        JobSettings(controller=controller, hierarchy=hierarchy)
