"""The LP-grown H -> V (cone_rays_by_lp) against the double description and known answers.

Both methods must give the same vertices, rays and lines on every input; where the LP method
cannot certify a step it hands over to the double description, so the tests also check that
it really ran (not its fallback) where it should.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import feasibility.polyhedra.cone_dd as cone_dd
from feasibility.contacts import PyramidSpec, RectangleContact
from feasibility.exceptions import InvalidInputError, NumericalError
from feasibility.lp import LpStatus, solve_lp
from feasibility.polyhedra import HPolyhedron, VPolyhedron, h_to_v, parse_cdd, v_to_h
from feasibility.polyhedra.cone_dd import cone_generators
from feasibility.spatial import ReferenceFrame, Transform
from tests.conftest import CDD_DIR

# cddlib corpus inputs on which the LP method must certify every step itself (no fallback);
# the others are infeasible, not full-dimensional, or (rhomtria) have vertices 1e-10 apart.
_LP_CERTIFIES = ["examples-ine_cross8.ine", "examples-ine_cross6.ine", "examples-ine_cube6.ine",
                 "examples-ine3d_icododeca.ine", "examples-ine3d_dodeca.ine",
                 "examples-ine_sampleh7.ine", "examples-ine_ex1.ine", "examples_project1.ine",
                 "examples-ext_cyclic12-6.ext", "examples-ext_ccc5.ext", "examples-ext_ccp5.ext",
                 "examples-ext_reg24-5.ext"]
_CORPUS = sorted(p.name for p in CDD_DIR.iterdir() if p.suffix in (".ine", ".ext"))


@pytest.fixture
def lp_runs(monkeypatch: pytest.MonkeyPatch) -> list[str]:
    """Record each call of the LP method: "ok" or the reason it handed over to the DD."""
    calls: list[str] = []
    original = cone_dd.rays_by_lp

    def recording(*args, **kwargs):
        try:
            out = original(*args, **kwargs)
        except cone_dd.LpRaysAbandoned as exc:
            calls.append(str(exc))
            raise
        calls.append("ok")
        return out

    monkeypatch.setattr(cone_dd, "rays_by_lp", recording)
    return calls


def _h_of(name: str) -> HPolyhedron:
    data = parse_cdd((CDD_DIR / name).read_text())
    return data.polyhedron if name.endswith(".ine") else v_to_h(data.polyhedron)


def _same_rows(a: np.ndarray, b: np.ndarray, tol: float) -> bool:
    """The same set of rows, to `tol` relative to the largest entry."""
    if a.shape != b.shape:
        return False
    if a.size == 0:
        return True
    scale = max(1.0, float(np.abs(a).max()))
    dist = np.linalg.norm(a[:, None, :] - b[None, :, :], axis=2) / scale
    return bool(dist.min(axis=1).max() < tol and dist.min(axis=0).max() < tol)


def _assert_same_v(v1: VPolyhedron, v2: VPolyhedron) -> None:
    assert _same_rows(v1.vertices, v2.vertices, 1e-9)
    assert _same_rows(v1.rays, v2.rays, 1e-9)
    assert v1.lines.shape == v2.lines.shape
    if v1.lines.size:  # the same span: each basis projects onto the other without loss
        assert np.allclose(v1.lines @ v2.lines.T @ v2.lines, v1.lines, atol=1e-9)


@pytest.mark.parametrize("name", _CORPUS)
def test_corpus_lp_equals_dd(name: str, lp_runs: list[str]) -> None:
    """Every corpus polyhedron: method "lp" gives the double description's V-form."""
    h = _h_of(name)
    _assert_same_v(h_to_v(h, method="lp"), h_to_v(h, method="dd"))
    if name in _LP_CERTIFIES:
        assert lp_runs == ["ok"]


def _cwc_contacts() -> list[RectangleContact]:
    """Four rectangles (thesis model, inner 4-edge pyramids, fmin = 0) at distinct poses."""
    pyramid = PyramidSpec(kind="inner", edges=4)
    foot = {"extent_x": (-0.08, 0.13), "extent_y": (-0.045, 0.05)}
    knee = {"extent_x": (-0.05, 0.05), "extent_y": (-0.04, 0.04)}
    hand = {"extent_x": (-0.06, 0.06), "extent_y": (-0.04, 0.04)}
    poses = [((0.0, 0.11, 0.0), (0.0, 0.0, 0.1), 0.7, foot),
             ((0.08, -0.12, 0.02), (0.05, -0.1, -0.2), 0.7, foot),
             ((0.3, -0.1, 0.05), (0.0, -0.4, 0.1), 0.6, knee),
             ((0.6, 0.3, 1.0), (0.0, -np.pi / 2, 0.0), 0.5, hand)]
    return [RectangleContact(f"c{k}", Transform.from_rpy(translation=xyz, rpy=rpy),
                             friction=mu, pyramid=pyramid, **shape)
            for k, (xyz, rpy, mu, shape) in enumerate(poses)]


