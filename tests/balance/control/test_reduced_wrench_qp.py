"""The reduced cQP (equalities substituted, torque rows screened) solves the reference cQP.

Cross-check of two formulations of (6.9)-(6.14) on the G1 at simulated states: the reference
(`build_wrench_qp`, world axes, equalities as +- row pairs, all 2 n torque rows, Clarabel's
robust settings) and the default reduced one (contact axes, substituted equalities, a few
screened torque rows, fast settings).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from balance.control.clarabel_solver import ClarabelDenseQp, ClarabelOptions
from balance.control.mcb_controller import FAST_CLARABEL, McbController, McbOptions
from balance.control.support_reduction import SupportReduction
from balance.control.torque_screening import _ScreenedQp, default_cost_scale
from balance.exceptions import QpSolverError
from balance.sim.harness import run
from balance.validate import ValidationSettings, prepare_validation
from feasibility.contacts import PointContact
from feasibility.contacts.friction_pyramid import PyramidSpec
from feasibility.spatial import Transform
from scenes.g1_samples import hand_on_wall_scene, lift_box_scene
from tests.balance.control.box_in_hands import boxes_in_hands

# Reference and reduced solutions at the same state agree to this [N, N·m]: both solvers stop at
# a relative gap of 1e-9 on costs of ~1e5, which leaves the small-weight (Q_sup = 1e-3) part of
# the distribution free to ~1e-3 N.
WRENCH_ATOL = 0.01
TORQUE_ATOL = 0.01


def test_point_contact_reduction_keeps_only_the_normal_force() -> None:
    """A frictionless point contact (3.44): one coordinate z = f_n, o = 0, and the fmin row
    becomes -z <= -fmin; inconsistent equalities raise."""
    pyramid = PyramidSpec(kind="inner", edges=4)
    face = PointContact("p", Transform.identity(), friction=0.0, pyramid=pyramid,
                        fmin=5.0).face_matrix()
    r = SupportReduction.from_rows(face.A, face.b, face.A_eq, face.b_eq)
    assert r.size == 1
    np.testing.assert_allclose(np.abs(r.basis[:, 0]), [0, 0, 1, 0, 0, 0], atol=1e-12)
    np.testing.assert_allclose(face.A_eq @ r.basis, 0.0, atol=1e-12)
    np.testing.assert_allclose(r.offset, 0.0, atol=1e-12)
    f_n = r.basis[2, 0] * np.array([1.0])  # the z of f_n = 1 N
    assert np.all(r.a @ (5.0 * f_n) <= r.b + 1e-9) and not np.all(r.a @ (4.0 * f_n) <= r.b)
    with pytest.raises(QpSolverError, match="inconsistent"):
        SupportReduction.from_rows(np.zeros((0, 6)), np.zeros(0), np.eye(6)[[0, 0]],
                                   np.array([1.0, 2.0]))


# The cross-checks compare formulations, so both solve to a tighter gap than the default 1e-9
# (with binding wrist-torque rows the default left 1e-2 N·m between them on a foot torque).
CROSS_CHECK_TOLERANCE = 1e-11


def _states(scene, seconds: float):
    from balance.robots import builtin_profile

    gains = dataclasses.replace(builtin_profile("g1").gains, qp_tolerance=CROSS_CHECK_TOLERANCE)
    prepared = boxes_in_hands(prepare_validation(scene, ValidationSettings(gains=gains)))
    trajectory = run(prepared.world, prepared.controller, duration=seconds, qpos_every=25)
    return prepared.controller, trajectory.qpos


def _twin(controller: McbController, **options) -> McbController:
    return controller.with_options(dataclasses.replace(controller.options, **options))


@pytest.mark.parametrize("scene", [hand_on_wall_scene(), lift_box_scene()],
                         ids=["hand-on-wall", "lift-box"])
def test_reduced_formulation_gives_the_reference_solution(scene) -> None:
    """At 8 simulated states the reduced and reference cQPs give the same wrenches and torques
    (WRENCH_ATOL, TORQUE_ATOL); with one torque slot the screened solver still does (its re-solve
    and full-row fallback), and so does the dense form of the reduced cQP (both scenes are
    lifted by default: 13 and 24 variables). In the box scene the wrist torque rows bind
    (|tau| = tau_max) and are held for the next step; on the wall no joint comes near its
    limit and the QP carries no torque row."""
    controller, states = _states(scene, 0.2)
    reference = _twin(controller, formulation="reference")
    one_slot = _twin(controller, torque_slots=1)
    reduced = controller._reduced  # noqa: SLF001
    assert reduced.lifted and reduced.nx == (24 if scene.name == "g1-lift-box" else 13)
    other_form = _twin(controller, lifted=False)
    worst = 0.0
    for qpos in states:
        qvel = np.zeros(qpos.shape[0] - 1)
        ref = reference.step(qpos, qvel)
        for fast in (controller.step(qpos, qvel), one_slot.step(qpos, qvel),
                     other_form.step(qpos, qvel)):
            assert ref.qp_solved and fast.qp_solved
            np.testing.assert_allclose(fast.wrenches, ref.wrenches, atol=WRENCH_ATOL)
            np.testing.assert_allclose(fast.torques, ref.torques, atol=TORQUE_ATOL)
        jp = controller._kinematics.joint  # noqa: SLF001 - J' of the last step
        worst = max(worst, float(np.max(np.abs(jp.T @ ref.wrenches.ravel())
                                        / controller._tau_max)))  # noqa: SLF001
    held = controller._solver._joints  # noqa: SLF001 - the joints the next step holds
    if scene.name == "g1-lift-box":
        assert worst == pytest.approx(1.0, abs=1e-4)
        assert one_slot._solver.full_solves > 0  # noqa: SLF001 - the fallback ran
        binding = np.flatnonzero(np.abs(ref.torques) >= controller._tau_max - 1e-3)  # noqa: SLF001
        assert binding.size >= 1 and set(binding) <= set(held)
    else:  # no joint near its limit: the screened QP holds no torque row at all
        assert held.size == 0 and set(controller._solver._solvers) == {0}  # noqa: SLF001


def test_scaled_cost_resolves_the_distribution_in_fewer_iterations() -> None:
    """Clarabel sees the cQP's cost times 1 / min(Q) = 1e3 (the same minimiser). At the 8
    simulated hand-on-wall states, at the default tolerance (1e-9) and the controller's fast
    settings, the scaled screened QP lands within 1e-3 N of a 1e-12 solve (measured 1.2e-4 N;
    unscaled 5.2e-3 N), in fewer interior-point iterations (40 against 57 over the 8)."""
    controller, states = _states(hand_on_wall_scene(), 0.2)
    rq = controller._reduced  # noqa: SLF001 - refilled by each step
    assert default_cost_scale(rq) == pytest.approx(1e3)
    fast = dataclasses.replace(FAST_CLARABEL, tolerance=1e-9)
    errors, iterations = {1.0: [], 1e3: []}, {1.0: 0, 1e3: 0}
    for qpos in states:
        controller.step(qpos, np.zeros(qpos.shape[0] - 1))
        tight = None
        for scale, options in ((1.0, ClarabelOptions(tolerance=1e-12)), (1.0, fast), (1e3, fast)):
            qp = _ScreenedQp(rq, 0, scale)
            qp.fill(rq, np.zeros(0, dtype=int))
            x, status, solved, its = ClarabelDenseQp(
                qp.p, qp.q, qp.a, qp.b, a_mask=qp.mask, p_mask=qp.p_mask, n_eq=qp.n_eq,
                options=options).solve()
            assert solved, status
            wrenches = rq.wrenches(x[:rq.n_vars])
            if tight is None:
                tight = wrenches
                continue
            errors[scale].append(float(np.abs(wrenches - tight).max()))
            iterations[scale] += its
    assert max(errors[1e3]) < 1e-3
    assert max(errors[1e3]) < max(errors[1.0])
    assert iterations[1e3] < iterations[1.0]


def test_anisotropic_support_weights_and_the_reference_agree() -> None:
    """With Q_sup not isotropic within its force and torque blocks (so T^T Q T changes with the
    foot rotations) the reduced cQP still gives the reference's wrenches (WRENCH_ATOL)."""
    controller, states = _states(hand_on_wall_scene(), 0.1)
    gains = dataclasses.replace(controller.gains, q_sup=(1e-3, 2e-3, 1.5e-3, 3e-3, 5e-3, 4e-3))
    reduced = McbController(controller.robot, supports=controller.supports,
                            com_target=controller.com_target,
                            base_rotation_target=controller.base_rotation_target,
                            joint_targets=controller.joint_targets,
                            options=McbOptions(gains=gains))
    assert reduced._reduced._gram is None  # noqa: SLF001 - the per-step path is the one tested
    reference = _twin(reduced, formulation="reference")
    for qpos in states:
        qvel = np.zeros(qpos.shape[0] - 1)
        fast, ref = reduced.step(qpos, qvel), reference.step(qpos, qvel)
        assert fast.qp_solved and ref.qp_solved
        np.testing.assert_allclose(fast.wrenches, ref.wrenches, atol=WRENCH_ATOL)
