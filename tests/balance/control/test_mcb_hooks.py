"""The controller's hooks: moving set points, the CoM-wrench hook and the fixed-size cQP.

Set points with velocities enter the compliances as Delta v = v - Omega v_d (Table 4.4,
Omega = blkdiag(I, R_A R_D^T)); the hook replaces F_c^cpl in w = m g0 + F_c; an inactive
support stays in the cQP with its rows relaxed (6.108)-(6.112), which for a fixed assignment
gives the cQP of today's formulation with that end-effector as an interaction task.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from balance.control.mcb_controller import InteractionTask, McbController
from balance.sim.harness import run
from balance.validate import ValidationSettings, prepare_validation
from scenes.g1_samples import hand_on_wall_scene

# Two formulations of one cQP agree to this [N, N·m] (both at a relative gap of 1e-11; the
# banded equality pairs of a switchable point contact allow 1e-4 N·m).
WRENCH_ATOL = 0.01
TIGHT = 1e-11


@pytest.fixture(scope="module")
def wall():
    """The G1 with a hand on a wall, 0.3 s simulated: (prepared run, a moving state)."""
    gains = dataclasses.replace(prepare_validation(hand_on_wall_scene(), ValidationSettings())
                                .controller.gains, qp_tolerance=TIGHT)
    prepared = prepare_validation(hand_on_wall_scene(), ValidationSettings(gains=gains))
    run(prepared.world, prepared.controller, duration=0.3)
    return prepared, prepared.world.data.qpos.copy(), prepared.world.data.qvel.copy()


def _twin(controller: McbController, **changes) -> McbController:
    return controller.with_options(dataclasses.replace(controller.options, **changes))


def test_moving_set_points_damp_the_velocity_error(wall) -> None:
    """With x_c,d_dot and omega_b,d set, the hook sees F^K = -K (x - x_d) - rotation and
    F^D = -D (v - Omega v_d) to 1e-9; without the hook w = m g0 + F^K + F^D."""
    prepared, qpos, qvel = wall
    ctl = _twin(prepared.controller)
    gains = ctl.gains
    seen = {}

    def hook(com, twist, stiffness, damping):
        seen.update(com=com, twist=twist, stiffness=stiffness, damping=damping)
        return stiffness + damping

    ctl.com_wrench_hook = hook
    target = ctl.com_target + np.array([0.01, -0.02, 0.005])
    velocity, omega = np.array([0.05, -0.1, 0.02]), np.array([0.1, -0.2, 0.3])
    yaw = np.array([[np.cos(0.1), -np.sin(0.1), 0.0], [np.sin(0.1), np.cos(0.1), 0.0],
                    [0.0, 0.0, 1.0]])
    rotation_d = yaw @ ctl.base_rotation_target
    ctl.set_com_reference(target, velocity, [1.0, 2.0, 3.0])
    ctl.set_base_reference(rotation_d, omega)
    out = ctl.step(qpos, qvel)
    kin = ctl.kinematics
    np.testing.assert_allclose(seen["com"], kin.com, atol=1e-12)
    np.testing.assert_allclose(seen["stiffness"][:3],
                               -np.asarray(gains.com_stiffness) * (kin.com - target), atol=1e-9)
    d = np.concatenate([gains.com_damping, gains.base_rot_damping])
    omega_in_a = kin.base_rotation @ rotation_d.T @ omega
    error = np.concatenate([kin.com_velocity - velocity, kin.base_angular_velocity - omega_in_a])
    np.testing.assert_allclose(seen["damping"], -d * error, atol=1e-9)
    np.testing.assert_allclose(seen["twist"][:3], kin.com_velocity, atol=1e-12)
    np.testing.assert_allclose(out.com_wrench,
                               ctl.gravity_wrench + seen["stiffness"] + seen["damping"],
                               atol=1e-9)
    ctl.com_wrench_hook = None
    again = ctl.step(qpos, qvel)
    np.testing.assert_allclose(again.com_wrench, out.com_wrench, atol=1e-9)


def test_the_com_wrench_hook_replaces_the_compliance(wall) -> None:
    """A hook returning a constant F_c gives w = m g0 + F_c, and the cQP distributes it."""
    prepared, qpos, qvel = wall
    ctl = _twin(prepared.controller)
    f_c = np.array([3.0, -2.0, 10.0, 0.5, -0.4, 0.1])
    ctl.com_wrench_hook = lambda *_: f_c
    out = ctl.step(qpos, qvel)
    np.testing.assert_allclose(out.com_wrench, ctl.gravity_wrench + f_c, atol=1e-12)
    assert np.abs(out.delta_c).max() < 0.05  # Q_c >> Q_sup: the supports produce w


def test_an_inactive_support_is_todays_interaction_task(wall) -> None:
    """Fixed assignment: the hand as an inactive support (rows relaxed, weight q_int, F^def
    = 0) gives the wrenches of today's cQP with the hand as an interaction task of zero
    compliance (WRENCH_ATOL); switching it active changes only Q, b and F^def (the same
    solver, the same sizes) and gives the active stance's wrenches again."""
    prepared, qpos, qvel = wall
    base = prepared.controller
    hand = base.supports[2]
    inactive = dataclasses.replace(hand, active=False)
    fixed = McbController(base.robot, supports=[*base.supports[:2], inactive],
                          com_target=base.com_target,
                          base_rotation_target=base.base_rotation_target,
                          joint_targets=base.joint_targets, options=base.options)
    task = InteractionTask("hand", hand.frame, base.robot.frame_transform(hand.frame),
                           stiffness=np.zeros(6), damping=np.zeros(6))
    today = McbController(base.robot, supports=base.supports[:2], interactions=[task],
                          com_target=base.com_target,
                          base_rotation_target=base.base_rotation_target,
                          joint_targets=base.joint_targets, options=base.options)
    mine, theirs = fixed.step(qpos, qvel), today.step(qpos, qvel)
    assert mine.qp_solved and theirs.qp_solved
    np.testing.assert_allclose(mine.wrenches, theirs.wrenches, atol=WRENCH_ATOL)
    np.testing.assert_allclose(mine.torques, theirs.torques, atol=WRENCH_ATOL)
    assert np.abs(mine.wrenches[2]).max() < 0.5  # F ~ F^def = 0 at q_int (soft, Q_c >> Q_int)
    # the reference formulation (world axes) agrees with the relaxed rows too
    reference = _twin(fixed, formulation="reference").step(qpos, qvel)
    np.testing.assert_allclose(reference.wrenches, mine.wrenches, atol=WRENCH_ATOL)
    solver, n_vars = fixed._solver, fixed._reduced.n_vars  # noqa: SLF001
    fixed.set_support_state(hand.name, active=True, weight=base.gains.q_sup)
    switched = fixed.step(qpos, qvel)
    assert fixed._solver is solver and fixed._reduced.n_vars == n_vars  # noqa: SLF001
    active = _twin(base).step(qpos, qvel)
    np.testing.assert_allclose(switched.wrenches, active.wrenches, atol=WRENCH_ATOL)
    assert switched.wrenches[2, :3] @ base.surface_rotations[2][:, 2] > 1.0  # pressing
    with pytest.raises(ValueError, match="equality rows"):
        base.set_support_state(hand.name, active=False)  # substituted equalities


