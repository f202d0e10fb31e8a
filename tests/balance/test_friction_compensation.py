"""The joint friction compensation f tanh(qdot / v0) (balance.control.friction_compensation)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from balance.control.friction_compensation import FrictionCompensation


def test_compensation_is_the_smoothed_coulomb_friction():
    comp = FrictionCompensation(np.array([0.3, 0.3, 1.0]), velocity=0.01)
    tau = comp.torque([0.01, -1.0, 0.0])
    assert tau == pytest.approx([0.3 * math.tanh(1.0), -0.3 * math.tanh(100.0), 0.0])
    assert tau[1] == pytest.approx(-0.3, abs=1e-12)  # a moving joint: the full friction


@pytest.mark.parametrize("velocity", [0.0, -0.01])
def test_velocity_must_be_positive(velocity):
    with pytest.raises(ValueError, match="must be > 0 rad/s"):
        FrictionCompensation(np.array([0.3]), velocity=velocity)


def test_validate_rejects_it_for_controllers_with_their_own_torques():
    """hmcb sends its own torques: one line before any posture is solved."""
    from balance.validate import ValidationSettings, prepare_validation
    from feasibility.exceptions import InvalidInputError
    from scenes.g1_samples import lift_box_scene

    with pytest.raises(InvalidInputError, match=r"^--friction-compensation velocity does not "
                       r"apply to --controller hmcb: it sends its own torques, not the MCB's "
                       r"\(velocity compensation applies to mcb, mcb\+, mcb-act, mcb-pc\)$"):
        prepare_validation(lift_box_scene(), ValidationSettings(
            controller="hmcb", friction_compensation="velocity"))
