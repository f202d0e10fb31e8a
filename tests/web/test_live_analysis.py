"""Live analysis: per-contact cache, polygon, margin and verdict of the panel."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from feasibility.support_polygon import compute_support_polygon
from feasibility.verdict import Verdict
from scenes import load_scene_reference, scene_to_stance
from web.live_analysis import LiveAnalyzer


def test_analyzer_reuses_unchanged_contacts() -> None:
    """The live analyzer rebuilds only contacts that changed (per-contact cache)."""
    flat = load_scene_reference("flat_double_support")
    analyzer = LiveAnalyzer()
    first = analyzer.stance(flat)
    moved = dataclasses.replace(flat, contacts=(
        dataclasses.replace(flat.contacts[0], position=(0.05, 0.1, 0.0)), flat.contacts[1]))
    second = analyzer.stance(moved)
    assert second.contacts[1] is first.contacts[1]
    assert second.contacts[0] is not first.contacts[0]
    assert np.allclose(second.contacts[0].position, [0.05, 0.1, 0.0])


@pytest.mark.parametrize("name", ["ladder_hands_on_rungs", "hand_on_wall", "lean_too_far"])
def test_live_polygon_matches_the_slice_method(name: str) -> None:
    """The live (ray shooting) polygon's area agrees with the slice method's to 1e-4."""
    scene = load_scene_reference(name)
    live = LiveAnalyzer().analyse(scene)
    reference = compute_support_polygon(scene_to_stance(scene), method="slice")
    assert live.polygon.area == pytest.approx(reference.area, rel=1e-4)


def test_verdict_follows_the_margin() -> None:
    """Leaning too far gives a negative margin and INFEASIBLE; flat feet +0.1 m and FEASIBLE."""
    analyzer = LiveAnalyzer()
    lean = analyzer.analyse(load_scene_reference("lean_too_far"))
    assert lean.margin.distance < 0 and lean.verdict is Verdict.INFEASIBLE
    flat = analyzer.analyse(load_scene_reference("flat_double_support"))
    assert flat.margin.distance == pytest.approx(0.1, abs=1e-6)
    assert flat.verdict is Verdict.FEASIBLE


def test_robustness_without_com() -> None:
    """Without a CoM the robustness is not computed."""
    scene = dataclasses.replace(load_scene_reference("flat_double_support"), com=None)
    assert LiveAnalyzer().robustness(scene) == (None, "no com")


def test_a_contact_drag_defers_the_wrench_check_and_a_com_drag_does_not() -> None:
    """Mid-drag of a contact the verdict is pending; P(A, b) is kept, so a CoM move is checked."""
    flat = load_scene_reference("flat_double_support")
    analyzer = LiveAnalyzer()
    moved = dataclasses.replace(flat, contacts=(
        dataclasses.replace(flat.contacts[0], position=(0.05, 0.1, 0.0)), flat.contacts[1]))
    dragging = analyzer.analyse(moved, live=True)
    assert dragging.verdict is None and dragging.margin is not None
    released = analyzer.analyse(moved)
    assert released.verdict is Verdict.FEASIBLE
    beyond = analyzer.analyse(moved.with_com((0.5, 0.0, 0.7)), live=True)
    assert beyond.verdict is Verdict.INFEASIBLE
    assert beyond.evaluation.wrench_set is released.evaluation.wrench_set
