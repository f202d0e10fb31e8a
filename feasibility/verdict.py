"""Feasibility verdicts: an enum with a message table, never a bare boolean."""

from __future__ import annotations

import enum

__all__ = ["Verdict", "verdict_from_margin"]


class Verdict(enum.Enum):
    """Outcome of a feasibility test with a tolerance band.

    UNCERTAIN means the margin lies within the tolerance band around zero, in the spirit of
    cvxpy's ``*_INACCURATE`` statuses: neither answer can be trusted at that precision.
    """

    FEASIBLE = "feasible"
    INFEASIBLE = "infeasible"
    UNCERTAIN = "uncertain"

    @property
    def message(self) -> str:
        """One-line human explanation of the verdict."""
        return _MESSAGES[self]


_MESSAGES = {
    Verdict.FEASIBLE: "feasible: the stance can hold this wrench with margin",
    Verdict.INFEASIBLE: "infeasible: no admissible contact wrenches produce this wrench",
    Verdict.UNCERTAIN: "uncertain: the margin is within the numerical tolerance of zero",
}


def verdict_from_margin(margin: float, band: float) -> Verdict:
    """Map a signed margin (positive inside) to a verdict; |margin| <= band is UNCERTAIN."""
    if margin > band:
        return Verdict.FEASIBLE
    if margin < -band:
        return Verdict.INFEASIBLE
    return Verdict.UNCERTAIN
