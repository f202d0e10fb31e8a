"""Extreme rays as null vectors of their zero sets, with forward error bounds (private).

An extreme ray r of the double description is the unit null vector v of W = work[Z], the rows
it lies on (rank dim - 1). Every sign test s = w . r (w a unit row) is then off by at most
|r - v|, which these functions bound from above:

- :func:`certify_rays`, a posteriori and cheap (a Gram matrix and a 6 x 6 inverse per ray):
  with H = W^T W + |Z| r r^T, interlacing for a rank-one update gives lambda_min(H) <=
  lambda_2(W^T W) = sigma_{dim-1}(W)^2 and lambda_min(H) >= 1 / ||H^-1||_F, so
  sigma = ||H^-1||_F^(-1/2) is a lower bound on sigma_{dim-1}(W) (for any unit r). Then
  sin angle(r, v) <= ||W r|| / sigma_{dim-1}, and |r - v| <= 2 (||W r|| + dim eps sqrt|Z|) / sigma,
  the second term covering the rounding of the computed residual; sigma itself allows for the
  rounding of H and of its inverse (10 dim (|Z| + 1) eps). A ray whose residual is above its
  rounding level first takes Newton steps r <- r - H^-1 W^T W r on the bordered system.
- :func:`svd_null_vectors`, the fallback for numerically singular H: the null vector from an SVD,
  with error 8 eps sqrt|Z| / (sigma_{dim-1} / sigma_1).
"""

from __future__ import annotations

import numpy as np

__all__ = ["basis_rays", "certify_rays", "svd_null_vectors"]

_EPS = float(np.finfo(float).eps)
_NEWTON_STEPS = 4  # at most; each squares the relative residual of an isolated null vector
_SLACK = 4.0  # a residual within this factor of its rounding level takes no Newton step
_CHUNK = 1 << 23  # numbers in one temporary of outer products or row stacks (64 MiB)
_MATMUL_DIM = 32  # from this dimension on, Gram matrices by batched products of row stacks


def svd_null_vectors(rays: np.ndarray, zero_sets: np.ndarray, work: np.ndarray
                     ) -> tuple[np.ndarray, np.ndarray]:
    """Recompute rays as the null vectors of their incident rows, with forward error estimates.

    The SVD gives null(W_Z) to working precision and its smallest nonzero singular value sigma;
    the estimate of the ray's error is 8 eps sqrt(|Z|) / (sigma / sigma_max). Rows are stacked
    with zero padding (to at least dim rows) so that one batched thin SVD serves all rays.
    Returns the rays (unit norm, oriented as `rays`) and the estimates.
    """
    n, dim = rays.shape
    if n == 0 or dim == 1:  # in one dimension the ray is +-1 itself: nothing to refine
        return rays, np.zeros(n)
    sizes = zero_sets.sum(axis=1)
    stack = np.zeros((n, max(int(sizes.max()), dim), dim))
    ray_idx, row_idx = np.nonzero(zero_sets)
    slot = np.arange(ray_idx.size) - np.repeat(np.cumsum(sizes) - sizes, sizes)
    stack[ray_idx, slot] = work[row_idx]
    _, sigma, vt = np.linalg.svd(stack, full_matrices=False)
    null = vt[:, -1, :]
    null *= np.where(np.einsum("ij,ij->i", null, rays) < 0, -1.0, 1.0)[:, None]
    relative = sigma[:, dim - 2] / np.maximum(sigma[:, 0], 1e-300)
    return null, 8.0 * _EPS * np.sqrt(sizes) / np.maximum(relative, 1e-300)


def _residuals(rays: np.ndarray, ray_idx: np.ndarray, rows: np.ndarray, k: int
               ) -> tuple[np.ndarray, np.ndarray]:
    """Entries w_j . r of W_Z r for each (ray, row) incidence, and ||W_Z r|| for each ray."""
    rho = np.einsum("ij,ij->i", rays.take(ray_idx, axis=0), rows)
    return rho, np.sqrt(np.bincount(ray_idx, weights=rho * rho, minlength=k))


def _sigma_lower(gram: np.ndarray, rays: np.ndarray, sizes: np.ndarray
                 ) -> tuple[np.ndarray, np.ndarray]:
    """H^-1 for H = gram + |Z| r r^T, and the lower bound sigma on sigma_{dim-1}(W_Z).

    lambda_min(H) >= 1 / ||H^-1||_F, less the rounding of H (||dH|| <= 2 dim |Z| eps) and of
    the computed inverse (relative 4 dim eps cond(H), with ||H||_F <= 2 |Z|): 10 dim (|Z| + 1)
    eps in all. sigma is 0 where that leaves nothing (H numerically singular).
    """
    dim = rays.shape[1]
    h = gram + sizes[:, None, None] * (rays[:, :, None] * rays[:, None, :])
    try:
        inv = np.linalg.inv(h)
    except np.linalg.LinAlgError:
        return np.zeros_like(h), np.zeros(h.shape[0])
    lam = 1.0 / np.sqrt(np.einsum("kij,kij->k", inv, inv)) - 10.0 * dim * (sizes + 1.0) * _EPS
    return inv, np.sqrt(np.maximum(lam, 0.0))


