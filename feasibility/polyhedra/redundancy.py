"""Canonical forms by linear programming: redundant rows, implicit equalities, redundant generators.

This is independent of the double description method (it only uses LPs on HiGHS), so it doubles
as a cross-check of :mod:`feasibility.polyhedra.double_description`, whose outputs are already
minimal.
"""

from __future__ import annotations

import numpy as np

from feasibility.lp import LpStatus, solve_lp
from feasibility.polyhedra.h_polyhedron import HPolyhedron
from feasibility.polyhedra.subspaces import orthonormal_range
from feasibility.polyhedra.v_polyhedron import VPolyhedron
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances

__all__ = ["canonical_h", "implicit_equalities", "prune_v"]


def implicit_equalities(h: HPolyhedron, *, tolerances: Tolerances = DEFAULT_TOLERANCES
                        ) -> np.ndarray | None:
    """Return a boolean mask (m,) of the inequality rows tight on all of P, or None if P is empty.

    Repeated LPs max t s.t. A_free x + t <= b_free, t <= 1 (rows at unit norm): when t* > 0 no
    free row is an implicit equality; when t* = 0 the rows with a nonzero dual multiplier form a
    positive combination 0 <= 0, so they are tight on all of P and move to the equality set.
    """
    n = h.normalized()
    m, d = n.A.shape
    tight = np.zeros(m, dtype=bool)
    while True:
        free = np.flatnonzero(~tight)
        a_eq = np.vstack([n.A_eq, n.A[tight]])
        b_eq = np.concatenate([n.b_eq, n.b[tight]])
        if free.size == 0:
            return tight if _equalities_consistent(a_eq, b_eq, tolerances) else None
        res = solve_lp(
            np.concatenate([np.zeros(d), [-1.0]]),
            A_ub=np.hstack([n.A[free], np.ones((free.size, 1))]),
            b_ub=n.b[free],
            A_eq=np.hstack([a_eq, np.zeros((a_eq.shape[0], 1))]) if a_eq.shape[0] else None,
            b_eq=b_eq if a_eq.shape[0] else None,
            bounds=[(None, None)] * d + [(None, 1.0)],
        )
        if res.status is LpStatus.INFEASIBLE:
            return None
        t_star = float(res.solution()[-1])
        if t_star < -tolerances.verify:
            return None
        if t_star > tolerances.verify:
            return tight
        duals = np.abs(res.ineq_duals) if res.ineq_duals is not None else np.zeros(free.size)
        binding = duals > tolerances.verify * max(1.0, float(duals.max(initial=0.0)))
        if not binding.any():
            return tight
        tight[free[binding]] = True


def _equalities_consistent(a_eq: np.ndarray, b_eq: np.ndarray, tol: Tolerances) -> bool:
    if a_eq.shape[0] == 0:
        return True
    x, *_ = np.linalg.lstsq(a_eq, b_eq, rcond=None)
    return bool(np.max(np.abs(a_eq @ x - b_eq)) <= tol.verify * max(1.0, np.abs(b_eq).max()))


def canonical_h(h: HPolyhedron, *, tolerances: Tolerances = DEFAULT_TOLERANCES) -> HPolyhedron:
    """Return a minimal H-representation of the same set, by LP.

    Implicit equalities are moved to the equality block (orthonormal rows), then each inequality
    is removed if maximising it over the remaining rows cannot exceed its bound. Rows come out at
    unit norm. An empty set gives ``HPolyhedron.empty``.
    """
    tight = implicit_equalities(h, tolerances=tolerances)
    if tight is None:
        return HPolyhedron.empty(h.dim)
    n = h.normalized()
    a_eq = np.vstack([n.A_eq, n.A[tight]])
    b_eq = np.concatenate([n.b_eq, n.b[tight]])
    if a_eq.shape[0]:
        u, sigma, vt = np.linalg.svd(a_eq, full_matrices=False)
        rank = int(np.sum(sigma > tolerances.rank * max(1.0, float(sigma[0]))))
        a_eq, b_eq = vt[:rank], (u[:, :rank].T @ b_eq) / sigma[:rank]
    a, b = n.A[~tight], n.b[~tight]
    # Drop rows that vanish on the affine hull (constant there, hence redundant once feasible).
    if a_eq.shape[0]:
        a_proj = a - (a @ a_eq.T) @ a_eq
        live = np.linalg.norm(a_proj, axis=1) > tolerances.rank
        a, b = a[live], b[live]
    keep = np.ones(a.shape[0], dtype=bool)
    for i in range(a.shape[0]):
        others = keep.copy()
        others[i] = False
        res = solve_lp(
            -a[i],
            A_ub=np.vstack([a[others], a[i]]),
            b_ub=np.concatenate([b[others], [b[i] + 1.0]]),
            A_eq=a_eq if a_eq.shape[0] else None,
            b_eq=b_eq if a_eq.shape[0] else None,
        )
        if res.status is LpStatus.OPTIMAL and -res.optimum() <= b[i] + tolerances.verify:
            keep[i] = False
    return HPolyhedron(a[keep], b[keep], a_eq, b_eq, dim=h.dim)


