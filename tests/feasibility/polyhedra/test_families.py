"""Generated polytope families with closed-form face counts, in up to 8 dimensions."""

from __future__ import annotations

import itertools
from math import comb

import numpy as np
import pytest

from feasibility.polyhedra import HPolyhedron, VPolyhedron, h_to_v, v_to_h, verify_pair


def _cube_h(d: int) -> HPolyhedron:
    return HPolyhedron(np.vstack([np.eye(d), -np.eye(d)]), np.ones(2 * d))


def _cross_v(d: int) -> VPolyhedron:
    return VPolyhedron(np.vstack([np.eye(d), -np.eye(d)]))


def _cyclic_facets(n: int, d: int) -> int:
    """Facet count of the cyclic polytope C(n, d) (Gale's evenness condition)."""
    k = d // 2
    if d % 2:
        return 2 * comb(n - k - 1, k)
    return n * comb(n - k, k) // (n - k)


@pytest.mark.parametrize("d", range(2, 9))
def test_cube(d: int) -> None:
    """The d-cube [-1, 1]^d has 2^d vertices (all ±1 sign vectors) and 2d facets."""
    v = h_to_v(_cube_h(d))
    assert v.vertices.shape == (2**d, d)
    expected = {tuple(s) for s in itertools.product((-1.0, 1.0), repeat=d)}
    assert {tuple(np.round(x, 12)) for x in v.vertices} == expected
    h = v_to_h(v)
    assert (h.n_inequalities, h.n_equalities) == (2 * d, 0)
    assert verify_pair(h, v, rng=np.random.default_rng(d), n_directions=10).ok


@pytest.mark.parametrize("d", range(2, 9))
def test_cross_polytope(d: int) -> None:
    """The d-cross-polytope conv{±e_i} has 2^d facets sum(s_i x_i) <= 1 and 2d vertices."""
    h = v_to_h(_cross_v(d))
    assert h.n_inequalities == 2**d
    signs = np.round(h.A * np.sqrt(d), 12)
    assert {tuple(s) for s in signs} == {tuple(s) for s in itertools.product((-1.0, 1.0), repeat=d)}
    np.testing.assert_allclose(h.b, 1 / np.sqrt(d), atol=1e-12)
    v = h_to_v(h)
    assert v.vertices.shape == (2 * d, d)
    assert verify_pair(h, v, rng=np.random.default_rng(d), n_directions=10).ok


CYCLIC = [(n, d) for d in range(3, 9) for n in (d + 2, d + 4)]


@pytest.mark.parametrize(("n", "d"), CYCLIC, ids=[f"C({n},{d})" for n, d in CYCLIC])
def test_cyclic_polytope(n: int, d: int) -> None:
    """C(n, d) on the moment curve has the facet count of Gale's evenness condition."""
    t = np.linspace(-1.0, 1.0, n)
    points = np.column_stack([t**k for k in range(1, d + 1)])
    h = v_to_h(VPolyhedron(points))
    assert h.n_inequalities == _cyclic_facets(n, d)
    v = h_to_v(h)
    assert v.vertices.shape[0] == n  # every moment-curve point is a vertex
    assert verify_pair(h, v, rng=np.random.default_rng(n * d), n_directions=10).ok


@pytest.mark.parametrize("d", [3, 4, 5, 6])
def test_random_sphere_points_round_trip(d: int) -> None:
    """Random points on a sphere are in convex position: V -> H -> V returns all of them."""
    rng = np.random.default_rng(100 + d)
    points = rng.normal(size=(3 * d + 6, d))
    points /= np.linalg.norm(points, axis=1, keepdims=True)
    h = v_to_h(VPolyhedron(points))
    v = h_to_v(h)
    assert v.vertices.shape[0] == points.shape[0]
    dist = np.linalg.norm(v.vertices[:, None, :] - points[None, :, :], axis=2).min(axis=1)
    assert dist.max() < 1e-9
    assert verify_pair(h, v, rng=rng, n_directions=10).ok


