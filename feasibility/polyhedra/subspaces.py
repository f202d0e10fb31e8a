"""Null spaces, ranks and orthonormal ranges by SVD, with relative thresholds; pivoted QR."""

from __future__ import annotations

import math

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
    """QR with column pivoting (Businger-Golub), the choice LAPACK's dgeqp3 makes.

    Each step takes the remaining column of largest residual norm (the first on ties) and
    removes its direction from the others (Gram-Schmidt, applied twice for orthogonality), so
    the leading columns of the permutation are a well-conditioned independent subset and
    |R_kk| is the residual norm of the k-th pivot.

    Returns:
        (|diagonal of R|, shape (min(m, n),), nonincreasing; the column permutation, shape
        (n,)). R itself and Q are not formed.
    """
    rest = np.array(matrix, dtype=float, copy=True)
    m, n = rest.shape
    order: list[int] = []
    diag = np.zeros(min(m, n))
    norms = (rest * rest).sum(axis=0)
    for k in range(min(m, n)):
        p = int(norms.argmax())
        if norms[p] <= 0.0:
            break  # the remaining columns are zero: so is the rest of R's diagonal
        diag[k] = math.sqrt(norms[p])
        q = rest[:, p] / diag[k]
        rest -= q[:, None] * (q @ rest)
        rest -= q[:, None] * (q @ rest)  # reorthogonalise ("twice is enough")
        order.append(p)
        norms = (rest * rest).sum(axis=0)
        norms[order] = -1.0
    taken = np.zeros(n, dtype=bool)
    taken[order] = True
    return diag, np.concatenate([np.array(order, dtype=np.intp), np.flatnonzero(~taken)])