def prune_v(v: VPolyhedron, *, tolerances: Tolerances = DEFAULT_TOLERANCES) -> VPolyhedron:
    """Return a minimal V-representation: drop generators that are combinations of the others.

    A vertex is dropped if it lies in conv(other vertices) + cone(rays) + span(lines); a ray if it
    lies in cone(other rays) + span(lines). Lines are reduced to an orthonormal basis and vertices
    and rays are projected orthogonally to it. One LP per generator.
    """
    if v.is_empty:
        return v
    lines = orthonormal_range(v.lines, tolerances.rank).T if v.lines.size else v.lines
    verts, rays = v.vertices, v.rays
    if lines.shape[0]:
        verts = verts - (verts @ lines.T) @ lines
        rays = rays - (rays @ lines.T) @ lines
    ray_norm = np.linalg.norm(rays, axis=1)
    rays = rays[ray_norm > tolerances.rank]
    if rays.size:
        rays = rays / np.linalg.norm(rays, axis=1, keepdims=True)
    verts = _unique_rows(verts, tolerances.verify)
    rays = _unique_rows(rays, tolerances.verify)
    lines, rays = _implicit_lines(rays, lines, v.dim, tolerances)
    if lines.shape[0]:
        verts = _unique_rows(verts - (verts @ lines.T) @ lines, tolerances.verify)

    keep_r = np.ones(rays.shape[0], dtype=bool)
    for i in range(rays.shape[0]):
        others = keep_r.copy()
        others[i] = False
        if _in_combination(rays[i], np.zeros((0, v.dim)), rays[others], lines, tolerances):
            keep_r[i] = False
    rays = rays[keep_r]
    keep_v = np.ones(verts.shape[0], dtype=bool)
    for i in range(verts.shape[0]):
        others = keep_v.copy()
        others[i] = False
        if others.any() and _in_combination(verts[i], verts[others], rays, lines, tolerances):
            keep_v[i] = False
    return VPolyhedron(verts[keep_v], rays, lines, dim=v.dim)


def _implicit_lines(rays: np.ndarray, lines: np.ndarray, dim: int, tol: Tolerances
                    ) -> tuple[np.ndarray, np.ndarray]:
    """Move rays r with -r in cone(rays) + span(lines) to the lineality space (one LP each)."""
    changed = True
    while changed and rays.shape[0]:
        changed = False
        for i in range(rays.shape[0]):
            if _in_combination(-rays[i], np.zeros((0, dim)), rays, lines, tol):
                basis = np.vstack([lines, rays[i]])
                lines = orthonormal_range(basis, tol.rank).T
                rays = rays - (rays @ lines.T) @ lines
                norms = np.linalg.norm(rays, axis=1)
                rays = rays[norms > tol.rank] / norms[norms > tol.rank, None]
                rays = _unique_rows(rays, tol.verify)
                changed = True
                break
    return lines, rays


def _unique_rows(rows: np.ndarray, tol: float) -> np.ndarray:
    if rows.shape[0] <= 1:
        return rows
    keep: list[int] = []
    for i, r in enumerate(rows):
        if all(np.max(np.abs(r - rows[j])) > tol for j in keep):
            keep.append(i)
    return rows[keep]


def _in_combination(target: np.ndarray, points: np.ndarray, rays: np.ndarray, lines: np.ndarray,
                    tol: Tolerances) -> bool:
    """Is target = sum l_i p_i + sum m_j r_j + sum n_k l_k with l in the simplex, m >= 0?"""
    n_p, n_r, n_l = points.shape[0], rays.shape[0], lines.shape[0]
    if n_p + n_r + n_l == 0:
        return False
    gens = np.vstack([points, rays, lines]).T
    a_eq = gens
    b_eq = target
    if n_p:  # convex combination of the points
        a_eq = np.vstack([a_eq, np.concatenate([np.ones(n_p), np.zeros(n_r + n_l)])])
        b_eq = np.concatenate([b_eq, [1.0]])
    elif np.linalg.norm(target) <= tol.verify:
        return True
    bounds = [(0.0, None)] * (n_p + n_r) + [(None, None)] * n_l
    res = solve_lp(np.zeros(n_p + n_r + n_l), A_eq=a_eq, b_eq=b_eq, bounds=bounds)
    return res.status is LpStatus.OPTIMAL
