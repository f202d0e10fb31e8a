"""`stancelab validate --controller hmcb --hierarchy NAME`: JSON task residuals, one-line errors."""

from __future__ import annotations

import json


def test_hmcb_json_reports_each_task_residual(run_cli):
    """The knees stance under 'confined' (Support; CoM + Int; Posture) for 0.3 s: passes, the
    note names the hierarchy, and --json gives each task's level and residual delta_k, none
    sacrificed (|delta| below 2 % of the weight)."""
    result = run_cli("validate", "knees-confined-space", "--controller", "hmcb", "--hierarchy",
                     "confined", "--duration", "0.3", "--json")
    assert result.exit_code == 0, result.output
    report = json.loads(result.stdout)
    assert report["passed"]
    assert any(n.startswith("controller hmcb (thesis 7.2), hierarchy confined") for n in
               report["notes"])
    residuals = report["task_residuals"]
    assert set(residuals) == {"com", "posture"}  # no interaction task in this scene
    assert residuals["com"]["level"] == 2 and residuals["posture"]["level"] == 3
    weight = report["mass_simulated"] * 9.81
    for entry in residuals.values():
        assert not entry["sacrificed"] and entry["first_sacrificed"] is None
        assert 0.0 <= entry["max_force"] < 0.02 * weight


def test_hierarchy_errors_exit_2_in_one_line(run_cli):
    """An unknown preset, or --hierarchy without hmcb (on a scene whose controller is the
    default mcb; knees-confined-space names kind hmcb): exit 2, one line naming the option."""
    for args, message in ((["--controller", "hmcb", "--hierarchy", "upside-down"],
                           "--hierarchy must be one of com-over-int, int-over-com, confined, "
                           "mcb-equivalent"),
                          (["--hierarchy", "confined"], "--hierarchy needs --controller hmcb")):
        result = run_cli("validate", "flat-double-support", "--duration", "0.05", *args)
        assert result.exit_code == 2, result.output
        assert message in result.stderr
        assert len(result.stderr.strip().splitlines()) == 1


def test_hmcb_json_names_the_sacrificed_task(run_cli):
    """lean-too-far (the CoM set point beyond the feet): the supports cannot produce the CoM
    compliance's wrench, so the cQP bends the com task (level 2) from the first step after
    settling (0.2 s) by hundreds of newtons; the posture task is kept; exit 1."""
    result = run_cli("validate", "lean-too-far", "--controller", "hmcb", "--duration", "0.4",
                     "--json")
    assert result.exit_code == 1, result.output
    report = json.loads(result.stdout)
    com, posture = report["task_residuals"]["com"], report["task_residuals"]["posture"]
    assert com["sacrificed"] and abs(com["first_sacrificed"] - 0.2) < 0.01
    assert com["max_force"] > 0.3 * report["mass_simulated"] * 9.81
    assert com["sacrificed_time"] > 0.1
    assert not posture["sacrificed"]
