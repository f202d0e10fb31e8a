"""The simplicial fast path of the double description against the general path.

Random affine images of the standard d-simplex (d = 2..12), both directions through the public
h_to_v / v_to_h: the fast path must be taken, agree with the row-by-row method (the fast path
switched off), and pass verify_pair with the exact incidence counts of a simplex (each vertex on
d facets, each facet through d vertices). Inputs with redundant rows or generators, and
degenerate ones (a non-simplicial homogenisation, implicit equalities), must not take it and still
give the right answer.
"""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.polyhedra import HPolyhedron, VPolyhedron, cone_dd, h_to_v, v_to_h, verify_pair
from feasibility.polyhedra.simplex_fast_path import simplicial_rays
from feasibility.tolerances import DEFAULT_TOLERANCES

DIMS = list(range(2, 13))


@pytest.fixture
def fast_path_calls(monkeypatch) -> list[bool]:
    """Record, for each kernel call, whether the simplicial fast path answered."""
    taken: list[bool] = []

    def spy(work, tol):
        found = simplicial_rays(work, tol)
        taken.append(found is not None)
        return found

    monkeypatch.setattr(cone_dd, "simplicial_rays", spy)
    return taken


def _general(monkeypatch, convert, source):
    """`convert(source)` with the fast path switched off (the row-by-row method)."""
    with monkeypatch.context() as patch:
        patch.setattr(cone_dd, "simplicial_rays", lambda work, tol: None)
        return convert(source)


def _affine_simplex(d: int, seed: int) -> tuple[np.ndarray, HPolyhedron]:
    """Vertices (d + 1, d) of a random affine image of the standard simplex, and its facets."""
    rng = np.random.default_rng(seed)
    m = rng.normal(size=(d, d)) + 2.0 * np.eye(d)
    t = rng.normal(size=d) * 3.0
    vertices = np.vstack([np.zeros(d), np.eye(d)]) @ m.T + t
    # x = M y + t with y >= 0, sum y <= 1: y = M^-1 (x - t)
    m_inv = np.linalg.inv(m)
    a = np.vstack([-m_inv, np.ones(d) @ m_inv])
    b = np.concatenate([-m_inv @ t, [1.0 + np.ones(d) @ m_inv @ t]])
    return vertices, HPolyhedron(a, b)


def _sorted_rows(rows: np.ndarray) -> np.ndarray:
    return rows[np.lexsort(np.round(rows, 8).T[::-1])]


def _simplex_incidences(h: HPolyhedron, v: VPolyhedron, d: int) -> None:
    report = verify_pair(h, v)
    assert report.ok, report
    assert report.dimension == d
    hn = h.normalized()
    slack = v.vertices @ hn.A.T - hn.b
    scale = np.maximum(1.0, np.linalg.norm(v.vertices, axis=1))[:, None]
    tight = np.abs(slack / scale) <= DEFAULT_TOLERANCES.incidence
    assert v.vertices.shape[0] == d + 1 and v.rays.shape[0] == 0
    assert hn.A.shape[0] == d + 1
    assert np.all(tight.sum(axis=1) == d)  # each vertex on exactly d facets
    assert np.all(tight.sum(axis=0) == d)  # each facet through exactly d vertices


@pytest.mark.parametrize("d", DIMS)
def test_h_to_v_of_a_simplex_takes_the_fast_path_and_agrees(d, monkeypatch, fast_path_calls):
    vertices, h = _affine_simplex(d, seed=d)
    v = h_to_v(h)
    assert fast_path_calls == [True]
    general = _general(monkeypatch, h_to_v, h)
    assert np.allclose(_sorted_rows(v.vertices), _sorted_rows(general.vertices), atol=1e-9)
    assert np.allclose(_sorted_rows(v.vertices), _sorted_rows(vertices), atol=1e-9)
    _simplex_incidences(h, v, d)


@pytest.mark.parametrize("d", DIMS)
def test_v_to_h_of_a_simplex_takes_the_fast_path_and_agrees(d, monkeypatch, fast_path_calls):
    vertices, _ = _affine_simplex(d, seed=100 + d)
    v = VPolyhedron(vertices)
    h = v_to_h(v)
    assert fast_path_calls == [True]
    general = _general(monkeypatch, v_to_h, v)
    rows = np.hstack([h.A, h.b[:, None]])
    assert np.allclose(_sorted_rows(rows),
                       _sorted_rows(np.hstack([general.A, general.b[:, None]])), atol=1e-9)
    _simplex_incidences(h, v, d)


