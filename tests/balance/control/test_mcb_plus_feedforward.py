"""MCB+'s feedforward (thesis 6.3): the controller's F_ff and tau_ff against (6.43), (6.51).

The controller forms them by the thesis notes' shortcut 1.4 (w = M nu_d_dot + C nu_d in CoM
coordinates); here they are rebuilt from the task-space dynamics (6.36), Lambda and mu of
T_TS (6.34) with the damped inverse (6.52), from Pinocchio's matrices at the same two states,
and must agree to 1e-8. At rest with a pure CoM acceleration F_ff is m a_d (the CoM
coordinates decouple the linear momentum) exactly.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pinocchio as pin
import pytest

from balance.control.tracking import (
    base_to_com_transform,
    damped_pseudo_inverse,
    task_space_feedforward,
    task_space_transform,
)
from balance.conventions import mujoco_to_pinocchio_q, mujoco_to_pinocchio_v
from balance.sim.harness import run
from balance.validate import ValidationSettings, prepare_validation
from scenes.g1_samples import lift_box_scene
from tests.balance.dynamics.com_jacobians_reference import com_frame_jacobians

ATOL = 1e-8


@pytest.fixture(scope="module")
def box():
    """The G1 holding a box (2 feet, 2 interaction hands: 6 psi = 24 < n = 29), 0.2 s in."""
    prepared = prepare_validation(lift_box_scene(), ValidationSettings())
    run(prepared.world, prepared.controller, duration=0.2)
    return prepared


def _tracking(prepared):
    ctl = prepared.controller
    return ctl.with_options(dataclasses.replace(ctl.options, tracking=True, pinv_damping=1e-2))


def _state(robot, frames, qpos, qvel):
    """(M_b, C_b, T_bc, Ad, J', base omega, frames' omega) at MuJoCo's (qpos, qvel)."""
    q, v = mujoco_to_pinocchio_q(qpos), mujoco_to_pinocchio_v(qpos, qvel)
    robot.update(q, v)
    jac = com_frame_jacobians(robot, frames)
    data = robot.data
    mass = pin.crba(robot.model, data, q).copy()
    mass = np.triu(mass) + np.triu(mass, 1).T
    coriolis = pin.computeCoriolisMatrix(robot.model, data, q, v).copy()
    pin.centerOfMass(robot.model, data, q)
    t_bc = base_to_com_transform(data.oMi[1].rotation, data.com[0] - data.oMi[1].translation,
                                 robot.com_jacobian()[:, 6:])
    omega = data.oMi[1].rotation @ v[3:6]
    omegas = [robot.frame_jacobian(f)[3:] @ v for f in frames]
    return mass, coriolis, t_bc, jac.adjoint, jac.joint, omega, omegas


