"""The Minkowski sum grown from support queries against the pairwise sum it replaces.

Differential: the same facets and extreme generators as ``method="pairwise"`` on every library
stance, on seeded random stances with fmin and fmax and on random polytopes. Independent: the
support function of the H-form (by LP) equals the sum of the summands' support functions.
"""

from __future__ import annotations

import importlib

import numpy as np
import pytest

from feasibility.contacts import PointContact, PolygonContact, PyramidSpec, RectangleContact
from feasibility.exceptions import InvalidInputError
from feasibility.lp import LpStatus, solve_lp
from feasibility.polyhedra import HPolyhedron, VPolyhedron, minkowski_sum_with_facets, verify_pair
from feasibility.spatial import ReferenceFrame, Transform
from feasibility.stance.stance import Stance
from feasibility.stance.wrench_set import wrench_coordinates
from scenes import list_library, load_library_scene, scene_to_stance

INNER4 = PyramidSpec("inner", 4)


def _summands(stance: Stance) -> list[VPolyhedron]:
    m = wrench_coordinates(stance).matrix
    return [c.wrench_cone(ReferenceFrame.WORLD).v.linear_map(m) for c in stance.contacts]


def _random_stance(seed: int, n: int) -> Stance:
    """n contacts around a 0.6 m box: rectangles with fmin and fmax, points, polygons with fmin."""
    rng = np.random.default_rng(seed)
    contacts = []
    for i in range(n):
        pose = Transform.from_rpy(translation=rng.uniform([-0.3, -0.3, 0.0], [0.3, 0.3, 0.4]),
                                  rpy=rng.uniform([-0.3, -0.3, -np.pi], [0.3, 0.3, np.pi]))
        mu = float(rng.uniform(0.4, 0.9))
        fmin, fmax = float(rng.uniform(5, 30)), float(rng.uniform(300, 800))
        if i % 3 == 0:
            contacts.append(RectangleContact.centred(f"rect{i}", pose, size=(0.2, 0.1), fmin=fmin,
                                                     fmax=fmax, friction=mu, pyramid=INNER4))
        elif i % 3 == 1:
            contacts.append(PointContact(f"point{i}", pose, friction=mu, pyramid=INNER4))
        else:
            angles = np.sort(rng.uniform(0, 2 * np.pi, 5))
            contacts.append(PolygonContact(f"poly{i}", pose, friction=mu, pyramid=INNER4,
                                           vertices=0.06 * np.c_[np.cos(angles), np.sin(angles)],
                                           fmin=fmin))
    return Stance(contacts, mass=60.0)


def _same_facets(a: HPolyhedron, b: HPolyhedron, tol: float) -> None:
    assert a.A.shape == b.A.shape
    rows_a, rows_b = np.hstack([a.A, a.b[:, None]]), np.hstack([b.A, b.b[:, None]])
    dist = np.abs(rows_a[:, None, :] - rows_b[None, :, :]).max(axis=2)
    assert dist.min(axis=1).max() <= tol  # every facet of a is one of b
    assert dist.min(axis=0).max() <= tol  # and conversely


def _same_points(a: np.ndarray, b: np.ndarray, tol: float) -> None:
    assert a.shape == b.shape
    if a.shape[0]:
        dist = np.abs(a[:, None, :] - b[None, :, :]).max(axis=2)
        assert dist.min(axis=1).max() <= tol
        assert dist.min(axis=0).max() <= tol


def _check_support_function(summands: list[VPolyhedron], h: HPolyhedron, seed: int) -> None:
    """max c . x over {A x <= b} (LP) = sum_k max_j c . v_kj for directions c in P's polar."""
    rng = np.random.default_rng(seed)
    rays = np.vstack([s.rays for s in summands])
    checked = 0
    for _ in range(60):
        c = -h.A[rng.choice(h.A.shape[0], 3)].T @ rng.uniform(0.1, 1.0, 3)  # bounded below
        if rays.shape[0] and np.min(rays @ c) < 0:
            continue
        res = solve_lp(c, A_ub=h.A, b_ub=h.b)
        assert res.status is LpStatus.OPTIMAL
        expected = sum(float(np.min(s.vertices @ c)) for s in summands)
        assert res.optimum() == pytest.approx(expected, rel=1e-7, abs=1e-7)
        checked += 1
    assert checked >= 30


@pytest.mark.parametrize("name", [e.name for e in list_library()])
def test_library_stance_same_as_pairwise(name: str) -> None:
    summands = _summands(scene_to_stance(load_library_scene(name)))
    v, h = minkowski_sum_with_facets(summands, method="support")
    v_ref, h_ref = minkowski_sum_with_facets(summands, method="pairwise")
    _same_facets(h, h_ref, 1e-9)
    _same_points(v.vertices, v_ref.vertices, 1e-9)
    _same_points(v.rays, v_ref.rays, 1e-9)
    assert verify_pair(h, v).ok


