"""`DenseActiveSetReuse`: a small dense QP solved on the last active set, KKT-certified.

For min 1/2 x^T P x + q^T x s.t. A x <= b (P positive definite) and a working set W (rows of
the last solution that held with equality), the equality QP

    min 1/2 x^T P x + q^T x   s.t.  A_W x = b_W

is solved by its Schur complement (no interior point): with S_W = A_W P^-1 A_W^T,

    z_W = -S_W^-1 (b_W + A_W P^-1 q),   x = -P^-1 (q + A_W^T z_W),

Clarabel's multiplier sign (P x + q + A^T z = 0, z >= 0). The point is the full QP's unique
minimiser when the Karush-Kuhn-Tucker conditions hold, as in
:class:`~balance.control.active_set_reuse.ActiveSetReuse` (the MCB's):

* dual feasibility: z_W >= -`dual_tolerance` (a negative one: the row would come off its bound;
  those rows are released and the equality QP solved again, at most `releases` times);
* primal feasibility: every row holds, A x <= b + `primal_tolerance` (units of A's rows);
* stationarity and complementary slackness (z = 0 off W) hold by construction.

Otherwise (the active set changed, or S_W is singular: W's rows are dependent) :meth:`solve`
returns None and the caller solves by interior point and passes the solution to
:meth:`observe`, whose active rows (slack < `active_tolerance`) become the next W.
The HMCB's torque-limited cQP (:meth:`~balance.control.hmcb_qp.HmcbWrenchQp._solve_held`) uses
it; tests/balance/control/test_hmcb_active_set.py checks it against the interior-point solve.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import lapack

__all__ = ["DenseActiveSetReuse"]

#: smallest diagonal of S_W's Cholesky factor relative to its largest (else W is taken as
#: degenerate: cond(S_W) above ~1e10 leaves its multipliers unreliable)
PIVOT_RATIO = 1e-5


class DenseActiveSetReuse:
    """Solve dense QPs min 1/2 x^T P x + q^T x, A x <= b on the last active set.

    Args:
        primal_tolerance: row violation that fails the certificate (A's row units).
        dual_tolerance: how negative a multiplier on W may be (the cost's scale).
        active_tolerance: slack below which a row is active (> `primal_tolerance`).
        releases: re-solves per step after releasing W's rows of negative multiplier.

    Attributes:
        attempts, certified: steps that tried a working set, and those certified.
    """

    def __init__(self, *, primal_tolerance: float = 1e-6, dual_tolerance: float = 1e-6,
                 active_tolerance: float = 1e-5, releases: int = 1) -> None:
        if not active_tolerance > primal_tolerance:
            raise ValueError("active_tolerance must exceed primal_tolerance")
        self.primal_tolerance = float(primal_tolerance)
        self.dual_tolerance = float(dual_tolerance)
        self.active_tolerance = float(active_tolerance)
        self.releases = max(0, int(releases))
        self.working: np.ndarray | None = None
        self.attempts = 0
        self.certified = 0

    def reset(self) -> None:
        """Forget the working set (the rows' layout changed)."""
        self.working = None

    def observe(self, a: np.ndarray, b: np.ndarray, x: np.ndarray) -> None:
        """Take the rows of A (m, n) x <= b (m,) active at `x` (n,) as the next working set."""
        self.working = np.flatnonzero(b - a @ x < self.active_tolerance)

    def solve(self, p: np.ndarray, q: np.ndarray, a: np.ndarray, b: np.ndarray
              ) -> tuple[np.ndarray, np.ndarray] | None:
        """Return (x (n,), z (m,)), the certified minimiser and multipliers, or None.

        On success the working set becomes the solution's active set.
        """
        if self.working is None:
            return None
        self.attempts += 1
        p_factor, info = lapack.dpotrf(p, lower=True)
        if info != 0:
            return None
        p_inv_q, _ = lapack.dpotrs(p_factor, q, lower=True)
        working = self.working
        for _ in range(self.releases + 1):
            solved = self._equality_solve(p_factor, p_inv_q, a, b, working)
            if solved is None:
                return None
            x, z_w = solved
            negative = z_w < -self.dual_tolerance
            if not negative.any():
                break
            working = working[~negative]
        else:
            return None
        slack = b - a @ x
        if (slack < -self.primal_tolerance).any():
            return None
        z = np.zeros(b.shape[0])
        z[working] = np.maximum(z_w, 0.0)
        self.working = np.flatnonzero(slack < self.active_tolerance)
        self.certified += 1
        return x, z

    @staticmethod
    def _equality_solve(p_factor: np.ndarray, p_inv_q: np.ndarray, a: np.ndarray,
                        b: np.ndarray, working: np.ndarray
                        ) -> tuple[np.ndarray, np.ndarray] | None:
        """(x, z_W) of the equality QP on rows `working`, or None when S_W is degenerate."""
        if working.shape[0] == 0:
            return -p_inv_q, np.zeros(0)
        a_w = a[working]
        p_inv_at, _ = lapack.dpotrs(p_factor, a_w.T, lower=True)
        s_factor, info = lapack.dpotrf(a_w @ p_inv_at, lower=True)
        if info != 0:
            return None
        pivots = s_factor.diagonal()  # positive
        if pivots.min() < PIVOT_RATIO * pivots.max():
            return None
        z_w, _ = lapack.dpotrs(s_factor, b[working] + a_w @ p_inv_q, lower=True)
        z_w = -z_w
        x = -(p_inv_q + p_inv_at @ z_w)
        return x, z_w
