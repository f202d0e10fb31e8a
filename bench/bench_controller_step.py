"""MCB controller step on the G1: dynamics, QP and simulation time per 1 kHz step.

Stances: flat double support (2 supports), hand on a wall (2 feet + hand: 3 supports), holding
a box (2 supports + 2 interaction hands: 4 task frames), the library's ladder (2 feet + 2 palms
on rungs: 4 supports). Each runs `DURATION` s of simulated
time, on the same machine in the same run, with

* ``clarabel``: the default, the reduced cQP (equalities substituted, torque rows screened) on
  Clarabel with the controller's fast settings, each step first solved on the last step's
  active set and kept when KKT certifies it (``ActiveSetReuse``);
* ``clarabel-ipm``: the same without the active-set reuse (every step by interior point);
* ``clarabel-ref``: the reference formulation (`build_wrench_qp`: world axes, +- equality pairs,
  all 2 n torque rows) on Clarabel's robust settings, the controller before this change;
* ``osqp``: the reduced cQP on the optional OSQP adapter (warm-started ADMM, 1e-6);
* ``mcb+``: the default with MCB+'s tracking on (thesis 6.3; on a static stance its feedforward
  is zero and skipped: the same step as ``clarabel``'s, side by side);

and prints the median and p99 of each part [ms] (``qp`` = assembly + update + solve), the
minimum step (the least-disturbed one on a shared machine), the real-time factor of the whole
loop (controller + MuJoCo + recording), and how far each variant's wrenches are from the
reference's on the first step (max abs difference [N, N·m]); ``cert`` is the share of steps
whose solution the active-set reuse certified.

Each (stance, variant) runs `REPEATS` times, the variants of a stance alternating, and the
statistics pool the steps of all its runs; ``runs`` gives the range of the per-run step medians
(on a shared VM the machine's speed drifts over seconds: one run alone can land in a slow
window); ``/ref`` is the step median over the reference formulation's in the same alternating
runs, which changes far less with the machine's speed than either does.
Goal: controller step (dynamics + QP) median < 0.5 ms; simulation faster than real time.
Then MCB against MCB+ on the thesis's 20 s CoM sinusoid (6.3.3: 6 cm along y at 1/3 Hz, 5/10/5 s
envelope; the library scene motion-com-sinusoid, its motion timeline as the schedule) on the
feet: step median and p99 [ms] and the real-time factor of the whole loop by
wall time and by CPU time on one core (BLAS single-threaded, as every run here). After the
table, the reduced locked-inertia MPC's step next to the MCB's on the V10 wall stance
(``bench_mpc_step.step_rows``), then the HMCB's next to the MCB's (``bench_hmcb_step``).
Run: .venv/bin/python bench/bench_controller_step.py [REPEATS]
"""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from balance.sim.harness import run  # noqa: E402
from balance.validate import ValidationSettings, prepare_validation  # noqa: E402
from scenes import load_library_scene  # noqa: E402
from scenes.g1_samples import (  # noqa: E402
    flat_feet_scene,
    hand_on_wall_scene,
    lift_box_scene,
)

DURATION = 1.0
REPEATS = 3
VARIANTS = (("clarabel-ref", "clarabel", "reference", False, False),
            ("clarabel", "clarabel", "reduced", True, False),
            ("clarabel-ipm", "clarabel", "reduced", False, False),
            ("osqp", "osqp", "reduced", False, False),
            ("mcb+", "clarabel", "reduced", True, True))


def _run(scene, solver: str, formulation: str, reuse: bool, tracking: bool):  # noqa: FBT001
    prepared = prepare_validation(scene, ValidationSettings())
    controller = prepared.controller.with_options(dataclasses.replace(
        prepared.controller.options, qp_solver=solver, formulation=formulation,
        active_set_reuse=reuse, tracking=tracking))
    first = controller.step(prepared.world.data.qpos, prepared.world.data.qvel)
    controller._solver = None  # noqa: SLF001 - rebuild inside the timed run
    trajectory = run(prepared.world, controller, duration=DURATION)
    reuse = getattr(controller._solver, "reuse", None)  # noqa: SLF001
    certified = reuse.certified / max(reuse.attempts, 1) if reuse is not None else np.nan
    return trajectory, first.wrenches, certified


