"""Polyhedral operations: Minkowski sums, projection, slicing, intersection, containment,
Chebyshev centre and the cddlib text format, each against an independent computation."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from feasibility.exceptions import EmptySetError, PolyhedronError
from feasibility.polyhedra import (
    HPolyhedron,
    VPolyhedron,
    affine_slice,
    canonical_h,
    chebyshev_center,
    format_cdd,
    h_contains_h,
    h_contains_v,
    h_to_v,
    intersect,
    minkowski_sum,
    parse_cdd,
    project,
    prune_v,
    v_to_h,
    verify_pair,
)
from tests.references import minkowski_brute_force


def _box(lo, hi) -> HPolyhedron:
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    d = lo.size
    return HPolyhedron(np.vstack([np.eye(d), -np.eye(d)]), np.concatenate([hi, -lo]))


def _same_set(p: VPolyhedron, q: VPolyhedron) -> bool:
    """Mutual containment: every generator of each inside the other's facets."""
    return h_contains_v(v_to_h(p), q) and h_contains_v(v_to_h(q), p)


def test_minkowski_of_boxes_is_a_box() -> None:
    """[0,1]^3 + [-2,-1] x [0,3] x [1,1] = [-2,0] x [0,4] x [1,2] (8 vertices)."""
    a = h_to_v(_box([0, 0, 0], [1, 1, 1]))
    b = VPolyhedron(np.array(list(itertools.product([-2, -1], [0, 3], [1]))), dim=3)
    s = minkowski_sum([a, b])
    assert s.vertices.shape == (8, 3)
    assert _same_set(s, h_to_v(_box([-2, 0, 1], [0, 4, 2])))


