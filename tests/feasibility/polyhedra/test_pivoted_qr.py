"""pivoted_qr (numpy Householder QR with column pivoting) against LAPACK's dgeqp3 via scipy."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg

from feasibility.polyhedra.subspaces import pivoted_qr


@pytest.mark.parametrize("shape", [(3, 10), (6, 40), (6, 6), (8, 3), (12, 200)])
def test_same_pivots_and_diagonal_as_lapack_on_generic_matrices(shape):
    """Generic matrices (no ties): the same permutation's leading part and |diag(R)|."""
    rng = np.random.default_rng(shape[0] * shape[1])
    for _ in range(10):
        a = rng.normal(size=shape) * rng.uniform(0.1, 10.0, shape[1])
        diag, perm = pivoted_qr(a)
        _, r, ref_perm = scipy.linalg.qr(a, mode="economic", pivoting=True)
        k = min(shape)
        np.testing.assert_array_equal(perm[:k], ref_perm[:k])
        np.testing.assert_allclose(np.abs(diag), np.abs(np.diag(r)), rtol=1e-10,
                                   atol=1e-12 * np.abs(r[0, 0]))
        assert sorted(perm) == list(range(shape[1]))


def test_rank_deficient_input_shows_in_the_diagonal():
    """A rank-2 matrix of 5 columns in R^4: two clearly nonzero pivots, then ~0."""
    rng = np.random.default_rng(3)
    a = rng.normal(size=(4, 2)) @ rng.normal(size=(2, 5))
    diag, perm = pivoted_qr(a)
    assert abs(diag[1]) > 1e-3 and np.all(np.abs(diag[2:]) < 1e-12 * abs(diag[0]))
    assert np.linalg.matrix_rank(a[:, perm[:2]]) == 2


def test_zero_columns_are_handled():
    """A zero matrix gives a zero diagonal and the identity permutation."""
    diag, perm = pivoted_qr(np.zeros((3, 4)))
    np.testing.assert_array_equal(diag, 0.0)
    np.testing.assert_array_equal(perm, np.arange(4))
