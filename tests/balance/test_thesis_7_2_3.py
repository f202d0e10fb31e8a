"""Thesis 7.2.3 on the G1 (V1-V3): static hand loads and dynamic decoupling, MCB against HMCB.

Shared runs (module fixtures): V1 2 s, V2 and V3 1.5 s, under the MCB, 'int-over-com' and
'com-over-int' each.
"""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from balance.validate import ValidationSettings, prepare_validation
from tests.balance.hmcb_experiments import (
    CONTROLLERS,
    HAND_WEIGHT,
    STEP_TIME,
    commanded_rows_hold,
    hands_scene,
    rotation_angle,
    run_experiment,
)


@pytest.fixture(scope="module")
def static_load():
    """V1: 5 kg (scaled: 21.4 N) hanging at each hand, 2 s, per controller."""
    scene = hands_scene(HAND_WEIGHT, com_height=0.66, hand_stiffness=800.0)
    return {c: run_experiment(scene, *c, duration=2.0) for c in CONTROLLERS}


def _steady_error(outcome):
    """(CoM error (3,) [m], base rotation error [rad]) over the last 0.3 s / at the end."""
    tr, ctl = outcome.trajectory, outcome.controller
    late = tr.time >= tr.time[-1] - 0.3
    dx = (tr.com[late] - tr.com_target[late]).mean(axis=0)
    angle = rotation_angle(ctl.kinematics.base_rotation @ ctl.base_rotation_target.T)
    return dx, angle


@pytest.mark.parametrize("controller", [("mcb", None), ("hmcb", "int-over-com")])
def test_v1_mcb_and_int_over_com_hold_the_com_under_hand_loads(static_load, controller):
    """MCB and 'Int over CoM' (7.30: Z_c J_c^T F_c = Z_c J_c^T F_ext,c = 0): the CoM frame's
    steady error stays under 2 mm and 0.2 degree."""
    dx, angle = _steady_error(static_load[controller])
    assert np.linalg.norm(dx) < 2e-3
    assert np.degrees(angle) < 0.2


def test_v1_com_over_int_shows_the_predicted_steady_error(static_load):
    """'CoM over Int': the hand loads reach the CoM level through (7.29),
    Z_c J_c^T F_c = -Z_c J_int^T F_ext,int, so the CoM compliance settles at
    dx = -K^-1 F_c. The simulated offset (about 3 cm, mostly down: the thesis's TORO showed
    2.3 cm) matches the prediction at the final state within 15 %."""
    outcome = static_load[("hmcb", "com-over-int")]
    ctl = outcome.controller
    dx, _ = _steady_error(outcome)
    level = next(k for k, lv in enumerate(ctl.levels) if "com" in lv)
    z = ctl.decomposition.null_space_base(level)
    jac = ctl.task_jacobians()
    f_ext = np.concatenate([load.wrench for load in outcome.loads])
    f_c = -np.linalg.solve(z @ jac["com"].T, z @ jac["interaction"].T @ f_ext)
    predicted = -f_c[:3] / np.array(ctl.gains.com_stiffness)
    assert np.linalg.norm(predicted) > 0.01  # a real offset, 5x the MCB's bound
    assert np.linalg.norm(dx - predicted) < 0.15 * np.linalg.norm(predicted)


@pytest.fixture(scope="module")
def com_step():
    """V2: the CoM set point +5 cm up at 0.2 s, 1.5 s, per controller."""
    scene = hands_scene(0.0)
    return {c: run_experiment(scene, *c, duration=1.5, com_step=0.05) for c in CONTROLLERS}


@pytest.fixture(scope="module")
def hand_step():
    """V3: both hands' set points +10 cm up at 0.2 s, 1.5 s, per controller."""
    scene = hands_scene(0.0)
    return {c: run_experiment(scene, *c, duration=1.5, hand_step=0.10) for c in CONTROLLERS}


def _peak_after_step(outcome, values):
    return float(values[outcome.trajectory.time >= STEP_TIME].max())


def _com_error(outcome):
    tr = outcome.trajectory
    return np.linalg.norm(tr.com - tr.com_target, axis=1)


def _no_fall_no_violation(outcome, scene_fmin=50.0 * 33.341142 / 76.4):
    tr = outcome.trajectory
    assert tr.qp_solved.all()
    assert _com_error(outcome)[-1] < 0.03
    assert commanded_rows_hold(outcome.controller, tr) < 1e-3
    normals = tr.commanded[:, :2, 2]
    assert normals.min() > scene_fmin - 1e-3


