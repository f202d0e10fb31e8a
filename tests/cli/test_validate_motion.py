"""`stancelab validate` on a motion: it runs the motion's length, a row per phase, the plot."""

from __future__ import annotations

import json

from tests.g1_feet import g1_feet

# the CoM over the left sole's centre; the right foot lifted 3 cm and put down again
STEP = g1_feet("[0.035, 0.1, 0.66]") + """\
motion:
  duration: 2.4
  interactions:
    - name: right_foot
      waypoints: [{t: 1.2, offset: [0, 0, 0.03]}]
  contacts:
    - {t: 0.3, contact: right_foot, action: break}
    - {t: 1.5, contact: right_foot, action: make}
"""


def test_validate_runs_the_motion_and_reports_each_phase(run_cli, tmp_path) -> None:
    """No --duration: the motion's 2.4 s run; --json has three passed phases split at the
    switches (0.8 s, 1.75 s), each with its supports' force minima; --plot writes the figure;
    the text report has the phase table."""
    path, plot = tmp_path / "step.yaml", tmp_path / "run.png"
    path.write_text(STEP)
    result = run_cli("validate", path, "--json", "--plot", plot)
    assert result.exit_code == 0, result.stdout + result.stderr
    document = json.loads(result.stdout)
    assert document["duration"] > 2.39
    rows = document["phases"]
    assert [(r["start"], r["end"], r["contacts"]) for r in rows] == [
        (0.0, 0.8, ["left_foot", "right_foot"]), (0.8, 1.75, ["left_foot"]),
        (1.75, 2.4, ["left_foot", "right_foot"])]
    assert all(r["passed"] for r in rows)
    assert rows[1]["min_normal_force"]["left_foot"] > 0.9 * document["mass_simulated"] * 9.81
    assert plot.stat().st_size > 10_000
    text = run_cli("validate", path, "--duration", "1.2")
    assert text.exit_code == 0
    assert "phases" in text.stdout and "initial" in text.stdout
    assert "the run stops at 1.2 s, before the motion ends (2.4 s)" in " ".join(
        text.stdout.split())
