"""The active-set reuse gives the cQP's solution, and refuses a wrong active set.

Cross-checks on the G1 in simulation: the default controller (each step first solves the cQP
with the last step's active rows as equalities, kept when the KKT conditions certify it)
against its twin that solves every step by interior point (``active_set_reuse=False``), at the
same states, both at a tight tolerance; and each certified solution against the KKT conditions
of the full cQP evaluated here in numpy (multipliers by non-negative least squares).
"""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np
import pytest
from scipy.optimize import nnls

from balance.control.mcb_controller import McbController
from balance.control.reduced_wrench_qp import ReducedWrenchQp
from balance.robots import builtin_profile
from balance.validate import ValidationSettings, prepare_validation
from scenes.g1_samples import hand_on_wall_scene, lift_box_scene
from tests.balance.control.box_in_hands import boxes_in_hands

TIGHT = 1e-11
#: the controller against interior-point solutions at TIGHT [N, N·m] (measured 6.2e-4 N). The
#: difference is the interior point's: it stops short of the boundary, its active rows at a
#: slack of ~1e-7. On the wall run it was up to 9.3e-5 N from the exact KKT solution of its
#: own active set (a dense solve in numpy), the certified solution within 5e-10 N of it. With
#: the wall's rows fixed in its axes one step (t = 0.537 s) differs by 6.6e-3 N: there the
#: certified solution meets the KKT conditions to 7e-13, the interior point's only to 4e-4, so
#: a step beyond this tolerance must be such a step (the test checks both residuals).
WRENCH_ATOL = 2e-3
#: the torques J'^T F of those wrenches [N·m] (measured 5.7e-4 N·m)
TORQUE_ATOL = 1e-2


#: relative stationarity residual |P x + q + A_eq^T l + A_act^T mu| / |P x + q| (mu >= 0) of a
#: certified solution (measured <= 6.5e-12)
KKT_RTOL = 1e-9


def kkt_residual(qp: ReducedWrenchQp, wrenches: np.ndarray) -> tuple[float, float]:
    """Return (relative stationarity residual, worst row violation [N, N·m]) of the full
    reduced cQP in `qp` (filled at the step) at the solution whose wrenches are `wrenches`.

    x = T^T (F - F0) (T's blocks have orthonormal columns), y = Q_c^(1/2) H x when lifted. The
    rows within 1e-6 of their bound are active; their multipliers and the equalities' come
    from a non-negative least-squares fit of the cost gradient.
    """
    x = qp.transform.T @ (wrenches.ravel() - qp.offset)
    if qp.lifted:
        x = np.concatenate([x, qp.eq_a[:, :qp.nx] @ x])
    b = qp.torque_map
    torque = b @ x + qp.torque_offset
    rows = np.vstack([qp.contact_unit_a, b, -b])
    slack = np.concatenate([qp.contact_unit_b - qp.contact_unit_a @ x,
                            qp.torque_limits - torque, qp.torque_limits + torque])
    gradient = qp.p @ x + qp.q
    columns = np.hstack([qp.eq_a.T, -qp.eq_a.T, rows[slack < 1e-6].T])
    _, residual = nnls(columns, -gradient)
    return residual / np.linalg.norm(gradient), float(-slack.min())


def _prepared(scene):
    """The prepared run at TIGHT; a scene with loads gets them as boxes in the hands."""
    gains = dataclasses.replace(builtin_profile("g1").gains, qp_tolerance=TIGHT)
    return boxes_in_hands(prepare_validation(scene, ValidationSettings(gains=gains)))

def _interior_point_twin(controller: McbController) -> McbController:
    return controller.with_options(dataclasses.replace(controller.options,
                                                       active_set_reuse=False))


@pytest.mark.parametrize("scene", [hand_on_wall_scene(), lift_box_scene()],
                         ids=["hand-on-wall", "lift-box"])
