"""`validate --controller li-mpc | li-mpc-reduced | lipm-mpc` and `--com-step`: plumbing, bad
input, and the LIPM MPC through the harness on flat feet."""

from __future__ import annotations

import numpy as np
import pytest

from balance.control.mpc_setup import ComStep
from balance.validate import ValidationSettings, validate_scene
from feasibility.exceptions import InvalidInputError
from scenes import load_library_scene
from scenes.g1_samples import flat_feet_scene


@pytest.mark.parametrize(("text", "message"), [
    ("0.05,0,0", "expected DX,DY,DZ@T"), ("1,2@1", "expected DX,DY,DZ@T"),
    ("0.05,0,x@1", "not a number"), ("0.05,0,0@-1", "time must be >= 0"),
    ("0.05,0,nan@1", "finite"), ("0.9,0,0@1", "within 0.5 m")])
def test_bad_com_step_is_a_one_line_error(text: str, message: str) -> None:
    """Each malformed --com-step names the option and what is wrong, on one line."""
    with pytest.raises(InvalidInputError, match=message) as info:
        ComStep.parse(text)
    assert "--com-step" in str(info.value) and "\n" not in str(info.value)


def test_com_step_parses_and_previews() -> None:
    """"0.05,0,-0.01@1.5" steps the set point at 1.5 s, not before."""
    step = ComStep.parse("0.05,0,-0.01@1.5")
    target = step.preview(np.array([0.0, 0.0, 0.7]))
    np.testing.assert_allclose(target(1.49), [0.0, 0.0, 0.7])
    np.testing.assert_allclose(target(1.5), [0.05, 0.0, 0.69])


def test_unknown_controller_is_refused() -> None:
    """An unknown --controller lists the known ones."""
    with pytest.raises(InvalidInputError, match=r"mcb, mcb\+, li-mpc, li-mpc-reduced, lipm-mpc"):
        ValidationSettings(controller="hmcb")


def test_lipm_mpc_refuses_a_stance_beyond_its_model() -> None:
    """8.1's LIPM needs flat feet on one floor: knees in a confined space are refused in one
    line naming the contact."""
    scene = load_library_scene("knees_confined_space")
    with pytest.raises(InvalidInputError, match="lipm-mpc") as info:
        validate_scene(scene, settings=ValidationSettings(controller="lipm-mpc", duration=0.1))
    assert "\n" not in str(info.value)


def test_lipm_mpc_follows_a_com_step_on_flat_feet() -> None:
    """The LIPM MPC through the harness: a 2 cm forward step of the set point at 0.3 s is
    reached within 5 mm by 1.5 s, the feet stay (< 2 mm) and the run passes."""
    report = validate_scene(flat_feet_scene(0.0), settings=ValidationSettings(
        controller="lipm-mpc", duration=1.5, com_step=ComStep((0.02, 0.0, 0.0), 0.3)))
    tr = report.trajectory
    assert report.passed, report.outcome
    np.testing.assert_allclose(tr.com_target[-1, 0] - tr.com_target[0, 0], 0.02, atol=1e-9)
    assert abs(tr.com[-1, 0] - tr.com_target[-1, 0]) < 0.005
    assert report.metrics.slip_max < 0.002


def test_reduced_mpc_through_validate_follows_a_com_step() -> None:
    """`validate --controller li-mpc-reduced --com-step 0.03,0,0@0.6` on the front-wall stance
    (the reduced MPC every 50 ms, its first step every 1 ms): the CoM is within 1 cm of the new
    set point at 1.8 s, every step solved, and the run passes."""
    from scenes.g1_samples import hands_on_front_wall_scene

    settings = ValidationSettings(controller="li-mpc-reduced", duration=1.8,
                                  com_step=ComStep((0.03, 0.0, 0.0), 0.6))
    report = validate_scene(hands_on_front_wall_scene(), settings=settings)
    tr = report.trajectory
    assert report.passed, report.outcome
    assert tr.qp_solved.all()
    assert np.linalg.norm(tr.com[-1] - tr.com_target[-1]) < 0.01
    assert "controller li-mpc-reduced (thesis 8.2)" in report.notes


def test_locked_inertia_mpc_refuses_held_loads() -> None:
    """8.2 treats every end effector as a support: a scene whose load the hands hold
    (interaction tasks) is refused in one line."""
    from scenes.g1_samples import lift_box_scene

    with pytest.raises(InvalidInputError, match="every end effector as a support") as info:
        validate_scene(lift_box_scene(), settings=ValidationSettings(controller="li-mpc",
                                                                     duration=0.1))
    assert "\n" not in str(info.value)
