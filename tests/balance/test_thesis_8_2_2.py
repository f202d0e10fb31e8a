"""Thesis 8.2.2 (V10) on the G1: the locked-inertia cQP-MPC in front of a wall, and its reduced
variant.

Feet (6-D rectangles) and both hands (frictionless point contacts) on a wall 30 cm in front; the
CoM set point steps 5 cm forward at t = 1 s; N = 10, T = 50 ms. One 3 s run of the full MPC
(re-solved every 10 ms to keep the test short), shared by the tests.
"""

from __future__ import annotations

import numpy as np
import pytest

from balance.control.locked_inertia_mpc import LockedInertiaMpc, MpcSettings
from balance.control.mpc_setup import ComStep, stance_wrench_rows
from balance.sim.harness import run
from balance.validate import ValidationSettings, prepare_validation
from scenes.g1_samples import hands_on_front_wall_scene

STEP = ComStep((0.05, 0.0, 0.0), 1.0)
SETTINGS = MpcSettings(point_default=6.5, resolve_every=10)
CAPTURE = (0.8, 1.1, 1.3)


def _controller(prepared, *, reduced: bool, settings: MpcSettings = SETTINGS,
                start=None) -> LockedInertiaMpc:
    mpc = prepared.controller
    start = mpc.com_target.copy() if start is None else start
    rows = (stance_wrench_rows(prepared.contacts, prepared.robot.mass, 9.81) if reduced
            else None)
    return LockedInertiaMpc(prepared.robot, supports=mpc.supports, com_target=start,
                            base_rotation_target=mpc.base_rotation_target,
                            joint_targets=mpc.joint_targets, gains=mpc.gains, settings=settings,
                            wrench_set=rows, com_preview=STEP.preview(start))


@pytest.fixture(scope="module")
def wall_run():
    """The 3 s run, every solve's predicted wrenches checked, states captured at CAPTURE."""
    prepared = prepare_validation(hands_on_front_wall_scene(),
                                  ValidationSettings(controller="li-mpc", com_step=STEP))
    start = prepared.controller.com_target.copy()
    controller = _controller(prepared, reduced=False, start=start)
    data = prepared.world.data
    solutions, states = [], {}

    def schedule(t, ctl):
        if ctl.last_solution is not None and (not solutions or
                                              solutions[-1][1] is not ctl.last_solution):
            solutions.append((ctl.kinematics.rotations[:4].copy(), ctl.last_solution))
        for at in CAPTURE:
            if at not in states and t >= at:
                states[at] = (data.qpos.copy(), data.qvel.copy(), t)

    trajectory = run(prepared.world, controller, duration=3.0, schedule=schedule)
    return prepared, start, trajectory, solutions, states


def test_prepared_controller_is_the_locked_inertia_mpc(wall_run) -> None:
    """`validate --controller li-mpc` builds the 8.2 MPC, all four end effectors supports."""
    prepared = wall_run[0]
    assert isinstance(prepared.controller, LockedInertiaMpc)
    assert not prepared.controller.reduced
    assert [s.name for s in prepared.controller.supports] == [
        "left_foot", "right_foot", "left_hand", "right_hand"]


def test_every_predicted_step_satisfies_the_contact_model(wall_run) -> None:
    """(8.25)-(8.26): A_i F_i <= b_i (1e-6 of the row's scale) and the point contacts'
    equalities (|.| < 1e-6) at all N steps of every solve, in each contact's frame."""
    prepared, _, _, solutions, _ = wall_run
    supports = prepared.controller.supports
    assert len(solutions) > 250 and all(sol.solved for _, sol in solutions)
    worst = 0.0
    for rotations, sol in solutions:
        wrenches = sol.step_wrenches.reshape(10, 4, 6)
        for i, support in enumerate(supports):
            r = rotations[i]
            local = np.concatenate([wrenches[:, i, :3] @ r, wrenches[:, i, 3:] @ r], axis=1)
            scale = np.linalg.norm(support.a_local, axis=1) * 100.0 + 1.0
            worst = max(worst, float(((local @ support.a_local.T - support.b) / scale).max()))
            if support.a_eq_local.shape[0]:
                eq = np.abs(local @ support.a_eq_local.T - support.b_eq).max()
                assert eq < 1e-6
    assert worst < 1e-6


def test_motion_anticipates_the_step_by_at_most_one_horizon(wall_run) -> None:
    """The CoM does not move before t = 1 - N T = 0.5 s (< 0.2 mm) but has moved forward by
    1 mm before the step at 1 s: the MPC previews the set point over its 0.5 s horizon."""
    _, start, tr, _, _ = wall_run
    dx = tr.com[:, 0] - tr.com[0, 0]
    assert np.abs(dx[tr.time < 0.5]).max() < 2e-4
    assert dx[np.searchsorted(tr.time, 1.0) - 1] > 1e-3
    assert np.allclose(tr.com_target[tr.time >= 1.0], start + [0.05, 0.0, 0.0])


def test_settles_within_one_and_a_half_seconds(wall_run) -> None:
    """From t = 2.5 s the CoM is within 1 cm of the new set point and slower than 1 cm/s."""
    _, start, tr, _, _ = wall_run
    late = tr.time >= 2.5
    error = np.linalg.norm(tr.com[late] - (start + [0.05, 0.0, 0.0]), axis=1)
    assert error.max() < 0.01
    speed = np.linalg.norm(np.diff(tr.com[late], axis=0), axis=1) / np.diff(tr.time[late])
    assert speed.max() < 0.01
    assert tr.qp_solved.all()


