"""Thesis 8.1.5 (V9) on the G1: the LIPM MPC with the momentum observer, legs on position servos,
both hands pushed against a fixed table in front.

The hands (backs, on the 8.2.2 wall 30 cm in front, here the table's edge) are held by a
Cartesian compliance relative to the hip; their set points move 3 cm forward (the thesis's
9 cm on TORO, scaled to what the G1's 5 cm heel can balance) over 0.3-0.6 s and stay there.
Two 3 s runs, with K_e != 0 and with K_e = 0.
"""

from __future__ import annotations

import numpy as np
import pytest

from balance.control.lipm_setup import LipmSettings, hand_push_schedule, lipm_setup
from balance.sim.position_harness import run_lipm
from balance.validate import ValidationSettings, prepare_validation
from scenes.g1_samples import hands_on_front_wall_scene

FEET = ("left_foot", "right_foot")
HANDS = ("left_hand", "right_hand")


def _run(use_disturbance: bool):  # noqa: FBT001
    prepared = prepare_validation(hands_on_front_wall_scene(), ValidationSettings())
    world, controller = lipm_setup(prepared, feet=FEET, hands=HANDS,
                                   settings=LipmSettings(use_disturbance=use_disturbance))
    robot = controller.robot
    points = [np.array([robot.frame_position(f) for f in names]) for names in (FEET, HANDS)]
    schedule = hand_push_schedule(controller, np.array([0.03, 0.0, 0.0]), start=0.3, ramp=0.3)
    trajectory = run_lipm(world, controller, duration=3.0, feet=FEET, hands=HANDS,
                          foot_points=points[0], hand_points=points[1], schedule=schedule)
    return world, trajectory


@pytest.fixture(scope="module")
def table_push():
    return {use: _run(use) for use in (True, False)}


def test_legs_and_waist_are_position_servos(table_push) -> None:
    """The position-actuated G1 (MjSpec): 15 servos (12 leg, 3 waist joints, gain kp = -bias),
    14 arm torque motors."""
    model = table_push[True][0].model
    servo = model.actuator_biasprm[:, 1] != 0.0
    assert servo.sum() == 15 and (~servo).sum() == 14
    np.testing.assert_allclose(model.actuator_gainprm[servo, 0], -model.actuator_biasprm[servo, 1])
    names = {model.actuator(a).name for a in np.flatnonzero(servo)}
    assert all("leg" in n or "hip" in n or "knee" in n or "ankle" in n or "waist" in n
               for n in names)


def test_observer_estimates_the_table_force(table_push) -> None:
    """In steady state (2.5-3 s) the observer's hand forces along x are within 10 % of the
    simulated table forces (each hand, K_e != 0 run), and the table pushes (> 5 N per hand)."""
    tr = table_push[True][1]
    late = tr.time >= 2.5
    measured = tr.measured[late, :, 0].mean(axis=0)
    estimated = tr.estimated[late, :, 0].mean(axis=0)
    assert np.all(measured < -5.0)
    np.testing.assert_allclose(estimated, measured, rtol=0.10)


def test_disturbance_input_reduces_the_com_displacement(table_push) -> None:
    """8.1.5: the CoM's x displacement at the end is smaller in magnitude with K_e != 0 than
    with K_e = 0 (thesis +1.5 cm vs -3.0 cm: ratio 0.5; here below 0.5), the K_e = 0 run
    giving way backward; with K_e the CoP goes further back (the larger contact force)."""
    shift = {use: tr.com[-1, 0] - tr.com[0, 0] for use, (_, tr) in table_push.items()}
    assert shift[False] < -1e-3
    assert abs(shift[True]) < 0.5 * abs(shift[False])
    cop = {use: tr.cop_measured[-1, 0] for use, (_, tr) in table_push.items()}
    assert cop[True] < cop[False] - 0.01


def test_printed_zmp_sign_is_unstable_behind_the_mpc() -> None:
    """(8.19) as printed (s = +1) behind the MPC's CoP law (K_x > 1) is a positive loop: without
    any push the CoM runs off by more than 5 cm within 0.4 s (or the run diverges), where the
    default s = -1 keeps it (the 3 s runs above, and < 5 mm here)."""
    from balance.exceptions import SimulationError

    shifts = {}
    for sign in (1.0, -1.0):
        prepared = prepare_validation(hands_on_front_wall_scene(), ValidationSettings())
        world, controller = lipm_setup(prepared, feet=FEET, hands=HANDS,
                                       settings=LipmSettings(zmp_sign=sign))
        robot = controller.robot
        points = [np.array([robot.frame_position(f) for f in names]) for names in (FEET, HANDS)]
        try:
            tr = run_lipm(world, controller, duration=0.4, feet=FEET, hands=HANDS,
                          foot_points=points[0], hand_points=points[1])
            shifts[sign] = float(np.linalg.norm(tr.com[-1, :2] - tr.com[0, :2]))
        except SimulationError:
            shifts[sign] = np.inf
    assert shifts[1.0] > 0.05
    assert shifts[-1.0] < 0.005
