"""The scene's `motion:` block: read, saved, phases, set points; bad entries are one line."""

from __future__ import annotations

import math

import numpy as np
import pytest

from scenes import SceneError, load_scene, save_scene, scene_json_schema
from scenes.motion_check import check_motion
from scenes.motion_phases import free_windows, load_factor, phases
from tests.g1_feet import g1_feet

FEET = g1_feet() + """\
loads:
  - {name: box, point: [0.3, 0.0, 0.8], wrench: [0, 0, -20, 0, 0, 0]}
"""

MOTION = FEET + """\
motion:
  duration: 6.0
  com:
    waypoints: [{t: 1.0, offset: [0, 0, 0]}, {t: 5.0, offset: [0, -0.2, 0]}]
    interpolation: linear
  interactions:
    - name: right_foot
      waypoints: [{t: 3.0, offset: [0, 0, 0.05]}]
  contacts:
    - {t: 2.0, contact: right_foot, action: break, durations: {press: 0.1, weight: 0.2, load: 0.3}}
    - {t: 4.0, contact: right_foot, action: make}
  loads:
    - {t: 0.5, load: box, action: attach, ramp: 1.0}
  pushes:
    - {body: pelvis, start: 1.0, duration: 0.1, force: [10, 0, 0]}
"""


def _scene(tmp_path, text: str, name: str = "m.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return load_scene(path)


def test_the_block_round_trips_and_is_in_the_schema(tmp_path) -> None:
    """Every key is read as written and survives save -> load; the schema has the block."""
    scene = _scene(tmp_path, MOTION)
    motion = scene.motion
    assert motion.duration == 6.0
    assert motion.contacts[0].durations.load == 0.3
    assert motion.contacts[0].switch_time == pytest.approx(2.5)  # after load + weight
    assert motion.contacts[1].switch_time == pytest.approx(4.25)  # after the default press
    assert motion.pushes[0].force == (10.0, 0.0, 0.0)
    assert load_scene(save_scene(scene, tmp_path / "out.yaml")) == scene
    schema = scene_json_schema()
    assert "motion" in schema["properties"]
    assert "ContactEventModel" in schema["$defs"]


def test_phases_split_at_the_contact_switches(tmp_path) -> None:
    """Three phases: both feet, the left foot alone from the break's switch, both again."""
    scene = _scene(tmp_path, MOTION)
    got = [(p.start, p.end, p.contacts, p.name) for p in phases(scene)]
    assert got == [(0.0, 2.5, ("left_foot", "right_foot"), "initial"),
                   (2.5, 4.25, ("left_foot",), "break right_foot"),
                   (4.25, 6.0, ("left_foot", "right_foot"), "make right_foot")]
    assert free_windows(scene, "right_foot") == [(2.6, 4.0, True)]
    assert load_factor(scene, "box", 0.0) == 0.0  # first event attach: absent at first
    assert load_factor(scene, "box", 1.0) == pytest.approx(0.5)
    assert load_factor(scene, "box", 2.0) == 1.0


def test_check_evaluates_each_phase_and_warns_at_an_infeasible_switch(tmp_path) -> None:
    """The CoM moves from above the left foot (y = 0.1) to y = -0.1 by 5 s: feasible on both
    feet, then on the left foot alone until it leaves the foot (|y - 0.1| > 2.5 cm)."""
    report = check_motion(_scene(tmp_path, MOTION))
    verdicts = [p.verdict.value for p in report.phases]
    assert verdicts[0] == "feasible"
    # the CoM passes y = 0.075 (the left sole's inner edge) at t = 1 + 4 * 0.025 / 0.2 = 1.5 s;
    # the box (20 N at x = 0.3) pushes the required CoP forward, so the single foot fails
    assert verdicts[1] == "infeasible"
    assert verdicts[2] == "feasible"
    assert report.phases[1].first_infeasible == pytest.approx(2.5)
    # at the switch (2.5 s) the CoM set point is y = 0.1 - 0.2 * 1.5 / 4 = 0.025
    first = report.transitions[0]
    assert first.com[1] == pytest.approx(0.025)
    assert (first.before.value, first.after.value) == ("feasible", "infeasible")
    assert any("transition at t = 2.5 s (break right_foot)" in w for w in report.warnings)
    assert not report.feasible


def test_a_feasible_lift_has_no_warning(tmp_path) -> None:
    """CoM kept over the left foot's centre (x 3.5 cm, y 0.1): every phase and switch holds."""
    feet = FEET.split("loads:")[0]
    text = feet.replace("com: [0.0, 0.1, 0.66]", "com: [0.035, 0.1, 0.66]") + """\
motion:
  duration: 3.0
  contacts:
    - {t: 0.5, contact: right_foot, action: break}
    - {t: 1.5, contact: right_foot, action: make}
"""
    report = check_motion(_scene(tmp_path, text))
    assert report.feasible and not report.warnings
    assert [len(p.phase.contacts) for p in report.phases] == [2, 1, 2]
    # on the left foot alone the polygon is its sole: the CoM is 2.5 cm from the side edges
    assert report.phases[1].margin == pytest.approx(0.025, abs=1e-3)


BAD = [
    ("contacts:\n    - {t: 1.0, contact: left_hand, action: break}",
     "motion.contacts[0].contact: 'left_hand' is not a contact of the scene"),
    ("contacts:\n    - {t: 1.0, contact: right_foot, action: break}\n"
     "    - {t: 1.2, contact: right_foot, action: make}",
     "motion.contacts[1].t: the make of 'right_foot' at 1.2 s overlaps its break"),
    ("contacts:\n    - {t: 2.0, contact: right_foot, action: break}\n"
     "    - {t: 1.0, contact: left_foot, action: break}",
     "motion.contacts[1].t: events must be in time order"),
    ("contacts:\n    - {t: 5.5, contact: right_foot, action: break}",
     "motion.contacts[0].t: the transition ends at 6.25 s, beyond the motion's duration (6 s)"),
    ("contacts:\n    - {t: 1.0, contact: left_foot, action: break}\n"
     "    - {t: 3.0, contact: right_foot, action: break}",
     "motion.contacts: no support is left from 3.5 s to 6 s (break right_foot)"),
    ("contacts:\n    - {t: 1.0, contact: right_foot, action: break}\n"
     "    - {t: 3.0, contact: right_foot, action: break}",
     "motion.contacts[1].action: 'right_foot' is already broken (motion.contacts[0])"),
    ("com:\n    waypoints: [{t: 2.0, offset: [0, 0, 0]}, {t: 1.0, offset: [0, 0, 0]}]",
     "motion.com.waypoints[1].t: must be after the waypoint before it (2 s), got 1"),
    ("com:\n    waypoints: [{t: 7.0, offset: [0, 0, 0]}]",
     "motion.com.waypoints[0].t: is 7 s, beyond the motion's duration (6 s)"),
    ("com:\n    sinusoid: {axis: [0, 1, 0], amplitude: 0.05, frequency: 0.3, hold: 6.0, "
     "ramp_up: 1.0}", "motion.com.sinusoid: ends at 7 s, beyond the motion's duration"),
    ("com:\n    waypoints: [{t: 1.0, offset: [0, 0, 0], position: [0, 0, 0.6]}]",
     "motion.com.waypoints[0]: give position or offset, not both"),
    ("loads:\n    - {t: 1.0, load: crate, action: attach}",
     "motion.loads[0].load: 'crate' is not a load of the scene (box)"),
    ("interactions:\n    - {name: right_foot, waypoints: [{t: 1.0, offset: [0, 0, 0.1]}]}",
     "motion.interactions[0].waypoints[0].t: 1 s: 'right_foot' is a support then"),
    ("base:\n    waypoints: [{t: 1.0}]",
     "motion.base.waypoints[0].rpy: is required for a base waypoint"),
    ("pushes:\n    - {body: pelvis, start: 6.0, duration: 0.1, force: [1, 0, 0]}",
     "motion.pushes[0].start: is 6 s, at or after the end of the motion"),
    ("contacts:\n    - {t: 1.0, contact: right_foot, action: dance}",
     "motion.contacts[0].action: must be one of 'make' or 'break', got 'dance'"),
]


@pytest.mark.parametrize(("entry", "message"), BAD, ids=[m.split(":")[0] + str(k)
                                                         for k, (_, m) in enumerate(BAD)])
def test_malformed_entries_are_one_line_naming_the_field(tmp_path, entry, message) -> None:
    """Each malformed entry gives a SceneError naming the file, the field and the problem."""
    text = FEET + f"motion:\n  duration: 6.0\n  {entry}\n"
    with pytest.raises(SceneError) as info:
        _scene(tmp_path, text, "bad.yaml")
    line = str(info.value)
    assert "\n" not in line
    assert "bad.yaml" in line
    assert message in line, line


def test_a_sinusoid_set_point_and_its_derivatives(tmp_path) -> None:
    """6.3.3: y_d = 0.06 sin(2 pi t / 3) in the hold; velocity and acceleration by finite
    differences agree to 1e-6 (ramp, hold and ramp)."""
    from scenes.motion_phases import com_path

    text = FEET.replace("com: [0.0, 0.1, 0.66]", "com: [0.0, 0.0, 0.66]") + """\
motion:
  duration: 20.0
  com:
    sinusoid: {axis: [0, 2, 0], amplitude: 0.06, frequency: 0.3333333333333333, ramp_up: 5.0,
               hold: 10.0, ramp_down: 5.0}
"""
    path = com_path(_scene(tmp_path, text))
    at = path.at(5.0 + 0.75)  # a quarter period into the hold: the crest
    assert at.position[1] == pytest.approx(0.06 * math.sin(2 * math.pi * 5.75 / 3))
    assert path.at(20.0).position[1] == pytest.approx(0.0, abs=1e-12)
    for t in (2.3, 9.1, 17.6):
        h = 1e-5
        fd_v = (path.at(t + h).position - path.at(t - h).position) / (2 * h)
        fd_a = (path.at(t + h).velocity - path.at(t - h).velocity) / (2 * h)
        np.testing.assert_allclose(path.at(t).velocity, fd_v, atol=1e-6)
        np.testing.assert_allclose(path.at(t).acceleration, fd_a, atol=1e-5)
