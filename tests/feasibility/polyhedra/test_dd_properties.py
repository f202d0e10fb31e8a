"""Property tests (hypothesis) of the double description method on perturbed inputs.

Near-degenerate inputs must come out right or raise NumericalError, never silently drop a vertex
or a facet. "Right" is judged against a brute-force vertex enumeration in exact rational
arithmetic on the very same float input (tests/references.py).
"""

from __future__ import annotations

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from feasibility.exceptions import NumericalError
from feasibility.polyhedra import HPolyhedron, VPolyhedron, h_to_v, v_to_h, verify_pair
from tests.references import exact_polytope_vertices

# Integer polytopes in R^3, several of them degenerate (vertices on more than 3 facets).
_CUBE = (np.vstack([np.eye(3), -np.eye(3)]), np.ones(6))
_OCTAHEDRON = (np.array([[s1, s2, s3] for s1 in (1, -1) for s2 in (1, -1) for s3 in (1, -1)],
                        dtype=float), np.ones(8))
_PYRAMID = (np.array([[0, 0, -1], [2, 0, 1], [-2, 0, 1], [0, 2, 1], [0, -2, 1]], dtype=float),
            np.array([0, 2, 2, 2, 2], dtype=float))
_CUBOCTA = (np.vstack([np.eye(3), -np.eye(3),
                       [[s1, s2, s3] for s1 in (1, -1) for s2 in (1, -1) for s3 in (1, -1)]]),
            np.concatenate([np.ones(6), 2 * np.ones(8)]))
BASES = [_CUBE, _OCTAHEDRON, _PYRAMID, _CUBOCTA]


@st.composite
def perturbed_polytope(draw: st.DrawFn) -> tuple[np.ndarray, np.ndarray]:
    a, b = BASES[draw(st.integers(0, len(BASES) - 1))]
    eps = draw(st.sampled_from([0.0, 1e-15, 1e-13, 1e-11, 1e-9, 1e-7, 1e-5, 1e-3]))
    noise = np.array(draw(st.lists(st.integers(-3, 3), min_size=a.size + b.size,
                                   max_size=a.size + b.size)), dtype=float)
    a2 = a + eps * noise[: a.size].reshape(a.shape)
    b2 = b + eps * noise[a.size :]
    scale = draw(st.sampled_from([1e-3, 1.0, 1e3]))  # row scaling must not matter
    duplicate = draw(st.booleans())
    if duplicate:  # a redundant copy of row 0, scaled
        a2, b2 = np.vstack([a2, 2 * a2[:1]]), np.concatenate([b2, 2 * b2[:1]])
    return a2 * scale, b2 * scale


def _cluster_count(points: np.ndarray, radius: float) -> int:
    """Number of groups of points when points closer than `radius` are merged (single link)."""
    n = points.shape[0]
    parent = list(range(n))

    def find(i: int) -> int:
        while parent[i] != i:
            i = parent[i]
        return i

    for i in range(n):
        for j in range(i + 1, n):
            if np.linalg.norm(points[i] - points[j]) < radius:
                parent[find(i)] = find(j)
    return len({find(i) for i in range(n)})


@given(perturbed_polytope(), st.sampled_from(["dd", "lp"]))
def test_perturbed_polytopes_right_or_loud(problem: tuple[np.ndarray, np.ndarray],
                                           method: str) -> None:
    """h_to_v finds every exact vertex (to 1e-8 relative) or raises NumericalError.

    Both methods: the double description, and the LP-grown cone (which hands over to the
    double description where it cannot certify a step).

    Exact vertices closer than the float resolution of the input (a perturbation of 1e-15
    splits a degenerate vertex into points 1e-15 apart) may come out as one vertex; any two
    exact vertices more than 1e-8 apart must come out as two.
    """
    a, b = problem
    expected = exact_polytope_vertices(a, b)
    scale = max(1.0, float(np.abs(expected).max()))
    try:
        v = h_to_v(HPolyhedron(a, b), method=method)
    except NumericalError:
        return
    assert v.rays.shape[0] == 0 and v.lines.shape[0] == 0
    dist = np.linalg.norm(v.vertices[:, None, :] - expected[None, :, :], axis=2) / scale
    assert dist.min(axis=1).max() < 1e-8  # each of ours is a true vertex
    assert dist.min(axis=0).max() < 1e-8  # each true vertex is found
    n_out = v.vertices.shape[0]
    assert _cluster_count(expected, 1e-8 * scale) <= n_out <= expected.shape[0]


@given(perturbed_polytope())
def test_h_v_h_round_trip(problem: tuple[np.ndarray, np.ndarray]) -> None:
    """H -> V -> H -> V gives the same vertices (to 1e-8 relative) and a certified pair.

    Vertex clusters tighter than 1e-9 (relative) may be resolved differently by the two passes.
    """
    a, b = problem
    try:
        v = h_to_v(HPolyhedron(a, b))
        h = v_to_h(v)
        v2 = h_to_v(h)
    except NumericalError:
        return
    scale = max(1.0, float(np.abs(v.vertices).max()))
    dist = np.linalg.norm(v2.vertices[:, None, :] - v.vertices[None, :, :], axis=2) / scale
    assert dist.min(axis=1).max() < 1e-8 and dist.min(axis=0).max() < 1e-8
    assert _cluster_count(v2.vertices, 1e-9 * scale) == _cluster_count(v.vertices, 1e-9 * scale)
    report = verify_pair(h, v2, rng=np.random.default_rng(0), n_directions=8)
    assert report.max_violation < 1e-9
    assert report.lp_mismatches == 0


@given(st.integers(4, 12), st.integers(2, 5), st.integers(0, 2**31 - 1))
def test_random_v_round_trip(n: int, d: int, seed: int) -> None:
    """Random point clouds: every input point is inside v_to_h, and extreme points are kept."""
    rng = np.random.default_rng(seed)
    points = rng.integers(-5, 6, size=(n, d)).astype(float)  # integer, often degenerate
    try:
        h = v_to_h(VPolyhedron(points))
        v = h_to_v(h)
    except NumericalError:
        return
    assert h.contains(points, tol=1e-9).all()
    # each output vertex is one of the input points
    dist = np.linalg.norm(v.vertices[:, None, :] - points[None, :, :], axis=2).min(axis=1)
    assert dist.max() < 1e-9
    assert verify_pair(h, v, rng=rng, n_directions=5).lp_mismatches == 0
