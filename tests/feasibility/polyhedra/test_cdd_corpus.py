"""Every file of cddlib's example corpus converts to exactly the counts of its README.

The README's answers were computed by cddlib in exact rational arithmetic; see
tests/data/cdd/README.md for the counting conventions (cddlib omits the origin of a
homogeneous cone, counts lines among rays, and counts facets without the trivial 1 >= 0).
"""

from __future__ import annotations

import re

import numpy as np
import pytest

from feasibility.polyhedra import (
    HPolyhedron,
    canonical_h,
    h_to_v,
    parse_cdd,
    prune_v,
    v_to_h,
    verify_pair,
)
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances
from tests.conftest import CDD_DIR

_ROW = re.compile(r"\| `(.+?)` \| (H|V), .*?\| (.*) \|$")
_H_ANSWER = re.compile(r"(\d+) vertices, (\d+) rays \((\d+) of them lines\)")
_V_ANSWER = re.compile(r"(\d+) facets \((\d+) of them equalities\)")


def _corpus() -> list[tuple[str, str, tuple[int, ...]]]:
    rows = []
    for line in (CDD_DIR / "README.md").read_text().splitlines():
        match = _ROW.match(line)
        if match:
            name, kind, answer = match.groups()
            pattern = _H_ANSWER if kind == "H" else _V_ANSWER
            rows.append((name, kind, tuple(int(g) for g in pattern.match(answer).groups())))
    return rows


CORPUS = _corpus()


def test_corpus_is_complete() -> None:
    """The README table lists every example file shipped in the corpus folder."""
    files = {p.name for p in CDD_DIR.iterdir() if p.suffix in (".ine", ".ext")}
    assert {name for name, _, _ in CORPUS} == files
    assert len(CORPUS) == 34


def _cdd_vertex_count(h: HPolyhedron, n_vertices: int, n_rays: int, n_lines: int) -> int:
    """cddlib lists no origin for a homogeneous input unless the set is the origin alone."""
    return 0 if h.is_homogeneous and (n_rays or n_lines) else n_vertices


@pytest.mark.parametrize(("name", "kind", "expected"), CORPUS, ids=[c[0] for c in CORPUS])
def test_corpus_counts(name: str, kind: str, expected: tuple[int, ...]) -> None:
    """Our double description gives cddlib's exact counts, and the result verifies."""
    data = parse_cdd((CDD_DIR / name).read_text())
    rng = np.random.default_rng(7)
    if kind == "H":
        h = data.polyhedron
        v = h_to_v(h)
        n_lines = v.lines.shape[0]
        got = (_cdd_vertex_count(h, v.vertices.shape[0], v.rays.shape[0], n_lines),
               v.rays.shape[0] + n_lines, n_lines)
        # every vertex and ray against every input row
        assert h.contains(v.vertices, tol=1e-9).all()
        if v.rays.size:
            assert (v.rays @ h.normalized().A.T).max() <= 1e-9
        # rhomtria's rounded input has vertex clusters ~1e-10 apart: the hull of our (1e-16
        # accurate) vertices is ill-posed there, so certify against the input rows themselves.
        facets = h if "rhomtria" in name else v_to_h(v)
    else:
        v = data.polyhedron
        cdd_h = v_to_h(v, cdd_convention=True)
        got = (cdd_h.n_inequalities + cdd_h.n_equalities, cdd_h.n_equalities)
        facets = v_to_h(v)
    assert got == expected
    # the minimal pair certifies itself: facets vs generators, minimality, completeness by LP
    generators = v if kind == "H" else h_to_v(facets)
    # For rhomtria, resolve incidences finer than its 1e-10 clusters and skip the LP
    # completeness test, which cannot see below HiGHS's 1e-7 tolerance.
    fine = "rhomtria" in name
    tol = Tolerances(incidence=1e-12, rank=1e-13) if fine else DEFAULT_TOLERANCES
    report = verify_pair(facets, generators, tolerances=tol, rng=rng,
                         n_directions=0 if fine else 25)
    assert report.ok, report


@pytest.mark.parametrize(("name", "kind", "expected"), CORPUS, ids=[c[0] for c in CORPUS])
def test_corpus_lp_redundancy_agrees(name: str, kind: str, expected: tuple[int, ...]) -> None:
    """LP-based canonical forms (independent of the double description) give the same sizes.

    rhomtria is skipped: its rounded input splits vertices only ~1e-10 apart, below what an LP
    at HiGHS's 1e-7 feasibility tolerance can tell apart (the double description resolves them).
    """
    if "rhomtria" in name:
        pytest.skip("vertex clusters 1e-10 apart are below LP resolution")
    data = parse_cdd((CDD_DIR / name).read_text())
    if kind == "H":
        v = h_to_v(data.polyhedron)
        h = v_to_h(v)
    else:
        h = v_to_h(data.polyhedron)
        v = h_to_v(h)
    c = canonical_h(data.polyhedron if kind == "H" else h)
    assert (c.n_inequalities, c.n_equalities) == (h.n_inequalities, h.n_equalities)
    pv = prune_v(v if kind == "H" else data.polyhedron)
    assert pv.vertices.shape[0] == v.vertices.shape[0]
    assert pv.rays.shape[0] == v.rays.shape[0]
    assert pv.lines.shape[0] == v.lines.shape[0]
