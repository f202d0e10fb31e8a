"""The double description method on a polyhedral cone (Motzkin et al. 1953; Fukuda & Prodon 1996).

Given K = {y in R^n : M y >= 0, E y = 0}, compute its lineality space and the extreme rays of its
pointed part (orthogonal to the lineality space). This is the one numerical kernel behind both
H -> V and V -> H (by polarity); see :mod:`feasibility.polyhedra.double_description`.

Numerics (thesis-ch3.md section 11; the thesis gives no tolerances, A12):

- every row of M and E and every ray is kept at unit Euclidean norm, so the sign test ``s = m . r``
  compares dimensionless numbers;
- ``|s| <= tol.zero`` is an incidence (r lies on the hyperplane of m); ``|s| >= tol.ambiguous``
  is a strict sign; anything in between raises :class:`NumericalError` instead of guessing, so
  a near-degenerate input never silently loses a ray;
- incidence sets of new rays are inherited combinatorially (Z(new) = Z(r+) & Z(r-) + {row}),
  which is exact, rather than recomputed from rounded values;
- adjacency (Fukuda & Prodon 1996, Props. 7-8): r+ and r- must share at least dim - 2 zero rows;
  the algebraic test (those rows have rank dim - 2) decides, and where its rank is numerically
  unclear the combinatorial test (no third ray's zero set contains the common set) does.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg
import scipy.sparse

from feasibility.exceptions import NumericalError
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances

__all__ = [
    "ConeGenerators",
    "cone_generators",
    "matrix_rank",
    "null_space",
    "orthonormal_range",
]

_PAIR_CHUNK = 4096  # candidate pairs tested at once
_MAX_ZERO = 1e-8  # a ray whose zero band exceeds this cannot certify any incidence
_DENSE_GRAM = 200_000  # common-row masks up to this many entries use a dense product
_DIRECT_COMBINATORIAL = 2_000_000  # pairs x rays x rows up to which the exact test runs alone
_EPS = float(np.finfo(float).eps)
# Third-smallest eigenvalue of a common-row Gram matrix (rows at unit norm), relative to its
# largest: above _RANK_POSITIVE (a relative singular value > 1e-4) the rank is certainly
# dim - 2. Gram eigenvalues cannot certify a rank deficiency (their error is ~1e-16 |S|), so
# the other pairs go to an SVD of the rows, which can (thresholds on sigma / sigma_max).
_RANK_POSITIVE = 1e-8
_SVD_POSITIVE = 1e-10
_SVD_ZERO = 1e-13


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
    _, sigma, vt = np.linalg.svd(matrix, full_matrices=True)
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


def _classify(values: np.ndarray, errors: np.ndarray, tol: Tolerances, row: int) -> np.ndarray:
    """Return the sign (-1, 0, +1) of each scaled inner product, refusing ambiguous ones.

    A ray with a forward error estimate e (from :func:`_refine`) has zero band
    z = max(tol.zero, 4 e) and ambiguity band a = max(tol.ambiguous, 10 z): |s| <= z is an
    incidence, |s| >= a a strict sign, anything in between raises. A ray so ill-determined that
    z exceeds ``_MAX_ZERO`` cannot resolve any |s| < a and raises too.
    """
    magnitude = np.abs(values)
    zero = np.maximum(tol.zero, 4.0 * errors)
    band = np.maximum(tol.ambiguous, 10.0 * zero)
    ambiguous = (magnitude < band) & ((magnitude > zero) | (zero > _MAX_ZERO))
    if np.any(ambiguous):
        k = int(np.flatnonzero(ambiguous)[np.argmin(magnitude[ambiguous])])
        raise NumericalError(
            f"double description: input row {row} passes within {magnitude[k]:.1e} (relative) "
            f"of a vertex or ray known only to {zero[k]:.0e}, inside the ambiguity band "
            f"({zero[k]:.0e}, {band[k]:.0e}); the input is nearly degenerate: round or perturb "
            "it, or change Tolerances"
        )
    signs = np.zeros(values.shape, dtype=np.int8)
    signs[values > zero] = 1
    signs[values < -zero] = -1
    return signs


def _refine(rays: np.ndarray, zero_sets: np.ndarray, work: np.ndarray, dim: int
            ) -> tuple[np.ndarray, np.ndarray]:
    """Recompute rays as the null vectors of their incident rows, with forward error estimates.

    Each extreme ray spans null(W_Z) for its zero set Z (rank dim - 1). The SVD gives that
    vector to working precision and its smallest nonzero singular value sigma; the estimate
    of the ray's error is 8 eps sqrt(|Z|) / (sigma / sigma_max). Rows are stacked with zero
    padding so that one batched SVD serves all rays.
    """
    n = rays.shape[0]
    if n == 0 or dim == 1:  # in one dimension the ray is +-1 itself: nothing to refine
        return rays, np.zeros(n)
    sizes = zero_sets.sum(axis=1)
    stack = np.zeros((n, int(sizes.max()), dim))
    ray_idx, row_idx = np.nonzero(zero_sets)
    slot = np.arange(ray_idx.size) - np.repeat(np.cumsum(sizes) - sizes, sizes)
    stack[ray_idx, slot] = work[row_idx]
    _, sigma, vt = np.linalg.svd(stack, full_matrices=True)
    null = vt[:, -1, :]
    null *= np.sign(np.einsum("ij,ij->i", null, rays))[:, None]
    top = np.maximum(sigma[:, 0], 1e-300)
    relative = sigma[:, dim - 2] / top if dim >= 2 else np.ones(n)
    errors = 8.0 * np.finfo(float).eps * np.sqrt(sizes) / np.maximum(relative, 1e-300)
    return null, errors


def _overlap_counts(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """|a_i & b_j| for boolean rows, by one BLAS product (exact in float64 up to 2^53).

    A non-finite entry (seen once from a BLAS kernel on this kind of machine) falls back to an
    integer product, so a count is never wrong.
    """
    counts = a.astype(np.float64) @ b.T.astype(np.float64)
    if not np.all(np.isfinite(counts)):
        counts = (a.astype(np.int32) @ b.T.astype(np.int32)).astype(np.float64)
    return counts


def _adjacent_pairs(
    zero_sets: np.ndarray, pos: np.ndarray, neg: np.ndarray, dim: int, outer: np.ndarray,
    work: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Return the (pos, neg) ray index pairs that are adjacent.

    Candidates must share at least dim - 2 zero rows. Each candidate is then decided by the
    algebraic test, rank of its common rows = dim - 2, from the eigenvalues of the Gram matrix
    sum_{j in common} w_j w_j^T (``outer`` holds the flattened w_j w_j^T). Candidates whose third
    smallest eigenvalue is neither clearly zero nor clearly positive fall back to the exact
    combinatorial test (no third ray's zero set contains the common set).
    """
    zp = zero_sets[pos]
    zn = zero_sets[neg]
    counts = _overlap_counts(zp, zn)  # |Z(p) & Z(n)| for every pair
    ip, jn = np.nonzero(counts >= dim - 2)
    if ip.size == 0 or dim <= 2:
        return pos[ip], neg[jn]
    if ip.size * zero_sets.size <= _DIRECT_COMBINATORIAL:  # small: the exact test is cheapest
        keep = _no_third_ray_contains(zp[ip] & zn[jn], zero_sets)
        return pos[ip[keep]], neg[jn[keep]]
    keep = np.zeros(ip.size, dtype=bool)
    unsure_idx: list[np.ndarray] = []
    for start in range(0, ip.size, _PAIR_CHUNK):
        sl = slice(start, start + _PAIR_CHUNK)
        common = zp[ip[sl]] & zn[jn[sl]]
        if common.size <= _DENSE_GRAM:
            gram = (common.astype(float) @ outer).reshape(-1, dim, dim)
        else:
            gram = (scipy.sparse.csr_matrix(common, dtype=float) @ outer).reshape(-1, dim, dim)
        eig = np.linalg.eigvalsh(gram)
        level = eig[:, 2] / np.maximum(1.0, eig[:, -1])  # rank >= dim - 2 iff eig[2] > 0
        keep[sl] = level > _RANK_POSITIVE  # certified: eigenvalue error is ~1e-16 |S|
        unsure = np.flatnonzero(level <= _RANK_POSITIVE) + start
        if unsure.size:
            unsure_idx.append(unsure)
    if unsure_idx:
        idx = np.concatenate(unsure_idx)
        keep[idx] = _rank_by_svd(zp[ip[idx]] & zn[jn[idx]], work, dim, zero_sets)
    return pos[ip[keep]], neg[jn[keep]]


