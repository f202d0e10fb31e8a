"""The double description method on a polyhedral cone (Motzkin et al. 1953; Fukuda & Prodon 1996).

Given K = {y in R^n : M y >= 0, E y = 0}, compute its lineality space and the extreme rays of its
pointed part (orthogonal to the lineality space). This is the one numerical kernel behind both
H -> V and V -> H (by polarity); see :mod:`feasibility.polyhedra.double_description`.

Numerics (thesis-ch3.md section 11; the thesis gives no tolerances, A12):

- every row of M and E and every ray is kept at unit Euclidean norm, so the sign test ``s = m . r``
  compares dimensionless numbers;
- every ray carries a forward error bound e; with z = max(tol.zero, 4 e), ``|s| <= z`` is an
  incidence (r lies on the hyperplane of m), ``|s| >= max(tol.ambiguous, 10 z)`` a strict sign,
  and anything in between raises :class:`NumericalError` instead of guessing, so a
  near-degenerate input never silently loses a ray;
- a new ray r = a r- - b r+ gets the a priori bound ((|a| + |b|) e + 2 (e + eps)) / |r| from its
  parents; as soon as a sign test cannot be decided with it, every ray derived since the last
  time is certified a posteriori from its zero set (:mod:`feasibility.polyhedra.null_vectors`),
  which also gives the output rays to working precision;
- incidence sets of new rays are inherited combinatorially (Z(new) = Z(r+) & Z(r-) + {row}),
  which is exact, rather than recomputed from rounded values; they are packed bitsets;
- adjacency (Fukuda & Prodon 1996, Props. 7-8, :mod:`feasibility.polyhedra.dd_adjacency`): r+
  and r- must share at least dim - 2 zero rows and no third ray's zero set may contain the common
  set (exact on the exact zero sets); very large candidate sets use the algebraic test (rank
  dim - 2) instead, falling back to the combinatorial one where the rank is numerically unclear.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from feasibility.exceptions import NumericalError
from feasibility.polyhedra.dd_adjacency import (
    adjacent_pairs,
    mark_row,
    unpack_zero_sets,
    word_count,
)
from feasibility.polyhedra.null_vectors import certify_rays
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances

__all__ = [
    "ConeGenerators",
    "cone_generators",
    "matrix_rank",
    "null_space",
    "orthonormal_range",
]

_MAX_ZERO = 1e-8  # a ray whose zero band exceeds this cannot certify any incidence
_SMALL_PRODUCT = 1 << 17  # multiply-adds per matrix product kept below OpenBLAS's threading
_EPS = float(np.finfo(float).eps)


@dataclass(frozen=True)
class ConeGenerators:
    """Generators of a cone K = cone(rays) + span(lines).

    Attributes:
        rays: extreme rays of the pointed part, unit norm, orthogonal to ``lines``, shape (r, n).
        lines: orthonormal basis of the lineality space, shape (l, n).
        incidence: ``incidence[i, j]`` is True when ray i lies on the hyperplane of input row j of
            M, shape (r, m).
    """

    rays: np.ndarray
    lines: np.ndarray
    incidence: np.ndarray


def null_space(matrix: np.ndarray, rel_tol: float) -> np.ndarray:
    """Return an orthonormal basis of null(matrix) as columns, shape (n, n - rank).

    The rank counts singular values above ``rel_tol * max(1, sigma_max)``.
    """
    n = matrix.shape[1]
    if matrix.shape[0] == 0:
        return np.eye(n)
    # vt is n x n either way; a tall matrix needs no left singular vectors beyond the first n
    _, sigma, vt = np.linalg.svd(matrix, full_matrices=matrix.shape[0] < n)
    threshold = rel_tol * max(1.0, float(sigma[0]) if sigma.size else 0.0)
    rank = int(np.sum(sigma > threshold))
    return vt[rank:].T.copy()


def matrix_rank(rows: np.ndarray, rel_tol: float) -> int:
    """Numerical rank: singular values above ``rel_tol * max(1, sigma_max)``."""
    if rows.shape[0] == 0:
        return 0
    sigma = np.linalg.svd(rows, compute_uv=False)
    return int(np.sum(sigma > rel_tol * max(1.0, float(sigma[0]))))


def orthonormal_range(matrix: np.ndarray, rel_tol: float) -> np.ndarray:
    """Return an orthonormal basis of the row space of `matrix` as columns, shape (n, rank)."""
    n = matrix.shape[1]
    if matrix.shape[0] == 0:
        return np.zeros((n, 0))
    _, sigma, vt = np.linalg.svd(matrix, full_matrices=False)
    threshold = rel_tol * max(1.0, float(sigma[0]) if sigma.size else 0.0)
    rank = int(np.sum(sigma > threshold))
    return vt[:rank].T.copy()


def _unit_rows(matrix: np.ndarray, rel_tol: float) -> tuple[np.ndarray, np.ndarray]:
    """Scale rows to unit norm; return the rows and a mask of the rows that were not ~zero."""
    norms = np.linalg.norm(matrix, axis=1)
    scale = max(1.0, float(norms.max())) if norms.size else 1.0
    keep = norms > rel_tol * scale
    out = np.zeros_like(matrix)
    out[keep] = matrix[keep] / norms[keep, None]
    return out, keep


def _band(errors: np.ndarray, tol: Tolerances) -> np.ndarray:
    """Ambiguity band max(tol.ambiguous, 10 z), z = max(tol.zero, 4 e), of rays with errors e."""
    return np.maximum(max(tol.ambiguous, 10.0 * tol.zero), 40.0 * errors)


def _near(values: np.ndarray, errors: np.ndarray, tol: Tolerances) -> np.ndarray:
    """Indices of the rays inside their ambiguity band (see :func:`_incident`)."""
    return (np.abs(values) < _band(errors, tol)).nonzero()[0]


def _incident(values: np.ndarray, near: np.ndarray, errors: np.ndarray, tol: Tolerances,
              row: int) -> None:
    """Certify that the `near` rays lie on the row and set their values to exactly 0.

    A ray with a forward error bound e has zero band z = max(tol.zero, 4 e) and ambiguity
    band a = max(tol.ambiguous, 10 z): |s| <= z is an incidence, |s| >= a a strict sign,
    anything in between raises. A ray so ill-determined that z exceeds ``_MAX_ZERO`` cannot
    resolve any |s| < a and raises too. The `near` rays are those with |s| < a.
    """
    magnitude = np.abs(values[near])
    zero = np.maximum(tol.zero, 4.0 * errors[near])
    ambiguous = (magnitude > zero) | (zero > _MAX_ZERO)
    if ambiguous.any():
        k = int(np.flatnonzero(ambiguous)[np.argmin(magnitude[ambiguous])])
        band = max(tol.ambiguous, 10.0 * zero[k])
        raise NumericalError(
            f"double description: input row {row} passes within {magnitude[k]:.1e} (relative) "
            f"of a vertex or ray known only to {zero[k]:.0e}, inside the ambiguity band "
            f"({zero[k]:.0e}, {band:.0e}); the input is nearly degenerate: round or perturb "
            "it, or change Tolerances"
        )
    values[near] = 0.0


def _insertion_order(work: np.ndarray, start: np.ndarray) -> np.ndarray:
    """Order the remaining rows so that likely non-redundant rows come first.

    Redundant rows cost little once every non-redundant row is in (they cut no ray), so the
    intermediate cones stay close to the final one. A row is likely non-redundant when it is
    extreme in the cone spanned by the rows: cut that cone by e . x = 1 (e the mean row) and
    take the rows that maximise fixed pseudo-random directions on that section. Rows with
    e . w <= 0 go first. The order never changes the result, only the time.
    """
    rest = np.setdiff1d(np.arange(work.shape[0]), start, assume_unique=True)
    if rest.size <= 2:
        return rest
    e = work.mean(axis=0)
    height = work[rest] @ e
    low = height <= 1e-3 * max(float(np.abs(height).max()), 1e-300)
    if np.all(low):
        return rest
    section_t = (work[rest[~low]] / height[~low, None]).T
    directions = np.random.default_rng(0).normal(size=(work.shape[1], min(4 * rest.size, 4096))).T
    winners = np.empty(directions.shape[0], dtype=np.intp)
    block = max(1, _SMALL_PRODUCT // section_t.size)  # products that BLAS runs on one thread
    for start in range(0, directions.shape[0], block):
        scores = directions[start : start + block] @ section_t
        winners[start : start + block] = np.argmax(scores, axis=1)
    _, first = np.unique(winners, return_index=True)
    likely = rest[~low][winners[np.sort(first)]]
    ordered = np.concatenate([rest[low], likely])
    return np.concatenate([ordered, np.setdiff1d(rest, ordered, assume_unique=True)])


def _initial_basis(rows: np.ndarray, dim: int, rel_tol: float) -> np.ndarray:
    """Pick `dim` well-conditioned, linearly independent rows by QR with column pivoting."""
    _, r, perm = scipy.linalg.qr(rows.T, mode="economic", pivoting=True)
    diag = np.abs(np.diag(r))
    if diag.size < dim or diag[dim - 1] <= rel_tol * max(1.0, float(diag[0])):
        raise NumericalError(
            "double description: could not find an independent starting basis "
            f"(needed {dim} rows); the input is numerically rank deficient"
        )
    return np.asarray(perm[:dim])


def _double_description(work: np.ndarray, dim: int, labels: np.ndarray, tol: Tolerances
                        ) -> tuple[np.ndarray, np.ndarray]:
    """Insert the rows of `work` one at a time; the first `dim` rows are the starting basis.

    Returns:
        The extreme rays of {u : work @ u >= 0} (unit norm, shape (r, dim)) and their zero
        sets over the rows of `work`, shape (r, m). `labels` name the rows in error messages.
    """
    n_work = work.shape[0]
    outer = np.einsum("ij,ik->ijk", work, work).reshape(n_work, dim * dim)
    rays = np.linalg.inv(work[:dim]).T  # row j satisfies work[:dim] @ ray_j = e_j
    rays /= np.linalg.norm(rays, axis=1, keepdims=True)
    start_zero = ~np.eye(dim, dtype=bool)
    rays, errors = certify_rays(rays, start_zero, work[:dim], outer[:dim])
    words = np.zeros((dim, word_count(n_work)), dtype=np.uint64)
    for j in range(dim):
        mark_row(words, np.flatnonzero(start_zero[:, j]), j)
    # Rays [0, certified) carry a posteriori bounds (certify_rays); the rays after them were
    # derived since and carry a priori bounds until a sign test needs better (see below).
    certified = dim
    for i in range(dim, n_work):
        values = rays @ work[i]
        near = _near(values, errors, tol)
        if near.size and near[-1] >= certified:  # a derived ray is near: certify them all
            # except those certainly cut off by this row (they are dropped below)
            todo = certified + (values[certified:] > -_band(errors[certified:], tol)).nonzero()[0]
            rays[todo], errors[todo] = certify_rays(
                rays.take(todo, axis=0), unpack_zero_sets(words.take(todo, axis=0), i),
                work[:i], outer[:i])
            values[todo] = rays.take(todo, axis=0) @ work[i]
            certified = rays.shape[0]
            near = _near(values, errors, tol)
        if near.size:
            _incident(values, near, errors, tol, int(labels[i]))
            mark_row(words, near, i)
        neg = (values < 0.0).nonzero()[0]
        if neg.size == 0:
            continue
        ip, jn, common = adjacent_pairs(words, values, neg, dim, work[: i + 1], outer[: i + 1])
        keep = values >= 0.0
        certified = int(np.count_nonzero(keep[:certified]))
        a, b = values[ip], values[jn]  # a > 0 > b
        new_rays = a[:, None] * rays.take(jn, axis=0) - b[:, None] * rays.take(ip, axis=0)
        norms = np.sqrt(np.einsum("ij,ij->i", new_rays, new_rays))
        new_rays /= norms[:, None]
        mark_row(common, slice(None), i)
        # A priori forward error of r = a r- - b r+ (unit parents with errors e, a and b
        # computed to e + eps): (|a| e + |b| e + 2 (e + eps)) / |r|.
        new_errors = (a - b + 2.0) * (np.maximum(errors[ip], errors[jn]) + 4.0 * _EPS) / norms
        rays = np.concatenate([rays.compress(keep, axis=0), new_rays])
        errors = np.concatenate([errors.compress(keep), new_errors])
        words = np.concatenate([words.compress(keep, axis=0), common])
        if rays.shape[0] == 0:
            break
    if certified < rays.shape[0]:  # the output rays to working precision
        rays[certified:], errors[certified:] = certify_rays(
            rays[certified:], unpack_zero_sets(words[certified:], n_work), work, outer)
    return rays, unpack_zero_sets(words, n_work)


def cone_generators(
    rows: np.ndarray,
    equalities: np.ndarray | None = None,
    *,
    tolerances: Tolerances = DEFAULT_TOLERANCES,
) -> ConeGenerators:
    """Lineality and extreme rays of K = {y : rows @ y >= 0, equalities @ y = 0}.

    Args:
        rows: inequality rows M, shape (m, n); callers scale columns beforehand.
        equalities: equality rows E, shape (k, n), or None.
        tolerances: zero / ambiguity / rank thresholds (see the module docstring).

    Returns:
        The extreme rays of the pointed part of K (unit norm, orthogonal to the lineality) and an
        orthonormal lineality basis, both in the coordinates of `rows`, with the incidence of
        every ray on every input row.

    Raises:
        NumericalError: when a sign test is ambiguous or the input is numerically singular.
    """
    tol = tolerances
    m_rows, n = rows.shape
    eq = np.zeros((0, n)) if equalities is None else np.asarray(equalities, dtype=float)
    unit, nonzero = _unit_rows(rows, tol.rank)
    eq_unit, _ = _unit_rows(eq, tol.rank)

    basis_eq = null_space(eq_unit, tol.rank)  # y = basis_eq z
    reduced = unit[nonzero] @ basis_eq
    reduced_unit, live = _unit_rows(reduced, tol.rank)
    row_ids = np.flatnonzero(nonzero)[live]
    reduced_unit = reduced_unit[live]

    lineality_z = null_space(reduced_unit, tol.rank)  # in z coordinates
    complement_z = null_space(lineality_z.T, tol.rank) if lineality_z.shape[1] else np.eye(
        basis_eq.shape[1]
    )
    lines = (basis_eq @ lineality_z).T
    dim = complement_z.shape[1]
    if dim == 0:  # K is a linear subspace (possibly {0})
        return ConeGenerators(
            np.zeros((0, n)), _orthonormal(lines, tol), np.zeros((0, m_rows), dtype=bool)
        )

    work, _ = _unit_rows(reduced_unit @ complement_z, tol.rank)  # rows in u coordinates
    start = _initial_basis(work, dim, tol.rank)
    order = np.concatenate([start, _insertion_order(work, start)])
    rays, zero_sets = _double_description(work[order], dim, row_ids[order], tol)

    rays_y = rays @ complement_z.T @ basis_eq.T
    if rays_y.size:
        rays_y /= np.linalg.norm(rays_y, axis=1, keepdims=True)
    incidence = np.zeros((rays_y.shape[0], m_rows), dtype=bool)
    incidence[:, ~nonzero] = True  # zero rows hold with equality everywhere
    if rays_y.shape[0]:
        incidence[:, np.flatnonzero(nonzero)[~live]] = True
        incidence[:, row_ids[order]] = zero_sets
    return ConeGenerators(rays_y, _orthonormal(lines, tol), incidence)


def _orthonormal(lines: np.ndarray, tol: Tolerances) -> np.ndarray:
    """Return an orthonormal basis (rows) of the span of `lines`."""
    if lines.shape[0] == 0:
        return lines.reshape(0, lines.shape[1])
    return orthonormal_range(lines, tol.rank).T
