"""`validate --friction-compensation acceleration`: under mcb/mcb+/hmcb; else one line, exit 2."""

from __future__ import annotations

import json


def test_acceleration_compensation_runs_under_hmcb(run_cli):
    """The knees stance under HMCB 'confined' with the feed-forward for 0.3 s: passes, and the
    note names the controller."""
    result = run_cli("validate", "knees-confined-space", "--controller", "hmcb",
                     "--friction-compensation", "acceleration", "--duration", "0.3", "--json")
    assert result.exit_code == 0, result.output
    report = json.loads(result.stdout)
    assert report["passed"]
    assert any(n.startswith("controller hmcb") for n in report["notes"])


def test_acceleration_compensation_needs_mcb_or_hmcb(run_cli):
    """Under li-mpc: exit 2, one line naming the option, the controller and where it applies."""
    result = run_cli("validate", "flat-double-support", "--duration", "0.05", "--controller",
                     "li-mpc", "--friction-compensation", "acceleration")
    assert result.exit_code == 2, result.output
    assert ("--friction-compensation acceleration does not apply to --controller li-mpc: "
            "acceleration compensation predicts the joints from the MCB's or the HMCB's own "
            "command (mcb, mcb+, hmcb)") in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


def test_an_unknown_compensation_model_is_one_line(run_cli):
    """--friction-compensation takes velocity or acceleration: anything else is exit 2."""
    result = run_cli("validate", "flat-double-support", "--duration", "0.05",
                     "--friction-compensation", "yes")
    assert result.exit_code == 2, result.output
    assert result.stderr.strip() == ("error: --friction-compensation must be velocity or "
                                     "acceleration, got 'yes'")
