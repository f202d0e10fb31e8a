"""A ray's null vector to extended precision, for sign tests that float64 cannot decide (private).

A ray r of the double description whose zero set W = work[Z] is ill-conditioned carries a
forward error bound 2 (||W r|| + dim eps sqrt|Z|) / sigma (:mod:`null_vectors`) that the
rounding term alone can push into a sign test's ambiguity band. Here the residual W r is
evaluated in numpy's longdouble (x86: 64-bit significand, eps_x = 2^-63), Newton steps on the
bordered system H = W^T W + |Z| r r^T (H^-1 in float64) move r onto null(W) to that precision,
and the bound becomes 2 (||W r_x|| + 1.01 dim eps_x sqrt|Z|) / sigma plus the rounding of
r_x to float64 (sqrt(dim) eps / 2); sigma is the same certified lower bound on
sigma_{dim-1}(W). Where longdouble is no wider than float64 nothing is gained and the float64
bound stands.
"""

from __future__ import annotations

import numpy as np

from feasibility.polyhedra.null_vectors import _sigma_lower

__all__ = ["certify_rays_extended"]

_EPS = float(np.finfo(float).eps)
_EPS_X = float(np.finfo(np.longdouble).eps)
_STEPS = 6  # Newton steps at most; each multiplies the error by about eps cond(H)


def certify_rays_extended(rays: np.ndarray, zero_sets: np.ndarray, work: np.ndarray
                          ) -> tuple[np.ndarray, np.ndarray]:
    """Rays moved onto null(W_Z) in extended precision, and their forward error bounds.

    Args:
        rays: unit rays, shape (k, dim) (a few: the ones a sign test could not decide).
        zero_sets: boolean zero sets over the rows of `work`, shape (k, m).
        work: unit rows, shape (m, dim).

    Returns:
        Unit rays (float64, shape (k, dim)) and bounds e (k,) on their distance to the unit null
        vector of W_Z; infinite where the bordered matrix is numerically singular.
    """
    k, dim = rays.shape
    out = rays.copy()
    errors = np.full(k, np.inf)
    if _EPS_X >= _EPS:
        return out, errors
    for n in range(k):
        w = work[zero_sets[n]]
        size = w.shape[0]
        inv, sigma = _sigma_lower((w.T @ w)[None], rays[n][None], np.array([float(size)]))
        if not sigma[0] > 0.0:
            continue
        w_x = w.astype(np.longdouble)
        inv_x = inv[0].astype(np.longdouble)
        r = rays[n].astype(np.longdouble)
        for _ in range(_STEPS):
            r = r - inv_x @ (w_x.T @ (w_x @ r))
            r = r / np.sqrt(np.sum(r * r))
        residual = float(np.sqrt(np.sum((w_x @ r) ** 2)))
        rounding = 1.01 * dim * _EPS_X * np.sqrt(size)
        out[n] = np.asarray(r, dtype=float)
        errors[n] = 2.0 * (residual + rounding) / float(sigma[0]) + np.sqrt(dim) * _EPS / 2
    return out, errors