def test_hand_forces_fall_below_their_default(wall_run) -> None:
    """8.2.2: to accelerate the CoM toward the wall the MPC lets go of the hands: their
    commanded normal force falls more than 2 N below the 6.5 N default (15 N on TORO, scaled)
    around the step; it holds the default (0.3 N) before anticipating and is back within 4 N
    of it at the end (3.6 N measured on the wall frictionless as the scene says, mu 0, condim
    1; with the world builder's former hidden mu = 1 it was within 3 N)."""
    _, _, tr, _, _ = wall_run
    hands = np.linalg.norm(tr.commanded[:, 2:, :3], axis=2)
    around = (tr.time > 0.5) & (tr.time < 1.5)
    assert hands[around].min(axis=0).max() < 6.5 - 2.0
    assert np.abs(hands[tr.time < 0.4] - 6.5).max() < 0.3
    assert np.abs(hands[-1] - 6.5).max() < 4.0


def test_reduced_variant_gives_the_same_first_step_wrench(wall_run) -> None:
    """The P(A, b)-reduced MPC's F[0] on the same state equals the full MPC's within 5 % (of
    |F[0]|), before, just after and during the step."""
    prepared, start, _, _, states = wall_run
    for qpos, qvel, t in states.values():
        results = []
        for reduced in (False, True):
            ctl = _controller(prepared, reduced=reduced, start=start)
            ctl.time = t
            ctl.step(qpos, qvel)
            assert ctl.last_solution.solved
            results.append(ctl.last_solution.first_wrenches)
        full, red = results
        assert np.linalg.norm(red - full) < 0.05 * np.linalg.norm(full)
    assert len(states) == len(CAPTURE)


def test_first_step_resolve_against_the_plan_is_the_reduced_solution(wall_run) -> None:
    """With the later resultants held at the reduced MPC's own optimum, the first-step problem
    (the 1 kHz re-solve between 50 ms MPC solves) returns the same F[0] (within 1e-4 of |F[0]|)
    on the same state: fixing variables at their optimum keeps the others' optimum."""
    from balance.control.cqp_mpc import CqpMpcSolver
    from balance.control.locked_inertia_mpc import solver_options

    prepared, start, _, _, states = wall_run
    qpos, qvel, t = states[CAPTURE[1]]
    ctl = _controller(prepared, reduced=True, start=start)
    ctl.time = t
    ctl.step(qpos, qvel)
    reduced = ctl.last_solution
    problem = ctl.build_problem(plan=reduced.resultants[1:])
    assert problem.layout == "first-step" and problem.n_variables == 14
    first = CqpMpcSolver(problem, solver_options(SETTINGS)).solve(problem)
    assert first.solved
    scale = np.linalg.norm(reduced.first_wrenches)
    assert np.linalg.norm(first.first_wrenches - reduced.first_wrenches) < 1e-4 * scale


def test_closed_form_first_step_problem_is_the_prediction_built_one(wall_run) -> None:
    """The 1 kHz first-step problem built in closed form (:class:`FirstStepQp`) is the one built
    from the prediction (8.22) (:func:`build_first_step_problem`) on every captured state, with
    the plan perturbed away from the optimum: P, q (to 1e-9 of their scale), the same rows, the
    same predicted states, and the same solved F[0] to the solver's tolerance (1e-6 of |F[0]|);
    the controller's :class:`FirstStepSolver` certifies the repeated problem on Clarabel's active
    set (0 iterations) with the same F[0] (1e-5 of |F[0]|: Clarabel's 1e-8 gap leaves ~1e-4 N,
    the KKT solve is exact)."""
    from balance.control.cqp_mpc import CqpMpcSolver
    from balance.control.first_step_solver import FirstStepSolver
    from balance.control.locked_inertia_mpc import solver_options

    prepared, start, _, _, states = wall_run
    rng = np.random.default_rng(17)
    for qpos, qvel, t in states.values():
        ctl = _controller(prepared, reduced=True, start=start)
        ctl.time = t
        ctl.step(qpos, qvel)
        plan = ctl.last_solution.resultants[1:] * (1.0 + 0.05 * rng.standard_normal((9, 6)))
        fast, old = (ctl.build_problem(plan=plan, closed_form=c) for c in (True, False))
        assert fast.layout == old.layout == "first-step"
        np.testing.assert_allclose(fast.p, old.p, rtol=0, atol=1e-9 * np.abs(old.p).max())
        np.testing.assert_allclose(fast.q, old.q, rtol=0, atol=1e-9 * np.abs(old.q).max())
        np.testing.assert_allclose(fast.a, old.a, atol=1e-12)
        np.testing.assert_allclose(fast.b, old.b, atol=1e-9)
        assert np.array_equal(fast.a_mask, old.a_mask) and fast.row_labels == old.row_labels
        wrenches = []
        for problem in (fast, old):
            solution = CqpMpcSolver(problem, solver_options(SETTINGS)).solve(problem)
            assert solution.solved
            wrenches.append(solution)
        scale = np.linalg.norm(wrenches[1].first_wrenches)
        assert np.linalg.norm(wrenches[0].first_wrenches
                              - wrenches[1].first_wrenches) < 1e-6 * scale
        np.testing.assert_allclose(wrenches[0].states, wrenches[1].states, atol=1e-9)
        np.testing.assert_allclose(wrenches[0].resultants, wrenches[1].resultants, atol=1e-6)
        # the controller's solver: Clarabel once, then the KKT system on its active set
        active = FirstStepSolver(fast, solver_options(SETTINGS))
        for _ in range(2):
            solution = active.solve(fast)
            assert solution.solved
            assert np.linalg.norm(solution.first_wrenches
                                  - wrenches[1].first_wrenches) < 1e-5 * scale
        assert (active.certified, active.attempts, solution.iterations) == (1, 1, 0)
