"""Tests of the span-form support LP and its dense simplex (used by ray shooting)."""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.lp import LpStatus, solve_lp
from feasibility.stance.wrench_distribution import (
    build_contact_constraints,
)
from feasibility.support_polygon import dense_simplex, span_lp
from feasibility.support_polygon.ray_shooting import clip_box_centre
from tests.known_answers import (
    KNOWN_POLYGONS,
    TILTED_SCENES,
    four_flat_points,
    hausdorff,
    two_horizontal_normals,
)


def face_support_value(stance, d: np.ndarray, box: float = 10.0) -> float:
    """Reference: max d . c_xy by HiGHS on the face (H) form, independent of the span form."""
    cons = build_contact_constraints(stance)
    w0, b_mat = stance.required_contact_wrench_affine()
    n6 = 6 * cons.n_contacts
    centre = clip_box_centre(stance)
    res = solve_lp(np.r_[np.zeros(n6), -d],
                   A_ub=np.hstack([cons.A_ub, np.zeros((cons.A_ub.shape[0], 2))]),
                   b_ub=cons.b_ub,
                   A_eq=np.vstack([np.hstack([cons.A_eq, np.zeros((cons.A_eq.shape[0], 2))]),
                                   np.hstack([cons.contact_map, -b_mat])]),
                   b_eq=np.concatenate([cons.b_eq, w0]),
                   bounds=[(None, None)] * n6 + [(centre[k] - box, centre[k] + box)
                                                 for k in (0, 1)])
    assert res.status is LpStatus.OPTIMAL
    return -res.objective


@pytest.mark.parametrize("scene", sorted(TILTED_SCENES))
def test_support_values_match_the_face_form_lp(scene):
    """For 12 directions the span-form optimum d . c equals the face-form optimum (1e-9 m)."""
    stance = TILTED_SCENES[scene]()
    lp = span_lp.SpanLp(stance, centre=clip_box_centre(stance), box=10.0)
    state = lp.state
    for angle in np.linspace(0.0, 2 * np.pi, 12, endpoint=False):
        shot = lp.support(angle, state)
        d = np.array([np.cos(angle), np.sin(angle)])
        assert d @ shot.point == pytest.approx(face_support_value(stance, d), abs=1e-9)
        state = shot.state


def test_the_optimal_range_holds_the_point_optimal():
    """Inside [lo, hi] the shot's point is still optimal; just outside it is not (square)."""
    stance, _ = four_flat_points()
    lp = span_lp.SpanLp(stance, centre=clip_box_centre(stance), box=10.0)
    shot = lp.support(np.pi / 4 + 0.1, lp.state)  # the corner (1, 1): normal cone [0, pi/2]
    np.testing.assert_allclose(shot.point, [1.0, 1.0], atol=1e-12)
    assert 0.0 - 1e-12 <= shot.lo <= shot.hi <= np.pi / 2 + 1e-12
    for angle in np.linspace(shot.lo, shot.hi, 5):
        d = np.array([np.cos(angle), np.sin(angle)])
        assert d @ shot.point == pytest.approx(face_support_value(stance, d), abs=1e-9)
    beyond = shot.hi + 0.05
    d = np.array([np.cos(beyond), np.sin(beyond)])
    assert d @ shot.point < face_support_value(stance, d) - 1e-3


def test_no_balancing_com_gives_no_feasible_state():
    """Two horizontal normals (EMPTY): phase 1 finds no feasible basis."""
    stance, _ = two_horizontal_normals()
    assert span_lp.SpanLp(stance, centre=clip_box_centre(stance), box=10.0).state is None


def test_simplex_survives_beales_cycling_example():
    """Beale (1955): Dantzig's rule cycles on it; with the Bland fallback the optimum -5/4 is
    reached (x4 = x6 = 1, x1 = 3/4)."""
    a = np.array([[1, 0, 0, 0.25, -8, -1, 9],
                  [0, 1, 0, 0.5, -12, -0.5, 3],
                  [0, 0, 1, 0, 0, 1, 0]], dtype=float)
    b = np.array([0.0, 0.0, 1.0])
    cost = np.array([[0, 0, 0, -0.75, 20, -0.5, 6]], dtype=float)
    basis = np.array([0, 1, 2])
    t = dense_simplex.tableau(a, b, cost, basis)
    dense_simplex.iterate(t, basis, 3, 1e-12)
    x = np.zeros(7)
    x[basis] = t[:3, -1]
    assert cost[0] @ x == pytest.approx(-1.25, abs=1e-12)
    np.testing.assert_allclose(x[[0, 3, 5]], [0.75, 1.0, 1.0], atol=1e-12)


@pytest.mark.parametrize("scene", ["four_flat_points", "flat_feet", "flat_feet_fmin",
                                   "fmax_octagon", "asymmetric_foot"])
def test_walk_gives_one_point_per_vertex(scene):
    """The parametric walk visits each vertex of a known polygon once, ccw, and nothing else."""
    stance, expected = KNOWN_POLYGONS[scene]()
    lp = span_lp.SpanLp(stance, centre=clip_box_centre(stance), box=10.0)
    points = lp.walk()
    assert points.shape == expected.vertices.shape
    assert hausdorff(points, expected.vertices) <= 1e-12
    edges = np.roll(points, -1, axis=0) - points
    turns = edges[:, 0] * np.roll(edges, -1, axis=0)[:, 1] - edges[:, 1] * np.roll(edges, -1,
                                                                                   axis=0)[:, 0]
    assert np.all(turns > 0)  # strictly convex, counter-clockwise


def test_walk_of_a_single_point_and_of_a_segment():
    """One contact point: the walk stays at it; two points: it goes back and forth once."""
    for scene in ("single_point", "two_points"):
        stance, expected = KNOWN_POLYGONS[scene]()
        points = span_lp.SpanLp(stance, centre=clip_box_centre(stance), box=10.0).walk()
        assert hausdorff(points, expected.vertices) <= 1e-12
        assert points.shape[0] <= 2


def test_pivot_is_the_same_in_place_and_on_a_strided_tableau():
    """BLAS updates a C-ordered tableau in place; a strided one takes the numpy path: same
    result, equal to the pivot written out (row r / T_rj, others minus T_ij times it)."""
    rng = np.random.default_rng(5)
    start = rng.normal(size=(5, 7))
    expected = start - np.outer(start[:, 2], start[1] / start[1, 2])
    expected[1] = start[1] / start[1, 2]
    contiguous = start.copy()
    wide = np.zeros((5, 9))
    wide[:, :7] = start
    strided = wide[:, :7]  # rows 9 apart: not C-contiguous
    for t in (contiguous, strided):
        basis = np.arange(5)
        dense_simplex.pivot(t, basis, 1, 2)
        np.testing.assert_allclose(t, expected, atol=1e-14)
        assert basis[1] == 2
    assert not wide[:, 7:].any()