def main(repeats: int = REPEATS) -> None:
    """Print one table row per (stance, variant), pooled over `repeats` alternating runs."""
    header = (f"{'stance':<16}{'variant':<14}{'dyn med':>9}{'qp med':>9}{'step med':>10}"
              f"{'step p99':>10}{'step min':>10}{'sim med':>9}{'RTF':>7}{'runs':>13}"
              f"{'/ref':>7}{'|dF| vs ref':>13}{'cert':>6}")
    print(header)
    for name, scene in (("2 feet", flat_feet_scene(0.0)), ("feet + hand", hand_on_wall_scene()),
                        ("feet + 2 hands", lift_box_scene()),
                        ("ladder (4)", load_library_scene("ladder_hands_on_rungs"))):
        times: dict[str, list[np.ndarray]] = {v[0]: [] for v in VARIANTS}
        rtf: dict[str, list[float]] = {v[0]: [] for v in VARIANTS}
        first: dict[str, np.ndarray] = {}
        certified: dict[str, list[float]] = {v[0]: [] for v in VARIANTS}
        for _ in range(repeats):
            for label, *variant in VARIANTS:
                trajectory, wrenches, share = _run(scene, *variant)
                certified[label].append(share)
                times[label].append(trajectory.step_time * 1e3)
                rtf[label].append(trajectory.duration / trajectory.wall_time)
                first.setdefault(label, wrenches)
        reference = first[VARIANTS[0][0]]
        ref_times = np.concatenate(times[VARIANTS[0][0]])
        ref_step = float(np.median(ref_times[:, 0] + ref_times[:, 1]))
        for label, *_ in VARIANTS:
            t = np.concatenate(times[label])
            step = t[:, 0] + t[:, 1]
            runs = [float(np.median(r[:, 0] + r[:, 1])) for r in times[label]]
            diff = float(np.abs(first[label] - reference).max())
            print(f"{name:<16}{label:<14}{np.median(t[:, 0]):9.3f}{np.median(t[:, 1]):9.3f}"
                  f"{np.median(step):10.3f}{np.percentile(step, 99):10.3f}{step.min():10.3f}"
                  f"{np.median(t[:, 2]):9.3f}{np.median(rtf[label]):7.2f}"
                  f"{min(runs):7.3f}-{max(runs):.3f}{np.median(step) / ref_step:7.3f}"
                  f"{diff:13.3g}{_percent(certified[label]):>6}", flush=True)


def motion_rows(repeats: int = 1) -> None:
    """Print MCB and MCB+ on the 20 s CoM sinusoid of 6.3.3: step median and p99 [ms], the
    real-time factor by wall time and by the process's CPU time (one core: BLAS runs
    single-threaded in the loop), and the largest horizontal CoM error."""
    import time

    from scenes import load_library_scene

    print(f"{'motion':<24}{'controller':<12}{'step med':>9}{'step p99':>9}{'RTF wall':>9}"
          f"{'RTF cpu':>9}{'CoM err max':>13}")
    rows: dict[str, list] = {"mcb": [], "mcb+": []}
    cpu: dict[str, list[float]] = {"mcb": [], "mcb+": []}
    for _ in range(repeats):
        for name in rows:
            # the library's 6.3.3 scene: its motion timeline is the schedule validate runs
            prepared = prepare_validation(load_library_scene("motion_com_sinusoid"),
                                          ValidationSettings(controller=name, duration=20.0))
            ctl = prepared.controller
            start = time.process_time()
            rows[name].append(run(prepared.world, ctl, duration=20.0,
                                  schedule=prepared.schedule))
            cpu[name].append(20.0 / (time.process_time() - start))
    for name, runs in rows.items():
        step = np.concatenate([(r.step_time[:, 0] + r.step_time[:, 1]) * 1e3 for r in runs])
        rtf = np.median([r.duration / r.wall_time for r in runs])
        error = max(float(np.linalg.norm((r.com - r.com_target)[:, :2], axis=1).max())
                    for r in runs)
        print(f"{'CoM sinusoid 6 cm, 20 s':<24}{name:<12}{np.median(step):9.3f}"
              f"{np.percentile(step, 99):9.3f}{rtf:9.2f}{np.median(cpu[name]):9.2f}"
              f"{100 * error:10.2f} cm", flush=True)


def _percent(shares: list[float]) -> str:
    """The mean share of certified steps, as a percentage ('-' without the reuse)."""
    share = float(np.mean(shares))
    return "-" if np.isnan(share) else f"{100 * share:.0f}%"


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else REPEATS)
    motion_rows()
    from bench_mpc_step import print_step_rows  # the 8.2 MPCs next to the MCB, same run

    print_step_rows()
    from bench_hmcb_step import print_hmcb_rows  # the HMCB (7.2) next to the MCB, same run

    print_hmcb_rows()
