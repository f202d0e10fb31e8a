"""`SupportReduction`: a support's equalities substituted out of its wrench (6.13).

A contact's face matrix may hold equalities A_eq F = b_eq (a frictionless point contact (3.44):
no tangential force, no torque). Interior-point solvers handle +- row pairs badly (the feasible
set has no interior), so the reduced cQP writes the local wrench as

    F_local = N z + o,   N (6, k) an orthonormal basis of null(A_eq),  o = A_eq^+ b_eq,

which satisfies the equalities exactly for every z (k = 6 - rank A_eq), and keeps the
inequalities as A N z <= b - A o. Both are constant in the contact frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from balance.exceptions import QpSolverError
from feasibility.tolerances import DEFAULT_TOLERANCES

__all__ = ["SupportReduction"]


@dataclass(frozen=True)
class SupportReduction:
    """The reduced coordinates z of one support wrench, contact axes.

    Attributes:
        basis: N (6, k), orthonormal columns spanning {F : A_eq F = 0}.
        offset: o (6,) [N, N·m], the least-norm solution of A_eq o = b_eq.
        a: A N (r, k): the inequality rows on z.
        b: b - A o (r,).
    """

    basis: np.ndarray
    offset: np.ndarray
    a: np.ndarray
    b: np.ndarray

    @classmethod
    def from_rows(cls, a: npt.ArrayLike, b: npt.ArrayLike, a_eq: npt.ArrayLike,
                  b_eq: npt.ArrayLike, *, rank_tol: float = DEFAULT_TOLERANCES.rank
                  ) -> SupportReduction:
        """Reduce A F <= b, A_eq F = b_eq (local wrench (f; tau), rows scaled by the caller).

        Raises:
            QpSolverError: the equalities are inconsistent (residual above 1e-9 of |b_eq|) or
                fix the whole wrench (k = 0).
        """
        a = np.asarray(a, float).reshape(-1, 6)
        b = np.asarray(b, float).reshape(-1)
        a_eq = np.asarray(a_eq, float).reshape(-1, 6)
        b_eq = np.asarray(b_eq, float).reshape(-1)
        if a_eq.shape[0] == 0:
            basis, offset = np.eye(6), np.zeros(6)
        else:
            norms = np.linalg.norm(a_eq, axis=1)
            if np.any(norms == 0.0):
                raise QpSolverError("a support equality row is zero", "BadEqualities")
            _, sigma, vt = np.linalg.svd(a_eq / norms[:, None])  # rows scaled: same null space
            rank = int(np.sum(sigma > rank_tol * max(sigma[0], 1e-300)))
            basis = vt[rank:].T
            offset = np.linalg.pinv(a_eq, rcond=rank_tol) @ b_eq
            residual = np.abs(a_eq @ offset - b_eq).max()
            if residual > 1e-9 * max(1.0, np.abs(b_eq).max()):
                raise QpSolverError(f"support equalities are inconsistent (residual "
                                    f"{residual:.3g})", "BadEqualities")
            if basis.shape[1] == 0:
                raise QpSolverError("support equalities fix the whole wrench", "BadEqualities")
        return cls(basis, offset, a @ basis, b - a @ offset)

    @property
    def size(self) -> int:
        """k, the number of reduced coordinates."""
        return self.basis.shape[1]
