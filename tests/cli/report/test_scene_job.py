"""A job never raises: failures of the analysis or of the code become failed records."""

from __future__ import annotations

import pytest

import scenes.evaluation
from cli.report.scene_job import JobSettings, SceneJob, run_scene_job
from scenes import load_library_scene
from scenes.exceptions import SceneEvaluationError

SETTINGS = JobSettings(robustness=False, posture_image=False)


@pytest.fixture
def job() -> SceneJob:
    return SceneJob("toe", "toe.yaml", {"friction": 0.5}, load_library_scene("toe-off"), SETTINGS)


@pytest.mark.parametrize(("error", "message"), [
    (SceneEvaluationError("toe.yaml", "degenerate"),
     "toe.yaml: cannot evaluate the scene: degenerate"),
    (RuntimeError("boom\nsecond line"), "internal error: RuntimeError: boom second line"),
])
def test_failures_become_failed_records(monkeypatch, job, error, message):
    """Our error keeps its one line; an unexpected one is named as internal, on one line."""
    def fail(*args, **kwargs):
        raise error

    monkeypatch.setattr(scenes.evaluation, "analyse", fail)
    outcome = run_scene_job(job)
    assert outcome.record["status"] == "failed" and outcome.record["error"] == message
    assert outcome.record["scene"] == "toe-off"
    assert outcome.record["parameters"] == {"friction": 0.5}
    assert outcome.figures == {}


def test_a_good_job_has_the_check_document_and_the_figure(job):
    """toe-off: status ok, the check verdict feasible, a top-view SVG, no simulation asked."""
    outcome = run_scene_job(job)
    assert outcome.record["status"] == "ok" and outcome.record["error"] is None
    assert outcome.record["check"]["verdict"] == "feasible"
    assert outcome.record["validation"] is None and outcome.record["agreement"] is None
    assert outcome.figures["polygon.svg"].startswith(b"<?xml")


def test_settings_are_checked():
    """A bad method or duration is refused when the settings are made."""
    with pytest.raises(ValueError, match="method must be one of slice, ray_shooting, lp, got 'x'"):
        JobSettings(method="x")
    with pytest.raises(ValueError, match=r"duration must be > 0 s, got 0.0"):
        JobSettings(duration=0.0)


def test_report_validates_with_the_chosen_controller():
    """`report --validate --controller X`: an unknown controller is refused when the settings
    are made; li-mpc-reduced runs the validation of a feet-only scene (its note in the record)."""
    with pytest.raises(ValueError, match=r"--controller must be one of mcb, mcb\+, mcb-pc, "
                                         r"mcb-act, hmcb, li-mpc"):
        JobSettings(controller="xyz")
    settings = JobSettings(robustness=False, posture_image=False, validate=True, duration=0.2,
                           controller="li-mpc-reduced")
    scene = load_library_scene("flat_double_support")
    outcome = run_scene_job(SceneJob("flat", "flat.yaml", {}, scene, settings))
    assert outcome.record["status"] == "ok", outcome.record
    assert "controller li-mpc-reduced (thesis 8.2)" in outcome.record["validation"]["notes"]


def test_regions_add_their_keys_and_figure():
    """--regions: the record's check has robust_region and torque_region, and regions.svg."""
    scene = load_library_scene("flat_double_support")
    settings = JobSettings(robustness=False, posture_image=False, regions=True)
    outcome = run_scene_job(SceneJob("flat", "flat_double_support", {}, scene, settings))
    assert outcome.record["status"] == "ok", outcome.record["error"]
    check = outcome.record["check"]
    assert check["robust_region"]["area"] < check["support_polygon"]["area"]
    assert check["torque_region"]["robot"] == "g1"
    assert b"<svg" in outcome.figures["regions.svg"]
