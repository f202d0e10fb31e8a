"""Validation watches the controller's assumptions and reports failed runs cleanly.

delta_c (Assumption 6.1), the storage function (6.23) with the power terms of (6.27), the fall
time and the minima up to it, fell vs slipped, plots of failed runs and the exit statuses.
Short MuJoCo runs of the G1 under the MCB controller.
"""

from __future__ import annotations

import numpy as np
import pytest
from typer.testing import CliRunner

from balance.sim.pushes import Push
from balance.validate import Outcome, ValidationSettings, validate_scene
from cli.exit_codes import ExitCode
from cli.figures.trajectory_plots import trajectory_figure
from cli.main import app
from scenes import load_library_scene

G1_WEIGHT = 33.341142 * 9.81


@pytest.fixture(scope="module")
def pushed():
    """flat-double-support, a 6 N·s sideways kick at 0.8 s, 1.6 s."""
    kick = Push("torso_link", start=0.8, duration=0.1, impulse=[0.0, 6.0, 0.0])
    return validate_scene(load_library_scene("flat_double_support"),
                          settings=ValidationSettings(duration=1.6, pushes=(kick,)))


@pytest.fixture(scope="module")
def leaning():
    """lean-too-far (the CoM beyond the toes, check: infeasible), 1.2 s."""
    return validate_scene(load_library_scene("lean_too_far"),
                          settings=ValidationSettings(duration=1.2))


def test_a_held_stance_meets_assumption_6_1_and_stays_passive(pushed) -> None:
    """With a kick: |delta_c| stays below 1 N and 1 N·m (well under the 2 % of m g limit), the
    kick puts > 0.1 J into the robot (nu^T tau_ext integrated), and the storage V (6.23) never
    rises more than 0.01 J above what the kick and the supports supplied ((6.27): V' =
    -dissipation - v_sup^T F_sup + nu^T tau_ext); the dissipation is >= 0 at every step."""
    m, tr = pushed.metrics, pushed.trajectory
    assert pushed.passed and not pushed.balance_sacrificed
    assert m.delta_c_max["force"] < 1.0 and m.delta_c_max["torque"] < 1.0
    dt = np.diff(tr.time, prepend=0.0)
    assert float(np.sum(tr.power[:, 2] * dt)) > 0.1
    assert m.storage_increase_max < 0.01
    assert tr.power[:, 0].min() >= 0.0
    document = pushed.to_dict()
    assert document["delta_c_max"] == m.delta_c_max and document["fall_time"] is None


def test_an_infeasible_stance_is_a_sacrificed_balance_and_a_fall(leaning) -> None:
    """lean-too-far: |delta_c| exceeds the limit from the first 0.2 s on (well before the fall:
    the QP could not balance the stance, not only the robot fell), the report says so, the
    outcome is FELL with a fall time, the storage rose > 10 J above what was supplied, and no
    force minimum is negative."""
    m, tr = leaning.metrics, leaning.trajectory
    assert leaning.outcome is Outcome.FELL and m.fall_time is not None
    assert leaning.balance_sacrificed
    assert any("balancing task was sacrificed" in note for note in leaning.notes)
    force = np.linalg.norm(tr.delta_c[:, :3], axis=1)
    first = float(tr.time[np.argmax(force > 0.02 * G1_WEIGHT)])
    assert first < 0.2 < m.fall_time
    assert m.storage_increase_max > 10.0
    assert min(m.min_normal_force.values()) >= 0.0
    assert min(m.min_commanded_normal_force.values()) >= 0.0


def test_a_toppling_robot_fell_and_did_not_slip() -> None:
    """lean-too-far stopped at 0.55 s, while its feet tip (before the CoM is 25 cm off): the
    outcome is FELL at the time a sole tilted 20 deg, not SLIPPED."""
    report = validate_scene(load_library_scene("lean_too_far"),
                            settings=ValidationSettings(duration=0.55))
    assert report.outcome is Outcome.FELL
    assert report.metrics.fall_time is not None and report.metrics.fall_time < 0.55


def test_plot_of_a_failed_run_is_readable(leaning) -> None:
    """The plot's force axis is scaled to the stance (below 3 m g, not the post-fall spikes),
    the fall is marked on every axis, and the commanded lines are in the legends; delta_c, the
    storage and the motors' energy have rows."""
    figure = trajectory_figure(leaning.trajectory, fall_time=leaning.metrics.fall_time)
    axes = figure.axes
    assert len(axes) == 6 and axes[5].get_ylabel() == "energy [J]"
    assert axes[1].get_ylim()[1] < 3 * G1_WEIGHT
    for axis in axes:
        assert "fall" in [t.get_text() for t in axis.get_legend().get_texts()]
    labels = [t.get_text() for t in axes[1].get_legend().get_texts()]
    assert "left_foot (commanded)" in labels


def test_cli_exit_statuses(tmp_path) -> None:
    """A push after the end of the run: one line, exit 2; a palm 2 m up (unreachable): one line
    naming the contact, exit 3 (UNREACHABLE), not 2."""
    runner = CliRunner()
    late = runner.invoke(app, ["validate", "flat_double_support", "--duration", "0.3",
                               "--push", "torso_link@1:0,5,0"])
    assert late.exit_code == ExitCode.BAD_INPUT
    assert late.output.strip().splitlines() == [
        "error: push on 'torso_link' starts at 1 s, after the end of the 0.3 s run"]
    scene = tmp_path / "high.yaml"
    scene.write_text(
        "name: high\nrobot: g1\ncontacts:\n"
        "  - {name: left_foot, link: left_foot, type: rectangle, position: [0, 0.1, 0],\n"
        "     extent: {x: [-0.05, 0.12], y: [-0.025, 0.025]}, friction: 0.7}\n"
        "  - {name: right_foot, link: right_foot, type: rectangle, position: [0, -0.1, 0],\n"
        "     extent: {x: [-0.05, 0.12], y: [-0.025, 0.025]}, friction: 0.7}\n"
        "  - {name: right_hand, type: point, position: [0.2, -0.2, 2.0], friction: 0.0,\n"
        "     rpy: [3.14159265, 0, 0]}\n")
    high = runner.invoke(app, ["validate", str(scene), "--duration", "0.2"])
    assert high.exit_code == ExitCode.UNREACHABLE == 3, high.output
    assert len(high.output.strip().splitlines()) == 1 and "right_hand" in high.output
