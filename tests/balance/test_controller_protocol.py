"""Every controller of CONTROLLERS satisfies the harness's `BalanceController` protocol, and gets
the stance analysis and `--state estimated` (issue 21, 2: one pipeline for every controller).

One G1 stance, the library's flat-double-support (feet flat, 32.7 kg G1: m g = 327.08 N).
"""

from __future__ import annotations

import numpy as np
import pytest

from balance.control.controller_protocol import BalanceController, ControllerStep, refusal
from balance.control.mcb_controller import McbController
from balance.control.mpc_setup import ComStep
from balance.controller_names import CONTROLLERS
from balance.validate import ValidationSettings, prepare_validation, validate_scene
from feasibility.exceptions import InvalidInputError
from scenes import load_library_scene

WRAPS_AN_MCB = {"mcb", "mcb+", "mcb-pc", "mcb-act"}
"""The controllers built around a running MCB (6.1); the others solve their own problem."""


@pytest.fixture(scope="module")
def scene():
    return load_library_scene("flat_double_support")


@pytest.fixture(scope="module")
def estimated(scene):
    """controller -> its 0.3 s validation with --state estimated (run once per module)."""
    return {name: validate_scene(scene, settings=ValidationSettings(
        controller=name, duration=0.3, state="estimated")) for name in CONTROLLERS}


@pytest.mark.parametrize("name", CONTROLLERS)
def test_controller_satisfies_the_protocol_and_steps(scene, name: str) -> None:
    """Built by validation, each controller is a BalanceController; one step at the posture
    returns a ControllerStep: 29 finite torques, a solved step, and (torque-controlled) support
    wrenches that carry the weight m g = 327.08 N within 0.1 % (the position-servoed lipm-mpc
    returns MuJoCo ctrl, one value per actuator, instead); each surface normal is world z."""
    prepared = prepare_validation(scene, ValidationSettings(controller=name, duration=0.3))
    controller = prepared.controller
    assert isinstance(controller, BalanceController)
    assert (controller.mcb is not None) == (name in WRAPS_AN_MCB)
    assert controller.mcb is None or isinstance(controller.mcb, McbController)
    robot = controller.robot
    data = prepared.world.data
    out = controller.step(data.qpos[:robot.model.nq], data.qvel[:robot.model.nv])
    assert isinstance(out, ControllerStep)
    assert out.torques.shape == (29,) and np.all(np.isfinite(out.torques))
    assert out.qp_solved
    assert np.asarray(out.wrenches).shape == (len(controller.frames), 6)
    weight = robot.mass * 9.81
    assert weight == pytest.approx(327.08, abs=0.01)
    if name == "lipm-mpc":
        assert out.ctrl.shape == (prepared.world.model.nu,) and out.delta_c is None
    else:
        assert out.ctrl is None
        assert out.wrenches[:2, 2].sum() == pytest.approx(weight, rel=1e-3)
    normals = controller.surface_rotations[:, :, 2]
    np.testing.assert_allclose(normals, [[0, 0, 1], [0, 0, 1]], atol=1e-3)  # flat feet
    # the CoM set point is the posture's CoM (mcb-act moves its x, y to argmin V_P, 6.5)
    assert controller.com_target[2] == pytest.approx(prepared.robot.com()[2], abs=1e-3)


@pytest.mark.parametrize("name", CONTROLLERS)
def test_every_controller_gets_the_stance_analysis_and_the_estimated_state(estimated,
                                                                            name: str) -> None:
    """--state estimated (Table 5.1), refused for all but mcb and hmcb before, runs under every
    controller: it passes, the estimate's orientation error stays below 1e-5 rad and the CoM
    within 2 mm of its set point (mcb-act: 2.5 cm, its set point jumps to argmin V_P). The
    support rank (7.31) and blind directions (7.32), skipped for mcb-pc and the MPCs before,
    are the stance's: both feet constrain 6 rows each (rank 12, full), and the blind
    directions equal the MCB's."""
    report, reference = estimated[name], estimated["mcb"]
    assert report.passed, report.outcome
    assert report.base_orientation_error_max is not None
    assert report.base_orientation_error_max < 1e-5
    # mcb-act's set point starts at argmin V_P, 2.49 cm ahead of the posture's CoM (6.5)
    assert report.metrics.com_error_max < (0.025 if name == "mcb-act" else 0.002)
    rank = report.support_rank.to_dict()
    assert (rank["rank"], rank["joint_rank"], rank["rows"], rank["full"]) == (12, 12, 12, True)
    assert rank["constrained_rows"] == {"left_foot": 6, "right_foot": 6}
    assert [b.body for b in report.blind_directions] == [
        b.body for b in reference.blind_directions]
    assert len(report.blind_directions) == 4
    for mine, theirs in zip(report.blind_directions, reference.blind_directions, strict=True):
        np.testing.assert_allclose(np.abs(mine.directions), np.abs(theirs.directions),
                                   atol=1e-9)


@pytest.mark.parametrize("name", ["mcb-pc", "mcb-act"])
def test_com_step_is_refused_in_one_line_by_the_controllers_that_move_their_own_set_point(
        scene, name: str) -> None:
    """mcb-pc (its set points move with the supports, 6.4) and mcb-act (the CoM set point's x,
    y is argmin V_P, 6.5) refuse --com-step before anything is built: one line naming the
    controller and the reason (it was silently ignored by mcb-act before)."""
    settings = ValidationSettings(controller=name, duration=0.3,
                                  com_step=ComStep((0.02, 0.0, 0.0), 0.1))
    with pytest.raises(InvalidInputError, match=f"--controller {name}: ") as info:
        validate_scene(scene, settings=settings)
    assert "\n" not in str(info.value) and str(info.value) == refusal(name, "com_step")
    assert "thesis 6." in str(info.value)


def test_other_controllers_accept_a_com_step() -> None:
    """Only mcb-pc and mcb-act refuse --com-step; the others move their set point with it."""
    assert [n for n in CONTROLLERS if refusal(n, "com_step")] == ["mcb-pc", "mcb-act"]


def test_lipm_mpc_says_how_it_meets_a_scenes_loads() -> None:
    """lipm-mpc is told nothing of the scene's loads (8.1 has no feedforward): the note says
    its momentum observer estimates them, and lift-box (two 59.84 N box loads at the wrists,
    x 33.34 / 76.4 kg on the G1: 26.1 N) still passes 0.3 s with both loads applied."""
    report = validate_scene(load_library_scene("lift_box"), settings=ValidationSettings(
        controller="lipm-mpc", duration=0.3))
    assert report.passed, report.outcome
    assert [load.name for load in report.loads_applied] == ["box_left", "box_right"]
    for load in report.loads_applied:
        assert load.wrench[2] == pytest.approx(-59.841 * report.mass_simulated / 76.4, rel=1e-3)
    assert any(n.startswith("controller lipm-mpc (thesis 8.1)") and "momentum observer" in n
               for n in report.notes)
