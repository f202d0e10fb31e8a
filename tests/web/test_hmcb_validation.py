"""The web app's HMCB choice: the validation runs the chosen hierarchy and its metrics name the
task residuals (the panel's dropdowns list every controller and preset)."""

from __future__ import annotations

from balance.control.hmcb_tasks import HIERARCHIES
from balance.controller_names import CONTROLLERS, HIERARCHY_NAMES
from scenes import load_library_scene
from web.panels.validation_panel import report_markdown
from web.robot_actions import run_validation


def test_the_presets_offered_are_the_controllers():
    """The panel offers hmcb and every Table 7.2 preset (the names the controller knows)."""
    assert "hmcb" in CONTROLLERS
    assert set(HIERARCHY_NAMES) == set(HIERARCHIES)


def test_hmcb_validation_reports_its_hierarchy_and_residuals():
    """0.1 s of knees-confined-space under 'int-over-com': the note names it, the Markdown
    lists each task's level and residual."""
    fractions: list[float] = []
    report = run_validation(load_library_scene("knees_confined_space"), duration=0.1,
                            progress=fractions.append, controller="hmcb",
                            hierarchy="int-over-com")
    assert any("hierarchy int-over-com" in note for note in report.notes)
    text = report_markdown(report)
    assert "**Task com** (level 2): max residual" in text
    assert "**Task posture** (level 3)" in text
    assert fractions[-1] == 1.0
