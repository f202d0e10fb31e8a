"""Scene evaluation: closed-form load capacity, the verdict rules, cross-checks of the steps."""

from __future__ import annotations

import dataclasses

import pytest

from feasibility.verdict import Verdict
from scenes import load_library_scene, scene_from_text
from scenes.evaluation import LOAD_CAPACITY_CAP, AnalysisOptions, analyse

ONE_FOOT = """\
name: one-foot
mass: 10.0
com: [0.0, 0.0, 0.8]
contacts:
  - name: foot
    type: rectangle
    position: [0.0, 0.0, 0.0]
    size: [0.2, 0.1]
    friction: 0.7
    pyramid: {kind: inner, edges: 4}
loads:
  - name: weight
    point: [0.3, 0.0, 1.0]
    wrench: [0.0, 0.0, -10.0, 0.0, 0.0, 0.0]
"""


def test_load_capacity_matches_the_cop_closed_form():
    """A vertical load F at x = d on a foot with x_max = 0.1 is carried up to
    s* = x_max m g / (F (d - x_max)) = 0.1 * 98.1 / (10 * 0.2) = 4.905 (CoP at the toe)."""
    evaluation = analyse(scene_from_text(ONE_FOOT), AnalysisOptions(robustness=False))
    (capacity,) = evaluation.loads
    assert capacity.name == "weight" and capacity.carried is True
    assert capacity.factor == pytest.approx(0.1 * 10.0 * 9.81 / (10.0 * 0.2), rel=1e-5)


def test_load_over_the_foot_is_capped():
    """A load right above the foot never tips it: the factor reaches the search cap."""
    text = ONE_FOOT.replace("point: [0.3, 0.0, 1.0]", "point: [0.0, 0.0, 1.0]")
    (capacity,) = analyse(scene_from_text(text), AnalysisOptions(robustness=False)).loads
    assert capacity.carried is True and capacity.factor == LOAD_CAPACITY_CAP


def test_load_too_heavy_reports_the_fraction_carried():
    """A load 10x the closed-form capacity is not carried; the largest factor is 0.4905."""
    text = ONE_FOOT.replace("-10.0, 0.0, 0.0, 0.0]", "-100.0, 0.0, 0.0, 0.0]")
    evaluation = analyse(scene_from_text(text), AnalysisOptions(robustness=False))
    (capacity,) = evaluation.loads
    assert evaluation.verdict is Verdict.INFEASIBLE
    assert capacity.carried is False
    assert capacity.factor == pytest.approx(0.4905, rel=1e-5)


def test_without_com_the_verdict_is_whether_any_com_balances():
    """No CoM: FEASIBLE for a non-empty polygon, INFEASIBLE for an empty one; no margins."""
    flat = dataclasses.replace(load_library_scene("flat-double-support"), com=None)
    evaluation = analyse(flat)
    assert evaluation.verdict is Verdict.FEASIBLE
    assert evaluation.com_margin is None and evaluation.com_check is None
    assert evaluation.robustness is None and evaluation.robustness_status == "no com"
    slope = dataclasses.replace(load_library_scene("infeasible-slope"), com=None)
    assert analyse(slope).verdict is Verdict.INFEASIBLE


def test_wrench_check_and_polygon_margin_agree_on_the_library():
    """At each library CoM the (3.51) wrench verdict and the polygon-margin verdict agree."""
    for name in ("flat-double-support", "hand-on-wall", "lean-too-far", "push-table", "toe-off"):
        evaluation = analyse(load_library_scene(name), AnalysisOptions(robustness=False))
        assert evaluation.com_check.verdict is evaluation.com_margin.verdict, name


def test_contact_summaries_count_faces_and_generators():
    """The thesis rectangle has 11 face rows (3.42); with fmin > 0 its span has 16 vertices and
    16 rays (thesis-ch3 section 4)."""
    evaluation = analyse(load_library_scene("lift-box"), AnalysisOptions(robustness=False))
    summary = evaluation.contacts[0]
    assert summary.scene_contact.name == "left_foot"
    assert (summary.n_faces, summary.n_generators) == (11, 32)
    assert set(evaluation.timings) == {"stance", "wrench_set", "polygon", "com", "loads",
                                       "optimal_com", "total"}
