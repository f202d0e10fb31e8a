"""Minkowski sums in V-form with pruning (thesis Def. 3.8, eq. 3.48; Fig. 3.11 step 3).

V_1 + V_2 = conv{v_i + w_j} + cone(R_1 u R_2) + span(L_1 u L_2). Sums are formed pairwise and
pruned after each step, so the 16^n vertex combinations of n rectangular contacts with f_min > 0
never all exist at once. Pruning uses the facets of the running sum from the double description
(:func:`extreme_generators`): a generator is extreme iff the facets through it have full rank.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from feasibility.exceptions import InvalidInputError, NumericalError, PolyhedronError
from feasibility.polyhedra.double_description import v_to_h
from feasibility.polyhedra.h_polyhedron import HPolyhedron
from feasibility.polyhedra.minkowski_support import minkowski_by_support
from feasibility.polyhedra.subspaces import matrix_rank, null_space, orthonormal_range
from feasibility.polyhedra.v_polyhedron import VPolyhedron
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances

__all__ = ["extreme_generators", "minkowski_sum", "minkowski_sum_with_facets"]

_SLACK = 10.0  # incidence band for pruning, in units of Tolerances.incidence
_METHODS = ("auto", "support", "pairwise")


def extreme_generators(
    v: VPolyhedron, *, tolerances: Tolerances = DEFAULT_TOLERANCES
) -> tuple[VPolyhedron, HPolyhedron]:
    """Drop the generators of `v` that are not extreme, using its facets.

    Returns:
        (pruned V-polyhedron, its minimal H-representation), same coordinates as `v`. A vertex is
        kept iff the facets and equalities tight at it have rank d - l (l = lineality dimension),
        a ray iff the facets containing it have rank d - l - 1; duplicates are merged.
    """
    if v.is_empty:
        return v, v_to_h(v, tolerances=tolerances)
    d = v.dim
    lines = orthonormal_range(v.lines, tolerances.rank).T if v.lines.shape[0] else v.lines
    verts, rays = v.vertices, v.rays
    if lines.shape[0]:  # minimal-face representatives orthogonal to the lineality space
        verts = verts - (verts @ lines.T) @ lines
        rays = rays - (rays @ lines.T) @ lines
    verts = _unique(verts, tolerances)
    rays = _unique(_unit(rays, tolerances.rank), tolerances)
    v = VPolyhedron(verts, rays, lines, dim=d)
    h = v_to_h(v, tolerances=tolerances)
    implicit = null_space(np.vstack([h.A, h.A_eq]), tolerances.rank).T  # lineality of P
    if implicit.shape[0] > lines.shape[0]:  # rays that combine into lines (e.g. force closure)
        lines = implicit
        verts = _unique(verts - (verts @ lines.T) @ lines, tolerances)
        rays = _unique(_unit(rays - (rays @ lines.T) @ lines, tolerances.rank), tolerances)
    lin = lines.shape[0]
    scale = np.maximum(1.0, np.linalg.norm(verts, axis=1))
    tight_v = np.abs(verts @ h.A.T - h.b) <= _SLACK * tolerances.incidence * scale[:, None]
    tight_r = np.abs(rays @ h.A.T) <= _SLACK * tolerances.incidence
    def rank(tight: np.ndarray) -> int:
        return matrix_rank(np.vstack([h.A_eq, h.A[tight]]), tolerances.rank)

    keep_v = [rank(t) >= d - lin for t in tight_v]
    keep_r = [rank(t) >= d - lin - 1 for t in tight_r]
    pruned = VPolyhedron(verts[np.array(keep_v, dtype=bool)],
                         rays[np.array(keep_r, dtype=bool)] if rays.shape[0] else rays,
                         lines, dim=d)
    return pruned, h


def _unit(rows: np.ndarray, rel_tol: float) -> np.ndarray:
    """Unit-norm rows, dropping (near-)zero ones (a ray inside the lineality space)."""
    if rows.shape[0] == 0:
        return rows
    norms = np.linalg.norm(rows, axis=1)
    live = norms > rel_tol
    return rows[live] / norms[live, None]


def _unique(rows: np.ndarray, tol: Tolerances) -> np.ndarray:
    """Merge rows equal up to tol.incidence relative to their norm (sorting, then neighbours)."""
    if rows.shape[0] <= 1:
        return rows
    scale = max(1.0, float(np.abs(rows).max()))
    keys = np.round(rows / (scale * tol.incidence * 100)).astype(np.int64)
    _, first = np.unique(keys, axis=0, return_index=True)
    return rows[np.sort(first)]


def minkowski_sum(
    polyhedra: Sequence[VPolyhedron],
    *,
    prune: bool = True,
    tolerances: Tolerances = DEFAULT_TOLERANCES,
) -> VPolyhedron:
    """Minkowski sum of V-polyhedra of one dimension (3.48).

    Args:
        polyhedra: the summands, at least one, all in the same coordinates and frame.
        prune: remove non-extreme generators after each pairwise sum (exact, by the double
            description); without it the vertex count is the product of the inputs'.
        tolerances: numerical thresholds.

    Returns:
        The sum, in the coordinates and frame of the inputs; empty if any summand is empty.
    """
    if not prune:
        _check(polyhedra)
        total = polyhedra[0]
        for nxt in polyhedra[1:]:
            total = _pair_sum(total, nxt, recession_complete=False)
        return total
    return minkowski_sum_with_facets(polyhedra, tolerances=tolerances)[0]


def minkowski_sum_with_facets(
    polyhedra: Sequence[VPolyhedron],
    *,
    tolerances: Tolerances = DEFAULT_TOLERANCES,
    method: str = "auto",
) -> tuple[VPolyhedron, HPolyhedron]:
    """Minkowski sum with pruning, returning the minimal V- and H-forms (Fig. 3.11 steps 3-4).

    Methods (docs/minkowski.md): ``"pairwise"`` puts all rays and lines in from the start (the
    recession cone of the sum is the sum of the recession cones), forms each pairwise vertex
    sum and prunes it against the full cone by the double description; the facets of the last
    pruning step are the H-form. ``"support"`` grows the facets from support queries
    (:mod:`~feasibility.polyhedra.minkowski_support`) and never forms vertex products; it
    applies to pointed, full-dimensional sums without lines. ``"auto"`` takes ``"support"``
    where it applies and the pairwise sum elsewhere, or where the support method meets an
    ambiguous sign test. The results are the same set.

    Returns:
        (V-form, H-form) of the sum, in the coordinates and frame of the inputs.

    Raises:
        NumericalError: if a sign test of the double description is ambiguous.
    """
    if method not in _METHODS:
        raise InvalidInputError(f"minkowski_sum_with_facets: method must be one of {_METHODS}, "
                                f"got {method!r}")
    _check(polyhedra)
    d = polyhedra[0].dim
    if any(p.is_empty for p in polyhedra):
        return VPolyhedron.empty(d), HPolyhedron.empty(d)
    if method != "pairwise":
        try:
            grown = minkowski_by_support(polyhedra, tolerances)
        except NumericalError:
            if method == "support":
                raise
            grown = None  # "auto": the pairwise sum decides (or raises) on its own sign tests
        if grown is not None:
            return grown
        if method == "support":
            raise InvalidInputError("minkowski_sum_with_facets: method 'support' needs a "
                                    "pointed, full-dimensional sum of summands without lines")
    rays = np.vstack([p.rays for p in polyhedra])
    lines = np.vstack([p.lines for p in polyhedra])
    total = VPolyhedron(polyhedra[0].vertices, rays, lines, dim=d)
    total, h = extreme_generators(total, tolerances=tolerances)
    for nxt in polyhedra[1:]:
        if nxt.vertices.shape[0] == 1 and not np.any(nxt.vertices):
            continue  # adding a cone whose rays are already in: nothing changes
        total, h = extreme_generators(_pair_sum(total, nxt, recession_complete=True),
                                      tolerances=tolerances)
    return total, h


def _check(polyhedra: Sequence[VPolyhedron]) -> None:
    if not polyhedra:
        raise PolyhedronError("minkowski_sum needs at least one polyhedron")
    dims = [p.dim for p in polyhedra]
    if any(dim != dims[0] for dim in dims):
        raise PolyhedronError(f"all summands must have the same dimension, got {dims}")


def _pair_sum(a: VPolyhedron, b: VPolyhedron, *, recession_complete: bool) -> VPolyhedron:
    """conv{v + w} + recession cone; `recession_complete`: a already holds every ray and line."""
    d = a.dim
    verts = (a.vertices[:, None, :] + b.vertices[None, :, :]).reshape(-1, d)
    if recession_complete:
        return VPolyhedron(verts, a.rays, a.lines, dim=d)
    return VPolyhedron(verts, np.vstack([a.rays, b.rays]), np.vstack([a.lines, b.lines]), dim=d)


