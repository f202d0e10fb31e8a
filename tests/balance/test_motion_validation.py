"""Motions in MuJoCo on the G1: contact transitions (thesis 6.7.3, Fig. 6.19) and 7.3.2 E3.

Two library scenes run once each (module fixtures, 6 s and 9 s simulated): the right foot lifted
and put back with a hand on a wall, and E3's sequence (hand placed, foot lifted, knee placed,
hand released).
"""

from __future__ import annotations

import numpy as np
import pytest

from balance.motion_metrics import TORQUE_STEP_LIMIT
from balance.validate import Outcome, validate_scene
from scenes import load_library_scene


@pytest.fixture(scope="module")
def lift():
    return validate_scene(load_library_scene("motion-lift-foot"))


@pytest.fixture(scope="module")
def kneel():
    return validate_scene(load_library_scene("motion-kneel"))


def _normals(report, which: str = "measured") -> np.ndarray:
    """(T, psi_sup) normal force [N] on each support."""
    tr = report.trajectory
    n = len(tr.support_names)
    wrench = tr.measured if which == "measured" else tr.commanded[:, :n]
    return np.einsum("tkj,kj->tk", wrench[..., :3], tr.normals)


def _window(report, start: float, end: float) -> np.ndarray:
    time = report.trajectory.time
    return (time >= start) & (time < end)


def test_the_g1_lifts_its_right_foot_and_puts_it_back(lift) -> None:
    """PASSED with every phase passed: the foot rises more than 4 cm (set point 5 cm), lands
    within 1 cm of where it stood, and carries more than its f_min (22 N) again; the left foot
    carries the robot alone meanwhile (more than 85 % of the weight)."""
    assert lift.outcome is Outcome.PASSED, lift.notes
    assert [p.phase.name for p in lift.phases] == ["initial", "break right_foot",
                                                  "make right_foot"]
    assert all(p.passed for p in lift.phases)
    tr = lift.trajectory
    right = tr.support_names.index("right_foot")
    lifted = _window(lift, 2.8, 3.2)  # the break ends at 2.75 s, the make starts at 3.4 s
    assert tr.frame_positions[lifted, right, 2].max() > 0.04
    assert np.linalg.norm(tr.frame_positions[-1, right] - tr.frame_positions[0, right]) < 0.01
    normals = _normals(lift)
    weight = lift.mass_simulated * 9.81
    assert normals[lifted, right].max() < 1.0  # in the air
    assert normals[lifted, tr.support_names.index("left_foot")].min() > 0.85 * weight
    assert normals[_window(lift, 5.5, 6.0), right].min() > 22.0


def test_the_torque_change_per_step_stays_under_the_threshold(lift, kneel) -> None:
    """No jumps (V7): in every phase of both runs, through every make and break, the largest
    per-step (1 ms) joint-torque change stays under TORQUE_STEP_LIMIT (docs/scene-format.md)."""
    for report in (lift, kneel):
        steps = [p.torque_step_max for p in report.phases]
        assert max(steps) < TORQUE_STEP_LIMIT, (report.scene, steps)
    # the transitions themselves are smooth to well under that: the lift's largest step
    assert max(p.torque_step_max for p in lift.phases) < 1.0


