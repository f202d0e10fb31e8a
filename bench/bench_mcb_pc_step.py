"""MCB-PC's step against the MCB's on the G1, on the same moving platform, in the same run.

Flat double support, the left foot on a position-servoed platform (4 cm up and down in 1.5 s,
twice): `validate`'s ``mcb`` and ``mcb-pc`` (the thesis's tanks 3, 0.2, 5 J, the polygon guard
on), alternating, `REPEATS` runs of `DURATION` s each. Prints each one's median and p99
controller step (dynamics + QP; MCB-PC's power split, tanks and guard are counted in its
dynamics) [ms] and the loop's real-time factor.
Run: .venv/bin/python bench/bench_mcb_pc_step.py [REPEATS]
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from balance.sim.harness import run  # noqa: E402
from balance.validate import ValidationSettings, prepare_validation  # noqa: E402
from scenes.g1_samples import flat_feet_scene  # noqa: E402
from scenes.ground_block import MovingGround  # noqa: E402

DURATION = 3.5
REPEATS = 3
PLATFORM = MovingGround("left_foot", 0.04, 1.5)


def main(repeats: int = REPEATS) -> None:
    steps: dict[str, list[np.ndarray]] = {"mcb": [], "mcb-pc": []}
    factors: dict[str, list[float]] = {"mcb": [], "mcb-pc": []}
    for _ in range(repeats):
        for name in steps:
            prepared = prepare_validation(flat_feet_scene(0.02), ValidationSettings(
                controller=name, ground=(PLATFORM,)))
            trajectory = run(prepared.world, prepared.controller, duration=DURATION)
            steps[name].append(trajectory.step_time[:, 0] + trajectory.step_time[:, 1])
            factors[name].append(trajectory.duration / trajectory.wall_time)
    for name, values in steps.items():
        pooled = np.concatenate(values) * 1e3
        print(f"{name:7s} step median {np.median(pooled):.3f} ms, p99 "
              f"{np.percentile(pooled, 99):.3f} ms, real-time factor "
              f"{min(factors[name]):.2f}-{max(factors[name]):.2f}")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else REPEATS)
