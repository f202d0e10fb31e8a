"""`stancelab validate --friction-feedforward`: runs under mcb/hmcb, one-line error otherwise."""

from __future__ import annotations

import json


def test_friction_feedforward_runs_under_hmcb(run_cli):
    """The knees stance under HMCB 'confined' with the feed-forward for 0.3 s: passes, and the
    note names the controller."""
    result = run_cli("validate", "knees-confined-space", "--controller", "hmcb",
                     "--friction-feedforward", "--duration", "0.3", "--json")
    assert result.exit_code == 0, result.output
    report = json.loads(result.stdout)
    assert report["passed"]
    assert any(n.startswith("controller hmcb") for n in report["notes"])


def test_friction_feedforward_needs_an_mcb_family_controller(run_cli):
    """Under li-mpc: exit 2, one line naming the option and the controller."""
    result = run_cli("validate", "flat-double-support", "--duration", "0.05", "--controller",
                     "li-mpc", "--friction-feedforward")
    assert result.exit_code == 2, result.output
    assert "--friction-feedforward runs under mcb, mcb+ or hmcb, not li-mpc" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
