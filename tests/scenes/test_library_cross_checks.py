"""Cross-checks of independent methods on every built-in scene.

The default support polygon (ray shooting) against the thesis pipeline's slice of P(A, b), and
the robustness SOCP in Clarabel's own form against the same problem written in cvxpy.
"""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.stance.robustness import RobustnessStatus, force_robustness
from feasibility.stance.wrench_set import build_stance_wrench_set
from feasibility.support_polygon import compute_support_polygon, slicing
from scenes import list_library, load_library_scene, scene_to_stance
from tests.feasibility.stance.test_robustness import REFERENCE_STATUS
from tests.known_answers import hausdorff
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


def test_default_ray_shooting_polygon_is_the_slice_of_p_on_every_library_scene():
    """Ray shooting (the default) and the slice of P(A, b) agree to 1e-6 m (Hausdorff)."""
    for entry in list_library():
        stance = scene_to_stance(load_library_scene(entry.name))
        fast = compute_support_polygon(stance, method="ray_shooting")
        slow = slicing.compute(stance, wrench_set=build_stance_wrench_set(stance))
        assert fast.kind == slow.kind, entry.name
        if fast.vertices.shape[0]:
            assert hausdorff(fast.vertices, slow.vertices) <= 1e-6, entry.name
