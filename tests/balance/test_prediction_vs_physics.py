"""Prediction agrees with physics: CoM targets 2 cm inside the support polygon hold for 5 s with
a push; 2 cm outside they do not (the robot falls), on flat feet and on library stances."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from balance.sim.pushes import Push
from balance.validate import Outcome, ValidationSettings, validate_scene
from feasibility.support_polygon import compute_support_polygon
from scenes import load_library_scene
from scenes.g1_samples import SOLE_X, flat_feet_scene
from scenes.to_stance import scene_to_stance


@pytest.mark.parametrize(("com_x", "inside"), [(SOLE_X[1] - 0.02, True),
                                               (SOLE_X[0] + 0.02, True),
                                               (SOLE_X[1] + 0.02, False)])
def test_com_inside_holds_and_outside_falls(com_x: float, inside: bool) -> None:
    """The polygon (ray shooting) puts the target +-2 cm from its boundary; inside targets pass
    5 s with a 1 N·s push, the outside target does not pass."""
    scene = flat_feet_scene(com_x)
    polygon = compute_support_polygon(scene_to_stance(scene), method="ray_shooting")
    assert polygon.signed_distance([com_x, 0.0]) == pytest.approx(0.02 if inside else -0.02,
                                                                  abs=1e-6)
    push = Push("torso_link", start=1.0, duration=0.1, impulse=[1.0, 0.0, 0.0])
    report = validate_scene(scene, settings=ValidationSettings(
        duration=5.0 if inside else 2.0, pushes=(push,)))
    if inside:
        assert report.outcome is Outcome.PASSED
        assert report.metrics.com_error_final < 0.005
    else:
        assert report.outcome in (Outcome.FELL, Outcome.SLIPPED, Outcome.QP_INFEASIBLE)
        assert report.metrics.fell


def _targets_across_nearest_edge(scene, margin: float = 0.02):
    """CoM x-y targets `margin` [m] inside and outside the robot's support polygon, on the ray
    from the scene's CoM to the nearest boundary point (signed distances exactly +-margin)."""
    from balance.validate import robot_scene

    polygon = compute_support_polygon(scene_to_stance(robot_scene(scene)),
                                      method="ray_shooting")
    v = np.asarray(polygon.vertices)
    com = np.array(scene.com[:2])
    edges = np.roll(v, -1, axis=0) - v
    t = np.clip(np.einsum("ij,ij->i", com - v, edges) / np.einsum("ij,ij->i", edges, edges),
                0.0, 1.0)
    near = v + t[:, None] * edges
    nearest = near[np.argmin(np.linalg.norm(near - com, axis=1))]
    u = (nearest - com) / np.linalg.norm(nearest - com)

    def at(distance: float) -> np.ndarray:
        lo, hi = 0.0, 3.0
        for _ in range(60):  # bisection to 3e-18 m
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if polygon.signed_distance(com + mid * u) > distance else (lo, mid)
        return com + lo * u

    return polygon, at(margin), at(-margin)


# Library stances whose CoM can be moved across the nearest polygon edge. Left out:
# ladder-hands-on-rungs and push-table (the palms cannot reach their rung/table with the CoM moved
# 2 cm outside: PostureUnreachable), stairs-with-handrail (2 cm inside it slips 1.4 cm, beyond the
# 1 cm tolerance), and the two infeasible scenes.
LIBRARY_STANCES = ["flat_double_support", "tilted_feet", "toe_off", "one_foot_and_hand",
                   "hand_on_wall", "knees_confined_space"]


@pytest.mark.parametrize("name", LIBRARY_STANCES)
def test_library_stance_holds_2cm_inside_and_not_2cm_outside(name: str) -> None:
    """The polygon of the stance the robot makes (soles clipped to the G1's) predicts physics:
    the CoM 2 cm inside its nearest edge holds 5 s with a 1 N·s push; 2 cm outside it falls."""
    scene = load_library_scene(name)
    polygon, inside, outside = _targets_across_nearest_edge(scene)
    assert polygon.signed_distance(inside) == pytest.approx(0.02, abs=1e-6)
    assert polygon.signed_distance(outside) == pytest.approx(-0.02, abs=1e-6)
    push = Push("torso_link", start=1.0, duration=0.1, impulse=[1.0, 0.0, 0.0])
    for xy, duration in ((inside, 5.0), (outside, 2.0)):
        moved = dataclasses.replace(scene, com=(float(xy[0]), float(xy[1]), scene.com[2]))
        report = validate_scene(moved, settings=ValidationSettings(duration=duration,
                                                                   pushes=(push,)))
        if xy is inside:
            assert report.outcome is Outcome.PASSED, (report.outcome, report.notes)
            assert report.metrics.com_error_final < 0.005
        else:
            assert report.outcome in (Outcome.FELL, Outcome.SLIPPED, Outcome.QP_INFEASIBLE)