def _no_third_ray_contains(common: np.ndarray, zero_sets: np.ndarray) -> np.ndarray:
    """The exact combinatorial test: only the pair's own two rays contain the common set."""
    containing = _overlap_counts(common, zero_sets) >= common.sum(axis=1)[:, None] - 0.5
    return containing.sum(axis=1) == 2


def _rank_by_svd(common: np.ndarray, work: np.ndarray, dim: int, zero_sets: np.ndarray
                 ) -> np.ndarray:
    """Adjacency of pairs the Gram test could not certify: SVD of the common rows themselves.

    Singular values carry an absolute error of ~1e-16, so sigma_{dim-2} / sigma_1 above
    _SVD_POSITIVE certifies rank dim - 2 (adjacent) and below _SVD_ZERO certifies rank < dim - 2
    (not adjacent). The rare pairs in between get the exact combinatorial test.
    """
    result = np.zeros(common.shape[0], dtype=bool)
    for start in range(0, common.shape[0], _PAIR_CHUNK):
        block = common[start : start + _PAIR_CHUNK]
        sizes = block.sum(axis=1)
        stack = np.zeros((block.shape[0], max(int(sizes.max()), dim), dim))
        pair_idx, row_idx = np.nonzero(block)
        slot = np.arange(pair_idx.size) - np.repeat(np.cumsum(sizes) - sizes, sizes)
        stack[pair_idx, slot] = work[row_idx]
        sigma = np.linalg.svd(stack, compute_uv=False)
        level = sigma[:, dim - 3] / np.maximum(sigma[:, 0], 1e-300)
        adjacent = level > _SVD_POSITIVE
        unclear = np.flatnonzero((level >= _SVD_ZERO) & ~adjacent)
        if unclear.size:
            adjacent[unclear] = _no_third_ray_contains(block[unclear], zero_sets)
        result[start : start + block.shape[0]] = adjacent
    return result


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
    section = work[rest[~low]] / height[~low, None]
    directions = np.random.default_rng(0).normal(size=(work.shape[1], min(4 * rest.size, 4096)))
    winners = np.argmax(section @ directions, axis=0)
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
    zero_sets = np.zeros((dim, n_work), dtype=bool)
    zero_sets[:, :dim] = ~np.eye(dim, dtype=bool)
    rays, errors = _refine(rays, zero_sets[:, :dim], work[:dim], dim)
    for i in range(dim, n_work):
        values = rays @ work[i]
        signs = _classify(values, errors, tol, int(labels[i]))
        pos = np.flatnonzero(signs > 0)
        neg = np.flatnonzero(signs < 0)
        zero_sets[:, i] = signs == 0
        if neg.size == 0:
            continue
        if pos.size:  # only the rows inserted so far enter the adjacency test
            ip, jn = _adjacent_pairs(zero_sets[:, : i + 1], pos, neg, dim, outer[: i + 1],
                                     work[: i + 1])
        else:
            ip = jn = np.zeros(0, dtype=int)
        new_rays = values[ip, None] * rays[jn] - values[jn, None] * rays[ip]
        norms = np.linalg.norm(new_rays, axis=1)
        new_rays /= norms[:, None]
        new_zero = zero_sets[ip] & zero_sets[jn]
        new_zero[:, i] = True
        # Forward error of r = a r- - b r+ (unit parents with errors e, a and b computed to
        # e + eps): (|a| e + |b| e + 2 (e + eps)) / |r|. Rays whose bound would widen the zero
        # band beyond tol.zero are recomputed from their incident rows.
        parent = np.maximum(errors[ip], errors[jn]) + 4 * _EPS
        new_errors = (np.abs(values[ip]) + np.abs(values[jn]) + 2.0) * parent / norms
        loose = np.flatnonzero(4.0 * new_errors > tol.zero)  # would widen the zero band
        if loose.size:
            new_rays[loose], new_errors[loose] = _refine(
                new_rays[loose], new_zero[loose, : i + 1], work[: i + 1], dim)
        survivors = signs >= 0
        rays = np.vstack([rays[survivors], new_rays])
        errors = np.concatenate([errors[survivors], new_errors])
        zero_sets = np.vstack([zero_sets[survivors], new_zero])
        if rays.shape[0] == 0:
            break
    return rays, zero_sets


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