@pytest.mark.parametrize("n", [1, 2])
def test_random_stance_with_force_limits_same_as_pairwise(n: int) -> None:
    summands = _summands(_random_stance(n, n))
    v, h = minkowski_sum_with_facets(summands, method="support")
    v_ref, h_ref = minkowski_sum_with_facets(summands, method="pairwise")
    _same_facets(h, h_ref, 1e-9)
    _same_points(v.vertices, v_ref.vertices, 1e-9)
    _same_points(v.rays, v_ref.rays, 1e-9)


def test_three_contacts_with_fmax() -> None:
    """Both sums met an ambiguous sign test here before the extended-precision certificate
    (issue 18); now they agree, and the support function of the facets is the summands'."""
    summands = _summands(_random_stance(3, 3))
    v, h = minkowski_sum_with_facets(summands)
    assert verify_pair(h, v).ok
    assert (v.vertices.shape[0], v.rays.shape[0], h.A.shape[0]) == (399, 23, 1993)
    _check_support_function(summands, h, seed=3)
    v_ref, h_ref = minkowski_sum_with_facets(summands, method="pairwise")
    _same_facets(h, h_ref, 1e-9)
    _same_points(v.vertices, v_ref.vertices, 1e-9)


@pytest.mark.parametrize("dim,seed", [(3, 0), (3, 1), (4, 2), (5, 3)])
def test_random_polytopes_same_as_pairwise(dim: int, seed: int) -> None:
    rng = np.random.default_rng(seed)
    summands = [VPolyhedron(rng.normal(size=(8, dim)) * rng.uniform(0.2, 2.0, dim))
                for _ in range(3)]
    v, h = minkowski_sum_with_facets(summands, method="support")
    v_ref, h_ref = minkowski_sum_with_facets(summands, method="pairwise")
    _same_facets(h, h_ref, 1e-9)
    _same_points(v.vertices, v_ref.vertices, 1e-9)
    _check_support_function(summands, h, seed)


def test_squares_sum_to_a_square() -> None:
    square = VPolyhedron([[0, 0], [1, 0], [0, 1], [1, 1]])
    v, h = minkowski_sum_with_facets([square, square.linear_map(np.diag([2.0, 3.0]))],
                                     method="support")
    _same_points(v.vertices, np.array([[0, 0], [3, 0], [0, 4], [3, 4]], dtype=float), 1e-12)
    assert sorted(np.round(h.b / np.abs(h.A).sum(axis=1), 12).tolist()) == [0, 0, 3, 4]


def test_support_method_needs_a_pointed_sum() -> None:
    with_line = VPolyhedron([[0.0, 0.0]], lines=[[1.0, 0.0]])
    segment = VPolyhedron([[0.0, 0.0], [0.0, 1.0]])
    with pytest.raises(InvalidInputError, match="pointed, full-dimensional"):
        minkowski_sum_with_facets([with_line, segment], method="support")
    v, h = minkowski_sum_with_facets([with_line, segment])  # "auto": the pairwise sum
    assert v.lines.shape[0] == 1 and h.A.shape[0] == 2


def test_row_insertion_unchanged_after_an_ambiguous_row() -> None:
    """A row inside a ray's ambiguity band raises and leaves the cone as it was."""
    from feasibility.exceptions import NumericalError
    from feasibility.polyhedra.dd_row_insertion import RowInsertion
    from feasibility.tolerances import DEFAULT_TOLERANCES

    state = RowInsertion(np.eye(3), DEFAULT_TOLERANCES)  # the positive orthant: rays e1, e2, e3
    near = np.array([1e-11, 1.0, -1.0]) / np.sqrt(2.0)  # through e1 within (1e-12, 5e-11)
    with pytest.raises(NumericalError, match="ambiguity band"):
        state.insert(near)
    assert state.n_rows == 3 and state.rays.shape[0] == 3
    keep = state.insert(np.array([0.0, 1.0, -1.0]) / np.sqrt(2.0))  # y >= z: cuts e3
    assert keep is not None and keep.tolist() == [True, True, False]
    assert state.n_rows == 4
    zero = state.zero_sets()
    new = state.rays[-1]
    assert np.allclose(new, np.array([0.0, 1.0, 1.0]) / np.sqrt(2.0))
    assert zero.shape == (3, 4) and zero[-1].tolist() == [True, False, False, True]


