"""validate_scene and `stancelab validate`: G1 holds flat double support for 2 s with a push."""

from __future__ import annotations

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from balance.sim.pushes import Push
from balance.validate import Outcome, ValidationSettings, validate_scene
from cli.main import app
from scenes import load_library_scene

JSON_KEYS = {"passed", "fell", "com_error_max", "com_error_final", "slip_max",
             "min_normal_force", "real_time_factor", "controller_step_ms"}


@pytest.fixture(scope="module")
def report():
    push = Push("torso_link", start=1.0, duration=0.1, impulse=[0.0, 5.0, 0.0])
    return validate_scene(load_library_scene("flat_double_support"),
                          settings=ValidationSettings(duration=2.0, pushes=(push,)))


def test_g1_holds_flat_double_support_with_a_push(report) -> None:
    """The library scene passes: CoM back within 5 mm, feet within 1 cm, QP always solved,
    torques within limits, and the scene's centred 20 cm feet are clipped to the G1 sole."""
    m = report.metrics
    assert report.outcome is Outcome.PASSED and report.passed
    assert m.com_error_final < 0.005 and m.slip_max < 0.01 and m.qp_failures == 0
    assert m.torque_ratio_max <= 1.0
    assert any("clipped to the robot's sole" in note for note in report.notes)


def test_simulated_contact_forces_carry_the_weight(report) -> None:
    """At rest (t < 1 s) the simulated normal forces sum to m g (1 %) and match the commanded
    ones per foot (2 N): the simulator realises the distribution (6.20)."""
    tr = report.trajectory
    k = int(np.searchsorted(tr.time, 0.9))
    total = tr.measured[k, :, 2].sum()
    assert total == pytest.approx(33.341142 * 9.81, rel=0.01)
    np.testing.assert_allclose(tr.measured[k, :, 2], tr.commanded[k, :2, 2], atol=2.0)


def test_report_json_has_the_documented_keys(report) -> None:
    """to_dict() has the keys the CLI documents, per-contact minimum forces, median and p99."""
    document = report.to_dict()
    assert JSON_KEYS <= set(document)
    assert set(document["min_normal_force"]) == {"left_foot", "right_foot"}
    assert set(document["controller_step_ms"]) == {"median", "p99"}
    assert document["outcome"] == "passed"
    json.dumps(document)


def test_cli_validate_json_and_bad_input() -> None:
    """`stancelab validate SCENE --json` exits 0 with one JSON object; a malformed --push and
    an unknown robot exit 2 with one line."""
    runner = CliRunner()
    result = runner.invoke(app, ["validate", "flat_double_support", "--duration", "0.3",
                                 "--json"])
    assert result.exit_code == 0, result.output
    assert JSON_KEYS <= set(json.loads(result.stdout))
    bad = runner.invoke(app, ["validate", "flat_double_support", "--push", "torso:1,2,3"])
    assert bad.exit_code == 2
    unknown = runner.invoke(app, ["validate", "flat_double_support", "--robot", "nao"])
    assert unknown.exit_code == 2


def test_cli_plot_is_written(tmp_path) -> None:
    """--plot FILE.png writes a PNG (magic bytes) and refuses to overwrite it without --force."""
    runner = CliRunner()
    path = tmp_path / "run.png"
    args = ["validate", "flat_double_support", "--duration", "0.2", "--plot", str(path)]
    assert runner.invoke(app, args).exit_code == 0
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert runner.invoke(app, args).exit_code == 2
