"""`stancelab validate --json` under every controller of CONTROLLERS: one pipeline, one set of
keys (issue 21, 2). One library scene (flat-double-support), 0.3 s each, with a push."""

from __future__ import annotations

import json

import pytest

from balance.controller_names import CONTROLLERS
from balance.validation_settings import Outcome

COMMON_KEYS = {
    "scene", "robot", "outcome", "passed", "fell", "com_error_max", "com_error_final",
    "slip_max", "slip", "min_normal_force", "fmin", "min_commanded_normal_force",
    "force_error_rms", "torque_ratio_max", "qp_failures", "real_time_factor",
    "controller_step_ms", "breakdown_ms", "duration", "posture_residuals", "notes",
    "loads_applied", "mass_simulated", "fall_time", "delta_c_max", "storage_increase_max",
    "balance_sacrificed", "support_rank", "blind_directions", "base_orientation_error_max",
    "task_residuals", "joint_energy"}
"""The keys every controller's report has (controller-specific ones come on top)."""

WITH_STORAGE = {"mcb", "mcb+", "mcb-pc", "mcb-act"}
"""The controllers with the MCB's storage function V (6.23)."""

PUSH = "pelvis@0.05:40,0,0/0.1"
"""4 N·s forward on the pelvis (the 32.7 kg G1: about 0.12 m/s)."""


@pytest.fixture(scope="module")
def reports() -> dict[str, dict]:
    """controller -> the parsed `validate flat-double-support --json` of a 0.3 s pushed run."""
    from typer.testing import CliRunner

    from cli.main import app
    from tests.cli.conftest import CLI_ENV

    out = {}
    for name in CONTROLLERS:
        result = CliRunner().invoke(app, ["validate", "flat-double-support", "--controller",
                                          name, "--duration", "0.3", "--push", PUSH, "--json"],
                                    env=CLI_ENV)
        assert result.exit_code in (0, 1), (name, result.output)
        out[name] = json.loads(result.stdout)
    return out


@pytest.mark.parametrize("name", CONTROLLERS)
def test_every_controller_reports_the_common_keys(reports, name: str) -> None:
    """Each controller's JSON holds every common key, a known outcome (passed), the stance's
    support rank (12 rows, full) and the push: the CoM moved by more than 2 mm (0.5 mm unpushed;
    4.4 mm under lipm-mpc, 10-11 mm under the others). storage_increase_max is null where the
    controller has no storage function, delta_c_max where it has no CoM wrench (lipm-mpc)."""
    report = reports[name]
    assert COMMON_KEYS <= set(report), COMMON_KEYS - set(report)
    assert report["outcome"] in {o.value for o in Outcome}
    assert report["passed"]  # feet flat, a small push: every controller holds it
    assert report["scene"] == "flat-double-support" and report["robot"] == "g1"
    assert report["duration"] == pytest.approx(0.3, abs=1e-3)
    assert report["support_rank"]["rows"] == 12 and report["support_rank"]["full"]
    assert report["com_error_max"] > 0.002
    # no storage function (6.23) or CoM wrench: null, not a zero the run never computed
    assert (report["storage_increase_max"] is None) == (name not in WITH_STORAGE)
    assert (report["delta_c_max"] is None) == (name == "lipm-mpc")


def test_com_step_refusal_is_one_line_and_exit_2(run_cli) -> None:
    """--com-step with mcb-act: exit 2, one line naming the controller and the reason."""
    result = run_cli("validate", "flat-double-support", "--controller", "mcb-act",
                     "--duration", "0.3", "--com-step", "0.02,0,0@0.1")
    assert result.exit_code == 2, result.output
    assert result.stderr.strip().count("\n") == 0
    assert "--com-step does not apply to --controller mcb-act" in result.stderr
