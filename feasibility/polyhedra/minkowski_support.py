"""Minkowski sum and its facets grown from support queries (thesis eq. 3.48, Fig. 3.11 steps 3-4).

The sum P = V_1 + ... + V_n is never enumerated. Its support is the sum of the summands' supports,
min_{x in P} c . x = sum_k min_j c . v_kj (c in the dual of the recession cone), so one query
costs one product with the summands' vertices and its minimiser is a sum of one vertex per
summand. The H-form grows from an inner polyhedron Q = conv(found vertices) + cone(all rays):
the double description of Q's homogenised polar (rows (1, x) and (0, r),
:class:`~feasibility.polyhedra.dd_row_insertion.RowInsertion`) gives its facets; each new facet
is queried; a facet that P violates gets the violating vertex inserted, a facet that P does not
violate (within the double description's zero band) is a facet of P. When no facet is left
untested, Q = P. Algorithm: docs/minkowski.md.

Applies to pointed, full-dimensional sums of summands without lines; :func:`minkowski_by_support`
returns None elsewhere and the caller takes the pairwise path.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from feasibility.exceptions import NumericalError
from feasibility.polyhedra.dd_row_insertion import RowInsertion, zero_band
from feasibility.polyhedra.h_polyhedron import HPolyhedron
from feasibility.polyhedra.subspaces import matrix_rank, null_space, pivoted_qr
from feasibility.polyhedra.v_polyhedron import VPolyhedron
from feasibility.tolerances import Tolerances

__all__ = ["minkowski_by_support"]

_TIE = 0.01  # support values within _TIE * tol.zero of the minimum are ties
_MAX_ROUNDS = 10_000  # query rounds before giving up (each round adds at least one vertex)


class _SupportOracle:
    """Minimisers over P of linear functions u . (1, x') in the pipeline's scaled coordinates.

    x' = (x - centre) / scale; summand k's vertices are stored as (v_kj - centre_k) / scale, so a
    sum of one vertex per summand is a point x' of P without cancellation. Ties are broken by a
    fixed generic direction, so the minimiser is a vertex of P when the face of minimisers is
    bounded.
    """

    def __init__(self, summands: Sequence[np.ndarray], scale: np.ndarray) -> None:
        self.blocks = [(v - v.mean(axis=0)) / scale for v in summands if v.shape[0] > 1]
        self.offset = sum((v.mean(axis=0) for v in summands), np.zeros(scale.shape[0])) / scale
        self.secondary = np.random.default_rng(7).normal(size=scale.shape[0])

    def minimise(self, u: np.ndarray, tol: Tolerances) -> tuple[np.ndarray, np.ndarray]:
        """Minimising points x' (one per row of u, shape (q, d)) and their vertex indices."""
        q = u.shape[0]
        grad = u[:, 1:]
        point = np.zeros((q, grad.shape[1]))
        picks = np.zeros((q, len(self.blocks)), dtype=np.intp)
        for k, block in enumerate(self.blocks):
            values = grad @ block.T
            low = values.min(axis=1, keepdims=True)
            ties = values <= low + _TIE * tol.zero
            secondary = np.where(ties, block @ self.secondary, np.inf)
            pick = np.argmin(secondary, axis=1)
            picks[:, k] = pick
            point += block[pick]
        return point, picks


def _scale(summands: Sequence[VPolyhedron]) -> np.ndarray:
    """Column scale of P's centred vertices and rays: the sum of the summands' extents."""
    d = summands[0].dim
    extent = np.zeros(d)
    ray_top = np.zeros(d)
    for v in summands:
        extent += np.abs(v.vertices - v.vertices.mean(axis=0)).max(axis=0)
        if v.rays.shape[0]:
            ray_top = np.maximum(ray_top, np.abs(v.rays).max(axis=0))
    scale = np.maximum(extent, ray_top)
    top = float(scale.max())
    return np.maximum(scale, 1e-6 * top) if top > 0 else np.ones(d)


def _unit(rows: np.ndarray) -> np.ndarray:
    return rows / np.linalg.norm(rows, axis=1, keepdims=True)


def _start(rows: np.ndarray, oracle: _SupportOracle, tol: Tolerances
           ) -> tuple[np.ndarray, list[tuple[int, ...]]] | None:
    """Rows (unit, homogenised) that span R^(d+1), or None if P lies in a hyperplane.

    The ray rows first, then the minimiser and maximiser of P along each null direction of the
    rows so far (bounded: the direction is orthogonal to every ray).
    """
    points: list[tuple[int, ...]] = []
    d1 = rows.shape[1]
    while True:
        null = null_space(rows, tol.rank) if rows.shape[0] else np.eye(d1)
        if null.shape[1] == 0:
            return rows, points
        u = null[:, 0]
        found = False
        for sign in (1.0, -1.0):
            x, picks = oracle.minimise(sign * u[None, :], tol)
            row = np.concatenate([[1.0], x[0]])
            row = _unit(row[None, :])
            key = tuple(int(p) for p in picks[0])
            if abs(float(row[0] @ u)) > tol.rank and key not in points:
                rows = np.vstack([rows, row])
                points.append(key)
                found = True
        if not found:
            return None


def minkowski_by_support(
    polyhedra: Sequence[VPolyhedron], tolerances: Tolerances
) -> tuple[VPolyhedron, HPolyhedron] | None:
    """Minkowski sum in minimal V- and H-form, from support queries (see the module docstring).

    Returns:
        (V-form, H-form) in the coordinates of the inputs, or None where this method does not
        apply (a summand with lines, P not full-dimensional or not pointed); the caller then
        takes the pairwise path.

    Raises:
        NumericalError: if a sign test of the double description is ambiguous.
    """
    tol = tolerances
    d = polyhedra[0].dim
    if any(p.lines.shape[0] or p.is_empty for p in polyhedra):
        return None
    scale = _scale(polyhedra)
    oracle = _SupportOracle([p.vertices for p in polyhedra], scale)
    ray_list = [p.rays for p in polyhedra if p.rays.shape[0]]
    rays = np.vstack(ray_list) / scale if ray_list else np.zeros((0, d))
    rays = rays[np.linalg.norm(rays, axis=1) > tol.rank]
    ray_rows = np.hstack([np.zeros((rays.shape[0], 1)), _unit(rays)]) if rays.shape[0] else (
        np.zeros((0, d + 1)))
    started = _start(ray_rows, oracle, tol)
    if started is None:
        return None
    rows, points = started
    diag, perm = pivoted_qr(rows.T)
    if diag.size < d + 1 or diag[d] <= tol.rank * max(1.0, float(diag[0])):
        return None
    basis_ids = perm[: d + 1]
    state = RowInsertion(rows[basis_ids], tol, capacity=2 * rows.shape[0] + 64)
    kinds = list(basis_ids)  # per inserted row: index into `rows` (ray rows, then points)
    n_rays = ray_rows.shape[0]
    for i in perm[d + 1:]:
        state.insert(rows[i])
        kinds.append(int(i))
    point_rows = [rows[n_rays + j] for j in range(len(points))]
    point_keys = {key: j for j, key in enumerate(points)}
    grown = _grow(state, oracle, tol, point_keys)
    if grown is None:
        return None
    for key, row in grown:
        point_keys[key] = len(point_rows)
        point_rows.append(row)
        kinds.append(n_rays + point_keys[key])
    state.certify()
    return _forms(state, np.array(kinds), n_rays, rays, point_rows, oracle, scale, d, tol)


def _grow(state: RowInsertion, oracle: _SupportOracle, tol: Tolerances,
          known: dict[tuple[int, ...], int]) -> list[tuple[tuple[int, ...], np.ndarray]] | None:
    """Query every untested facet, insert the vertices that cut one, until none is left.

    Returns the inserted vertices (their summand indices and unit homogenised rows) in
    insertion order, or None after ``_MAX_ROUNDS`` rounds.

    Raises:
        NumericalError: if a vertex cannot be inserted (an ambiguous sign test) and nothing else
            is left to insert.
    """
    inserted: list[tuple[tuple[int, ...], np.ndarray]] = []
    seen = set(known)
    pending: dict[tuple[int, ...], np.ndarray] = {}
    tested = np.zeros(state.rays.shape[0], dtype=bool)
    for _ in range(_MAX_ROUNDS):
        todo = np.flatnonzero(~tested)
        tested[todo] = True
        # the deferred vertices are retried once every facet is tested
        candidates = [] if todo.size else list(pending.items())
        if todo.size:
            u = state.rays[todo]
            x, picks = oracle.minimise(u, tol)
            hom = np.hstack([np.ones((x.shape[0], 1)), x])
            norms = np.linalg.norm(hom, axis=1)
            values = np.einsum("ij,ij->i", u, hom) / norms
            cut = np.flatnonzero(values < -zero_band(state.errors[todo], tol))
            for q in cut[np.argsort(values[cut])]:  # deepest cut first
                key = tuple(int(p) for p in picks[q])
                if key not in seen and key not in pending:
                    candidates.append((key, hom[q] / norms[q]))
        if not candidates:
            if pending:
                continue  # every facet was valid: the next round retries the deferred ones
            return inserted
        failure: NumericalError | None = None
        progress = False
        for key, row in candidates:
            if key in seen:
                continue  # the minimiser of several facets
            try:
                keep = state.insert(row)
            except NumericalError as exc:
                # a facet of the inner polyhedron too ill-determined to decide the sign (a
                # sliver between close vertices): insert the other vertices first, which
                # usually cut it off, and retry this one in the next round
                pending[key] = row
                failure = exc
                continue
            pending.pop(key, None)
            seen.add(key)
            inserted.append((key, row))
            progress = True
            if keep is not None:
                tested = np.concatenate([tested[keep], np.zeros(
                    state.rays.shape[0] - int(np.count_nonzero(keep)), dtype=bool)])
        if not progress and failure is not None and not todo.size:
            raise failure
    return None


def _forms(state: RowInsertion, kinds: np.ndarray, n_rays: int, rays: np.ndarray,
           point_rows: list[np.ndarray], oracle: _SupportOracle, scale: np.ndarray, d: int,
           tol: Tolerances) -> tuple[VPolyhedron, HPolyhedron] | None:
    """Facets and extreme generators from the final polar rays and their zero sets."""
    zero = state.zero_sets()
    is_point = kinds >= n_rays
    facet = zero[:, is_point].any(axis=1)  # the polar ray on no vertex is the facet at infinity
    u = state.rays[facet]
    zero = zero[facet]
    cx = u[:, 1:] / scale
    a = -cx
    b = u[:, 0] - cx @ (oracle.offset * scale)
    norms = np.linalg.norm(a, axis=1)
    if np.any(norms <= tol.rank):
        return None
    a, b = a / norms[:, None], b / norms
    if matrix_rank(a, tol.rank) < d:
        return None  # P has lines: the pairwise path handles its lineality
    keep_v = _extreme(a, zero[:, is_point], d, tol)
    keep_r = _extreme(a, zero[:, ~is_point], d - 1, tol)
    hom = np.array(point_rows)[kinds[is_point] - n_rays]
    verts = (hom[:, 1:] / hom[:, :1]) * scale + oracle.offset * scale
    ray_ids = kinds[~is_point]
    out_rays = rays[ray_ids][keep_r] * scale
    out_rays = _unit(out_rays) if out_rays.shape[0] else out_rays
    v = VPolyhedron(verts[keep_v], out_rays, dim=d)
    return v, HPolyhedron(a, b, dim=d)


def _extreme(a: np.ndarray, zero: np.ndarray, rank: int, tol: Tolerances) -> np.ndarray:
    """Generators (columns of `zero`) whose incident facets have the given rank."""
    counts = zero.sum(axis=0)
    keep = counts >= rank
    ids = np.flatnonzero(keep)
    if ids.size == 0:
        return keep
    width = int(counts[ids].max())
    stacked = np.zeros((ids.size, width, a.shape[1]))
    for n, g in enumerate(ids):
        tight = a[zero[:, g]]
        stacked[n, : tight.shape[0]] = tight
    sigma = np.linalg.svd(stacked, compute_uv=False)
    keep[ids] = sigma[:, rank - 1] > tol.rank * np.maximum(1.0, sigma[:, 0])
    return keep