@pytest.mark.parametrize("d", [2, 5, 12])
def test_a_pointed_simplicial_cone_takes_the_fast_path(d, monkeypatch, fast_path_calls):
    """A x <= 0 with d independent rows: the rays are the columns of -A^-1."""
    a = np.random.default_rng(d).normal(size=(d, d)) + 2.0 * np.eye(d)
    h = HPolyhedron(a, np.zeros(d))
    v = h_to_v(h)
    assert fast_path_calls == [True]
    expected = -np.linalg.inv(a).T
    expected /= np.linalg.norm(expected, axis=1, keepdims=True)
    assert np.allclose(_sorted_rows(v.rays), _sorted_rows(expected), atol=1e-9)
    assert np.allclose(_sorted_rows(v.rays), _sorted_rows(_general(monkeypatch, h_to_v, h).rays),
                       atol=1e-9)
    assert verify_pair(h, v).ok


@pytest.mark.parametrize("d", [2, 4, 8, 12])
def test_redundant_rows_and_generators_take_the_general_path(d, fast_path_calls):
    vertices, h = _affine_simplex(d, seed=200 + d)
    shifted = HPolyhedron(np.vstack([h.A, h.A[:2]]), np.concatenate([h.b, h.b[:2] + [1.0, 0.0]]))
    v = h_to_v(shifted)  # one row shifted outwards (strictly redundant) and one duplicate
    assert np.allclose(_sorted_rows(v.vertices), _sorted_rows(vertices), atol=1e-9)
    padded = VPolyhedron(np.vstack([vertices, vertices.mean(axis=0), vertices[0]]))
    facets = v_to_h(padded)  # the centroid and a repeated vertex
    assert facets.A.shape[0] == d + 1
    assert fast_path_calls == [False, False]
    _simplex_incidences(h, v, d)
    _simplex_incidences(facets, VPolyhedron(vertices), d)


def test_a_non_simplicial_cone_with_dim_plus_one_rows_takes_the_general_path(fast_path_calls):
    """x >= 0, y >= 0, x + y >= 1: three rows in R^2, two vertices and two rays."""
    h = HPolyhedron(np.array([[-1.0, 0.0], [0.0, -1.0], [-1.0, -1.0]]), np.array([0.0, 0.0, -1.0]))
    v = h_to_v(h)
    assert fast_path_calls == [False]
    assert np.allclose(_sorted_rows(v.vertices), [[0.0, 1.0], [1.0, 0.0]])
    assert np.allclose(_sorted_rows(v.rays), [[0.0, 1.0], [1.0, 0.0]])
    assert verify_pair(h, v).ok


@pytest.mark.parametrize("d", [2, 6])
def test_implicit_equalities_take_the_general_path(d, fast_path_calls):
    """d + 1 rows with x_1 >= 0 and x_1 <= 0: a (d - 1)-simplex-like set, not full-dimensional."""
    a = np.vstack([-np.eye(d)[:1], np.eye(d)[:1], -np.eye(d)[1:]])
    b = np.zeros(d + 1)
    h = HPolyhedron(a, b)  # {x_1 = 0, x_i >= 0}: the origin and d - 1 rays
    v = h_to_v(h)
    assert fast_path_calls == [False]
    assert np.allclose(v.vertices, 0.0)
    assert np.allclose(_sorted_rows(v.rays), np.eye(d)[1:][::-1])
    minimal = HPolyhedron(a[2:], b[2:], np.eye(d)[:1], np.zeros(1))  # rows 0, 1 are x_1 = 0
    assert verify_pair(minimal, v).ok


def test_a_vertex_on_the_extra_row_is_certified_incident(monkeypatch, fast_path_calls):
    """x >= 1, y >= 0, y <= x - 1: the row x >= 1 is redundant but passes through the vertex
    (1, 0), an incidence the fast path certifies (the vertex lies on three rows)."""
    h = HPolyhedron(np.array([[-1.0, 0.0], [0.0, -1.0], [-1.0, 1.0]]), np.array([-1.0, 0.0, -1.0]))
    v = h_to_v(h)
    assert fast_path_calls == [True]
    assert np.allclose(v.vertices, [[1.0, 0.0]])
    assert np.allclose(_sorted_rows(v.rays), [[np.sqrt(0.5), np.sqrt(0.5)], [1.0, 0.0]])
    general = _general(monkeypatch, h_to_v, h)
    assert np.allclose(v.vertices, general.vertices)
    assert np.allclose(_sorted_rows(v.rays), _sorted_rows(general.rays))
    tight = np.abs(v.vertices @ h.normalized().A.T - h.normalized().b) <= 1e-12
    assert tight.sum() == 3
    assert verify_pair(HPolyhedron(h.A[1:], h.b[1:]), v).ok  # row 0 is redundant


def test_a_numerically_singular_basis_is_left_to_the_general_path():
    """Rows whose basis is singular to working precision: no certificate, no fast path."""
    work = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1e-17, 0.0]])
    work /= np.linalg.norm(work, axis=1, keepdims=True)
    assert simplicial_rays(work, DEFAULT_TOLERANCES) is None
    planar = np.vstack([work, [-np.sqrt(0.5), np.sqrt(0.5), 0.0]])  # rank 2 in R^3
    assert simplicial_rays(planar, DEFAULT_TOLERANCES) is None
