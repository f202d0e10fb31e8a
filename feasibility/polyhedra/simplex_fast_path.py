"""Simplicial cones in one step: the double description of dim or dim + 1 rows (private).

A pointed cone K = {u in R^dim : W u >= 0} with a nonsingular basis B of dim rows is simplicial
when every other row is >= 0 on the rays of {B u >= 0}: its extreme rays are then the columns
r_j of B^-1 (ray j lies on every basis row but j), and the other rows are redundant. This is
the homogenised H -> V of a d-simplex (d + 1 facets and the redundant row t >= 0) and the
polar V -> H of d + 1 affinely independent points, which the row-by-row method would pay
O(dim^4) for (one Gram inverse per ray in :mod:`feasibility.polyhedra.null_vectors`); here the
whole cone costs a few O(dim^3) matrix operations.

Which rows form the basis: with m = dim rows, all of them; with m = dim + 1 rows, the unique
(up to scale) linear dependence lambda^T W = 0 (from a QR factorisation) decides: K is a
full-dimensional simplicial cone only if lambda has exactly one entry k of one strict sign (then
w_k is a nonnegative combination of the others, so redundant); otherwise (two or more of each
sign: a non-simplicial cone; one sign only: implicit equalities) :func:`simplicial_rays` returns
None and the caller runs the general method. lambda only picks the candidate; the result is
certified independently:

- the rays: R = B^-1 with one step of iterative refinement R <- R + R (I - B R), columns at
  unit norm. Ray j is the null vector v_j of B_-j (B without row j), and by interlacing for a
  deleted row sigma_{dim-1}(B_-j) >= sigma_min(B), so its forward error is at most
  e_j = 2 (||B_-j r_j|| + 1.01 dim eps sqrt(dim - 1)) / sigma, sigma a lower bound on
  sigma_min(B) (its SVD value less 10 dim eps sigma_max for rounding), the same bound as the
  general path's (:func:`~feasibility.polyhedra.null_vectors.certify_rays`) with one SVD for
  all rays instead of one Gram inverse per ray;
- the sign tests: w_j . r_j > 0 and w_k . r_j, for every ray, are decided with the bands of
  :mod:`feasibility.polyhedra.dd_row_insertion` (zero below max(tol.zero, 4 e), strict above
  the ambiguity band); a ray cut off by w_k, an ambiguous test or a bound above ``MAX_ZERO``
  returns None, and the general method decides (or raises) instead.

The zero sets are exact: ray j lies on the basis rows other than j (it is their null vector)
and on w_k where certified.
"""

from __future__ import annotations

import numpy as np

from feasibility.polyhedra.dd_row_insertion import MAX_ZERO, ambiguity_band, zero_band
from feasibility.polyhedra.null_vectors import basis_rays
from feasibility.tolerances import Tolerances

__all__ = ["simplicial_rays"]

def _redundant_candidate(work: np.ndarray, tol: Tolerances) -> int | None:
    """For dim + 1 rows: the row the dependence lambda marks as redundant, or None (see above).

    lambda is the last column of the complete Q of work = Q R (orthogonal to work's columns).
    A rank below dim leaves every basis singular, which
    :func:`~feasibility.polyhedra.null_vectors.basis_rays` detects.
    """
    lam = np.linalg.qr(work, mode="complete")[0][:, -1]
    band = tol.rank * float(np.abs(lam).max())
    for sign in (1.0, -1.0):
        strict = np.flatnonzero(sign * lam < -band)
        if strict.size == 1 and np.count_nonzero(sign * lam > band) >= 1:
            return int(strict[0])
    return None


def simplicial_rays(work: np.ndarray, tol: Tolerances) -> tuple[np.ndarray, np.ndarray] | None:
    """Extreme rays of a simplicial {u : work @ u >= 0}, or None when the fast path does not apply.

    Args:
        work: unit rows of a cone with trivial lineality, shape (m, dim).
        tol: sign-test tolerances.

    Returns:
        Unit rays (dim, dim) and their zero sets over the rows of `work`, shape (dim, m), when
        m is dim, or dim + 1 with one row certified redundant; None otherwise (see the module
        docstring). The rays are certified to the same bands as the general method's.
    """
    m, dim = work.shape
    if m == dim:
        extra = None
    elif m == dim + 1:
        extra = _redundant_candidate(work, tol)
        if extra is None:
            return None
    else:
        return None
    rows = np.arange(m) if extra is None else np.delete(np.arange(m), extra)
    found = basis_rays(work[rows])
    if found is None:
        return None
    rays, errors = found
    if np.any(zero_band(errors, tol) > MAX_ZERO):
        return None
    strict = ambiguity_band(errors, tol)
    if np.any((rays * work[rows]).sum(axis=1) < strict):  # w_j . r_j, strictly positive
        return None
    zero_sets = np.zeros((dim, m), dtype=bool)
    zero_sets[:, rows] = ~np.eye(dim, dtype=bool)
    if extra is not None:
        values = rays @ work[extra]
        incident = np.abs(values) <= zero_band(errors, tol)
        if np.any(~incident & (values < strict)):  # cut off or ambiguous: not this basis
            return None
        zero_sets[:, extra] = incident
    return rays, zero_sets
