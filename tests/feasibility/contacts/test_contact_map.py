"""Tests of the contact map (3.25) and its internal-stress basis (3.45)."""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.contacts import contact_map, internal_stress_basis
from feasibility.exceptions import InvalidInputError
from feasibility.wrench import shift_wrench

POINTS = np.array([[0.1, 0.1, 0.0], [0.1, -0.1, 0.0], [0.45, 0.2, 0.5], [0.3, 0.0, 0.05]])
COM = np.array([0.05, 0.02, 0.9])


def test_single_force_block_is_r_cross_f() -> None:
    """A unit vertical force at x_i = (1, 0, 0), summed about the origin, gives
    tau = x_i x f = (0, -1, 0) (tau = r x f, A1)."""
    g = contact_map([[1.0, 0.0, 0.0]], [0.0, 0.0, 0.0])
    assert np.array_equal(g @ [0, 0, 1, 0, 0, 0], [0, 0, 1, 0, -1, 0])


def test_contact_map_sums_shifted_wrenches() -> None:
    """G @ stacked wrenches equals the sum of shift_wrench(F_i, x_i, x_c) (3.8, 3.25)."""
    rng = np.random.default_rng(3)
    wrenches = rng.normal(size=(4, 6))
    g = contact_map(POINTS, COM)
    expected = sum(shift_wrench(w, x, COM) for w, x in zip(wrenches, POINTS, strict=True))
    assert g.shape == (6, 24)
    assert np.allclose(g @ wrenches.ravel(), expected, atol=1e-14)


@pytest.mark.parametrize("n", [1, 2, 3, 4])
def test_internal_stress_basis_is_an_orthonormal_null_space(n: int) -> None:
    """E has shape (6n, 6(n-1)), orthonormal columns and G @ E = 0; [pinv(G), E] is square and
    invertible (3.45)."""
    g = contact_map(POINTS[:n], COM)
    e = internal_stress_basis(g)
    assert e.shape == (6 * n, 6 * (n - 1))
    assert np.allclose(g @ e, 0.0, atol=1e-14)
    assert np.allclose(e.T @ e, np.eye(6 * (n - 1)), atol=1e-14)
    full = np.hstack([np.linalg.pinv(g), e])
    assert np.linalg.matrix_rank(full) == 6 * n


def test_ridge_squeeze_is_internal_stress() -> None:
    """Two feet pushing towards each other along the line joining them (Fig. 3.3) add up to
    zero about any point: the stacked wrench lies in span(E) (projection residual 0)."""
    points = POINTS[:2]
    f = 30.0 * (points[1] - points[0]) / np.linalg.norm(points[1] - points[0])
    squeeze = np.concatenate([f, np.zeros(3), -f, np.zeros(3)])
    g = contact_map(points, COM)
    e = internal_stress_basis(g)
    assert np.allclose(g @ squeeze, 0.0, atol=1e-13)
    assert np.allclose(e @ (e.T @ squeeze), squeeze, atol=1e-13)


@pytest.mark.parametrize(
    ("points", "point", "message"),
    [
        (np.zeros((2, 2)), COM, "Expected contact_points to have shape (n, 3) with n >= 1 but "
                                "got (2, 2)"),
        (np.zeros((0, 3)), COM, "Expected contact_points to have shape (n, 3) with n >= 1 but "
                                "got (0, 3)"),
        (POINTS, [0.0, 1.0], "Expected point to have shape (3,) but got (2,)"),
        ([[np.inf, 0, 0]], COM, "contact_points and point must be finite"),
    ],
)
def test_contact_map_rejects_bad_input(points, point, message) -> None:
    """contact_map names the bad argument and its shape."""
    with pytest.raises(InvalidInputError) as err:
        contact_map(points, point)
    assert str(err.value) == message


def test_internal_stress_basis_rejects_non_contact_maps() -> None:
    """A (6, 7) matrix and a rank-deficient (6, 12) matrix are refused."""
    with pytest.raises(InvalidInputError) as err:
        internal_stress_basis(np.zeros((6, 7)))
    assert str(err.value) == ("Expected contact_map_matrix to have shape (6, 6n) with n >= 1 "
                              "but got (6, 7)")
    with pytest.raises(InvalidInputError) as err:
        internal_stress_basis(np.zeros((6, 12)))
    assert str(err.value) == "contact_map_matrix must have rank 6, got rank 0"
