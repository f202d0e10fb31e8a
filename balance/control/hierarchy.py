"""Strict task hierarchies with the full (6+n) mass matrix (thesis 7.1-7.2, (7.3)-(7.15)).

With M = L L^T (Cholesky) and W_k = L^-1 J_k^T, the dynamically consistent projector of the
levels above k, N_k = I - J_aug,k-1^T (J_aug,k-1^{M+})^T (7.11), is N_k = L (I - P_k) L^-1 with
P_k the orthogonal projector onto range(W_1, ..., W_k-1). Hence

    Xi_k = N_k J_k^T = L (I - P_k) W_k                                   (7.14)
    Z_k = V_k^T L^-1,  V_k an orthonormal basis of range((I - P_k) W_k)  (7.3), (7.6)

(the reconstruction of thesis-ch7-11 section 1.2: Z_k = rowbasis(J_k M^-1 N_k)). A level whose
rows conflict with the levels above keeps only its free directions (rank(Z_k) < m_k), so a
rank-deficient J_aug (redundant contacts, Fig. 7.5) needs no damping: singular values below
`RANK_TOLERANCE` of a level's largest count as zero. Then J_breve = [J_1; Z_2 M; ...] ... (7.7),
J_breve^-1 = [J_1^{M+}, Z_2^T, ...] (7.8), Lambda_breve = blkdiag((J_1 M^-1 J_1^T)^-1, I, ...)
(7.12: this Z_k makes each lower block the identity).
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.linalg import lapack

from feasibility.exceptions import NumericalError

__all__ = ["RANK_TOLERANCE", "HierarchyDecomposition", "consistent_jacobian", "dc_pinv",
           "decompose", "decompose_stacked", "projector"]

#: singular values of a level's projected W below this fraction of its W's largest are zero
RANK_TOLERANCE = 1e-9


def _cholesky(mass_matrix: np.ndarray) -> np.ndarray:
    """Return L (lower) with M = L L^T; NumericalError when M is not positive definite."""
    factor, info = lapack.dpotrf(mass_matrix, lower=True, clean=True)
    if info != 0:
        raise NumericalError("the mass matrix is not positive definite (Cholesky failed)")
    return factor


def dc_pinv(jacobian: np.ndarray, mass_matrix: np.ndarray) -> np.ndarray:
    """Return J^{M+} = M^-1 J^T (J M^-1 J^T)^+ (nv, m) (7.9); rank-revealing pseudo-inverse."""
    m_inv_jt = np.linalg.solve(mass_matrix, jacobian.T)
    return m_inv_jt @ np.linalg.pinv(jacobian @ m_inv_jt, rcond=RANK_TOLERANCE, hermitian=True)


def projector(j_aug: np.ndarray, mass_matrix: np.ndarray) -> np.ndarray:
    """Return N = I - J_aug^T (J_aug^{M+})^T (nv, nv) (7.11), the reference form for tests."""
    return np.eye(mass_matrix.shape[0]) - j_aug.T @ dc_pinv(j_aug, mass_matrix).T


@dataclass(frozen=True)
class HierarchyDecomposition:
    """One configuration's hierarchy: Xi's blocks and the null-space bases.

    Attributes:
        factor: L (nv, nv), M = L L^T.
        xi: per level, N_k J_k^T (nv, m_k) (N_1 = I): the columns of Xi (7.14).
        bases: per level, V_k (nv, r_k): orthonormal basis of the level's free directions in
            L^-1 coordinates (r_k = rank of the level after the ones above).
    """

    factor: np.ndarray
    xi: tuple[np.ndarray, ...]
    bases: tuple[np.ndarray, ...]

    @property
    def ranks(self) -> tuple[int, ...]:
        """r_k per level: the directions each level can still act in."""
        return tuple(b.shape[1] for b in self.bases)

    def null_space_base(self, level: int) -> np.ndarray:
        """Return Z_k = V_k^T L^-1 (r_k, nv) (7.3) of level `level` (0-based; level 0: V^T L^-1)."""
        basis = self.bases[level]
        z_t, _ = lapack.dtrtrs(self.factor, basis, lower=True, trans=1)  # L^-T V
        return np.asarray(z_t).T


def _range_basis(matrix: np.ndarray, scale: float) -> tuple[np.ndarray, bool]:
    """Return (orthonormal basis (rows, r) of range(matrix), whether by SVD).

    Singular values <= `RANK_TOLERANCE` * `scale` count as zero. A well-conditioned matrix
    (every Cholesky pivot of its Gram matrix above 1e-4 of the largest) is orthonormalised by
    Cholesky QR (one small factorisation, the controller's case); any other by an SVD.
    """
    if matrix.shape[1] == 0:
        return np.zeros((matrix.shape[0], 0)), False
    factor, info = lapack.dpotrf(matrix.T @ matrix, lower=False, clean=True)
    if info == 0:
        pivots = np.abs(np.diagonal(factor))
        if pivots.min() > 1e-4 * pivots.max() and pivots.max() > RANK_TOLERANCE * scale:
            basis, _ = lapack.dtrtrs(factor, matrix.T, lower=False, trans=1)  # R^-T A^T
            return np.asarray(basis).T, False
    u, sigma, _ = np.linalg.svd(matrix, full_matrices=False)
    return u[:, sigma > RANK_TOLERANCE * max(scale, 1e-300)], True


def decompose(mass_matrix: np.ndarray, levels: Sequence[np.ndarray], *,
              last_basis: bool = True) -> HierarchyDecomposition:
    """Return Xi's blocks and the bases of the levels `levels` (J_k (m_k, nv), first = top).

    `mass_matrix` (nv, nv) in the coordinates of the Jacobians (the controller's: CoM
    coordinates, (3.20)). With `last_basis` False the lowest level's basis is left empty (the
    control law does not need it).

    Raises:
        NumericalError: M is not positive definite.
    """
    nv = mass_matrix.shape[0]
    stacked = np.vstack(levels) if levels else np.zeros((0, nv))
    return decompose_stacked(mass_matrix, stacked, [j.shape[0] for j in levels],
                             last_basis=last_basis)


def _block_cholesky_qr(factor: np.ndarray, w_all: np.ndarray, jt_all: np.ndarray,
                       edges: Sequence[int], *, last_basis: bool
                       ) -> HierarchyDecomposition | None:
    """All levels at once by Cholesky QR of the upper levels' W (block Gram-Schmidt).

    W = Q R (R from the Cholesky of W^T W; a second pass when R's pivots span more than 1e3,
    which keeps Q orthogonal to ~1e-10): the columns of each level's block Q_k span (I - P_k) W_k
    and (I - P_k) W_k = Q_k R_kk, so V_k = Q_k and Xi_k = L Q_k R_kk; the lowest level, when
    its basis is not wanted, is Xi_r = J_r^T - (L Q) (Q^T W_r) (L W_r = J_r^T: `jt_all`).
    Only when no level loses a direction to the ones above (every pivot of R above 1e-4 of its
    level's largest column norm): None otherwise (the rank-revealing path).
    """
    nv, levels = factor.shape[0], len(edges) - 1
    top = levels if last_basis else levels - 1
    cols = edges[top]
    if top == 0 or cols > nv:
        return None
    w = w_all[:, :cols]
    gram = w.T @ w
    r, info = lapack.dpotrf(gram, lower=False, clean=True)
    if info != 0:
        return None
    pivots, norms = np.diagonal(r), np.diagonal(gram)  # norms: squared column norms
    for k in range(top):
        a, b = edges[k], edges[k + 1]
        if b > a and pivots[a:b].min() ** 2 <= 1e-8 * norms[a:b].max():
            return None
    q = np.asarray(lapack.dtrtrs(r, w.T, lower=False, trans=1)[0]).T  # W R^-1
    if pivots.min() < 1e-3 * pivots.max():  # the second pass (orthogonality ~ eps / ratio^2)
        r2, info = lapack.dpotrf(q.T @ q, lower=False, clean=True)
        if info != 0:
            return None
        q = np.asarray(lapack.dtrtrs(r2, q.T, lower=False, trans=1)[0]).T
        r = r2 @ r
    lq = factor @ q
    xi = [lq[:, edges[k]:edges[k + 1]] @ r[edges[k]:edges[k + 1], edges[k]:edges[k + 1]]
          for k in range(top)]
    bases = [q[:, edges[k]:edges[k + 1]] for k in range(top)]
    if top < levels:
        xi.append(jt_all[:, cols:] - lq @ (q.T @ w_all[:, cols:]))
        bases.append(np.zeros((nv, 0)))
    return HierarchyDecomposition(factor, tuple(xi), tuple(bases))


def decompose_stacked(mass_matrix: np.ndarray, stacked: np.ndarray, sizes: Sequence[int], *,
                      last_basis: bool = True) -> HierarchyDecomposition:
    """:func:`decompose` of the levels stacked in `stacked` (sum m_k, nv), `sizes` rows each."""
    factor = _cholesky(mass_matrix)
    nv = mass_matrix.shape[0]
    jt_all = np.ascontiguousarray(stacked.T)
    w_all, info = lapack.dtrtrs(factor, jt_all, lower=True)
    if info != 0:
        raise NumericalError("the mass matrix's Cholesky factor is singular")
    w_all = np.asarray(w_all)
    edges = [0, *itertools.accumulate(sizes)]
    fast = _block_cholesky_qr(factor, w_all, jt_all, edges, last_basis=last_basis)
    if fast is not None:
        return fast
    free_all = w_all.copy()
    taken = np.zeros((nv, nv))  # the bases found so far, columns [0, used)
    used = 0
    bases = []
    for k in range(len(sizes)):
        w, free = w_all[:, edges[k]:edges[k + 1]], free_all[:, edges[k]:edges[k + 1]]
        if used:
            above = taken[:, :used]
            free -= above @ (above.T @ w)
        if k + 1 < len(sizes) or last_basis:
            scale = float(np.sqrt(np.vdot(w, w)))  # Frobenius: >= the largest singular value
            basis, by_svd = _range_basis(free, scale)
            # re-orthogonalise against the levels above (round-off)
            if by_svd and used and basis.shape[1]:
                basis = basis - taken[:, :used] @ (taken[:, :used].T @ basis)
                basis, _ = np.linalg.qr(basis)
            taken[:, used:used + basis.shape[1]] = basis
            used += basis.shape[1]
        else:
            basis = np.zeros((nv, 0))
        bases.append(basis)
    xi_all = factor @ free_all
    xi = tuple(xi_all[:, edges[k]:edges[k + 1]] for k in range(len(sizes)))
    return HierarchyDecomposition(factor, xi, tuple(bases))


def consistent_jacobian(mass_matrix: np.ndarray, levels: Sequence[np.ndarray]
                        ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Return (J_breve (nv, nv), J_breve^-1 (nv, nv), Lambda_breve (nv, nv)) (7.5)-(7.8), (7.12).

    J_breve_1 = J_1 (full row rank assumed), J_breve_k = (Z_k M Z_k^T)^-1 Z_k M; J_breve^-1 =
    [J_1^{M+}, Z_2^T, ...]; Lambda_breve = J_breve^-T M J_breve^-1. Square only when the ranks
    add up to nv (a full joint-space posture level last).

    Raises:
        NumericalError: M is not positive definite, or the levels do not span nv directions.
    """
    dec = decompose(mass_matrix, levels)
    if sum(dec.ranks) != mass_matrix.shape[0]:
        raise NumericalError(f"the levels span {sum(dec.ranks)} of {mass_matrix.shape[0]} "
                             "directions: J_breve is not square")
    rows, inverse_cols = [levels[0]], [dc_pinv(levels[0], mass_matrix)]
    for k in range(1, len(levels)):
        z = dec.null_space_base(k)
        rows.append(np.linalg.solve(z @ mass_matrix @ z.T, z @ mass_matrix))
        inverse_cols.append(z.T)
    j_breve, j_inv = np.vstack(rows), np.hstack(inverse_cols)
    return j_breve, j_inv, j_inv.T @ mass_matrix @ j_inv
