"""A 20 s motion in `validate`: real-time factor on one core (issue 14: "faster than real time").

Runs the library's ``motion-com-sinusoid`` (thesis 6.3.3: both feet, the CoM set point a 1/3 Hz
sinusoid along y, amplitude 0 -> 6 cm -> 0 over 5/10/5 s) and ``motion-kneel`` (7.3.2 E3, 9 s:
four contact transitions) through :func:`balance.validate.validate_scene`, BLAS on one thread
(the harness's default), and prints per scene: simulated time, wall time, the process's CPU
time, the real-time factors simulated / wall and simulated / CPU (the latter is what one core
gives when the machine is shared: the wall clock then counts other processes' time), the
controller step median and p99 [ms], and the schedule's share (set points and the Fig. 6.19
scheduler, timed separately per step).
Goal: real-time factor > 1 on one core for the 20 s motion.
Run: .venv/bin/python bench/bench_motion.py
"""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from balance.motion_run import MotionSchedule  # noqa: E402
from balance.validate import validate_scene  # noqa: E402
from scenes import load_library_scene  # noqa: E402

SCENES = ("motion-com-sinusoid", "motion-kneel")


def _timed_schedule() -> list[float]:
    """Wrap MotionSchedule.__call__ to record its wall time per call; return the list."""
    spent: list[float] = []
    original = MotionSchedule.__call__

    def timed(self, t, controller):
        start = time.perf_counter()
        original(self, t, controller)
        spent.append(time.perf_counter() - start)

    MotionSchedule.__call__ = timed  # type: ignore[method-assign]
    return spent


def main() -> None:
    """Print one row per scene (see the module docstring)."""
    spent = _timed_schedule()
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print(f"{'scene':24} {'sim s':>6} {'wall s':>7} {'cpu s':>6} {'RTF wall':>8} "
          f"{'RTF cpu':>7} {'step ms':>7} {'p99 ms':>7} {'sched ms':>8}")
    for name in SCENES:
        scene = load_library_scene(name)
        spent.clear()
        wall0, cpu0 = time.perf_counter(), time.process_time()
        report = validate_scene(scene)
        wall, cpu = time.perf_counter() - wall0, time.process_time() - cpu0
        m = report.metrics
        simulated = report.trajectory.duration
        print(f"{name:24} {simulated:6.1f} {wall:7.1f} {cpu:6.1f} {simulated / wall:8.2f} "
              f"{simulated / cpu:7.2f} {m.controller_step_ms['median']:7.3f} "
              f"{m.controller_step_ms['p99']:7.3f} "
              f"{1e3 * sum(spent) / max(len(spent), 1):8.3f}   ({report.outcome.value})")


if __name__ == "__main__":
    main()