@pytest.mark.parametrize("d", [3, 4, 5, 6])
def test_random_tangent_halfspaces_round_trip(d: int) -> None:
    """Half-spaces tangent to the unit sphere are all facets: H -> V -> H returns each row."""
    rng = np.random.default_rng(200 + d)
    normals = rng.normal(size=(4 * d + 4, d))
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    h = HPolyhedron(np.vstack([normals, np.vstack([np.eye(d), -np.eye(d)])]),
                    np.concatenate([np.ones(normals.shape[0]), 3 * np.ones(2 * d)]))
    v = h_to_v(h)
    back = v_to_h(v)
    # each tangent row reappears (the ±3 box rows are redundant by construction)
    match = np.abs(back.A @ normals.T - 1).min(axis=0)
    assert match.max() < 1e-9
    np.testing.assert_allclose(back.b[np.abs(back.A @ normals.T - 1).argmin(axis=0)], 1.0,
                               atol=1e-9)
    assert back.n_inequalities == normals.shape[0]
    assert verify_pair(back, v, rng=rng, n_directions=10).ok


def test_empty_whole_space_and_point() -> None:
    """Edge cases: the empty set, R^d and a single point convert both ways."""
    empty = HPolyhedron(np.array([[1.0, 0.0], [-1.0, 0.0]]), np.array([-1.0, -1.0]))
    assert h_to_v(empty).is_empty
    assert v_to_h(VPolyhedron.empty(2)).contains([[0.0, 0.0]]).tolist() == [False]
    whole = h_to_v(HPolyhedron.whole_space(3))
    assert whole.lines.shape == (3, 3) and whole.rays.shape[0] == 0
    h = v_to_h(whole)
    assert (h.n_inequalities, h.n_equalities) == (0, 0)
    point = v_to_h(VPolyhedron([[1.0, 2.0, 3.0]]))
    assert (point.n_inequalities, point.n_equalities) == (0, 3)
    np.testing.assert_allclose(np.linalg.solve(point.A_eq, point.b_eq), [1, 2, 3], atol=1e-12)



def _two_foot_wrench_cone() -> np.ndarray:
    """The 32 scaled rays of the wrench cone of two tilted rectangular feet (degenerate)."""
    from feasibility.contacts import PyramidSpec, RectangleContact
    from feasibility.spatial import ReferenceFrame, Transform
    from feasibility.stance.stance import Stance
    from feasibility.stance.wrench_set import wrench_coordinates

    feet = [RectangleContact(name, Transform.from_rpy(translation=xyz, rpy=rpy),
                             pyramid=PyramidSpec(kind="inner", edges=4), friction=0.7,
                             extent_x=(-0.08, 0.13), extent_y=(-0.045, 0.05))
            for name, xyz, rpy in (("left", (0.0, 0.11, 0.0), (0.0, 0.0, 0.1)),
                                   ("right", (0.08, -0.12, 0.02), (0.05, -0.1, -0.2)))]
    stance = Stance(feet, mass=60.0)
    m = wrench_coordinates(stance).matrix
    return np.vstack([c.wrench_cone(ReferenceFrame.WORLD).v.rays @ m.T for c in feet])


def test_algebraic_adjacency_agrees_with_the_combinatorial_test(monkeypatch) -> None:
    """With every adjacency decided by rank (the path of very large candidate sets), the
    degenerate two-foot wrench cone converts to the same 170 facets and 32 extreme rays as
    with the exact combinatorial test (here many candidate pairs are not adjacent)."""
    from feasibility.polyhedra import dd_adjacency

    cone = VPolyhedron.cone(_two_foot_wrench_cone())
    h = v_to_h(cone)
    v = h_to_v(h)
    assert (h.n_inequalities, v.rays.shape[0]) == (170, 32)
    monkeypatch.setattr(dd_adjacency, "_DIRECT_COMBINATORIAL", 0)
    h_rank = v_to_h(cone)
    v_rank = h_to_v(h)
    assert (h_rank.n_inequalities, v_rank.rays.shape[0]) == (170, 32)
    assert (h_rank.A @ h.A.T).max(axis=1).min() > 1 - 1e-9  # the same unit facet rows
    assert (v_rank.rays @ v.rays.T).max(axis=1).min() > 1 - 1e-9  # the same unit rays
