"""H <-> V conversion by the double description method (thesis Fig. 3.11 steps 2 and 4).

Both directions homogenise and call the cone kernel :func:`cone_generators`:

- H -> V: P = {x : A x <= b, A_eq x = b_eq} lifts to K = {(t, x) : b t - A x >= 0, t >= 0,
  b_eq t - A_eq x = 0}; rays of K with t > 0 are vertices (divided by t), rays with t = 0 are
  rays of P, and K's lineality is P's lineality.
- V -> H (polarity): P = conv(V) + cone(R) + span(L) lifts to K = cone{(1, v), (0, r), ±(0, l)};
  its polar {c : c . g >= 0 for all generators g} is an H-cone whose extreme rays are the facets
  c0 + c . x >= 0 of P and whose lineality gives the equalities.

Inputs are scaled before the sign tests: coordinates are centred (V -> H) and every column is
divided by its largest magnitude, then rows go to unit norm inside the kernel. Results are mapped
back to the caller's coordinates.

Both conversions return minimal representations (the kernel only produces extreme rays): no
redundant vertex, ray, facet or equality.
"""

from __future__ import annotations

import numpy as np

from feasibility.polyhedra.cone_dd import cone_generators
from feasibility.polyhedra.h_polyhedron import HPolyhedron
from feasibility.polyhedra.subspaces import orthonormal_range
from feasibility.polyhedra.v_polyhedron import VPolyhedron
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances

__all__ = ["h_to_v", "v_to_h"]

_MIN_COLUMN_SCALE = 1e-6  # columns are scaled up by at most 1e6 relative to the largest
_SNAP = 1e-15  # output entries below this, relative to their row, are exact zeros


def _column_scale(*blocks: np.ndarray) -> np.ndarray:
    """Largest magnitude of each column over all blocks (1 where a column is all zero)."""
    stacked = np.vstack([b for b in blocks if b.size] or [np.zeros((1, blocks[0].shape[1]))])
    scale = np.max(np.abs(stacked), axis=0)
    top = float(scale.max())
    if top == 0:
        return np.ones_like(scale)
    # A column of round-off (e.g. 1e-16 where an exact 0 was meant) must not be blown up to 1.
    return np.maximum(scale, _MIN_COLUMN_SCALE * top)


def h_to_v(h: HPolyhedron, *, tolerances: Tolerances = DEFAULT_TOLERANCES,
           method: str = "auto") -> VPolyhedron:
    """Convert an H-polyhedron to its minimal V-representation.

    Args:
        h: the polyhedron.
        tolerances: numerical thresholds.
        method: ``"dd"`` (double description), ``"lp"`` (LP-grown inner cone certified by the
            double description of its polar, for many rows and few vertices) or ``"auto"``
            (``"lp"`` from 20 rows per dimension in 5 dimensions or more, homogenised); see
            :func:`~feasibility.polyhedra.cone_dd.cone_generators`. The result is the same.

    Returns:
        The vertices (minimal-face representatives orthogonal to the lineality space), extreme
        rays (unit norm, orthogonal to the lineality space) and an orthonormal lineality basis, in
        the same coordinates and frame as `h`. An empty P gives ``VPolyhedron.empty``; a cone gives
        the origin as its only vertex.

    Raises:
        NumericalError: if a sign test is ambiguous (nearly degenerate input).
    """
    d = h.dim
    x_scale = _column_scale(h.A, h.A_eq)  # x = x' / x_scale
    a = h.A / x_scale
    a_eq = h.A_eq / x_scale
    if h.is_homogeneous:  # a cone: no homogenising coordinate needed
        cone = cone_generators(-a, a_eq, tolerances=tolerances, method=method)
        rays = cone.rays / x_scale
        lines = cone.lines / x_scale
        return VPolyhedron(np.zeros((1, d)), _unit(_off_lines(rays, lines, tolerances)),
                           _basis(lines, tolerances), dim=d)
    t_scale = float(max(np.max(np.abs(h.b), initial=0.0), np.max(np.abs(h.b_eq), initial=0.0)))
    # t = t' / t_scale; a b column of round-off (a cone written with 1e-17 offsets) stays as is
    t_scale = t_scale if t_scale > _MIN_COLUMN_SCALE else 1.0
    rows = np.vstack([np.hstack([h.b[:, None] / t_scale, -a]), np.eye(1, d + 1)])
    eqs = np.hstack([h.b_eq[:, None] / t_scale, -a_eq])
    gens = cone_generators(rows, eqs, tolerances=tolerances, method=method)

    tol = tolerances
    t = gens.rays[:, 0]
    is_vertex = t > tol.zero
    is_ray = np.abs(t) <= tol.zero
    to_x = 1.0 / x_scale
    lines = gens.lines[:, 1:] * to_x
    line_basis = orthonormal_range(lines, tol.rank).T if lines.size else np.zeros((0, d))
    if not np.any(is_vertex):
        return VPolyhedron.empty(d)

    vertices = (gens.rays[is_vertex, 1:] * to_x) / (t[is_vertex, None] / t_scale)
    rays = gens.rays[is_ray, 1:] * to_x
    if line_basis.shape[0]:  # representatives orthogonal to the lineality, in caller units
        vertices = vertices - (vertices @ line_basis.T) @ line_basis
        rays = rays - (rays @ line_basis.T) @ line_basis
    if rays.size:
        rays /= np.linalg.norm(rays, axis=1, keepdims=True)
    return VPolyhedron(vertices, rays, line_basis, dim=d)