def test_feedforward_equals_the_task_space_dynamics(box) -> None:
    """With moving CoM, base and hand set points, F_ff = (6.43) and tau_ff = (6.51) to 1e-8,
    where Lambda, mu come from T_TS, (J')^+_rho and the backward differences of T_bc, T_TS^-1
    over the control period; and F_ff = w_c, tau_ff = ((J')^+ J')^T w_q of w = M nu_d_dot +
    C nu_d (the shortcut) with nu_d = T^-1 s."""
    ctl = _tracking(box)
    dt = ctl.options.timestep
    qpos, qvel = box.world.data.qpos.copy(), box.world.data.qvel.copy()
    qvel[6:] += 0.2 * np.sin(np.arange(qvel.size - 6))  # every joint moving
    qvel[:6] += [0.05, -0.03, 0.01, 0.1, -0.2, 0.15]
    later = qpos.copy()
    later[7:] += dt * qvel[6:]
    later[:3] += dt * qvel[:3]
    v_c, a_c = np.array([0.02, 0.12, -0.01]), np.array([0.1, -0.26, 0.05])
    w_b, dw_b = np.array([0.05, -0.1, 0.2]), np.array([0.3, 0.1, -0.2])
    hand = ctl.interactions[0]
    hand_twist = np.array([0.05, 0.0, -0.02, 0.1, 0.0, 0.0])
    hand_accel = np.array([0.1, 0.2, 0.0, 0.0, -0.3, 0.0])
    ctl.set_com_reference(ctl.com_target, v_c, a_c)
    ctl.set_base_reference(ctl.base_rotation_target, w_b, dw_b)
    ctl.set_interaction_reference(hand.name, hand.transform_target_to_world, hand_twist,
                                  hand_accel)
    ctl.step(qpos, qvel)
    out = ctl.step(later, qvel)
    assert out.f_ff is not None and out.tau_ff is not None

    robot, frames = ctl.robot, ctl.frames
    _, _, t_bc_a, ad_a, j_a, _, _ = _state(robot, frames, qpos, qvel)
    mass, coriolis, t_bc, ad, joint, omega, omegas = _state(robot, frames, later, qvel)
    rho = ctl.options.pinv_damping
    t, t_inv = task_space_transform(ad, joint, rho)
    t_inv_dot = (t_inv - task_space_transform(ad_a, j_a, rho)[1]) / dt
    t_bc_dot = (t_bc - t_bc_a) / dt
    m_bar = t_bc.T @ mass @ t_bc
    c_bar = t_bc.T @ coriolis @ t_bc + t_bc.T @ mass @ t_bc_dot
    # s = Omega xi_d (supports at rest), s_dot = Omega xi_d_dot + Omega_dot xi_d (Table 4.4)
    s, s_dot = np.zeros(t.shape[0]), np.zeros(t.shape[0])
    base_rel = robot.data.oMi[1].rotation @ ctl.base_rotation_target.T
    s[:6] = np.r_[v_c, base_rel @ w_b]
    s_dot[:6] = np.r_[a_c, base_rel @ dw_b + np.cross(omega, base_rel @ w_b)]
    rows = slice(6 + 6 * len(ctl.supports), 12 + 6 * len(ctl.supports))
    hand_rel = robot.frame_rotation(hand.frame) @ hand.transform_target_to_world.rotation.T
    s[rows] = np.r_[hand_twist[:3], hand_rel @ hand_twist[3:]]
    s_dot[rows] = np.r_[hand_accel[:3], hand_rel @ hand_accel[3:]
                        + np.cross(omegas[len(ctl.supports)], hand_rel @ hand_twist[3:])]
    f_ff, tau_ff = task_space_feedforward(m_bar, c_bar, t, t_inv, t_inv_dot, s, s_dot)
    assert np.abs(f_ff).max() > 1.0 and np.abs(tau_ff).max() > 0.1  # not trivially zero
    np.testing.assert_allclose(out.f_ff, f_ff, atol=ATOL, rtol=0)
    np.testing.assert_allclose(out.tau_ff, tau_ff, atol=ATOL, rtol=0)
    # the shortcut: w = M nu_d_dot + C nu_d
    nu_d = t_inv @ s
    w = m_bar @ (t_inv @ s_dot + t_inv_dot @ s) + c_bar @ nu_d
    np.testing.assert_allclose(out.f_ff, w[:6], atol=ATOL, rtol=0)
    pinv = damped_pseudo_inverse(joint, rho)
    np.testing.assert_allclose(out.tau_ff, (pinv @ joint).T @ w[6:], atol=ATOL, rtol=0)


def test_at_rest_the_feedforward_wrench_is_m_times_the_acceleration(box) -> None:
    """qvel = 0 and v_d = 0 with a_c,d = (0.1, -0.26, 0.05) m/s^2: F_ff's force is m a_c,d to
    1e-8 (in CoM coordinates the linear momentum is m x_c_dot: M's force rows are (m I, 0, 0));
    plain MCB (tracking off) gives F_ff = 0, tau_ff = 0, and w differs by F_ff alone."""
    ctl = _tracking(box)
    qpos, qvel = box.world.data.qpos.copy(), np.zeros_like(box.world.data.qvel)
    accel = np.array([0.1, -0.26, 0.05])
    ctl.set_com_reference(ctl.com_target, None, accel)
    out = ctl.step(qpos, qvel)
    np.testing.assert_allclose(out.f_ff[:3], ctl.robot.mass * accel, atol=ATOL, rtol=0)
    plain = box.controller.with_options(box.controller.options)
    plain.set_com_reference(plain.com_target, None, accel)
    mcb = plain.step(qpos, qvel)
    assert not mcb.f_ff.any() and not mcb.tau_ff.any()
    np.testing.assert_allclose(out.com_wrench - mcb.com_wrench, out.f_ff, atol=1e-9)