def test_e3_the_knee_replaces_the_foot_and_the_hand_returns_to_fmin(kneel) -> None:
    """7.3.2 E3 on the G1: every phase passes; once the knee is a support (its make ends at
    5.75 s), the hand's force returns to its f_min (9 N) within 2 N (commanded, and measured in
    the last 0.5 s before it is released at 7.5 s), the knee carries more than 10 % of the
    weight, and the left foot is unloaded (thesis: 810 -> 705 N on TORO)."""
    assert kneel.outcome is Outcome.PASSED, kneel.notes
    assert all(p.passed for p in kneel.phases), [p.to_dict() for p in kneel.phases]
    names = kneel.trajectory.support_names
    hand, knee, left = (names.index(n) for n in ("right_hand", "right_knee", "left_foot"))
    weight = kneel.mass_simulated * 9.81
    fmin = kneel.fmin["right_hand"]
    knee_on = _window(kneel, 6.0, 7.5)
    commanded, measured = _normals(kneel, "commanded"), _normals(kneel)
    assert np.abs(commanded[knee_on, hand] - fmin).max() < 2.0
    assert abs(measured[_window(kneel, 7.0, 7.5), hand].mean() - fmin) < 2.0
    assert measured[knee_on, knee].min() > 0.1 * weight
    before = measured[_window(kneel, 4.0, 5.0), left].mean()  # left foot and hand alone
    assert measured[knee_on, left].mean() < 0.8 * before
    assert kneel.phases[-1].phase.contacts == ("left_foot", "right_knee")
    assert kneel.phases[-1].min_normal_force["right_knee"] > kneel.fmin["right_knee"]


def test_validate_json_has_a_row_per_phase(kneel) -> None:
    """`validate --json` gets phases: [{start, end, contacts, passed, com_error_max,
    min_normal_force, ...}], one per contact set, in time order."""
    rows = kneel.to_dict()["phases"]
    assert [r["name"] for r in rows] == ["initial", "make right_hand", "break right_foot",
                                        "make right_knee", "break right_hand"]
    assert [r["start"] for r in rows] == pytest.approx([0.0, 1.25, 3.1, 5.25, 8.0])
    assert rows[-1]["end"] == 9.0
    for row in rows:
        assert row["passed"] is True
        assert set(row["min_normal_force"]) == set(row["contacts"])
        assert 0.0 <= row["com_error_max"] < 0.03


def test_the_plot_marks_phases_and_transitions(lift) -> None:
    """validate --plot on a motion: the phases' names on the top row at their starts, a dotted
    line at each start on every row, the transitions shaded and in each legend."""
    from cli.figures.trajectory_plots import trajectory_figure
    from cli.motion_output import motion_spans

    scene = load_library_scene("motion-lift-foot")
    spans = motion_spans(scene, lift.phases)
    assert spans["transitions"] == [(2.0, 2.75, "break right_foot"),
                                    (3.4, 4.15, "make right_foot")]
    figure = trajectory_figure(lift.trajectory, **spans)
    top = figure.axes[0]
    assert [(t.get_text(), t.xy[0]) for t in top.texts] == [
        ("initial", 0.0), ("break right_foot", 2.5), ("make right_foot", 3.65)]
    for axis in figure.axes:
        starts = sorted(line.get_xdata()[0] for line in axis.get_lines()
                        if line.get_linestyle() == ":")
        assert starts == pytest.approx([0.0, 2.5, 3.65])
        assert "contact transition (6.7.3)" in [t.get_text()
                                                for t in axis.get_legend().get_texts()]


def test_the_procedure_is_what_removes_the_torque_jump() -> None:
    """The same break and make of the right foot (CoM over the left foot), once with the 6.7.3
    ramps (0.25 s each) and once switched at once (all durations 0): switched at once, the
    torques jump by more than TORQUE_STEP_LIMIT in one 1 ms step; with the ramps the largest
    step is under a twentieth of that jump."""
    from scenes import scene_from_text
    from tests.g1_feet import g1_feet

    steps = {}
    for ramp in (0.0, 0.25):
        durations = f"{{press: {ramp}, weight: {ramp}, load: {ramp}}}"
        text = g1_feet("[0.035, 0.1, 0.66]") + f"""\
motion:
  duration: 2.5
  contacts:
    - {{t: 0.5, contact: right_foot, action: break, durations: {durations}}}
    - {{t: 1.5, contact: right_foot, action: make, durations: {durations}}}
"""
        report = validate_scene(scene_from_text(text, file="switch.yaml"))
        assert report.passed, report.notes
        steps[ramp] = max(p.torque_step_max for p in report.phases)
    assert steps[0.0] > TORQUE_STEP_LIMIT
    assert steps[0.25] < steps[0.0] / 20.0