def test_minkowski_with_rays_and_lines() -> None:
    """A segment plus a ray plus a line: a half-strip; generators are the summands' union."""
    seg = VPolyhedron([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
    ray = VPolyhedron([[0.0, 0.0, 0.0]], rays=[[0.0, 1.0, 0.0]])
    line = VPolyhedron([[0.0, 0.0, 1.0]], lines=[[0.0, 0.0, 1.0]])
    s = minkowski_sum([seg, ray, line])
    h = v_to_h(s)
    assert (s.vertices.shape[0], s.rays.shape[0], s.lines.shape[0]) == (2, 1, 1)
    assert h.n_inequalities == 3 and h.n_equalities == 0
    assert verify_pair(h, s).ok


def test_minkowski_with_an_empty_summand_is_empty() -> None:
    """Adding the empty set gives the empty set."""
    assert minkowski_sum([h_to_v(_box([0, 0], [1, 1])), VPolyhedron.empty(2)]).is_empty


@given(st.integers(0, 2**31 - 1))
def test_minkowski_matches_brute_force_and_commutes(seed: int) -> None:
    """Pruned pairwise sums equal the hull of all p*q sums; A + B = B + A; (A+B)+C = A+(B+C)."""
    rng = np.random.default_rng(seed)
    polys = [VPolyhedron(rng.normal(size=(int(rng.integers(3, 7)), 3))) for _ in range(3)]
    a, b, c = polys
    ab = minkowski_sum([a, b])
    brute = prune_v(VPolyhedron(minkowski_brute_force(a.vertices, b.vertices)))
    assert ab.vertices.shape[0] == brute.vertices.shape[0]
    assert _same_set(ab, brute)
    assert _same_set(ab, minkowski_sum([b, a]))
    assert _same_set(minkowski_sum([ab, c]), minkowski_sum([a, minkowski_sum([b, c])]))


def test_project_cube_to_plane_is_a_square() -> None:
    """The unit cube projected onto (x, y) is the unit square (4 vertices)."""
    square = project(_box([0, 0, 0], [1, 1, 1]), np.eye(2, 3))
    assert square.vertices.shape == (4, 2)
    assert _same_set(square, h_to_v(_box([0, 0], [1, 1])))


def test_projection_of_cdd_project1_matches_project1res() -> None:
    """cddlib's project1.ine projected onto (x1, x2, x3) equals project1res.ine (24 vertices)."""
    from tests.conftest import CDD_DIR

    full = parse_cdd((CDD_DIR / "examples_project1.ine").read_text()).polyhedron
    expected = parse_cdd((CDD_DIR / "examples_project1res.ine").read_text()).polyhedron
    image = project(full, np.eye(3, 6))
    assert image.vertices.shape[0] == 24
    assert h_contains_v(expected, image)
    assert h_contains_v(v_to_h(image), h_to_v(expected))


def test_slice_of_cube_is_a_square() -> None:
    """The cube [-1,1]^3 sliced at z = 0.5 in (x, y) is [-1,1]^2."""
    sliced = affine_slice(_box([-1] * 3, [1] * 3), np.eye(3, 2), [0.0, 0.0, 0.5])
    assert _same_set(h_to_v(sliced), h_to_v(_box([-1, -1], [1, 1])))
    with pytest.raises(PolyhedronError, match=r"Expected basis to have shape \(3, k\)"):
        affine_slice(_box([-1] * 3, [1] * 3), np.eye(2), [0.0, 0.0, 0.5])


def test_intersection_and_containment() -> None:
    """[0,2]^2 ∩ [1,3]^2 = [1,2]^2, canonical with 4 rows; LP and generator containment agree."""
    i = intersect([_box([0, 0], [2, 2]), _box([1, 1], [3, 3])])
    assert i.n_inequalities == 4
    assert _same_set(h_to_v(i), h_to_v(_box([1, 1], [2, 2])))
    assert h_contains_h(_box([0, 0], [2, 2]), i) and not h_contains_h(i, _box([0, 0], [2, 2]))
    assert h_contains_v(_box([0, 0], [2, 2]), h_to_v(i))
    assert not h_contains_v(i, h_to_v(_box([0, 0], [2, 2])))


def test_canonical_form_moves_implicit_equalities() -> None:
    """x <= 1, -x <= -1, y <= 2, -y <= 0, plus a redundant row: one equality, two rows."""
    h = HPolyhedron([[1, 0], [-1, 0], [0, 1], [0, -1], [1, 1]], [1, -1, 2, 0, 10])
    c = canonical_h(h)
    assert (c.n_inequalities, c.n_equalities) == (2, 1)
    np.testing.assert_allclose(abs(c.A_eq[0, 0]), 1.0)


def test_chebyshev_centre_closed_forms() -> None:
    """Box [0,4] x [0,2]: radius 1 at y = 1; a triangle's incircle; empty raises."""
    ball = chebyshev_center(_box([0, 0], [4, 2]))
    assert ball.radius == pytest.approx(1.0) and ball.centre[1] == pytest.approx(1.0)
    tri = HPolyhedron([[-1, 0], [0, -1], [1, 1]], [0, 0, 1])  # legs 1, incircle r = 1/(2+sqrt2)
    assert chebyshev_center(tri).radius == pytest.approx(1 / (2 + np.sqrt(2)))
    assert chebyshev_center(HPolyhedron([[1.0, 0.0]], [0.0])).radius == np.inf
    with pytest.raises(EmptySetError, match="empty"):
        chebyshev_center(HPolyhedron([[1.0], [-1.0]], [-1.0, -1.0]))


@pytest.mark.parametrize("poly", [
    HPolyhedron([[1, 0, 0], [0, 1, 0]], [1, 2], [[0, 0, 1]], [3]),
    VPolyhedron([[0.5, 0, 0], [1, 2, 3]], rays=[[0, 1, 0]], lines=[[0, 0, 1]]),
])
def test_cdd_text_round_trip(poly) -> None:
    """format_cdd then parse_cdd returns the same rows, with equalities/lines as linearity."""
    text = format_cdd(poly, comments=("round trip",))
    assert text.startswith("* round trip\n") and "linearity 1 1" in text
    back = parse_cdd(text).polyhedron
    if isinstance(poly, HPolyhedron):
        np.testing.assert_allclose(back.A, poly.A)
        np.testing.assert_allclose(back.b, poly.b)
        np.testing.assert_allclose(back.A_eq, poly.A_eq)
        np.testing.assert_allclose(back.b_eq, poly.b_eq)
    else:
        np.testing.assert_allclose(back.vertices, poly.vertices)
        np.testing.assert_allclose(back.rays, poly.rays)
        np.testing.assert_allclose(back.lines, poly.lines)


@pytest.mark.parametrize(("text", "message"), [
    ("begin\n 1 2 real\n 1 1\nend\n", "no 'H-representation'"),
    ("H-representation\nbegin\n 2 3 real\n 1 1 1\nend\n", "line 5: 'end' after 1 rows; line 3"),
    ("H-representation\nbegin\n 1 2 real\n 1 x\nend\n", "line 4: cannot read number 'x'"),
    ("V-representation\nbegin\n 1 2 real\n 2 1\nend\n", "V rows must start with 1"),
    ("H-representation\nlinearity 1 5\nbegin\n 1 2 real\n 1 1\nend\n", "linearity row 5"),
])
def test_cdd_parse_errors_name_the_line(text: str, message: str) -> None:
    """Malformed cddlib text raises PolyhedronError with where and what."""
    with pytest.raises(PolyhedronError, match=message):
        parse_cdd(text)


def test_rational_entries_are_exact() -> None:
    """cddlib's rational number type p/q is read exactly."""
    data = parse_cdd("H-representation\nbegin\n 1 3 rational\n 1/3 -2/3 1\nend\n")
    np.testing.assert_allclose(data.polyhedron.A, [[2 / 3, -1]])
    assert data.polyhedron.b[0] == pytest.approx(1 / 3) and data.number_type == "rational"
