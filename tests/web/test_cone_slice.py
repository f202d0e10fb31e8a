"""Wrench slices at the CoM: they contain the required point exactly when (3.51) holds."""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.stance import build_stance_wrench_set, check_com_wrench
from feasibility.verdict import Verdict
from scenes import load_scene_reference, scene_to_stance
from web.cone_slice import slice_wrench_set


@pytest.mark.parametrize("name", ["flat_double_support", "lean_too_far", "hand_on_wall"])
@pytest.mark.parametrize("kind", ["force", "torque"])
def test_slice_contains_required_iff_wrench_check_passes(name: str, kind: str) -> None:
    """contains_required agrees with the (3.51) check; every vertex satisfies every row."""
    scene = load_scene_reference(name)
    stance = scene_to_stance(scene)
    wrench_set = build_stance_wrench_set(stance)
    required = stance.required_contact_wrench(scene.com)
    weight = scene.mass * 9.81
    cone = slice_wrench_set(wrench_set, required, scene.com, kind=kind, clip=3 * weight)
    verdict = check_com_wrench(wrench_set, required).verdict
    assert cone.contains_required == (verdict is Verdict.FEASIBLE)
    assert cone.vertices.shape[0] >= 4
    slack = cone.h.A @ cone.vertices.T - cone.h.b[:, None]
    assert slack.max() <= 1e-6 * weight
    assert cone.faces.max() < cone.vertices.shape[0]


def test_force_slice_of_flat_feet_is_the_friction_pyramid_above_weight() -> None:
    """Flat feet, CoM above the middle, no required torque: the weight m g e_z is inside and
    every force in the slice has f_z >= 0 and |f_x| <= mu~ f_z (pyramid, mu~ = 0.7/sqrt 2)."""
    scene = load_scene_reference("flat_double_support")
    stance = scene_to_stance(scene)
    wrench_set = build_stance_wrench_set(stance)
    required = stance.required_contact_wrench(scene.com)
    weight = scene.mass * 9.81
    cone = slice_wrench_set(wrench_set, required, scene.com, kind="force", clip=3 * weight)
    assert np.allclose(cone.required, [0.0, 0.0, weight])
    assert cone.contains_required
    v = cone.vertices
    assert np.all(v[:, 2] >= -1e-6 * weight)
    assert np.all(np.abs(v[:, 0]) <= 0.7 / np.sqrt(2) * v[:, 2] + 1e-6 * weight)
    assert cone.clipped  # the cone is unbounded above: the clip box is active
