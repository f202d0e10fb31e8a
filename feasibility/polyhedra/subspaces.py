"""Null spaces, ranks and orthonormal ranges by SVD, with relative thresholds."""

from __future__ import annotations

import numpy as np

__all__ = ["matrix_rank", "null_space", "orthonormal_range"]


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
