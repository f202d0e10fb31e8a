"""`stancelab report` throughput on the library: scenes per second per worker, no validation.

Goal (issue 18, goal 6): at least 5x the throughput of 18 Dec 2026's main branch (the figures
of that run are in bench/README.md; the same command measures both). Two measurements:

- end to end: ``stancelab report <every library scene> --workers 1 --no-cache`` in a fresh
  process, start-up included (one worker: scenes / wall seconds is the per-worker rate);
- steady state: :func:`cli.report.scene_job.run_scene_job` on each library scene in this
  process after one warm-up scene, i.e. what each pool worker does once its imports are done
  (the pool's workers live for the whole batch; no process is started per scene), with and
  without the 3D posture image (MuJoCo's software renderer on a machine without a GPU).

Run: .venv/bin/python bench/bench_report.py
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))


def _library() -> list[str]:
    from scenes import list_library

    return [entry.name for entry in list_library()]


def end_to_end(names: list[str]) -> float:
    """Wall seconds of one `stancelab report` of `names` on one worker (no cache)."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    with tempfile.TemporaryDirectory() as folder:
        start = time.perf_counter()
        subprocess.run([str(Path(sys.executable).parent / "stancelab"), "report", *names,
                        "-o", str(Path(folder) / "report"), "--workers", "1", "--no-cache"],
                       cwd=REPO, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                       check=True, env={**env, "MUJOCO_GL": env.get("MUJOCO_GL", "egl")})
        return time.perf_counter() - start


def steady(names: list[str], *, images: bool) -> float:
    """Mean seconds per scene of run_scene_job in a warm process (after one warm-up)."""
    from cli.report.scene_job import JobSettings, SceneJob, run_scene_job
    from scenes import load_library_scene

    settings = JobSettings(posture_image=images)
    jobs = [SceneJob(n, n, {}, load_library_scene(n), settings) for n in names]
    run_scene_job(jobs[0])
    start = time.perf_counter()
    for job in jobs:
        run_scene_job(job)
    return (time.perf_counter() - start) / len(jobs)


def run() -> dict:
    """Scenes per second per worker: end to end and steady, with and without images."""
    names = _library()
    os.environ.setdefault("MUJOCO_GL", "egl")
    wall = end_to_end(names)
    return {"scenes": len(names), "end_to_end_s": wall,
            "steady_no_image_s": steady(names, images=False),
            "steady_image_s": steady(names, images=True)}


def report(result: dict) -> str:
    """Three lines: the rates in scenes per second per worker."""
    n = result["scenes"]
    return "\n".join([
        "Report throughput on the library (one worker, no validation; scenes/s per worker)",
        f"end to end (start-up included, images on): {n} scenes in {result['end_to_end_s']:.1f} "
        f"s = {n / result['end_to_end_s']:.2f} scenes/s",
        f"steady, images on:  {result['steady_image_s']:.2f} s/scene = "
        f"{1 / result['steady_image_s']:.2f} scenes/s",
        f"steady, images off: {result['steady_no_image_s']:.2f} s/scene = "
        f"{1 / result['steady_no_image_s']:.2f} scenes/s",
    ])


if __name__ == "__main__":
    print(report(run()))