def test_a_vertex_that_raises_is_retried(monkeypatch: pytest.MonkeyPatch) -> None:
    """A vertex whose insertion meets an ambiguous sign test is deferred, then inserted."""
    from feasibility.exceptions import NumericalError
    from feasibility.polyhedra import minkowski_support
    from feasibility.polyhedra.dd_row_insertion import RowInsertion

    summands = _summands(scene_to_stance(load_library_scene("hand-on-wall")))
    v_ref, h_ref = minkowski_sum_with_facets(summands, method="pairwise")
    insert = RowInsertion.insert
    refused: list[int] = []

    def flaky(self: RowInsertion, row: np.ndarray) -> np.ndarray | None:
        if self.n_rows > 40 and len(refused) < 3 and self.n_rows not in refused:
            refused.append(self.n_rows)
            raise NumericalError("double description: test-only ambiguous sign")
        return insert(self, row)

    monkeypatch.setattr(minkowski_support.RowInsertion, "insert", flaky)
    v, h = minkowski_sum_with_facets(summands, method="support")
    assert len(refused) == 3
    _same_facets(h, h_ref, 1e-9)
    _same_points(v.vertices, v_ref.vertices, 1e-9)


def test_a_vertex_that_always_raises_ends_in_the_pairwise_sum(
        monkeypatch: pytest.MonkeyPatch) -> None:
    """Deferred vertices that never insert raise ("support"); "auto" takes the pairwise sum."""
    from feasibility.exceptions import NumericalError
    from feasibility.polyhedra import minkowski_support
    from feasibility.polyhedra.dd_row_insertion import RowInsertion

    summands = _summands(scene_to_stance(load_library_scene("hand-on-wall")))
    v_ref, h_ref = minkowski_sum_with_facets(summands, method="pairwise")
    insert = RowInsertion.insert

    def stuck(self: RowInsertion, row: np.ndarray) -> np.ndarray | None:
        if self.n_rows > 40:
            raise NumericalError("double description: test-only ambiguous sign")
        return insert(self, row)

    monkeypatch.setattr(minkowski_support.RowInsertion, "insert", stuck)
    with pytest.raises(NumericalError, match="test-only"):
        minkowski_sum_with_facets(summands, method="support")
    monkeypatch.undo()

    def raises(*_: object) -> None:
        raise NumericalError("double description: test-only ambiguous sign")

    sum_module = importlib.import_module("feasibility.polyhedra.minkowski_sum")
    monkeypatch.setattr(sum_module, "minkowski_by_support", raises)
    v, h = minkowski_sum_with_facets(summands)  # "auto"
    _same_facets(h, h_ref, 0.0)
    _same_points(v.vertices, v_ref.vertices, 0.0)


def test_an_ill_conditioned_ray_is_decided_in_extended_precision(
        monkeypatch: pytest.MonkeyPatch) -> None:
    """Rows 0 and 1 differ by 5e-7: the ray e3 on both is known to ~5e-9 in float64, too
    coarse to certify an incidence (4 e > 1e-8); in extended precision to ~3e-12, so a
    row through it is incident and inserts."""
    from feasibility.polyhedra.dd_row_insertion import MAX_ZERO, RowInsertion
    from feasibility.polyhedra.null_vectors import certify_rays
    from feasibility.polyhedra.null_vectors_extended import certify_rays_extended
    from feasibility.tolerances import DEFAULT_TOLERANCES

    t = 5e-7
    w = np.array([[1.0, 0.0, 0.0], [-1.0, t, 0.0], [0.0, 1.0, 1.0]])
    w /= np.linalg.norm(w, axis=1, keepdims=True)
    ray = np.array([[0.0, 0.0, 1.0]])
    zero = np.array([[True, True, False]])
    _, e64 = certify_rays(ray, zero, w, np.einsum("ij,ik->ijk", w, w).reshape(3, 9))
    rays_x, e_x = certify_rays_extended(ray, zero, w)
    assert 4 * e64[0] > MAX_ZERO  # float64 cannot certify an incidence on this ray
    assert 4 * e_x[0] < 1e-10
    assert np.abs(rays_x[0] - ray[0]).max() <= 1e-15
    state = RowInsertion(w, DEFAULT_TOLERANCES)
    assert state.insert(np.array([0.0, 1.0, 0.0])) is None  # y >= 0: through e3, cuts nothing
    on_e3 = [i for i, r in enumerate(state.rays) if np.allclose(r, [0.0, 0.0, 1.0])]
    assert len(on_e3) == 1 and state.zero_sets()[on_e3[0]].tolist() == [True, True, False, True]
    from feasibility.exceptions import NumericalError  # without the extended certificate:

    insertion = importlib.import_module("feasibility.polyhedra.dd_row_insertion")
    monkeypatch.setattr(insertion, "certify_rays_extended",
                        lambda r, z, w: (r, np.full(r.shape[0], np.inf)))
    with pytest.raises(NumericalError, match="known only to"):
        RowInsertion(w, DEFAULT_TOLERANCES).insert(np.array([0.0, 1.0, 0.0]))
