"""The HMCB's torque-limited cQP on its last active set (DenseActiveSetReuse): KKT-certified
solutions equal the interior-point solve (Clarabel) and the cQP as written (7.16)-(7.21)."""

from __future__ import annotations

import numpy as np
import pytest

from balance.control.clarabel_solver import ClarabelDenseQp, ClarabelOptions
from balance.control.dense_active_set import DenseActiveSetReuse
from balance.control.hmcb_controller import HmcbController, HmcbOptions
from balance.control.hmcb_tasks import HIERARCHIES
from balance.sim.harness import run
from balance.validate import ValidationSettings, prepare_validation
from scenes import load_library_scene

TIGHT = ClarabelOptions(tolerance=1e-10)


def _clarabel(p, q, a, b):
    solver = ClarabelDenseQp(p, q, a, b, options=TIGHT)
    x, _, solved, _ = solver.solve()
    assert solved
    return x, np.array(solver.dual())


def test_certified_solutions_are_the_interior_point_ones():
    """Random strictly convex QPs (8 variables, 24 rows, ~5 active): after observing one
    solution, perturbed problems are either refused or solved to Clarabel's x and z (1e-6);
    small perturbations keep the active set (certified), large ones change it (refused)."""
    rng = np.random.default_rng(7)
    n, m = 8, 24
    root = rng.normal(size=(n, n))
    p = root.T @ root + 0.5 * np.eye(n)
    a = rng.normal(size=(m, n))
    q = rng.normal(size=n) * 4.0
    b = rng.uniform(0.1, 1.0, size=m)
    x0, _ = _clarabel(p, q, a, b)
    reuse = DenseActiveSetReuse()
    reuse.observe(a, b, x0)
    assert 2 <= reuse.working.shape[0] <= 10
    outcomes = {"certified": 0, "refused": 0}
    for size in np.repeat([1e-3, 1e-2, 1.0, 3.0], 10):
        dq = rng.normal(size=n) * size
        db = rng.normal(size=m) * size * 0.1
        reuse.observe(a, b, x0)
        result = reuse.solve(p, q + dq, a, b + db)
        x, z = _clarabel(p, q + dq, a, b + db)
        if result is None:
            outcomes["refused"] += 1
            continue
        outcomes["certified"] += 1
        np.testing.assert_allclose(result[0], x, atol=1e-6)
        np.testing.assert_allclose(result[1], z, atol=1e-6)
        assert np.all(a @ result[0] <= b + db + 1e-6)
    assert outcomes["certified"] >= 20  # every small perturbation
    assert outcomes["refused"] >= 5


def _hmcb(mcb, **options) -> HmcbController:
    return HmcbController(mcb.robot, supports=mcb.supports, interactions=mcb.interactions,
                          com_target=mcb.com_target.copy(),
                          base_rotation_target=mcb.base_rotation_target.copy(),
                          joint_targets=mcb.joint_targets,
                          options=HmcbOptions(gains=mcb.gains, levels=HIERARCHIES["confined"],
                                              **options))


class _Compared:
    """The reduced HMCB, each `every`-th step also solved as written on the same state."""

    def __init__(self, controller: HmcbController, written: HmcbController, every: int):
        self.controller, self.written, self.every = controller, written, every
        self.k = 0
        self.torque_errors: list[float] = []
        self.wrench_errors: list[float] = []
        self.scales: list[float] = []

    def step(self, qpos, qvel):
        out = self.controller.step(qpos, qvel)
        if self.k % self.every == 0:
            ref = self.written.step(qpos, qvel)
            assert ref.qp_solved and out.qp_solved
            self.torque_errors.append(float(np.abs(out.torques - ref.torques).max()))
            self.wrench_errors.append(float(np.abs(out.wrenches - ref.wrenches).max()))
            self.scales.append(float(np.abs(ref.torques).max()))
        self.k += 1
        return out

    def __getattr__(self, name):
        return getattr(self.controller, name)


@pytest.fixture(scope="module")
def ladder_run():
    """0.3 s on the ladder (4 supports, the G1's wrist torques at their limit) under HMCB
    'confined', every 10th step compared with (7.16)-(7.21) as written (Clarabel)."""
    prepared = prepare_validation(load_library_scene("ladder_hands_on_rungs"),
                                  ValidationSettings())
    mcb = prepared.controller
    compared = _Compared(_hmcb(mcb), _hmcb(mcb, formulation="reference"), every=10)
    trajectory = run(prepared.world, compared, duration=0.3, loads=prepared.loads)
    return compared, trajectory, mcb


def test_ladder_steps_are_certified_on_the_held_active_set(ladder_run):
    """The wrist torques bind on (nearly) every step; the held cQP is certified on >= 95 % of
    the steps (no interior point), and every torque stays within tau_max."""
    compared, trajectory, mcb = ladder_run
    qp = compared.controller._qp  # noqa: SLF001 - the solver's counters
    reuse = qp.held_reuse
    steps = trajectory.torques.shape[0]
    assert reuse.attempts >= 0.95 * steps
    assert reuse.certified >= 0.95 * reuse.attempts
    tau_max = mcb.gains.torque_limit_fraction * mcb.robot.torque_limits
    assert np.all(np.abs(trajectory.torques) <= tau_max * (1 + 1e-6))
    assert np.abs(trajectory.torques / tau_max).max() == pytest.approx(1.0, abs=1e-6)


def test_ladder_certified_steps_equal_the_written_cqp(ladder_run):
    """Each compared step's torques equal (7.16)-(7.21)'s (Clarabel, all 58 torque rows) to
    1e-5 of the largest torque, the support wrenches to 1e-3 N (measured: 1.3e-7 relative,
    9e-6 N: the solvers' tolerance)."""
    compared, _, _ = ladder_run
    assert len(compared.torque_errors) == 30
    scale = np.array(compared.scales)
    assert np.all(np.array(compared.torque_errors) <= 1e-5 * scale)
    assert max(compared.wrench_errors) <= 1e-3
