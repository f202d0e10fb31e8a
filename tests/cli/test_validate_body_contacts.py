"""`stancelab validate` on the body-contact library scenes: the scene's controller block runs."""

from __future__ import annotations

import json


def test_knees_only_runs_the_hmcb_confined_hierarchy_by_default(run_cli):
    """knees-only names `controller: {kind: hmcb, levels: confined}`: without --controller the
    HMCB runs with the scene's levels (the empty interaction level dropped); the shin plates
    give J_sup 12 of 12 rows, each keeping its 6."""
    result = run_cli("validate", "knees-only", "--duration", "0.3", "--json")
    assert result.exit_code == 0, result.output
    report = json.loads(result.stdout)
    assert report["passed"]
    assert "controller hmcb (thesis 7.2), hierarchy scene: support > com > posture" in (
        report["notes"])
    rank = report["support_rank"]
    assert (rank["rank"], rank["rows"], rank["full"]) == (12, 12, True)
    assert rank["constrained_rows"] == {"left_shin": 6, "right_shin": 6} and rank["dropped"] == []
    assert set(report["task_residuals"]) == {"com", "posture"}
