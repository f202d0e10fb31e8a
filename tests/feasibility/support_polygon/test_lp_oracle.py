"""Tests of the per-CoM LP oracle and of the reference polygon built from it.

Known-answer and cross-method tests are in test_known_polygons.py.
"""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.exceptions import InvalidInputError
from feasibility.stance.wrench_distribution import solve_wrench_distribution
from feasibility.support_polygon import lp_oracle
from feasibility.support_polygon.support_polygon import PolygonKind
from feasibility.verdict import Verdict
from tests.known_answers import TILTED_SCENES, G, four_flat_points, two_horizontal_normals


def test_margin_is_positive_inside_zero_on_the_edge_negative_outside():
    """Four flat points (+-1, +-1): the verdicts at the centre, on an edge, 1 mm beyond it."""
    stance, _ = four_flat_points()
    inside = lp_oracle.lp_oracle_margin(stance, (0.0, 0.0))
    edge = lp_oracle.lp_oracle_margin(stance, (1.0, 0.3))
    outside = lp_oracle.lp_oracle_margin(stance, (1.001, 0.3))
    assert inside.verdict is Verdict.FEASIBLE and inside.margin > 1.0
    assert edge.verdict is Verdict.UNCERTAIN and abs(edge.margin) <= 1e-9
    assert outside.verdict is Verdict.INFEASIBLE and outside.margin < -1e-3


def test_margin_of_one_point_contact_on_and_off_its_axis():
    """One flat point contact: above it the margin is the pyramid's, m g sin(atan mu~); beside
    it tau = 0 (an equality, never relaxed) cannot hold: margin -inf.

    Above the point the force is (0, 0, m g); the closest rows are the pyramid faces
    (+-1, 0, -mu~) / sqrt(1 + mu~^2), with slack m g mu~ / sqrt(1 + mu~^2).
    """
    stance, _ = four_flat_points()
    single = type(stance)([stance.contacts[0]], mass=50.0)
    above = lp_oracle.lp_oracle_margin(single, (1.0, 1.0))
    mu_tilde = 0.5 / np.sqrt(2.0)
    assert above.margin == pytest.approx(50.0 * G * np.sin(np.arctan(mu_tilde)), rel=1e-9)
    assert above.verdict is Verdict.FEASIBLE
    off = lp_oracle.lp_oracle_margin(single, (0.9, 1.0))
    assert off.margin == -np.inf and off.verdict is Verdict.INFEASIBLE


def test_margin_caps_at_the_weight():
    """Internal stress on the ridge could raise the margin without bound: it stops at m g."""
    stance = TILTED_SCENES["ridge"]()
    assert lp_oracle.lp_oracle_margin(stance, (0.0, 0.0)).margin <= 60.0 * G + 1e-9


@pytest.mark.parametrize("scene", sorted(TILTED_SCENES))
def test_oracle_agrees_with_the_wrench_distribution(scene):
    """On a grid of CoMs, FEASIBLE points have a wrench distribution, INFEASIBLE ones none."""
    stance = TILTED_SCENES[scene]()
    centre = np.mean([c.position[:2] for c in stance.contacts], axis=0)
    for dx in np.linspace(-0.3, 0.3, 4):
        for dy in np.linspace(-0.3, 0.3, 4):
            com = centre + (dx, dy)
            verdict = lp_oracle.lp_oracle_contains(stance, com)
            feasible = solve_wrench_distribution(stance, np.r_[com, 0.9]).feasible
            if verdict is Verdict.FEASIBLE:
                assert feasible
            elif verdict is Verdict.INFEASIBLE:
                assert not feasible


def test_empty_polygon_from_the_oracle():
    """No CoM balances on two horizontal normals: the oracle polygon is EMPTY after one LP."""
    stance, _ = two_horizontal_normals()
    poly = lp_oracle.compute(stance)
    assert poly.kind is PolygonKind.EMPTY and poly.extras["lps"] == 1


def test_interior_point_is_inside_and_recorded():
    """The oracle's interior point (largest margin) is strictly inside its polygon."""
    stance = TILTED_SCENES["slope_and_wall"]()
    poly = lp_oracle.compute(stance)
    assert poly.signed_distance(poly.extras["interior_point"]) > 0.01


def test_three_dimensional_com_is_accepted_and_its_height_ignored():
    """(x, y, z) gives the verdict of (x, y): static balance does not depend on the height."""
    stance, _ = four_flat_points()
    assert lp_oracle.lp_oracle_margin(stance, (0.5, 0.2, 7.0)).margin == pytest.approx(
        lp_oracle.lp_oracle_margin(stance, (0.5, 0.2)).margin, abs=1e-9)


@pytest.mark.parametrize(
    ("com", "message"),
    [
        ((0.0,), "Expected com_xy to have shape (2,) but got (1,)"),
        ((0.0, np.nan), "com_xy must be finite, got [0.0, nan]"),
    ],
)
def test_bad_com_is_rejected(com, message):
    """A CoM of the wrong shape or with NaNs raises InvalidInputError, message verbatim."""
    stance, _ = four_flat_points()
    with pytest.raises(InvalidInputError) as info:
        lp_oracle.lp_oracle_contains(stance, com)
    assert str(info.value) == message


def test_bad_clip_box_is_rejected():
    """clip_box <= 0 raises InvalidInputError, message verbatim."""
    stance, _ = four_flat_points()
    with pytest.raises(InvalidInputError) as info:
        lp_oracle.compute(stance, clip_box=-1.0)
    assert str(info.value) == "clip_box must be > 0, got -1.0"
