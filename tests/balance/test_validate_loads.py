"""Validation simulates every load of a scene at its own point, and the scene's mass.

Short MuJoCo runs (1.5 s) under the MCB controller on the G1.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from balance.validate import Outcome, ValidationSettings, prepare_validation, validate_scene
from feasibility.exceptions import InvalidInputError
from feasibility.verdict import Verdict
from scenes import SceneError, load_library_scene
from scenes.evaluation import AnalysisOptions, analyse
from scenes.g1_samples import G1_MASS, flat_feet_scene, hand_on_wall_scene
from scenes.scene import SceneLoad

SHORT = ValidationSettings(duration=1.5)


def _held(report, t0: float = 1.0) -> np.ndarray:
    """The simulated support wrenches (psi, 6) summed over supports, mean over t >= t0."""
    tr = report.trajectory
    return tr.measured[tr.time >= t0].sum(axis=1).mean(axis=0)


def test_push_table_applies_both_loads() -> None:
    """push-table (TORO scale, run on the G1 with the loads scaled by 33.34 / 76.4): both
    table loads are applied, each on a body near its point, and the feet's simulated
    horizontal force balances their sum, (79.5 + 60.8) N x 0.4364 = 61.2 N (within 2 N)."""
    report = validate_scene(load_library_scene("push_table"), settings=SHORT)
    applied = {load.name: load for load in report.loads_applied}
    assert set(applied) == {"table_on_right_hand", "table_on_left_hand"}
    scale = G1_MASS / 76.4
    assert applied["table_on_right_hand"].wrench[0] == pytest.approx(-79.5 * scale)
    assert applied["table_on_left_hand"].wrench[0] == pytest.approx(-60.8 * scale)
    assert report.passed
    assert _held(report)[0] == pytest.approx((79.5 + 60.8) * scale, abs=2.0)
    json_loads = report.to_dict()["loads_applied"]
    assert [entry["name"] for entry in json_loads] == ["table_on_right_hand",
                                                         "table_on_left_hand"]
    assert set(json_loads[0]) == {"name", "body", "point", "wrench"}


def test_a_pull_that_check_calls_infeasible_does_not_pass() -> None:
    """Hand on the wall plus a 250 N pull along +x at the pelvis (beyond the feet's friction,
    0.4 x 327 N): check says infeasible, and validation does not pass (it used to drop the
    load because a contact is on right_hand)."""
    pull = SceneLoad(name="pull", point=(0.0, 0.0, 0.75), wrench=(250.0, 0, 0, 0, 0, 0),
                     link="pelvis")
    scene = dataclasses.replace(hand_on_wall_scene(), loads=(pull,))
    assert analyse(scene, AnalysisOptions(robustness=False)).verdict is Verdict.INFEASIBLE
    report = validate_scene(scene, settings=SHORT)
    assert report.outcome is not Outcome.PASSED
    assert [load.body for load in report.loads_applied] == ["pelvis"]


def test_a_scene_mass_of_50_kg_is_simulated_at_50_kg() -> None:
    """robot g1 with mass 50, the CoM 6 cm forward and a 60 N table push at 0.7 m (check:
    feasible, 2.4 cm margin; at 33.34 kg the push would tip it): the model's masses are scaled
    (1.4996x, said in the notes), the simulated robot weighs 50 kg, the feet carry 50 kg x 9.81
    (within 1 %) and balance the push (within 2 N), and the run passes."""
    push = SceneLoad(name="table", point=(0.25, 0.0, 0.7), wrench=(-60.0, 0, 0, 0, 0, 0))
    scene = dataclasses.replace(flat_feet_scene(0.06), mass=50.0, loads=(push,))
    assert analyse(scene, AnalysisOptions(robustness=False)).verdict is Verdict.FEASIBLE
    report = validate_scene(scene, settings=SHORT)
    assert report.mass_simulated == pytest.approx(50.0, rel=1e-9)
    assert report.to_dict()["mass_simulated"] == pytest.approx(50.0, rel=1e-9)
    assert any("masses scaled" in note for note in report.notes)
    held = _held(report)
    assert held[2] == pytest.approx(50.0 * 9.81, rel=0.01)
    assert held[0] == pytest.approx(60.0, abs=2.0)
    assert report.passed


def test_unreachable_mass_and_unknown_link_are_one_line_errors() -> None:
    """A mass 3x the model's is refused, and so is a load on a link the robot lacks."""
    with pytest.raises(InvalidInputError, match="scales the model's masses only"):
        prepare_validation(dataclasses.replace(flat_feet_scene(0.02), mass=100.0), SHORT)
    bad = SceneLoad(name="x", point=(0.0, 0.0, 1.0), wrench=(1.0, 0, 0, 0, 0, 0), link="tail")
    with pytest.raises(SceneError, match=r"loads\[0\]\.link: 'tail' is not a contact frame"):
        prepare_validation(dataclasses.replace(flat_feet_scene(0.02), loads=(bad,)), SHORT)