def _grams(outer: np.ndarray, rows: np.ndarray, ray_idx: np.ndarray, row_idx: np.ndarray,
           starts: np.ndarray, sizes: np.ndarray) -> np.ndarray:
    """W_Z^T W_Z of each ray, shape (k, dim, dim), over groups of rays of :data:`_CHUNK` numbers.

    Below :data:`_MATMUL_DIM` as sums of the rows' outer products (`outer`, shape (m, dim^2));
    above it as one batched product of the zero-padded row stacks. The outer products of every
    incidence at once would be k |Z| dim^2 numbers, 12 GiB for the 200-simplex.
    """
    k, dim = sizes.shape[0], rows.shape[1]
    counts = sizes.astype(np.intp)
    ends = starts + counts
    gram = np.empty((k, dim, dim))
    if dim < _MATMUL_DIM:
        per_incidence = dim * dim
    else:
        width = max(int(counts.max()), 1)
        slot = np.arange(ray_idx.size) - np.repeat(starts, counts)
    first = 0
    while first < k:
        if dim < _MATMUL_DIM:
            budget = starts[first] + max(_CHUNK // per_incidence, 1)
            last = max(int(np.searchsorted(ends, budget, side="right")), first + 1)
        else:
            last = min(k, first + max(_CHUNK // (width * dim), 1))
        lo, hi = starts[first], ends[last - 1]
        if dim < _MATMUL_DIM:
            gram[first:last] = np.add.reduceat(outer.take(row_idx[lo:hi], axis=0),
                                               starts[first:last] - lo, axis=0
                                               ).reshape(-1, dim, dim)
        else:
            stack = np.zeros((last - first, width, dim))
            stack[ray_idx[lo:hi] - first, slot[lo:hi]] = rows[lo:hi]
            gram[first:last] = np.matmul(stack.transpose(0, 2, 1), stack)
        first = last
    return gram


def certify_rays(rays: np.ndarray, zero_sets: np.ndarray, work: np.ndarray, outer: np.ndarray
                 ) -> tuple[np.ndarray, np.ndarray]:
    """Return the rays, moved onto null(W_Z) where needed, and their forward error bounds.

    Sums run over the incidences (ray, row) only, so the cost is proportional to the sizes
    of the zero sets, not to the number of rows.

    Args:
        rays: unit rays, shape (k, dim).
        zero_sets: boolean zero sets over the rows of `work`, shape (k, m); every ray lies on
            at least one row.
        work: unit rows, shape (m, dim).
        outer: their flattened outer products w w^T, shape (m, dim * dim).

    Returns:
        Unit rays (k, dim) and bounds e (k,) on |r - v| (see the module docstring). Rays whose
        bordered matrix is numerically singular get the SVD null vector and estimate.
    """
    k, dim = rays.shape
    if k == 0 or dim == 1:
        return rays, np.zeros(k)
    ray_idx, row_idx = zero_sets.nonzero()  # ray-major
    rows = work.take(row_idx, axis=0)
    sizes = np.bincount(ray_idx, minlength=k).astype(float)
    starts = np.cumsum(sizes, dtype=np.intp) - sizes.astype(np.intp)
    gram = _grams(outer, rows, ray_idx, row_idx, starts, sizes)
    rounding = 1.01 * dim * _EPS * np.sqrt(sizes)
    rays = rays.copy()
    rho, residual = _residuals(rays, ray_idx, rows, k)
    inv, sigma = _sigma_lower(gram, rays, sizes)
    todo = ((residual > _SLACK * rounding) & (sigma > 0)).nonzero()[0]
    for _ in range(_NEWTON_STEPS):
        if todo.size == 0:
            break
        grad = np.add.reduceat(rho[:, None] * rows, starts, axis=0)  # W_Z^T W_Z r
        step = rays[todo] - np.einsum("kij,kj->ki", inv[todo], grad[todo])
        rays[todo] = step / np.linalg.norm(step, axis=1, keepdims=True)
        rho, residual = _residuals(rays, ray_idx, rows, k)
        inv[todo], sigma[todo] = _sigma_lower(gram[todo], rays[todo], sizes[todo])
        todo = todo[(residual[todo] > _SLACK * rounding[todo]) & (sigma[todo] > 0)]
    singular = sigma <= 0.0
    errors = 2.0 * (residual + rounding) / np.where(singular, 1.0, sigma)
    if singular.any():
        idx = singular.nonzero()[0]
        rays[idx], errors[idx] = svd_null_vectors(rays[idx], zero_sets[idx], work)
    return rays, errors


def basis_rays(basis: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """Unit rays (rows) of {B u >= 0} for nonsingular B, and their forward error bounds, or None.

    Ray j is the null vector of B without row j; with sigma a lower bound on sigma_min(B) (its
    SVD value less 10 dim eps sigma_max) its error is at most 2 (||B_-j r_j|| + rounding) /
    sigma, by interlacing (the bound of :func:`certify_rays` with one SVD for every ray; see
    :mod:`~feasibility.polyhedra.simplex_fast_path`). None when B is numerically singular.
    """
    dim = basis.shape[0]
    sigma = np.linalg.svd(basis, compute_uv=False)
    lower = float(sigma[-1]) - 10.0 * dim * _EPS * max(1.0, float(sigma[0]))
    if lower <= 0.0:
        return None
    try:
        inverse = np.linalg.inv(basis)
    except np.linalg.LinAlgError:
        return None
    inverse = inverse + inverse @ (np.eye(dim) - basis @ inverse)  # one refinement step
    rays = inverse.T / np.linalg.norm(inverse, axis=0)[:, None]
    products = rays @ basis.T  # products[j, i] = w_i . r_j
    np.fill_diagonal(products, 0.0)
    rounding = 1.01 * dim * _EPS * np.sqrt(max(dim - 1, 0))
    return rays, 2.0 * (np.linalg.norm(products, axis=1) + rounding) / lower
