"""Exit codes of `stancelab` (ruff/ty convention), and the one place verdicts map to them."""

from __future__ import annotations

import enum

from feasibility.verdict import Verdict

__all__ = ["ExitCode", "exit_code_for"]


class ExitCode(enum.IntEnum):
    """Process exit status.

    OK: feasible, or the command did its job. NEGATIVE: infeasible or uncertain (not shown
    feasible), or an empty polyhedron. BAD_INPUT: bad input or an IO error (one line on stderr,
    no traceback). UNREACHABLE: the input is valid but the robot cannot take the posture
    (``validate``: no joint configuration meets every contact with the CoM on target; one line
    naming the contact that is off and by how much). INTERNAL: a bug in stancelab (traceback
    on stderr). INTERRUPTED: Ctrl-C (128 + SIGINT, the shell convention; one line on stderr).
    """

    OK = 0
    NEGATIVE = 1
    BAD_INPUT = 2
    UNREACHABLE = 3
    INTERNAL = 101
    INTERRUPTED = 130


_VERDICT_CODES = {
    Verdict.FEASIBLE: ExitCode.OK,
    Verdict.INFEASIBLE: ExitCode.NEGATIVE,
    Verdict.UNCERTAIN: ExitCode.NEGATIVE,
}


def exit_code_for(verdict: Verdict) -> ExitCode:
    """Map a verdict to the exit code: FEASIBLE -> 0; INFEASIBLE and UNCERTAIN -> 1."""
    return _VERDICT_CODES[verdict]
