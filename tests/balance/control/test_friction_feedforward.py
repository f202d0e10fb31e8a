"""FrictionFeedforward: its predicted acceleration against Pinocchio's ABA with external forces,
and the torque it adds (f tanh(q_ddot / a0), within the motors' limits)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from balance.control.controller_protocol import BalanceController
from balance.control.friction_feedforward import FrictionFeedforward
from balance.conventions import mujoco_to_pinocchio_state
from balance.validate import ValidationSettings, prepare_validation
from scenes.g1_samples import lift_box_scene


@pytest.fixture(scope="module")
def box():
    prepared = prepare_validation(lift_box_scene(), ValidationSettings(
        controller="hmcb", hierarchy="int-over-com", friction_compensation="acceleration"))
    return prepared


def test_predicted_acceleration_is_the_aba_with_the_commanded_wrenches(box):
    """q_ddot = M^-1 (S^T tau + sum J_i^T F_i - h) equals the articulated-body algorithm with
    each commanded support wrench as an external force on its frame's joint (1e-8 relative),
    at a state with velocity and the controller's torques perturbed (a nonzero q_ddot)."""
    ctl = box.controller
    assert isinstance(ctl, FrictionFeedforward)
    assert isinstance(ctl, BalanceController)  # the harness's protocol, by delegation
    data = box.world.data
    rng = np.random.default_rng(3)
    qvel = data.qvel.copy()
    qvel[: ctl.robot.model.nv] += rng.normal(scale=0.2, size=ctl.robot.model.nv)
    out = ctl.controller.step(data.qpos, qvel)
    robot = ctl.robot
    model = robot.model
    q, v = np.zeros(model.nq), np.zeros(model.nv)
    mujoco_to_pinocchio_state(data.qpos, qvel, q, v)
    ctl._q[:], ctl._v[:] = q, v  # noqa: SLF001 - the state the wrapper's step would set
    torques = out.torques + rng.normal(scale=2.0, size=out.torques.shape)
    n_sup = len(ctl.supports)
    predicted = ctl.predicted_acceleration(torques, out.wrenches[:n_sup])
    fext = [pin.Force.Zero() for _ in range(model.njoints)]
    aba_data = model.createData()
    pin.forwardKinematics(model, aba_data, q)
    pin.updateFramePlacements(model, aba_data)
    for support, wrench in zip(ctl.supports, out.wrenches[:n_sup], strict=True):
        frame = model.frames[robot.frame_id(support.frame)]
        p = aba_data.oMf[robot.frame_id(support.frame)].translation
        world = pin.Force(wrench[:3], wrench[3:] + np.cross(p, wrench[:3]))  # about the origin
        fext[frame.parentJoint] += aba_data.oMi[frame.parentJoint].actInv(world)
    tau_full = np.concatenate([np.zeros(6), torques])
    expected = pin.aba(model, aba_data, q, v, tau_full, fext)
    assert np.abs(expected[6:]).max() > 0.5
    np.testing.assert_allclose(predicted, expected, atol=1e-8 * np.abs(expected).max())


def test_the_added_torque_is_the_friction_in_the_predicted_direction(box):
    """tau_ff - tau = f tanh(q_ddot / a0) per joint (f = the model's 0.3 N·m) while within the
    motors' limits (the second step re-solves the cQP: its tolerance)."""
    ctl = box.controller
    data = box.world.data
    friction = box.world.model.dof_frictionloss[6:ctl.robot.model.nv]
    assert friction == pytest.approx(np.full(ctl.robot.n_joints, 0.3))
    out = ctl.step(data.qpos, data.qvel)
    plain = ctl.controller.step(data.qpos, data.qvel)
    accel = ctl.predicted_acceleration(plain.torques, plain.wrenches[:len(ctl.supports)])
    expected = np.clip(plain.torques + friction * np.tanh(accel[6:] / ctl.acceleration_scale),
                       -ctl.robot.torque_limits, ctl.robot.torque_limits)
    np.testing.assert_allclose(out.torques, expected, atol=1e-6)  # two cQP solves: 1e-8 apart
    assert np.abs(out.torques - plain.torques).max() > 0.01
