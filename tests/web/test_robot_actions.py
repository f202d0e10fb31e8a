"""The adapter to balance/: posture and validation, or a one-line reason."""

from __future__ import annotations

import dataclasses

import numpy as np

from scenes import load_scene_reference
from web.robot_actions import ActionFailed, PostureOutcome, availability, solve_posture_qpos


def test_balance_is_available() -> None:
    """In this tree posture generation and validation import (no 'not available' reason)."""
    assert availability() == {"posture": None, "validate": None}


def test_posture_of_flat_feet_puts_soles_on_the_ground() -> None:
    """The flat scene's posture is a unit-quaternion MuJoCo qpos with the contacts on target."""
    outcome = solve_posture_qpos(load_scene_reference("flat_double_support"))
    assert isinstance(outcome, PostureOutcome)
    assert outcome.robot == "g1"
    assert abs(np.linalg.norm(outcome.qpos[3:7]) - 1.0) < 1e-9
    contact_residuals = [v for k, v in outcome.residuals.items() if k.startswith("contact")]
    assert contact_residuals and max(contact_residuals) < 1e-3


def test_unknown_frame_is_a_message() -> None:
    """A contact on a frame the robot lacks fails with a one-line message, not an exception."""
    scene = load_scene_reference("flat_double_support")
    bad = dataclasses.replace(scene, contacts=(
        dataclasses.replace(scene.contacts[0], link="tail"), scene.contacts[1]))
    outcome = solve_posture_qpos(bad)
    assert isinstance(outcome, ActionFailed)
    assert outcome.message.startswith("posture failed: ")
    assert "tail" in outcome.message
