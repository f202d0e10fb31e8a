"""Cross-field rules: the polygon test and the rules that guard scenes built in code."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from scenes import SceneError, scene_from_text
from scenes.checks import polygon_problem

SQUARE = [[0, 0], [1, 0], [1, 1], [0, 1]]


def test_convex_ccw_polygons_pass():
    """A ccw square, a triangle and a regular 12-gon have no problem."""
    angles = np.linspace(0, 2 * np.pi, 12, endpoint=False)
    assert polygon_problem(SQUARE) is None
    assert polygon_problem([[0, 0], [1, 0], [0, 1]]) is None
    assert polygon_problem(np.column_stack([np.cos(angles), np.sin(angles)])) is None


@pytest.mark.parametrize(("vertices", "problem"), [
    (SQUARE[::-1], "vertices must be counter-clockwise seen from the contact normal, got "
                   "clockwise"),
    ([[0, 0], [1, 0], [0.5, 0.2], [1, 1], [0, 1]], "polygon is not convex: vertex 2 turns right"),
    ([[0, 0], [1, 0], [1, 0], [0, 1]], "vertex 2 repeats the one before it"),
    ([[0, 0], [0.5, 0], [1, 0], [0, 1]], "polygon is not convex: vertex 1 is collinear with its "
                                         "neighbours"),
    ([[0, 0], [1, 0]], "a polygon needs at least 3 vertices, got 2"),
])
def test_bad_polygons_are_named(vertices, problem):
    """Clockwise, reflex, repeated and collinear vertices each give their own message."""
    assert polygon_problem(vertices) == problem


def test_rules_also_guard_scenes_built_in_code():
    """dataclasses.replace with fmax < fmin raises at construction, naming `<scene>`."""
    scene = scene_from_text("name: s\nmass: 10\ncontacts:\n  - {name: p, type: point, "
                            "position: [0, 0, 0], friction: 0.5, fmin: 30}\n")
    bad = dataclasses.replace(scene.contacts[0], fmax=10.0)
    with pytest.raises(SceneError) as info:
        dataclasses.replace(scene, contacts=(bad,), file="<scene>")
    assert str(info.value) == "<scene>: contacts[0].fmax: must be >= fmin (30 N), got 10"


def test_with_com_validates_the_new_com():
    """Scene.with_com checks the CoM has 3 finite entries."""
    scene = scene_from_text("name: s\nmass: 10\ncontacts:\n  - {name: p, type: point, "
                            "position: [0, 0, 0], friction: 0.5}\n", file="f.yaml")
    assert scene.with_com([0.1, 0.2, 0.7]).com == (0.1, 0.2, 0.7)
    with pytest.raises(SceneError) as info:
        scene.with_com([0.1, np.nan, 0.7])
    assert str(info.value) == "f.yaml: com: must be finite, got [0.1, nan, 0.7]"
