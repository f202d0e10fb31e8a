"""The static polygon on every library scene and on held-out random stances, against pypoman.

Goal (issue 18, goal 2): ``ray_shooting`` (the default method, whatever path it takes: a closed
form on flat ground, else the span-LP walk) at most 0.1x pypoman's Bretl-Lall on the same
lifted LP, on every library scene and on held-out seeded random stances of 1-8 contacts
(rectangles with fmin > 0 and fmax, points, polygons; tilted, non-coplanar:
``bench_pipeline.random_stance``, seeds 1000 + 10 n + k, never used while tuning), including
several 2- and 3-contact ones. Times: the minimum over rounds, ours and pypoman alternating,
fast calls in bursts of up to 20 (as ``bench_support_polygon``). Accuracy: Hausdorff distance
[m] between the two polygons (pypoman stops at its own looser tolerance).

Run: .venv/bin/python bench/bench_polygon_stances.py
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from bench import peers  # noqa: E402
from bench.bench_pipeline import random_stance  # noqa: E402
from bench.bench_support_polygon import hausdorff, pypoman_polygon  # noqa: E402
from bench.goals import goal_line  # noqa: E402
from feasibility.exceptions import StancelabError  # noqa: E402
from feasibility.support_polygon import ray_shooting  # noqa: E402

GOAL = 0.1
HELD_OUT = {1: 1, 2: 4, 3: 4, 4: 2, 5: 1, 6: 1, 7: 1, 8: 1}  # contacts: how many stances


def _inputs():
    from scenes import list_library, load_library_scene, scene_to_stance

    for entry in list_library():
        yield entry.name, scene_to_stance(load_library_scene(entry.name))
    for n, count in HELD_OUT.items():
        for k in range(count):
            yield f"held-out {n} contacts #{k}", random_stance(1000 + 10 * n + k, n)


def _timed(fn, best: float) -> float:
    burst = 1 if best == np.inf else max(1, min(20, int(0.02 / best)))
    for _ in range(burst):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


def run(*, rounds: int = 7) -> tuple[list[dict], str]:
    """One row per stance: ours and pypoman [s], the path ours took, vertices, Hausdorff."""
    projection, skip = peers.pypoman_projection()
    rows = []
    for label, stance in _inputs():
        row: dict = {"input": label, "contacts": len(stance.contacts)}
        try:
            polygon = ray_shooting.compute(stance)
        except StancelabError as exc:
            row["error"] = f"{type(exc).__name__}: {exc}"
            rows.append(row)
            continue
        row["path"], row["vertices"] = polygon.extras.get("path"), len(polygon.vertices)
        if polygon.empty or projection is None:
            ours = np.inf
            for _ in range(rounds):
                ours = _timed(lambda s=stance: ray_shooting.compute(s), ours)
            row["ours"] = ours
            rows.append(row)
            continue
        ours = peer = np.inf
        for _ in range(rounds):
            ours = _timed(lambda s=stance: ray_shooting.compute(s), ours)
            peer = _timed(lambda s=stance: pypoman_polygon(projection, s), peer)
        row.update(ours=ours, pypoman=peer, hausdorff=hausdorff(
            polygon.vertices, pypoman_polygon(projection, stance)))
        rows.append(row)
    return rows, skip


def report(rows: list[dict], skip: str) -> str:
    """The table [ms] with ratio ours / pypoman."""
    lines = ["Static polygon on the library and held-out stances (min over rounds, ms; ratio = "
             "ray_shooting / pypoman bretl)", *([skip] if skip else []),
             f"{'input':28s} {'n':>2s} {'path':>11s} {'ours':>7s} {'pypoman':>8s} {'ratio':>6s} "
             f"{'verts':>5s} {'Hausdorff':>9s}"]
    for r in rows:
        if "error" in r:
            lines.append(f"{r['input']:28s} {r['contacts']:2d} ERROR {r['error']}")
            continue
        if "pypoman" not in r:
            lines.append(f"{r['input']:28s} {r['contacts']:2d} {r['path']:>11s} "
                         f"{1e3 * r['ours']:7.3f}  (empty or no peer)")
            continue
        lines.append(f"{r['input']:28s} {r['contacts']:2d} {r['path']:>11s} "
                     f"{1e3 * r['ours']:7.3f} {1e3 * r['pypoman']:8.3f} "
                     f"{r['ours'] / r['pypoman']:6.3f} {r['vertices']:5d} {r['hausdorff']:9.1e}")
    return "\n".join(lines)


def goal_lines(rows: list[dict]) -> list[str]:
    """Goal 2 over every stance with a polygon, MET / MISSED."""
    timed = [r for r in rows if "pypoman" in r]
    if not timed:
        return ["goal polygon on library and held-out stances: not measured (pypoman missing)"]
    ratios = [r["ours"] / r["pypoman"] for r in timed]
    worst = timed[int(np.argmax(ratios))]
    small = [x for r, x in zip(timed, ratios, strict=True) if r["contacts"] <= 3]
    met = sum(x <= GOAL for x in ratios)
    return [goal_line(f"polygon <= {GOAL}x pypoman on every library and held-out stance: "
                      f"{met} of {len(ratios)} met, worst {max(ratios):.3f} ({worst['input']}), "
                      f"1-3 contacts worst {max(small):.3f}, median "
                      f"{float(np.median(ratios)):.3f}", met=met == len(ratios))]


if __name__ == "__main__":
    table, note = run()
    print(report(table, note), *goal_lines(table), sep="\n")