def test_reused_active_sets_give_the_interior_point_solution(scene) -> None:
    """0.6 s at 1 kHz with a 0.1 s shove of the pelvis (60 N sideways, from 0.2 s) and, on the
    wall, the CoM set point moving 3 cm toward the hand: at every step the certified solution
    equals the interior-point one (WRENCH_ATOL); most steps are certified in at most one
    interior-point iteration, and the active-set changes fall back (some steps not certified),
    giving the interior-point solution all the same. In the box scene the wrists are at their
    torque limit, so W holds torque rows."""
    prepared = _prepared(scene)
    world, controller = prepared.world, prepared.controller
    twin = _interior_point_twin(controller)
    model, data = world.model, world.data
    pelvis = model.body("pelvis").id
    start_com = controller.com_target.copy()
    worst, outliers = 0.0, 0
    for k in range(600):
        if scene.name == "g1-hand-on-wall":
            target = start_com + np.array([0.0, -0.03 * min(1.0, k / 400), 0.0])
            controller.set_com_target(target)
            twin.set_com_target(target)
        certified = controller._solver.reuse.certified if controller._solver else 0  # noqa: SLF001
        out = controller.step(data.qpos, data.qvel)
        if controller._solver.reuse.certified > certified:  # noqa: SLF001
            stationarity, violation = kkt_residual(controller._reduced,  # noqa: SLF001
                                                   out.wrenches)
            assert stationarity < KKT_RTOL and violation < 1e-6
        ref = twin.step(data.qpos, data.qvel)
        assert out.qp_solved and ref.qp_solved
        gap = float(np.abs(out.wrenches - ref.wrenches).max())
        if gap >= WRENCH_ATOL:  # then the interior point is the one off the KKT point
            mine = kkt_residual(controller._reduced, out.wrenches)[0]  # noqa: SLF001
            theirs = kkt_residual(twin._reduced, ref.wrenches)[0]  # noqa: SLF001
            assert mine < KKT_RTOL < theirs
            outliers += 1
        else:
            worst = max(worst, gap)
            np.testing.assert_allclose(out.torques, ref.torques, atol=TORQUE_ATOL)
        data.ctrl[:] = out.torques
        data.xfrc_applied[pelvis, :3] = (0.0, 60.0, 0.0) if 200 <= k < 300 else 0.0
        mujoco.mj_step(model, data)
    reuse = controller._solver.reuse  # noqa: SLF001
    assert worst < WRENCH_ATOL and outliers <= 3
    assert reuse.attempts == 599  # every step after the first
    assert 0.8 * reuse.attempts < reuse.certified < reuse.attempts
    assert reuse.iterations <= reuse.certified
    if scene.name == "g1-lift-box":
        upper, lower = reuse.working_set
        assert np.concatenate([upper[upper >= reuse._r], lower]).size >= 1  # noqa: SLF001


def test_a_wrong_working_set_is_refused() -> None:
    """At a box state, with no release allowed: a contact row added to W that is not active
    comes out with a negative multiplier and the certificate fails; with the binding wrist rows
    left out a torque row is violated and it fails; with the interior-point solution's active
    set it is certified in at most one iteration and equals that solution. With one release
    (the default) the padded W drops the row and gives the same solution."""
    prepared = _prepared(lift_box_scene())
    world, controller = prepared.world, prepared.controller
    twin = _interior_point_twin(controller)
    for _ in range(150):  # the wrists reach their torque limit at ~0.06 s
        out = controller.step(world.data.qpos, world.data.qvel)
        world.data.ctrl[:] = out.torques
        mujoco.mj_step(world.model, world.data)
    qpos, qvel = world.data.qpos.copy(), world.data.qvel.copy()
    ref = twin.step(qpos, qvel)
    x_ipm = twin._solver.solve().x  # noqa: SLF001 - its workspace still holds this state
    reuse = controller._solver.reuse  # noqa: SLF001
    controller.step(qpos, qvel)  # refills the controller's workspace at this state
    reuse.observe(x_ipm)  # W: the interior-point solution's active rows
    good = reuse.working_set
    r = reuse._r  # noqa: SLF001
    assert np.concatenate([good[0][good[0] >= r], good[1]]).size >= 1  # the wrists bind

    def attempt(working):
        reuse.set_working_set(*working)
        return reuse.solve()

    inactive = np.setdiff1d(np.arange(r), good[0])[0]
    padded = (np.sort(np.append(good[0], inactive)), good[1])
    reuse.releases = 0
    dual, primal = reuse.refused_dual, reuse.refused_primal
    assert attempt(padded) is None and reuse.refused_dual == dual + 1
    assert attempt((good[0][good[0] < r], np.zeros(0, dtype=int))) is None
    assert reuse.refused_primal == primal + 1
    solution = attempt(good)
    assert solution is not None and solution.iterations <= 1
    np.testing.assert_allclose(controller._reduced.wrenches(solution.x),  # noqa: SLF001
                               ref.wrenches.ravel(), atol=WRENCH_ATOL)
    reuse.releases = 1  # the default: the padded row is released, then certified
    released = attempt(padded)
    assert released is not None and reuse.refused_dual == dual + 1
    np.testing.assert_allclose(released.x, solution.x, atol=1e-9)
    assert np.array_equal(reuse.working_set[0], good[0])
