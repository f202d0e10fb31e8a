"""HMCB controller step next to the MCB's on G1 stances (thesis 7.2), alternating runs.

Stances: the library's knees in a confined space (2 feet + 2 knees: 4 supports), its ladder
(2 feet + 2 palms on rungs: 4 supports; the G1's wrist torques bind, so the HMCB's cQP holds
their rows), feet + 2 hands holding a box (2 supports + 2
interaction tasks: 4 task frames), and hand-on-strut (3 supports). Per stance and controller
(MCB; HMCB 'confined' and 'mcb-equivalent') `REPEATS` runs of `DURATION` s, the controllers
alternating; prints the pooled step median (dynamics + QP) [ms], p99, the real-time factor of the
whole loop (controller + MuJoCo + recording, one core: BLAS single-threaded) and the HMCB / MCB
ratio of the step medians of the same alternating runs.
Goal (issue 16): HMCB median within 2x of the MCB's on a 4-contact stance, RTF > 1.
Run: .venv/bin/python bench/bench_hmcb_step.py [REPEATS]  (also the end of
bench_controller_step.py)
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from balance.sim.harness import run  # noqa: E402
from balance.validate import ValidationSettings, prepare_validation  # noqa: E402
from scenes import load_library_scene  # noqa: E402
from scenes.g1_samples import lift_box_scene  # noqa: E402

DURATION = 1.0
REPEATS = 3
VARIANTS = (("mcb", "mcb", None), ("hmcb confined", "hmcb", "confined"),
            ("hmcb mcb-eq", "hmcb", "mcb-equivalent"))


def _run(scene, controller: str, hierarchy: str | None):
    prepared = prepare_validation(scene, ValidationSettings(controller=controller,
                                                            hierarchy=hierarchy))
    return run(prepared.world, prepared.controller, duration=DURATION, loads=prepared.loads)


def print_hmcb_rows(repeats: int = REPEATS) -> None:
    """Print one row per (stance, controller), pooled over `repeats` alternating runs."""
    print(f"\n{'stance':<16}{'controller':<16}{'step med':>10}{'step p99':>10}{'dyn med':>9}"
          f"{'qp med':>9}{'RTF':>7}{'/mcb':>7}")
    for name, scene in (("knees (4)", load_library_scene("knees_confined_space")),
                        ("ladder (4)", load_library_scene("ladder_hands_on_rungs")),
                        ("feet + 2 hands", lift_box_scene()),
                        ("hand on strut", load_library_scene("hand_on_strut"))):
        times: dict[str, list[np.ndarray]] = {v[0]: [] for v in VARIANTS}
        rtf: dict[str, list[float]] = {v[0]: [] for v in VARIANTS}
        for _ in range(repeats):
            for label, controller, hierarchy in VARIANTS:
                trajectory = _run(scene, controller, hierarchy)
                times[label].append(trajectory.step_time * 1e3)
                rtf[label].append(trajectory.duration / trajectory.wall_time)
        base = float(np.median(np.concatenate(times["mcb"])[:, :2].sum(axis=1)))
        for label, *_ in VARIANTS:
            t = np.concatenate(times[label])
            step = t[:, 0] + t[:, 1]
            print(f"{name:<16}{label:<16}{np.median(step):10.3f}{np.percentile(step, 99):10.3f}"
                  f"{np.median(t[:, 0]):9.3f}{np.median(t[:, 1]):9.3f}"
                  f"{np.median(rtf[label]):7.2f}{np.median(step) / base:7.2f}", flush=True)


if __name__ == "__main__":
    print_hmcb_rows(int(sys.argv[1]) if len(sys.argv) > 1 else REPEATS)
