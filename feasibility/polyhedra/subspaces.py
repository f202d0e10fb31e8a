"""Null spaces, ranks and orthonormal ranges by SVD, with relative thresholds; pivoted QR."""

from __future__ import annotations

import numpy as np

__all__ = ["matrix_rank", "null_space", "orthonormal_range", "pivoted_qr"]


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


def pivoted_qr(matrix: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Householder QR with column pivoting (Businger-Golub), the choice LAPACK's dgeqp3 makes.

    Each step moves the remaining column of largest residual norm to the front (the first on
    ties), so the leading columns of the permutation are a well-conditioned independent subset.

    Returns:
        (diagonal of R, shape (min(m, n),), nonincreasing in magnitude; the column
        permutation, shape (n,)). R itself and Q are not formed.
    """
    a = np.array(matrix, dtype=float, copy=True)
    m, n = a.shape
    perm = np.arange(n)
    diag = np.zeros(min(m, n))
    for k in range(min(m, n)):
        rest = a[k:, k:]
        p = k + int(np.argmax(np.einsum("ij,ij->j", rest, rest)))
        a[:, [k, p]] = a[:, [p, k]]
        perm[[k, p]] = perm[[p, k]]
        x = a[k:, k]
        alpha = float(np.linalg.norm(x))
        if alpha == 0.0:
            break  # the remaining columns are zero: so is the rest of R's diagonal
        v = x.copy()
        v[0] += alpha if x[0] >= 0 else -alpha
        v /= np.linalg.norm(v)
        a[k:, k:] -= 2.0 * np.outer(v, v @ a[k:, k:])
        diag[k] = a[k, k]
    return diag, perm