def test_v2_int_over_com_keeps_the_hand_through_a_com_step(com_step):
    """+5 cm CoM step: the right hand's peak error under 'Int over CoM' is 0.61x the MCB's
    (10 vs 17 mm) without friction compensation (with it 0.42x, the next test) and under 0.3x
    'CoM over Int''s (49 mm); no fall, no commanded wrench outside its contact model."""
    peak = {c: _peak_after_step(o, o.hand_error) for c, o in com_step.items()}
    int_over_com = peak[("hmcb", "int-over-com")]
    assert int_over_com < 0.7 * peak[("mcb", None)]
    assert int_over_com < 0.3 * peak[("hmcb", "com-over-int")]
    for outcome in com_step.values():
        _no_fall_no_violation(outcome)


@pytest.fixture(scope="module")
def com_step_compensated():
    """V2 as `com_step`, MCB and 'int-over-com', both with the joint-friction feed-forward."""
    scene = hands_scene(0.0)
    return {c: run_experiment(scene, *c, duration=1.5, com_step=0.05, friction_feedforward=True)
            for c in CONTROLLERS[:2]}


def test_v2_with_friction_feedforward_meets_the_thesis(com_step_compensated):
    """+5 cm CoM step, the G1 model as shipped (joint friction 0.3 N·m), both controllers with
    the friction feed-forward in the direction of their command's predicted joint acceleration
    (FrictionFeedforward): 'Int over CoM''s peak hand error is under 0.5x the MCB's (measured:
    4.7 vs 11.0 mm, 0.42x); no fall, no commanded wrench outside its contact model."""
    peak = {c: _peak_after_step(o, o.hand_error) for c, o in com_step_compensated.items()}
    assert peak[("hmcb", "int-over-com")] < 0.5 * peak[("mcb", None)]
    assert peak[("mcb", None)] > 0.005  # the MCB's hand still moves: the step happened
    for outcome in com_step_compensated.values():
        _no_fall_no_violation(outcome)


def test_v2_instant_decoupling_in_the_simulator():
    """(7.12) at rest, in MuJoCo without the G1's joint friction (0.3 N·m per joint, which at
    rest holds back small torques and is what keeps the run above 0.5x): the right hand's
    acceleration response to the 5 cm CoM step is under 5 % of the MCB's (the MCB: ~2.8 m/s^2)."""
    response = {}
    for controller, hierarchy in CONTROLLERS[:2]:
        prepared = prepare_validation(hands_scene(0.0), ValidationSettings(
            controller=controller, hierarchy=hierarchy))
        model, data, ctl = prepared.world.model, prepared.world.data, prepared.controller
        model.dof_frictionloss[:] = 0.0
        hand = model.body("right_wrist_yaw_link").id
        jac = np.zeros((3, model.nv))
        accelerations = []
        com0 = ctl.com_target.copy()
        for dz in (0.0, 0.05):
            ctl.set_com_target(com0 + [0.0, 0.0, dz])
            data.ctrl[:] = ctl.step(data.qpos, data.qvel).torques
            mujoco.mj_forward(model, data)
            mujoco.mj_jacBody(model, data, jac, None, hand)
            accelerations.append(jac @ data.qacc)
        response[controller] = float(np.linalg.norm(accelerations[1] - accelerations[0]))
    assert response["mcb"] > 1.0
    assert response["hmcb"] < 0.05 * response["mcb"]


def test_v3_com_over_int_keeps_the_com_through_a_hand_step(hand_step):
    """+10 cm step of both hands: the peak CoM error under 'CoM over Int' is under 0.5x the
    MCB's and 'Int over CoM''s (2.3 mm against 7 and 12 mm); no fall, no violation."""
    peak = {c: _peak_after_step(o, _com_error(o)) for c, o in hand_step.items()}
    com_over_int = peak[("hmcb", "com-over-int")]
    assert com_over_int < 0.5 * peak[("mcb", None)]
    assert com_over_int < 0.5 * peak[("hmcb", "int-over-com")]
    for outcome in hand_step.values():
        _no_fall_no_violation(outcome)
        assert _peak_after_step(outcome, outcome.hand_error) > 0.09  # the step happened
