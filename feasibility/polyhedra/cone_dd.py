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
- adjacency is the combinatorial test: r+ and r- are adjacent iff their common zero set has at
  least dim - 2 rows and no third ray's zero set contains it (Fukuda & Prodon 1996, Prop. 7).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from feasibility.exceptions import NumericalError
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances

__all__ = ["ConeGenerators", "cone_generators", "null_space", "orthonormal_range"]

_PAIR_CHUNK = 4096  # candidate pairs tested at once by the containment product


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


def _classify(values: np.ndarray, tol: Tolerances, row: int) -> np.ndarray:
    """Return the sign (-1, 0, +1) of each scaled inner product, refusing ambiguous ones."""
    magnitude = np.abs(values)
    ambiguous = (magnitude > tol.zero) & (magnitude < tol.ambiguous)
    if np.any(ambiguous):
        worst = float(magnitude[ambiguous].min())
        raise NumericalError(
            f"double description: input row {row} passes within {worst:.1e} (relative) of a "
            f"vertex or ray, inside the ambiguity band ({tol.zero:.0e}, {tol.ambiguous:.0e}); "
            "the input is nearly degenerate: round or perturb it, or change Tolerances"
        )
    signs = np.zeros(values.shape, dtype=np.int8)
    signs[values > tol.zero] = 1
    signs[values < -tol.zero] = -1
    return signs


def _adjacent_pairs(
    zero_sets: np.ndarray, pos: np.ndarray, neg: np.ndarray, dim: int
) -> tuple[np.ndarray, np.ndarray]:
    """Return the (pos, neg) ray index pairs that are adjacent (combinatorial test)."""
    zp = zero_sets[pos]
    zn = zero_sets[neg]
    # |Z(p) & Z(n)| for every pair through one integer product.
    counts = zp.astype(np.float32) @ zn.T.astype(np.float32)
    ip, jn = np.nonzero(counts >= dim - 2)
    if ip.size == 0:
        return ip, jn
    zf = zero_sets.T.astype(np.float32)
    keep = np.zeros(ip.size, dtype=bool)
    for start in range(0, ip.size, _PAIR_CHUNK):
        sl = slice(start, start + _PAIR_CHUNK)
        common = zp[ip[sl]] & zn[jn[sl]]
        size = common.sum(axis=1)
        # Number of rays (all of them, p and n included) whose zero set contains `common`.
        containing = (common.astype(np.float32) @ zf) >= size[:, None] - 0.5
        keep[sl] = containing.sum(axis=1) == 2
    return pos[ip[keep]], neg[jn[keep]]


def _initial_basis(rows: np.ndarray, dim: int, rel_tol: float) -> np.ndarray:
    """Pick `dim` well-conditioned, linearly independent rows by QR with column pivoting."""
    import scipy.linalg

    _, r, perm = scipy.linalg.qr(rows.T, mode="economic", pivoting=True)
    diag = np.abs(np.diag(r))
    if diag.size < dim or diag[dim - 1] <= rel_tol * max(1.0, float(diag[0])):
        raise NumericalError(
            "double description: could not find an independent starting basis "
            f"(needed {dim} rows); the input is numerically rank deficient"
        )
    return np.asarray(perm[:dim])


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
    n_work = work.shape[0]
    start = _initial_basis(work, dim, tol.rank)
    rays = np.linalg.inv(work[start]).T  # row j satisfies work[start] @ ray_j = e_j
    rays /= np.linalg.norm(rays, axis=1, keepdims=True)
    zero_sets = np.zeros((dim, n_work), dtype=bool)
    zero_sets[:, start] = ~np.eye(dim, dtype=bool)

    for i in np.setdiff1d(np.arange(n_work), start, assume_unique=True):
        signs = _classify(rays @ work[i], tol, int(row_ids[i]))
        pos = np.flatnonzero(signs > 0)
        neg = np.flatnonzero(signs < 0)
        zero_sets[:, i] = signs == 0
        if neg.size == 0:
            continue
        if pos.size:
            ip, jn = _adjacent_pairs(zero_sets, pos, neg, dim)
        else:
            ip = jn = np.zeros(0, dtype=int)
        values = rays @ work[i]
        new_rays = values[ip, None] * rays[jn] - values[jn, None] * rays[ip]
        new_rays /= np.linalg.norm(new_rays, axis=1, keepdims=True)
        new_zero = zero_sets[ip] & zero_sets[jn]
        new_zero[:, i] = True
        survivors = signs >= 0
        rays = np.vstack([rays[survivors], new_rays])
        zero_sets = np.vstack([zero_sets[survivors], new_zero])
        if rays.shape[0] == 0:
            break

    rays_y = rays @ complement_z.T @ basis_eq.T
    if rays_y.size:
        rays_y /= np.linalg.norm(rays_y, axis=1, keepdims=True)
    incidence = np.zeros((rays_y.shape[0], m_rows), dtype=bool)
    incidence[:, ~nonzero] = True  # zero rows hold with equality everywhere
    if rays_y.shape[0]:
        incidence[:, np.flatnonzero(nonzero)[~live]] = True
        incidence[:, row_ids] = zero_sets
    return ConeGenerators(rays_y, _orthonormal(lines, tol), incidence)


def _orthonormal(lines: np.ndarray, tol: Tolerances) -> np.ndarray:
    """Return an orthonormal basis (rows) of the span of `lines`."""
    if lines.shape[0] == 0:
        return lines.reshape(0, lines.shape[1])
    return orthonormal_range(lines, tol.rank).T