def v_to_h(
    v: VPolyhedron,
    *,
    tolerances: Tolerances = DEFAULT_TOLERANCES,
    cdd_convention: bool = False,
) -> HPolyhedron:
    """Convert a V-polyhedron to its minimal H-representation (facets and equalities).

    Args:
        v: the polyhedron.
        tolerances: numerical thresholds.
        cdd_convention: keep, as cddlib does, the facet of the homogenised cone at infinity when
            it is not the trivial row 1 >= 0 (it is redundant for P itself, so it is dropped by
            default). Only for cddlib-compatible output.

    Returns:
        Inequality rows normalised to unit norm (A x <= b) and orthonormal equality rows, in the
        same coordinates and frame as `v`. An empty P gives ``HPolyhedron.empty``.
    """
    d = v.dim
    if v.is_empty:
        return HPolyhedron.empty(d)
    if v.is_cone:  # polar of cone(R) + span(L) in R^d directly (its facet at infinity is 1 >= 0)
        scale = _column_scale(v.rays, v.lines)
        polar = cone_generators(v.rays / scale, v.lines / scale, tolerances=tolerances)
        a, b = _normalise(-polar.rays / scale, np.zeros(polar.rays.shape[0]))
        a_eq, b_eq = _orthonormal_equalities(polar.lines / scale, np.zeros(polar.lines.shape[0]),
                                             tolerances)
        return HPolyhedron(a, b, a_eq, b_eq, dim=d)
    centre = v.vertices.mean(axis=0)
    scale = _column_scale(v.vertices - centre, v.rays, v.lines)  # x' = (x - centre) / scale
    n_vert = v.vertices.shape[0]
    gen_rows = np.vstack([
        np.hstack([np.ones((n_vert, 1)), (v.vertices - centre) / scale]),
        np.hstack([np.zeros((v.rays.shape[0], 1)), v.rays / scale]),
    ])
    line_rows = np.hstack([np.zeros((v.lines.shape[0], 1)), v.lines / scale])
    polar = cone_generators(gen_rows, line_rows, tolerances=tolerances)

    # A polar ray incident to no vertex is the facet of K at infinity (t >= 0 on lin K).
    at_infinity = ~np.any(polar.incidence[:, :n_vert], axis=1)
    facets = polar.rays[~at_infinity]
    c0, cx = facets[:, 0], facets[:, 1:] / scale
    a = -cx
    b = c0 - cx @ centre
    lam0, lamx = polar.lines[:, 0], polar.lines[:, 1:] / scale
    a_eq = lamx
    b_eq = lamx @ centre - lam0
    if cdd_convention and np.any(at_infinity):
        a, b = _cdd_row_at_infinity(v, a, b, tolerances)
    a, b = _normalise(a, b)
    a_eq, b_eq = _orthonormal_equalities(a_eq, b_eq, tolerances)
    size = _SNAP * 10 * max(1.0, float(np.abs(v.vertices).max()))
    b = np.where(np.abs(b) <= size, 0.0, b)  # offsets of round-off size: the set is a cone there
    b_eq = np.where(np.abs(b_eq) <= size, 0.0, b_eq)
    return HPolyhedron(a, b, a_eq, b_eq, dim=d)


def _basis(lines: np.ndarray, tol: Tolerances) -> np.ndarray:
    """Orthonormal rows spanning `lines` (shape (l, d))."""
    return orthonormal_range(lines, tol.rank).T if lines.size else lines.reshape(0, lines.shape[1])


def _off_lines(rays: np.ndarray, lines: np.ndarray, tol: Tolerances) -> np.ndarray:
    """Rays projected orthogonally to the lineality space (in the caller's units)."""
    basis = _basis(lines, tol)
    return rays - (rays @ basis.T) @ basis if basis.shape[0] else rays


def _unit(rows: np.ndarray) -> np.ndarray:
    if rows.shape[0] == 0:
        return rows
    return rows / np.linalg.norm(rows, axis=1, keepdims=True)


def _cdd_row_at_infinity(
    v: VPolyhedron, a: np.ndarray, b: np.ndarray, tol: Tolerances
) -> tuple[np.ndarray, np.ndarray]:
    """Append cddlib's representative of the facet at infinity: e0 projected on lin K."""
    d = v.dim
    gens = np.vstack([
        np.hstack([np.ones((v.vertices.shape[0], 1)), v.vertices]),
        np.hstack([np.zeros((v.rays.shape[0], 1)), v.rays]),
        np.hstack([np.zeros((v.lines.shape[0], 1)), v.lines]),
    ])
    basis = orthonormal_range(gens, tol.rank)  # columns span lin K
    c = basis @ (basis.T @ np.eye(1, d + 1)[0])
    if np.linalg.norm(c[1:]) <= tol.rank * np.linalg.norm(c):
        return a, b  # it is the trivial row 1 >= 0
    return np.vstack([a, -c[None, 1:]]), np.concatenate([b, [c[0]]])


def _normalise(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    a = np.where(np.abs(a) <= _SNAP * np.abs(a).max(axis=1, keepdims=True, initial=0.0), 0.0, a)
    norms = np.linalg.norm(a, axis=1)
    norms[norms == 0] = 1.0
    return a / norms[:, None], b / norms


def _orthonormal_equalities(
    a_eq: np.ndarray, b_eq: np.ndarray, tol: Tolerances
) -> tuple[np.ndarray, np.ndarray]:
    """Rewrite A_eq x = b_eq with orthonormal rows spanning the same affine subspace."""
    if a_eq.shape[0] == 0:
        return a_eq, b_eq
    u, sigma, vt = np.linalg.svd(a_eq, full_matrices=False)
    rank = int(np.sum(sigma > tol.rank * max(1.0, float(sigma[0]))))
    # a_eq = u diag(sigma) vt  =>  vt[:rank] x = diag(1/sigma) u^T b_eq
    return vt[:rank], (u[:, :rank].T @ b_eq) / sigma[:rank]