def test_support_default_and_interaction_weight(wall) -> None:
    """set_support_state(default=...) moves F^def of a support (6.11): with a weight of
    1e3 on the left foot its wrench follows F^def; set_interaction_weight changes Q_int
    like a controller built with it (reduced = reference formulation)."""
    prepared, qpos, qvel = wall
    ctl = _twin(prepared.controller)
    first = ctl.step(qpos, qvel)
    shifted = first.wrenches[0] + np.array([0.0, 0.0, 20.0, 0.0, 0.0, 0.0])
    ctl.set_support_state("left_foot", default=shifted, weight=np.full(6, 1e-1))
    moved = ctl.step(qpos, qvel)
    gap_before = np.abs(first.wrenches[0] - shifted).max()
    gap_after = np.abs(moved.wrenches[0] - shifted).max()
    assert gap_before == pytest.approx(20.0, abs=1e-6) and gap_after < 0.5 * gap_before
    reference = _twin(ctl, formulation="reference").step(qpos, qvel)
    np.testing.assert_allclose(reference.wrenches, moved.wrenches, atol=WRENCH_ATOL)


def test_interaction_reference_and_weight() -> None:
    """Box in both hands: an interaction set point's twist enters as Delta v (the damping
    wrench -D (v - v_d) for a translating set point), and set_interaction_weight's Q_int
    reaches both formulations (reduced = reference, WRENCH_ATOL)."""
    from scenes.g1_samples import lift_box_scene

    prepared = prepare_validation(lift_box_scene(), ValidationSettings())
    ctl = _twin(prepared.controller, active_set_reuse=False)
    qpos, qvel = prepared.world.data.qpos.copy(), prepared.world.data.qvel.copy()
    qvel[6:] = 0.05  # every joint moving
    task = ctl.interactions[0]
    base = ctl.step(qpos, qvel)
    f_int = ctl._f_int.copy()  # noqa: SLF001 - F_int^cpl + feedforward of this step
    twist = np.array([0.2, -0.1, 0.3, 0.0, 0.0, 0.0])
    ctl.set_interaction_reference(task.name, task.transform_target_to_world, twist)
    moving = ctl.step(qpos, qvel)
    damping = np.asarray(ctl.gains.int_damping)
    np.testing.assert_allclose(ctl._f_int[:6] - f_int[:6], damping * twist,  # noqa: SLF001
                               atol=1e-9)
    ctl.set_interaction_weight(task.name, np.full(6, 1e-2))
    light = ctl.step(qpos, qvel)
    reference = _twin(ctl, formulation="reference").step(qpos, qvel)
    np.testing.assert_allclose(reference.wrenches, light.wrenches, atol=WRENCH_ATOL)
    assert np.abs(light.wrenches[2] - moving.wrenches[2]).max() > 0.1  # Q_int changed it
    assert np.abs(moving.wrenches[2] - base.wrenches[2]).max() > 0.1  # and so did v_d


def test_weights_ramped_step_by_step_reach_every_solver(wall) -> None:
    """A Q_sup ramp (the transition scheduler's use: a new weight every step) on the
    reused-active-set path gives, at every step, the reference formulation's wrenches with
    that weight (WRENCH_ATOL): cached solvers take the new P."""
    prepared, qpos, qvel = wall
    ctl = _twin(prepared.controller)
    ctl.step(qpos, qvel)
    for weight in np.geomspace(1e-3, 1.0, 6):
        ctl.set_support_state("left_foot", weight=np.full(6, weight))
        mine = ctl.step(qpos, qvel)
        reference = _twin(ctl, formulation="reference").step(qpos, qvel)
        np.testing.assert_allclose(mine.wrenches, reference.wrenches, atol=WRENCH_ATOL)
    assert ctl._solver.reuse.certified > 0  # noqa: SLF001 - the reuse path ran
