"""`validate --controller mcb-act` from the command line: notes, and a switch refused elsewhere."""

from __future__ import annotations

import json


def test_mcb_act_reports_its_potential(run_cli):
    """0.3 s of the lift-box scene under MCB-ACT: the notes give P(A, b)'s 29 facets, k_P and
    min d_k over the run (> 0: inside P(A, b)); the CoM drifts toward argmin V_P (x < 0)."""
    result = run_cli("validate", "lift-box", "--controller", "mcb-act", "--duration", "0.3",
                     "--json")
    assert result.exit_code == 0, result.output
    notes = json.loads(result.stdout)["notes"]
    setup = [n for n in notes if n.startswith("controller mcb-act")]
    summary = [n for n in notes if n.startswith("mcb-act: min d_k")]
    assert len(setup) == 1 and "(29 facets)" in setup[0]
    assert len(summary) == 1 and "inside P(A, b)" in summary[0]
    best_x = float(summary[0].split("argmin V_P at the end (")[1].split(",")[0])
    assert -0.05 < best_x < 0.0  # the box ahead of the feet moves it back


def test_a_switch_under_mcb_is_one_line(run_cli):
    """hand-replaces-foot plans a switch: under mcb, exit 2 with one line naming the field."""
    result = run_cli("validate", "hand-replaces-foot", "--controller", "mcb", "--duration",
                     "0.1")
    assert result.exit_code == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "controller.switch: a planned support switch needs " \
        "--controller mcb-act, not 'mcb'" in lines[0]
