"""Body contacts on the command line: `validate` on the knee scenes, `scenes --frames ROBOT`."""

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


def test_scenes_frames_lists_a_robots_contact_frames(run_cli):
    """`stancelab scenes --frames g1 --json`: every G1 frame with its body and kind; the shin
    plates 13.6 x 2.3 cm and padded, the toe frames compliant in x, y and the rotations; the
    table shows the plates' size in cm. A robot without a profile: one line, exit 2."""
    document = json.loads(run_cli("scenes", "--frames", "g1", "--json").stdout)
    frames = {f["name"]: f for f in document["frames"]}
    assert {"left_shin", "right_knee", "left_thigh", "right_forearm", "left_toe"} <= set(frames)
    shin = frames["left_shin"]
    assert (shin["body"], shin["kind"], shin["pad"]) == ("left_knee_link", "rectangle", True)
    assert round(shin["extent_x"][1] - shin["extent_x"][0], 4) == 0.1365
    assert frames["right_toe"]["compliant_axes"] == [0, 1, 3, 4, 5]
    assert not frames["left_foot"]["pad"] and frames["left_foot"]["compliant_axes"] == []
    table = run_cli("scenes", "--frames", "g1")
    assert table.exit_code == 0 and "13.6 x 2.3" in table.stdout
    assert "x,y,rx,ry,rz" in table.stdout
    missing = run_cli("scenes", "--frames", "h1")
    assert missing.exit_code == 2
    assert missing.stderr.strip() == ("error: no built-in profile for robot 'h1'; built-in "
                                      "profiles are apollo, g1, talos")
