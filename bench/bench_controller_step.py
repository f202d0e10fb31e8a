"""MCB controller step on the G1: dynamics, QP and simulation time per 1 kHz step.

Stances: flat double support (2 supports), hand on a wall (2 feet + hand: 3 supports), holding
a box (2 supports + 2 interaction hands: 4 task frames). Each runs `DURATION` s of simulated
time with the default Clarabel QP and with the optional OSQP adapter, on the same machine in the
same run, and prints the median and p99 of each part [ms], the real-time factor, and how far
OSQP's wrenches are from Clarabel's on the first step (max abs difference [N, N·m]).
Goal: controller step (dynamics + QP) median < 0.5 ms; simulation faster than real time.
Run: .venv/bin/python bench/bench_controller_step.py
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from balance.sim.harness import run  # noqa: E402
from balance.validate import ValidationSettings, prepare_validation  # noqa: E402
from tests.balance.g1_scenes import (  # noqa: E402
    flat_feet_scene,
    hand_on_wall_scene,
    lift_box_scene,
)

DURATION = 1.0


def _run(scene, solver: str):
    prepared = prepare_validation(scene, ValidationSettings())
    prepared.controller.qp_solver = solver
    first = prepared.controller.step(prepared.world.data.qpos, prepared.world.data.qvel)
    prepared.controller._solver = None  # noqa: SLF001 - rebuild inside the timed run
    trajectory = run(prepared.world, prepared.controller, duration=DURATION)
    return trajectory, first.wrenches


def main() -> None:
    """Print one table row per (stance, solver)."""
    header = (f"{'stance':<16}{'solver':<10}{'dyn med':>9}{'qp med':>9}{'step med':>10}"
              f"{'step p99':>10}{'sim med':>9}{'RTF':>7}{'|dF| vs clarabel':>18}")
    print(header)
    for name, scene in (("2 feet", flat_feet_scene(0.0)), ("feet + hand", hand_on_wall_scene()),
                        ("feet + 2 hands", lift_box_scene())):
        reference = None
        for solver in ("clarabel", "osqp"):
            trajectory, wrenches = _run(scene, solver)
            t = trajectory.step_time * 1e3
            step = t[:, 0] + t[:, 1]
            if reference is None:
                reference = wrenches
            diff = float(np.abs(wrenches - reference).max())
            print(f"{name:<16}{solver:<10}{np.median(t[:, 0]):9.3f}{np.median(t[:, 1]):9.3f}"
                  f"{np.median(step):10.3f}{np.percentile(step, 99):10.3f}"
                  f"{np.median(t[:, 2]):9.3f}{trajectory.duration / trajectory.wall_time:7.2f}"
                  f"{diff:18.3g}")


if __name__ == "__main__":
    main()
