"""HmcbController on G1 stances: MCB equivalence (7.2.2), the cQP's two formulations, presets."""

from __future__ import annotations

import numpy as np
import pytest

from balance.control.hmcb_controller import HmcbController, HmcbOptions
from balance.control.hmcb_tasks import HIERARCHIES, resolve_hierarchy
from balance.validate import ValidationSettings, prepare_validation
from feasibility.exceptions import InvalidInputError
from scenes import load_library_scene
from scenes.g1_samples import lift_box_scene


def _hmcb(mcb, levels, **options) -> HmcbController:
    return HmcbController(mcb.robot, supports=mcb.supports, interactions=mcb.interactions,
                          com_target=mcb.com_target.copy(),
                          base_rotation_target=mcb.base_rotation_target.copy(),
                          joint_targets=mcb.joint_targets,
                          options=HmcbOptions(gains=mcb.gains, levels=levels, **options))


@pytest.fixture(scope="module")
def box():
    """The G1 holding a box (2 feet, 2 hand interaction tasks), its MCB and state."""
    prepared = prepare_validation(lift_box_scene(), ValidationSettings())
    return prepared.controller, prepared.world.data.qpos.copy(), prepared.world.data.qvel.copy()


def test_mcb_equivalent_gives_the_mcb_torques(box):
    """Table 7.2 'MCB equivalent' (Sup + CoM + Int; Posture) on a static stance with the CoM
    set point 1-2 cm off (so F_c^cpl != 0) and the box's hand feedforward: the MCB's torques
    and wrenches to solver tolerance (7.25) vs (7.26) (tau_pose = 0 at q = q_d)."""
    mcb, qpos, qvel = box
    target = mcb.com_target.copy()
    mcb.com_target = target + [0.01, -0.005, 0.02]
    hmcb = _hmcb(mcb, HIERARCHIES["mcb-equivalent"])
    try:
        reference = mcb.step(qpos, qvel)
        step = hmcb.step(qpos, qvel)
    finally:
        mcb.com_target = target
    assert np.abs(reference.torques).max() > 10.0
    np.testing.assert_allclose(step.torques, reference.torques, atol=1e-4)
    np.testing.assert_allclose(step.wrenches, reference.wrenches, atol=1e-4)
    # the CoM residual is the MCB's delta_c (6.10): Q_c in both
    np.testing.assert_allclose(step.delta_c, reference.delta_c, atol=1e-5)


@pytest.mark.parametrize("name", list(HIERARCHIES))
def test_reduced_and_reference_formulations_agree(box, name):
    """The reduced cQP (delta eliminated, S = sum U Q^-1 U^T) equals (7.16)-(7.21) as written
    (Clarabel on 59 variables, the 6 equalities and all 58 torque rows)."""
    mcb, qpos, qvel = box
    mcb_target = mcb.com_target.copy()
    reduced = _hmcb(mcb, HIERARCHIES[name])
    written = _hmcb(mcb, HIERARCHIES[name], formulation="reference")
    for ctl in (reduced, written):
        ctl.com_target = mcb_target + [0.0, 0.01, -0.01]
    a, b = reduced.step(qpos, qvel), written.step(qpos, qvel)
    assert a.qp_solved and b.qp_solved
    np.testing.assert_allclose(a.torques, b.torques, atol=2e-4 * np.abs(b.torques).max())
    np.testing.assert_allclose(a.wrenches, b.wrenches, atol=2e-3)
    np.testing.assert_allclose(a.delta_c, b.delta_c, atol=1e-4)


def test_binding_torque_limits_are_solved_exactly():
    """On the ladder (4 supports) the G1's wrist-yaw torques bind (as under the MCB): the
    reduced cQP with those joints' rows held gives (7.16)-(7.21)'s solution, and every torque
    stays within tau_max."""
    prepared = prepare_validation(load_library_scene("ladder_hands_on_rungs"),
                                  ValidationSettings())
    mcb = prepared.controller
    qpos, qvel = prepared.world.data.qpos, prepared.world.data.qvel
    reduced = _hmcb(mcb, HIERARCHIES["confined"])
    written = _hmcb(mcb, HIERARCHIES["confined"], formulation="reference")
    a, b = reduced.step(qpos, qvel), written.step(qpos, qvel)
    tau_max = mcb.gains.torque_limit_fraction * mcb.robot.torque_limits
    ratio = np.abs(b.torques) / tau_max
    assert ratio.max() == pytest.approx(1.0, abs=1e-6)  # a limit binds
    assert np.all(np.abs(a.torques) <= tau_max * (1 + 1e-6))
    np.testing.assert_allclose(a.torques, b.torques, atol=1e-3 * np.abs(b.torques).max())
    np.testing.assert_allclose(a.wrenches, b.wrenches, atol=5e-2)


def test_hierarchy_errors_are_one_line():
    """An unknown preset, support below level 1, a missing com task, a repeated task."""
    with pytest.raises(InvalidInputError, match="--hierarchy must be one of com-over-int"):
        resolve_hierarchy("nope")
    for levels, message in (([["com"], ["support"]], "support task must be at level 1"),
                            ([["support"], ["posture"]], "com task is missing"),
                            ([["support", "com"], ["com"]], r"levels\[1\]: task 'com' appears "
                                                            "twice")):
        with pytest.raises(InvalidInputError, match=message) as info:
            resolve_hierarchy(None, levels)
        assert "\n" not in str(info.value)
    assert resolve_hierarchy(None, None) == ("confined", HIERARCHIES["confined"])


def test_the_coriolis_term_satisfies_the_power_identity(box):
    """tau_mu = C_bar nu of `HmcbOptions(coriolis=True)`: nu^T C_bar nu = 1/2 nu^T M_bar_dot nu
    (M_bar_dot = C + C^T), M_bar_dot by a central difference along the motion."""
    import pinocchio as pin

    from balance.conventions import pinocchio_to_mujoco_qpos

    mcb, qpos, qvel = box
    hmcb = _hmcb(mcb, HIERARCHIES["confined"], coriolis=True)
    rng = np.random.default_rng(3)
    qvel = rng.normal(scale=0.3, size=qvel.shape)
    hmcb.step(qpos, qvel)
    q0, v0 = hmcb._q.copy(), hmcb._v.copy()  # noqa: SLF001 - the state the step read
    nu = np.linalg.solve(hmcb.com_coordinates(), v0)
    power = nu @ hmcb._coriolis(q0, v0)  # noqa: SLF001
    dt = 1e-6
    masses = []
    for sign in (1.0, -1.0):
        q = pin.integrate(hmcb.robot.model, q0, sign * dt * v0)
        hmcb.step(pinocchio_to_mujoco_qpos(q), qvel)
        masses.append(hmcb.mass_matrix())
    m_dot = (masses[0] - masses[1]) / (2 * dt)
    assert abs(power) > 1e-3
    assert power == pytest.approx(0.5 * nu @ m_dot @ nu, rel=1e-4)
