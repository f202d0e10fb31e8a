"""Tests of PolygonContact: a pyramid at each vertex of a convex ccw polygon."""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.contacts import PolygonContact, PyramidSpec, RectangleContact
from feasibility.exceptions import InvalidInputError
from feasibility.lp import LpStatus, solve_lp
from feasibility.polyhedra.double_description import h_to_v
from feasibility.polyhedra.h_polyhedron import HPolyhedron
from feasibility.spatial import Transform

TRIANGLE = [[0.0, 0.0], [0.2, 0.0], [0.05, 0.12]]
INNER = PyramidSpec("inner", 4)


def _polygon(vertices, friction=0.5, pyramid=INNER, **kwargs) -> PolygonContact:
    return PolygonContact("pad", Transform.identity(), vertices=vertices, friction=friction,
                          pyramid=pyramid, **kwargs)


def test_rectangle_polygon_equals_the_corners_model() -> None:
    """TORO's foot as a 4-vertex polygon has the corners model's set: same rays, and its
    double-description facets equal Caron's closed form up to scale."""
    rect = RectangleContact("f", Transform.identity(), extent_x=(-0.08, 0.13),
                            extent_y=(-0.045, 0.05), friction=0.5, pyramid=INNER,
                            model="corners")
    poly = _polygon(rect.corners())
    assert np.allclose(poly.span_matrix().rays, rect.span_matrix().rays, atol=0)
    a_poly, a_rect = poly.face_matrix().A, rect.face_matrix().A
    a_rect = a_rect / np.linalg.norm(a_rect, axis=1, keepdims=True)
    assert a_poly.shape == a_rect.shape == (17, 6)
    assert np.all(np.linalg.norm(a_poly[:, None] - a_rect[None], axis=2).min(axis=1) < 1e-12)


def test_frictionless_triangle_is_its_cop_triangle() -> None:
    """friction 0: f_x = f_y = tau_z = 0 and, at f_z = 1, the CoP (-tau_y, tau_x) ranges over
    the triangle: h_to_v of the section gives its three vertices."""
    h = _polygon(TRIANGLE, friction=0.0).face_matrix()
    assert np.array_equal(h.A_eq, np.eye(6)[[0, 1, 5]])
    section = HPolyhedron(h.A, h.b, np.vstack([h.A_eq, np.eye(6)[2]]),
                          np.concatenate([h.b_eq, [1.0]]))
    cops = h_to_v(section).vertices[:, [4, 3]] * [-1.0, 1.0]
    assert cops.shape == (3, 2)
    assert np.all(np.linalg.norm(cops[:, None] - np.array(TRIANGLE)[None], axis=2)
                  .min(axis=1) < 1e-12)


def test_triangle_cop_extremes_by_lp() -> None:
    """LP over the frictional triangle's face at f_z = 1: max p_x = 0.2, max p_y = 0.12."""
    h = _polygon(TRIANGLE).face_matrix()
    a_eq, b_eq = np.eye(6)[[2]], [1.0]
    px = solve_lp(np.eye(6)[4], A_ub=h.A, b_ub=h.b, A_eq=a_eq, b_eq=b_eq)  # min tau_y
    py = solve_lp(-np.eye(6)[3], A_ub=h.A, b_ub=h.b, A_eq=a_eq, b_eq=b_eq)
    assert px.status is LpStatus.OPTIMAL and py.status is LpStatus.OPTIMAL
    assert np.isclose(-px.objective, 0.2, atol=1e-12)
    assert np.isclose(-py.objective, 0.12, atol=1e-12)


def test_force_points_are_the_vertices() -> None:
    """force_points() is the vertex list at z = 0; the rays are 4 per vertex."""
    c = _polygon(TRIANGLE)
    assert np.array_equal(c.force_points(), np.column_stack([TRIANGLE, np.zeros(3)]))
    assert c.span_matrix().rays.shape == (12, 6)


def test_stores_a_read_only_copy_of_the_vertices() -> None:
    """Mutating the input array does not change the contact; vertices cannot be written."""
    v = np.array(TRIANGLE)
    c = _polygon(v)
    v[0, 0] = 9.0
    assert np.array_equal(c.vertices, TRIANGLE)
    with pytest.raises(ValueError, match="read-only"):
        c.vertices[0, 0] = 1.0


@pytest.mark.parametrize(
    ("vertices", "message"),
    [
        (TRIANGLE[::-1], "vertices must form a strictly convex polygon in counter-clockwise "
                         "order, got a clockwise turn at vertex 0"),
        ([[0, 0], [0.1, 0], [0.2, 0], [0.1, 0.1]],
         "vertices must form a strictly convex polygon in counter-clockwise order, got a "
         "straight turn at vertex 1"),
        ([[0, 0], [0.2, 0], [0.2, 0.1], [0.15, 0.02], [0, 0.1]],
         "vertices must form a strictly convex polygon in counter-clockwise order, got a "
         "clockwise turn at vertex 3"),
        ([[np.cos(a), np.sin(a)] for a in 4 * np.pi * np.arange(5) / 5],
         "vertices must form a simple convex polygon, got one that winds 2 times"),
        ([[0, 0], [0, 0], [0.1, 0.1]], "vertices must be distinct, got vertex 0 repeated"),
        ([[0, 0], [0.1, 0]], "Expected vertices to have shape (k, 2) with k >= 3 but got (2, 2)"),
        ([[0, 0, 0], [1, 0, 0], [0, 1, 0]],
         "Expected vertices to have shape (k, 2) with k >= 3 but got (3, 3)"),
        ([[0, 0], [np.nan, 0], [0, 1]], "vertices must be finite"),
    ],
)
def test_constructor_rejects_bad_polygons(vertices, message) -> None:
    """Non-convex, clockwise, degenerate or malformed vertex lists fail with a clear message."""
    with pytest.raises(InvalidInputError) as err:
        _polygon(vertices)
    assert str(err.value) == message
