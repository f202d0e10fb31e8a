"""Intersection of H-polyhedra, followed by redundancy removal, and containment tests."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from feasibility.exceptions import PolyhedronError
from feasibility.lp import LpStatus, solve_lp
from feasibility.polyhedra.h_polyhedron import HPolyhedron
from feasibility.polyhedra.redundancy import canonical_h
from feasibility.polyhedra.v_polyhedron import VPolyhedron
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances

__all__ = ["h_contains_h", "h_contains_v", "intersect"]


def intersect(polyhedra: Sequence[HPolyhedron], *,
              tolerances: Tolerances = DEFAULT_TOLERANCES) -> HPolyhedron:
    """Return the canonical H-form of P_1 ∩ ... ∩ P_k (same coordinates and frame)."""
    if not polyhedra:
        raise PolyhedronError("intersect needs at least one polyhedron")
    total = polyhedra[0]
    for other in polyhedra[1:]:
        total = total.intersect(other)
    return canonical_h(total, tolerances=tolerances)


def h_contains_v(outer: HPolyhedron, inner: VPolyhedron, *,
                 tolerances: Tolerances = DEFAULT_TOLERANCES) -> bool:
    """Whether conv(V) + cone(R) + span(L) ⊆ {A x <= b, A_eq x = b_eq}: every generator checked.

    Violations are measured on unit-norm rows, relative to max(1, |vertex|).
    """
    if inner.is_empty:
        return True
    h = outer.normalized()
    tol = tolerances.verify
    scale = np.maximum(1.0, np.linalg.norm(inner.vertices, axis=1))
    checks = [
        ((inner.vertices @ h.A.T - h.b) / scale[:, None]).max(initial=-np.inf) <= tol,
        (inner.rays @ h.A.T).max(initial=-np.inf) <= tol,
        np.abs(inner.lines @ h.A.T).max(initial=0.0) <= tol,
        (np.abs(inner.vertices @ h.A_eq.T - h.b_eq) / scale[:, None]).max(initial=0.0) <= tol,
        np.abs(inner.rays @ h.A_eq.T).max(initial=0.0) <= tol,
        np.abs(inner.lines @ h.A_eq.T).max(initial=0.0) <= tol,
    ]
    return bool(all(checks))


def h_contains_h(outer: HPolyhedron, inner: HPolyhedron, *,
                 tolerances: Tolerances = DEFAULT_TOLERANCES) -> bool:
    """Whether inner ⊆ outer, by one LP per row of `outer` (max a_j x over inner <= b_j)."""
    if outer.dim != inner.dim:
        raise PolyhedronError(f"dimensions differ: {outer.dim} and {inner.dim}")
    h = outer.normalized()
    rows = [(a, b) for a, b in zip(h.A, h.b, strict=True)]
    rows += [(a, b) for a, b in zip(h.A_eq, h.b_eq, strict=True)]
    rows += [(-a, -b) for a, b in zip(h.A_eq, h.b_eq, strict=True)]
    for a, b in rows:
        res = solve_lp(-a, A_ub=inner.A, b_ub=inner.b, A_eq=inner.A_eq, b_eq=inner.b_eq)
        if res.status is LpStatus.INFEASIBLE:
            return True  # the empty set is contained in everything
        if res.status is LpStatus.UNBOUNDED or -res.optimum() > b + tolerances.verify:
            return False
    return True
