"""The scene's ``ground:`` list and validate's ``--ground``: parsing, round trip, errors."""

from __future__ import annotations

import math

import pytest

from feasibility.exceptions import InvalidInputError
from scenes.exceptions import SceneError
from scenes.ground_block import CompliantGround, MovingGround, parse_ground
from scenes.load import scene_from_text
from scenes.save import scene_to_yaml

SCENE = """
name: one-foot-platform
robot: g1
contacts:
  - {name: left_foot, link: left_foot, type: rectangle, position: [0.0, 0.1, 0.0],
     size: [0.17, 0.05], friction: 0.7, pyramid: {kind: inner, edges: 4}}
  - {name: right_foot, link: right_foot, type: rectangle, position: [0.0, -0.1, 0.0],
     size: [0.17, 0.05], friction: 0.7, pyramid: {kind: inner, edges: 4}}
"""


def test_ground_entries_load_and_round_trip():
    text = SCENE + """ground:
  - {contact: left_foot, kind: moving, amplitude: 0.04, period: 1.5}
  - {contact: right_foot, kind: compliant, stiffness: 30000.0, damping: 100.0}
"""
    scene = scene_from_text(text, file="p.yaml")
    assert scene.ground == (MovingGround("left_foot", 0.04, 1.5, 2, 0.5),
                            CompliantGround("right_foot", 30000.0, 100.0))
    again = scene_from_text(scene_to_yaml(scene), file="again.yaml")
    assert again.ground == scene.ground


@pytest.mark.parametrize(("entry", "field", "words"), [
    ("{contact: left_foot, kind: moving, amplitude: 0.04}", "ground[0].period", "required"),
    ("{contact: hand, kind: compliant, stiffness: 1.0, damping: 0.0}", "ground[0].contact",
     "not a contact"),
    ("{contact: left_foot, kind: moving, amplitude: 0.5, period: 1.0}", "ground[0].amplitude",
     "within"),
    ("{contact: left_foot, kind: compliant, stiffness: -3.0, damping: 1.0}",
     "ground[0].stiffness", "must be > 0, got -3"),
    ("{contact: left_foot, kind: sliding, stiffness: 3.0, damping: 1.0}", "kind", "moving"),
])
def test_bad_ground_entries_are_one_line_errors(entry, field, words):
    with pytest.raises(SceneError) as error:
        scene_from_text(SCENE + f"ground:\n  - {entry}\n", file="bad.yaml")
    message = str(error.value)
    assert "\n" not in message and "bad.yaml" in message
    assert field in message and words in message


def test_parse_ground_option():
    assert parse_ground("moving:left_foot:0.04:1.5") == MovingGround("left_foot", 0.04, 1.5)
    assert parse_ground("moving:left_foot:-0.03:2:3:1") == MovingGround("left_foot", -0.03, 2.0,
                                                                         3, 1.0)
    assert parse_ground("compliant:left_foot:3e4:100") == CompliantGround("left_foot", 3e4,
                                                                          100.0)
    for bad, words in (("moving:left_foot:0.04", "expected"), ("flat:left_foot:1:2", "expected"),
                       ("moving:left_foot:x:1", "numbers"), ("moving:left_foot:0.04:0.1",
                                                              ">= 0.2 s"),
                       ("compliant:left_foot:0:1", "stiffness > 0"),
                       ("moving:left_foot:0.04:1:1.5", "whole number"),
                       ("compliant:left_foot:nan:1", "finite")):
        with pytest.raises(InvalidInputError, match=words) as error:
            parse_ground(bad)
        assert "\n" not in str(error.value)


def test_moving_ground_path():
    """d(t) = A (1 - cos(2 pi (t - start) / T)) / 2 for `cycles` periods, its derivative."""
    motion = MovingGround("left_foot", 0.04, 2.0, cycles=2, start=0.5)
    assert motion.displacement(0.4) == (0.0, 0.0)
    d, v = motion.displacement(1.5)
    assert d == pytest.approx(0.04) and v == pytest.approx(0.0, abs=1e-15)
    d, v = motion.displacement(1.0)
    assert d == pytest.approx(0.02) and v == pytest.approx(math.pi * 0.04 / 2.0)
    assert motion.displacement(4.6) == (0.0, 0.0) and motion.end == 4.5
