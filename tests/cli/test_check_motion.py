"""`stancelab check` on a scene with a motion: a row per phase, switch warnings, exit status."""

from __future__ import annotations

import json

from scenes.library import library_path
from tests.g1_feet import g1_feet

LIFT = g1_feet() + """\
motion:
  duration: 4.0
  com:
    waypoints: [{t: 1.0, offset: [0, -0.1, 0]}]
  contacts:
    - {t: 2.0, contact: right_foot, action: break}
    - {t: 3.0, contact: right_foot, action: make}
"""


def test_the_library_lift_has_three_feasible_phases(run_cli) -> None:
    """motion-lift-foot: three phases, every one and every switch feasible, exit 0;
    the text has the phase table, the JSON the same phases."""
    text = run_cli("check", "motion-lift-foot", "--no-robustness")
    assert text.exit_code == 0, text.stdout
    assert "motion phases" in text.stdout and "warning" not in text.stdout
    assert "break right_foot" in text.stdout
    document = json.loads(run_cli("check", "motion-lift-foot", "--json",
                                  "--no-robustness").stdout)
    phases = document["motion"]["phases"]
    assert [(p["start"], p["end"], p["verdict"]) for p in phases] == [
        (0.0, 2.5, "feasible"), (2.5, 3.65, "feasible"), (3.65, 6.0, "feasible")]
    assert phases[1]["contacts"] == ["left_foot", "right_hand"]
    assert document["motion"]["feasible"] is True
    assert library_path("motion-kneel").exists()


def test_a_switch_outside_the_support_region_warns_and_exits_1(run_cli, tmp_path) -> None:
    """The CoM goes to the middle (y = 0) and the right foot breaks there: the left foot alone
    cannot hold it. One warning for the phase, one for each switch, exit 1."""
    path = tmp_path / "lift.yaml"
    path.write_text(LIFT)
    result = run_cli("check", path, "--no-robustness")
    assert result.exit_code == 1
    warnings = [line for line in result.stdout.splitlines() if line.startswith("warning:")]
    assert len(warnings) == 3, result.stdout
    assert warnings[0].startswith("warning: phase 2 (break right_foot, 2.5-3.25 s): the CoM set "
                                  "point does not balance from t = 2.50 s on")
    assert warnings[1].startswith("warning: transition at t = 2.5 s (break right_foot): the CoM")
    document = json.loads(run_cli("check", path, "--json", "--no-robustness").stdout)
    switch = document["motion"]["transitions"][0]
    assert (switch["before"], switch["after"], switch["feasible"]) == ("feasible", "infeasible",
                                                                       False)
    assert switch["com"][1] == 0.0


def test_a_malformed_event_is_one_line_and_exit_2(run_cli, tmp_path) -> None:
    """An event naming no contact of the scene: one line on stderr, exit 2."""
    path = tmp_path / "bad.yaml"
    path.write_text(LIFT.replace("contact: right_foot, action: make",
                                 "contact: right_hand, action: make"))
    result = run_cli("check", path)
    assert result.exit_code == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1
    assert "motion.contacts[1].contact: 'right_hand' is not a contact of the scene" in lines[0]


def test_the_sinusoid_is_checked_at_its_crests() -> None:
    """motion-com-sinusoid (6.3.3): one phase, 400 set points over 20 s; the smallest margin is
    at a crest (|y| = 6 cm) to the polygon's side, which with f_min on the far foot lies at
    y = 0.125 - 0.2 f_min / (m g) (closed form: the near foot's outer edge carries m g - f_min,
    the far foot's inner edge f_min)."""
    from scenes import load_library_scene
    from scenes.motion_check import check_motion

    scene = load_library_scene("motion-com-sinusoid")
    (phase,) = check_motion(scene).phases
    assert phase.verdict.value == "feasible" and phase.samples == 400
    side = 0.125 - 0.2 * 22.0 / (scene.mass * 9.81)
    assert abs(phase.margin - (side - 0.06)) < 5e-4
    assert 5.0 < phase.worst_time < 15.0  # within the envelope's hold


def test_the_phases_use_the_soles_check_evaluates(run_cli) -> None:
    """--soles robot clips the sinusoid's rectangles to the G1's soles (the same here) and the
    phases are checked on them: the same single feasible phase."""
    document = json.loads(run_cli("check", "motion-com-sinusoid", "--soles", "robot", "--json",
                                  "--no-robustness").stdout)
    assert document["motion"]["feasible"] is True
    assert [p["verdict"] for p in document["motion"]["phases"]] == ["feasible"]