def _extreme_generators(rays: np.ndarray) -> np.ndarray:
    """The generators that no LP writes as a conic combination of the others (unit norm)."""
    keep = []
    for k in range(len(rays)):
        others = np.delete(rays, k, axis=0)
        res = solve_lp(np.zeros(len(others)), A_eq=others.T, b_eq=rays[k], bounds=(0.0, None))
        keep.append(res.status is not LpStatus.OPTIMAL)
    out = rays[np.array(keep)]
    return out / np.linalg.norm(out, axis=1, keepdims=True)


def test_four_contact_wrench_cone_rays_are_its_extreme_generators(lp_runs: list[str]) -> None:
    """H -> V of the 4-contact wrench cone's facets gives back exactly its extreme generators.

    The 64 corner-pyramid edges (world frame, torques scaled by 0.1 m as in wrench_set) span a
    cone with 334 facets; an LP per generator says which 40 are extreme. The LP method
    (which "auto" picks here: 334 rows in 6 dimensions) must return those 40, certified.
    """
    scale = np.diag([1, 1, 1, 10, 10, 10.0])  # (f, tau / 0.1 m)
    gens = np.vstack([c.wrench_cone(ReferenceFrame.WORLD).v.rays @ scale
                      for c in _cwc_contacts()])
    expected = _extreme_generators(gens)
    h = v_to_h(VPolyhedron.cone(gens))
    assert (h.n_inequalities, expected.shape[0]) == (334, 40)
    v = h_to_v(h)
    assert lp_runs == ["ok"]
    assert _same_rows(v.rays, expected, 1e-9)
    assert (v.rays @ h.A.T).max() <= 1e-12  # every ray satisfies every facet
    _assert_same_v(v, h_to_v(h, method="dd"))


def test_many_facets_few_vertices_polytope(lp_runs: list[str]) -> None:
    """20 random points on the 5-sphere: V -> H has hundreds of facets; H -> V gives the points."""
    points = np.random.default_rng(3).normal(size=(20, 5))
    points /= np.linalg.norm(points, axis=1, keepdims=True)
    h = v_to_h(VPolyhedron(points))
    assert h.n_inequalities >= 20 * 6  # "auto" takes the LP method
    v = h_to_v(h)
    assert lp_runs == ["ok"]
    assert _same_rows(v.vertices, points, 1e-9)


def test_lineality_and_equalities_reduce_before_the_lp_method(lp_runs: list[str]) -> None:
    """A 90-gon times a line, inside a plane of R^4: 90 vertices, one line, the equality kept."""
    angles = np.linspace(0.0, 2 * np.pi, 90, endpoint=False)
    a2 = np.column_stack([np.cos(angles), np.sin(angles)])
    a = np.hstack([a2, np.zeros((90, 2))])  # x3 free (a line), x4 fixed by an equality
    h = HPolyhedron(a, np.ones(90), np.array([[0.0, 0.0, 0.0, 1.0]]), np.array([0.5]))
    v = h_to_v(h, method="lp")
    assert lp_runs == ["ok"]
    assert v.vertices.shape == (90, 4) and v.rays.shape[0] == 0 and v.lines.shape[0] == 1
    assert np.allclose(np.abs(v.lines[0]), [0, 0, 1, 0], atol=1e-12)
    assert np.allclose(v.vertices[:, 3], 0.5, atol=1e-12)
    radius = np.linalg.norm(v.vertices[:, :2], axis=1)
    assert np.allclose(radius, 1.0 / np.cos(np.pi / 90), atol=1e-12)  # the 90-gon's corners


@settings(max_examples=60, deadline=None)
@given(st.integers(6, 14), st.integers(3, 5), st.integers(0, 2**31 - 1))
def test_degenerate_integer_polytopes_lp_equals_dd(n: int, d: int, seed: int) -> None:
    """Integer point clouds (many points on common facets): both methods, same vertices."""
    points = np.random.default_rng(seed).integers(-3, 4, size=(n, d)).astype(float)
    try:
        h = v_to_h(VPolyhedron(points))
        v_dd = h_to_v(h, method="dd")
    except NumericalError:
        return
    if v_dd.vertices.shape[0] == 0 or v_dd.lines.shape[0]:
        return
    v_lp = h_to_v(h, method="lp")
    _assert_same_v(v_lp, v_dd)


def test_unknown_method_is_rejected() -> None:
    with pytest.raises(InvalidInputError, match="method must be one of"):
        cone_generators(np.eye(3), method="qhull")
