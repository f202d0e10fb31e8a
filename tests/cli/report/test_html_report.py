"""The HTML pages: escaped values, one row per scene, sort keys, links to pages and figures."""

from __future__ import annotations

from cli.report.html_report import index_page, scene_page
from cli.report.tables import summarise

RECORD = {"id": "x1", "file": "a<b>.yaml", "scene": "<script>alert(1)</script>",
          "parameters": {"friction": 0.5}, "status": "ok", "error": None,
          "check": {"verdict": "feasible", "expect": None, "method": "slice", "mass": 30.0,
                    "com": [0, 0, 0.7], "com_margin": -0.0125, "wrench_margin": 12.0,
                    "robustness": None, "robustness_status": "unbounded",
                    "support_polygon": {"area": 0.05, "vertices": [[0, 0]]}, "cwc": {"facets": 7},
                    "contacts": []},
          "validation": None, "validation_error": "posture unreachable", "agreement": None,
          "notes": ["n1"], "seconds": 2.0, "figures": {"polygon": "figures/x1-polygon.svg"}}


def test_index_escapes_and_sorts_numbers():
    """The scene name is escaped, the row links to its page, numbers carry numeric sort keys."""
    page = index_page([RECORD], summarise([RECORD]), title="T & U")
    assert "<script>alert(1)</script>" not in page
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in page
    assert 'href="scenes/x1.html"' in page
    assert 'data-sort="-0.0125">-0.013</td>' in page
    assert "<title>T &amp; U</title>" in page
    assert page.count("<tr>") == 2  # the header row and one scene


def test_scene_page_shows_figures_error_and_notes():
    """The page links its figure from ../figures, shows the validation error and the notes."""
    page = scene_page(RECORD)
    assert '<img src="../figures/x1-polygon.svg" alt="polygon">' in page
    assert '<p class="error">posture unreachable</p>' in page
    assert "<li>n1</li>" in page and "a&lt;b&gt;.yaml" in page


def test_a_motion_gets_a_row_per_phase():
    """A scene with a motion: the page has the phase table, the check's verdict and the run's
    result in each row, and the switch warnings."""
    from cli.report.scene_job import JobSettings, SceneJob, run_scene_job
    from scenes import load_library_scene

    scene = load_library_scene("motion-lift-foot")
    record = run_scene_job(SceneJob("m", "m.yaml", {}, scene, JobSettings(
        robustness=False, posture_image=False))).record
    phases = record["check"]["motion"]["phases"]
    assert [p["contacts"] for p in phases] == [["left_foot", "right_foot", "right_hand"],
                                               ["left_foot", "right_hand"],
                                               ["left_foot", "right_foot", "right_hand"]]
    row = {"index": 1, "passed": False, "com_error_max": 0.012,
           "min_normal_force": {"left_foot": 290.0}}
    record["validation"] = {"outcome": "fell", "passed": False, "phases": [row]}
    record["check"]["motion"]["warnings"] = ["transition at t = 2.5 s <x>"]
    page = scene_page(record)
    assert "<h2>Motion phases</h2>" in page
    assert page.count("<tr>") >= 4  # the header and three phases
    assert '<td class="text">break right_foot</td>' in page
    assert '<td class="text">FAILED</td><td class="text">1.20</td>' in page
    assert "<li>transition at t = 2.5 s &lt;x&gt;</li>" in page
