"""A small dense tableau simplex for the support LPs: one array, rank-1 pivots in place.

The tableau is a single array ``T`` of shape (m + k, n + 1): m constraint rows B^-1 A, then k cost
rows c - c_B B^-1 A (reduced costs), and the right-hand side as the last column (B^-1 b, and
-c_B B^-1 b in the cost rows). ``basis[r]`` is the column basic in row r; an index >= n marks an
artificial column of phase 1, which is not stored (an artificial that leaves never re-enters).

Pricing is Dantzig's (most negative reduced cost), switching to Bland's rule (lowest index enters,
ties of the ratio test leave by lowest basic index) after ``BLAND_AFTER`` degenerate pivots in a
row, so that cycling cannot occur. The ratio test only pivots on entries above ``PIVOT``.
"""

from __future__ import annotations

import math

import numpy as np

from feasibility.exceptions import NumericalError

__all__ = ["BLAND_AFTER", "OPTIMAL", "PIVOT", "iterate", "leaving_row", "pivot", "tableau"]

PIVOT = 1e-11
"""Smallest pivot entry (rows are scaled to unit max-norm)."""

OPTIMAL = 1e-10
"""Reduced costs above -OPTIMAL count as optimal (cost rows in metres per unit variable)."""

BLAND_AFTER = 20
"""Degenerate pivots in a row before Bland's rule takes over."""


def tableau(a: np.ndarray, b: np.ndarray, costs: np.ndarray, basis: np.ndarray) -> np.ndarray:
    """Return the tableau [B^-1 A, B^-1 b; costs - c_B B^-1 A, -c_B B^-1 b] of a basis.

    Args:
        a: constraint matrix, shape (m, n).
        b: right-hand side, shape (m,).
        costs: cost rows, shape (k, n).
        basis: basic column of each row, shape (m,).
    """
    binv = np.linalg.inv(a[:, basis])
    body = np.hstack([binv @ a, (binv @ b)[:, None]])
    return np.vstack([body, np.hstack([costs, np.zeros((costs.shape[0], 1))])
                      - costs[:, basis] @ body])


def pivot(t: np.ndarray, basis: np.ndarray, r: int, j: int, entry: float | None = None) -> None:
    """Make column j basic in row r: one rank-1 update of the whole tableau, in place.

    `entry` is T_rj if the caller has it.
    """
    row = t[r] * (1.0 / (t[r, j] if entry is None else entry))
    t -= np.multiply.outer(t[:, j], row)
    t[r] = row
    basis[r] = j


def leaving_row(t: np.ndarray, basis: np.ndarray, j: int, *,
                bland: bool) -> tuple[int, float, float]:
    """The ratio test min b_r / T_rj over T_rj > PIVOT (b clipped at 0) for entering column j.

    Ties (within 1e-12) leave by the lowest basic index when `bland`, else by the largest
    pivot entry (the stabler pivot; on the degenerate vertices of the support LPs it also takes
    fewer pivots). The m entries are few: plain Python floats are cheaper than numpy calls.

    Returns:
        (row r, pivot entry T_rj, b_r), or (-1, 0.0, 0.0) if no entry is above PIVOT.
    """
    m = basis.shape[0]
    column, rhs = t[:m, j].tolist(), t[:m, -1].tolist()
    best, r = math.inf, -1
    for i in range(m):
        a = column[i]
        if a > PIVOT:
            ratio = rhs[i] / a if rhs[i] > 0.0 else 0.0
            if ratio < best - 1e-12 or (ratio <= best + 1e-12 and a > column[r]):
                best, r = ratio, i
    if r < 0:
        return -1, 0.0, 0.0
    if bland:
        ties = [i for i in range(m) if column[i] > PIVOT
                and (rhs[i] / column[i] if rhs[i] > 0.0 else 0.0) <= best + 1e-12]
        r = min(ties, key=lambda i: basis[i])
    return r, column[r], rhs[r]


def iterate(t: np.ndarray, basis: np.ndarray, row: int, feas: float) -> int:
    """Primal simplex on a feasible tableau until the reduced costs in `row` are >= -OPTIMAL.

    Args:
        t: the tableau (updated in place).
        basis: its basic columns (updated in place).
        row: index of the cost row of t to price on (its reduced costs follow the pivots).
        feas: a right-hand side entry <= feas counts as zero (a degenerate pivot).

    Returns:
        The number of pivots.

    Raises:
        NumericalError: if the LP is unbounded or the simplex does not converge.
    """
    reduced = t[row, :-1]
    degenerate = 0
    limit = 50 * (t.shape[0] + t.shape[1])
    for pivots in range(limit):
        bland = degenerate >= BLAND_AFTER
        if not bland:
            j = int(reduced.argmin())
            if reduced[j] >= -OPTIMAL:
                return pivots
        else:
            improving = np.flatnonzero(reduced < -OPTIMAL)
            if improving.size == 0:
                return pivots
            j = int(improving[0])
        r, entry, level = leaving_row(t, basis, j, bland=bland)
        if r < 0:
            raise NumericalError("support LP unbounded despite the clipping box")
        degenerate = degenerate + 1 if level <= feas else 0
        pivot(t, basis, r, j, entry)
    raise NumericalError(f"support LP simplex did not converge in {limit} pivots")
