"""Certificates for a pair of representations of one polyhedron.

Every polyhedral result in Stancelab can be re-verified: each facet against every generator, each
vertex against every row, the minimality of both sides by rank tests on the incidences, and
optionally completeness by LPs in random directions (a vertex missing from V makes max c.x over
V smaller than over H for an open set of directions c).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from feasibility.exceptions import InvalidInputError
from feasibility.lp import LpStatus, solve_lp
from feasibility.polyhedra.h_polyhedron import HPolyhedron
from feasibility.polyhedra.subspaces import matrix_rank
from feasibility.polyhedra.v_polyhedron import VPolyhedron
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances

__all__ = ["CertificateReport", "affine_dimension", "verify_pair"]


@dataclass(frozen=True)
class CertificateReport:
    """What :func:`verify_pair` found; ``ok`` is True when every check passed.

    Attributes:
        max_violation: largest violation of any row by any generator, relative to the scale of
            the generators (vertices by max(1, |v|), rays and lines at unit norm).
        worst_row: index of the inequality row with that violation (-1 if none).
        worst_generator: ("vertex" | "ray" | "line", index) of that violation.
        non_facets: inequality rows whose incident generators do not span a facet (redundant).
        non_extreme: ("vertex" | "ray", index) generators that are not extreme (redundant).
        lp_mismatches: directions where max c.x over H and over V disagree (completeness).
        dimension: affine dimension of P.
    """

    max_violation: float
    worst_row: int
    worst_generator: tuple[str, int]
    non_facets: tuple[int, ...]
    non_extreme: tuple[tuple[str, int], ...]
    lp_mismatches: int
    dimension: int
    tolerance: float

    @property
    def ok(self) -> bool:
        """True when every generator satisfies every row and both sides are minimal and complete."""
        return (self.max_violation <= self.tolerance and not self.non_facets
                and not self.non_extreme and self.lp_mismatches == 0)


def affine_dimension(v: VPolyhedron, rel_tol: float = 1e-9) -> int:
    """Affine dimension of P from its generators (-1 for the empty set)."""
    if v.is_empty:
        return -1
    span = np.vstack([v.vertices[1:] - v.vertices[0], v.rays, v.lines])
    if span.shape[0] == 0:
        return 0
    sigma = np.linalg.svd(span, compute_uv=False)
    return int(np.sum(sigma > rel_tol * max(1.0, float(sigma[0]))))


def verify_pair(
    h: HPolyhedron,
    v: VPolyhedron,
    *,
    tolerances: Tolerances = DEFAULT_TOLERANCES,
    rng: np.random.Generator | None = None,
    n_directions: int = 0,
) -> CertificateReport:
    """Check that `h` and `v` describe the same polyhedron, both minimally.

    Args:
        h: H-representation (any row scaling).
        v: V-representation.
        tolerances: ``tolerances.verify`` bounds the relative violation; ``tolerances.rank`` the
            rank tests.
        rng: random generator for the LP completeness test (needed when n_directions > 0).
        n_directions: number of random directions c for which max c.x is compared by LP.

    Returns:
        A :class:`CertificateReport`.
    """
    tol = tolerances.verify
    hn = h.normalized()
    d = h.dim
    if v.is_empty:
        feasible = solve_lp(np.zeros(d), A_ub=hn.A, b_ub=hn.b, A_eq=hn.A_eq, b_eq=hn.b_eq)
        mismatch = int(feasible.status is not LpStatus.INFEASIBLE)
        return CertificateReport(0.0, -1, ("", -1), (), (), mismatch, -1, tol)

    vscale = np.maximum(1.0, np.linalg.norm(v.vertices, axis=1))
    s_v = (v.vertices @ hn.A.T - hn.b) / vscale[:, None]  # (p, m), <= 0 inside
    s_r = v.rays @ hn.A.T
    s_l = np.abs(v.lines @ hn.A.T)
    e_v = np.abs(v.vertices @ hn.A_eq.T - hn.b_eq) / vscale[:, None]
    e_r = np.abs(v.rays @ hn.A_eq.T)
    e_l = np.abs(v.lines @ hn.A_eq.T)
    worst, worst_row, worst_gen = -np.inf, -1, ("", -1)
    blocks = (("vertex", s_v, True), ("ray", s_r, True), ("line", s_l, True),
              ("vertex", e_v, False), ("ray", e_r, False), ("line", e_l, False))
    for label, block, is_ineq in blocks:
        if block.size and block.max() > worst:
            worst = float(block.max())
            gen, row = np.unravel_index(int(np.argmax(block)), block.shape)
            worst_gen = (label, int(gen))
            worst_row = int(row) if is_ineq else -1
    worst = max(worst, 0.0)

    dim = affine_dimension(v, tolerances.rank)
    lin_dim = v.lines.shape[0]
    inc_v = np.abs(s_v) <= tolerances.incidence
    inc_r = np.abs(s_r) <= tolerances.incidence
    homog_v = np.hstack([np.ones((v.vertices.shape[0], 1)), v.vertices])
    homog_r = np.hstack([np.zeros((v.rays.shape[0], 1)), v.rays])
    homog_l = np.hstack([np.zeros((lin_dim, 1)), v.lines])
    non_facets = []
    for j in range(hn.n_inequalities):
        tight = np.vstack([homog_v[inc_v[:, j]], homog_r[inc_r[:, j]], homog_l])
        if not inc_v[:, j].any() or matrix_rank(tight, tolerances.rank) != dim:
            non_facets.append(j)
    # A vertex (ray) is extreme iff its tight rows, with the equalities, have rank d - l
    # (d - l - 1 for a ray of the recession cone), l being the lineality dimension.
    non_extreme: list[tuple[str, int]] = []
    for label, inc, needed in (("vertex", inc_v, d - lin_dim), ("ray", inc_r, d - lin_dim - 1)):
        for i in range(inc.shape[0]):
            if matrix_rank(np.vstack([hn.A_eq, hn.A[inc[i]]]), tolerances.rank) < needed:
                non_extreme.append((label, i))
    mismatches = 0
    if n_directions:
        if rng is None:
            raise InvalidInputError("verify_pair needs rng when n_directions > 0")
        mismatches = _lp_directions(hn, v, rng, n_directions, tol)
    return CertificateReport(worst, worst_row, worst_gen, tuple(non_facets), tuple(non_extreme),
                             mismatches, dim, tol)


def _lp_directions(h: HPolyhedron, v: VPolyhedron, rng: np.random.Generator, count: int,
                   tol: float) -> int:
    """Count random directions where sup c.x differs between H (by LP) and V (by enumeration)."""
    mismatches = 0
    scale = max(1.0, float(np.abs(v.vertices).max()))
    for _ in range(count):
        c = rng.normal(size=h.dim)
        c /= np.linalg.norm(c)
        unbounded_v = bool(np.any(v.rays @ c > tol) or np.any(np.abs(v.lines @ c) > tol))
        res = solve_lp(-c, A_ub=h.A, b_ub=h.b, A_eq=h.A_eq, b_eq=h.b_eq)
        if res.status is LpStatus.UNBOUNDED or unbounded_v:
            mismatches += int(not (res.status is LpStatus.UNBOUNDED and unbounded_v))
            continue
        best_v = float(np.max(v.vertices @ c))
        mismatches += int(res.status is not LpStatus.OPTIMAL
                          or abs(-res.optimum() - best_v) > 1e3 * tol * scale)
    return mismatches
