"""The robustness SOCP in Clarabel's own form against cvxpy's, on every built-in scene."""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.stance.robustness import RobustnessStatus, force_robustness
from scenes import list_library, load_library_scene, scene_to_stance
from tests.feasibility.stance.test_robustness import REFERENCE_STATUS
from tests.references import robustness_by_cvxpy


def test_direct_clarabel_form_agrees_with_cvxpy_on_every_library_scene():
    """Same status and rho (to 1e-6 of the weight) on each library scene at its CoM."""
    compared = 0
    for entry in list_library():
        scene = load_library_scene(entry.name)
        stance, com = scene_to_stance(scene), np.asarray(scene.com, dtype=float)
        ours = force_robustness(stance, com)
        status, rho = robustness_by_cvxpy(stance, com)
        assert ours.status is REFERENCE_STATUS[status], entry.name
        if ours.status is RobustnessStatus.OPTIMAL:
            assert ours.value == pytest.approx(rho, abs=1e-6 * stance.weight), entry.name
            compared += 1
    assert compared >= 5
