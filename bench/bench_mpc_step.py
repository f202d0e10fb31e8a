"""The locked-inertia cQP-MPC (thesis 8.2) on the G1 in front of a wall: full vs P(A, b)-reduced.

Stance: feet (6-D) and both hands (point contacts) on a wall 30 cm in front
(``hands_on_front_wall_scene``), the CoM set point 5 cm forward at t = 1 s, N = 10, T = 50 ms.

1. First-step solve, side by side: states captured every 0.1 s from 0.5 to 1.5 s of a run of the
   full MPC; on each, both variants build their cQP-MPC and solve it (each on its own Clarabel
   solver with the controller's settings, warmed on the first state), `REPEATS` times,
   alternating; prints the medians of build and solve [ms], the ratios full / reduced of the
   solve and of build + solve, the variables and rows, and the largest
   |F_red[0] - F_full[0]| / |F_full[0]| over the states; then the first-step re-solve against
   the reduced MPC's plan (the 1 kHz part of ``first_step_between``).
2. The control step in the 1 kHz loop (:func:`step_rows`): the reduced MPC re-solved every 1 ms,
   and re-solved every 50 ms with the first-step distribution re-solved every 1 ms against its
   plan (``first_step_between``), next to the MCB (its default, reduced cQP) on the same stance,
   `DURATION` s each; median and p99 of the controller step (dynamics + QP) [ms] and the
   real-time factor of the loop.
   bench/bench_controller_step.py prints these rows after its own table.
BLAS runs single-threaded, as in the harness.
Run: .venv/bin/python bench/bench_mpc_step.py [REPEATS]
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from balance.control.cqp_mpc import CqpMpcSolver  # noqa: E402
from balance.control.locked_inertia_mpc import (  # noqa: E402
    LockedInertiaMpc,
    MpcSettings,
    solver_options,
)
from balance.control.mpc_setup import ComStep, stance_wrench_rows  # noqa: E402
from balance.sim.blas_threads import single_threaded_blas  # noqa: E402
from balance.sim.harness import run  # noqa: E402
from balance.validate import ValidationSettings, prepare_validation  # noqa: E402
from scenes.g1_samples import hands_on_front_wall_scene  # noqa: E402

REPEATS = 5
DURATION = 1.0
STEP = ComStep((0.05, 0.0, 0.0), 1.0)


def _controller(prepared, start, *, reduced: bool, every: int = 1,
                between: bool = False) -> LockedInertiaMpc:
    mcb = prepared.controller
    rows = stance_wrench_rows(prepared.contacts, prepared.robot.mass, 9.81) if reduced else None
    settings = MpcSettings(resolve_every=every, first_step_between=between)
    return LockedInertiaMpc(prepared.robot, supports=mcb.supports, com_target=start,
                            base_rotation_target=mcb.base_rotation_target,
                            joint_targets=mcb.joint_targets, gains=mcb.gains,
                            settings=settings, wrench_set=rows, com_preview=STEP.preview(start))


def _states(prepared, start) -> list[tuple[np.ndarray, np.ndarray, float]]:
    controller = _controller(prepared, start, reduced=False, every=10)
    data, states = prepared.world.data, []

    def schedule(t, _ctl):
        if t >= 0.5 + 0.1 * len(states) - 1e-9:
            states.append((data.qpos.copy(), data.qvel.copy(), t))

    run(prepared.world, controller, duration=1.55, schedule=schedule)
    return states


def first_step_table(repeats: int = REPEATS) -> None:
    """Print the side-by-side first-step solve of the full and the reduced MPC."""
    prepared = prepare_validation(hands_on_front_wall_scene(), ValidationSettings())
    start = prepared.controller.com_target.copy()
    states = _states(prepared, start)
    variants = {"full": _controller(prepared, start, reduced=False),
                "reduced": _controller(prepared, start, reduced=True)}
    timings = {name: ([], []) for name in variants}
    shapes, first, solvers = {}, {}, {}
    worst = 0.0
    with single_threaded_blas():
        for qpos, qvel, t in states:
            for _ in range(repeats):
                for name, ctl in variants.items():
                    ctl.time = t
                    ctl.step(qpos, qvel)  # kinematics at the state (and one solve)
                    t0 = time.perf_counter()
                    problem = ctl.build_problem()
                    t1 = time.perf_counter()
                    if name not in solvers:
                        solvers[name] = CqpMpcSolver(problem, solver_options(ctl.settings))
                    solver = solvers[name]
                    solution = solver.solve(problem)
                    t2 = time.perf_counter()
                    timings[name][0].append(t1 - t0)
                    timings[name][1].append(t2 - t1)
                    shapes[name] = (problem.n_variables, problem.a.shape[0])
                    first[name] = solution.first_wrenches
            worst = max(worst, float(np.linalg.norm(first["reduced"] - first["full"])
                                     / np.linalg.norm(first["full"])))
    print(f"{'variant':<10}{'vars':>6}{'rows':>6}{'build med':>11}{'solve med':>11}"
          f"{'total':>9}{'full/this solve':>17}{'full/this total':>17}")
    total = {n: float(np.median(np.add(*timings[n]))) * 1e3 for n in variants}
    solves = {n: float(np.median(timings[n][1])) * 1e3 for n in variants}
    for name in variants:
        build = float(np.median(timings[name][0])) * 1e3
        print(f"{name:<10}{shapes[name][0]:>6}{shapes[name][1]:>6}{build:11.3f}"
              f"{solves[name]:11.3f}{total[name]:9.3f}{solves['full'] / solves[name]:17.2f}"
              f"{total['full'] / total[name]:17.2f}")
    print(f"first-step wrench, reduced vs full over {len(states)} states: max relative "
          f"difference {100 * worst:.2f} %")
    ctl = variants["reduced"]
    plan = ctl.last_solution.resultants[1:]
    times = []
    with single_threaded_blas():
        solver = None
        for _ in range(repeats * len(states)):
            t0 = time.perf_counter()
            problem = ctl.build_problem(plan=plan)
            solver = solver or CqpMpcSolver(problem, solver_options(ctl.settings))
            solver.solve(problem)
            times.append(time.perf_counter() - t0)
    print(f"first-step re-solve against the plan ({problem.n_variables} variables, "
          f"{problem.a.shape[0]} rows): build + solve median {np.median(times) * 1e3:.3f} ms")


def step_rows(duration: float = DURATION) -> list[str]:
    """Return table rows: MCB and reduced-MPC controller step in the 1 kHz loop (same stance)."""
    rows = []
    for label, every, between in (("mcb", 0, False), ("li-mpc-reduced", 1, False),
                                  ("reduced 50ms+1ms", 50, True)):
        prepared = prepare_validation(hands_on_front_wall_scene(), ValidationSettings())
        controller = prepared.controller
        if label != "mcb":
            controller = _controller(prepared, controller.com_target.copy(), reduced=True,
                                     every=every, between=between)
            controller.time = 0.5  # the run covers the anticipation and the step
        trajectory = run(prepared.world, controller, duration=duration)
        step = (trajectory.step_time[:, 0] + trajectory.step_time[:, 1]) * 1e3
        rows.append(f"{'front wall (4)':<16}{label:<18}{np.median(step):10.3f}"
                    f"{np.percentile(step, 99):10.3f}"
                    f"{trajectory.duration / trajectory.wall_time:7.2f}")
    return rows


def print_step_rows(duration: float = DURATION) -> None:
    """Print :func:`step_rows` under a header."""
    print(f"{'stance':<16}{'controller':<18}{'step med':>10}{'step p99':>10}{'RTF':>7}")
    for row in step_rows(duration):
        print(row, flush=True)


if __name__ == "__main__":
    first_step_table(int(sys.argv[1]) if len(sys.argv) > 1 else REPEATS)
    print_step_rows()
