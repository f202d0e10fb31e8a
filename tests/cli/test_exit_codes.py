"""Exit codes: the values of the contract and the single verdict mapping."""

from __future__ import annotations

from cli.exit_codes import ExitCode, exit_code_for
from feasibility.verdict import Verdict


def test_exit_code_values():
    """0 ok, 1 negative verdict, 2 bad input, 3 posture unreachable (validate), 101 internal
    error (ruff/ty convention), 130 interrupted (128 + SIGINT)."""
    assert [int(c) for c in ExitCode] == [0, 1, 2, 3, 101, 130]


def test_verdicts_map_to_codes():
    """FEASIBLE -> 0; INFEASIBLE and UNCERTAIN (not shown feasible) -> 1."""
    assert exit_code_for(Verdict.FEASIBLE) is ExitCode.OK
    assert exit_code_for(Verdict.INFEASIBLE) is ExitCode.NEGATIVE
    assert exit_code_for(Verdict.UNCERTAIN) is ExitCode.NEGATIVE


def test_validate_names_an_unknown_disturbance_body_in_one_line(run_cli):
    """`validate --disturbance` takes robot bodies only: one line naming it, exit 2."""
    result = run_cli("validate", "flat-double-support", "--duration", "0.05",
                     "--disturbance", "nobody")
    assert result.exit_code == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "'nobody' is not a body of robot g1" in lines[0]
