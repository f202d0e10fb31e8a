"""Compressed sparse column matrices from dense numpy arrays, for Clarabel and HiGHS.

Both solvers read a CSC matrix as ``data``, ``indices`` (row of each entry), ``indptr`` (where
each column starts) and ``shape``; Clarabel reads them off any object with those attributes, so
:mod:`feasibility` needs no scipy.sparse (docs/start-up.md).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["CscMatrix", "dense_to_csc"]


@dataclass(frozen=True)
class CscMatrix:
    """A sparse matrix in compressed sparse column form (sorted rows, no duplicates).

    Attributes:
        data: the nonzero values, column by column, shape (nnz,).
        indices: their rows, int64, shape (nnz,).
        indptr: column j's entries are ``data[indptr[j]:indptr[j + 1]]``, int64, shape (n + 1,).
        shape: (rows, columns).
    """

    data: np.ndarray
    indices: np.ndarray
    indptr: np.ndarray
    shape: tuple[int, int]
    has_canonical_format: bool = True  # sorted rows, no duplicates (Clarabel checks it)


def dense_to_csc(matrix: np.ndarray) -> CscMatrix:
    """Return the exact nonzeros of a dense 2-D array as a :class:`CscMatrix`."""
    a = np.asarray(matrix, dtype=float)
    mask = a != 0.0
    cols, rows = np.nonzero(mask.T)  # column-major order: by column, then row
    indptr = np.concatenate([[0], np.cumsum(mask.sum(axis=0))]).astype(np.int64)
    return CscMatrix(data=np.ascontiguousarray(a[rows, cols]), indices=rows.astype(np.int64),
                     indptr=indptr, shape=(int(a.shape[0]), int(a.shape[1])))
