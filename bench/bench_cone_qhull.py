"""V->H of 4-8 contact wrench cones: ours (v_to_h, our double description) against qhull.

Inputs: the cones (fmin = 0, no fmax) of the seeded random 4-8 contact stances of
bench_pipeline (rectangles, points, polygons; tilted, non-coplanar), generators scaled as in
wrench_set.wrench_coordinates. The peer is scipy's ConvexHull (qhull) of the slice of the
generators by s . u = 1 (s the mean unit generator), in coordinates of the hyperplane; a facet
of that 5-D polytope is a facet of the cone. qhull triangulates, so its facet count is the
number of distinct facet hyperplanes (rounded to 1e-9). Times: the minimum over rounds,
alternating. Goal (issue 18, goal 4): ours <= 1x qhull. Run: .venv/bin/python
bench/bench_cone_qhull.py
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np
from scipy.spatial import ConvexHull

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from bench.bench_pipeline import random_stance  # noqa: E402
from bench.goals import goal_line  # noqa: E402
from feasibility.polyhedra import VPolyhedron, v_to_h  # noqa: E402
from feasibility.spatial import ReferenceFrame  # noqa: E402
from feasibility.stance.wrench_set import wrench_coordinates  # noqa: E402

GOAL = 1.0


def cone_rays(n: int) -> np.ndarray:
    """The scaled generators of the cone of random stance n (no force limits), unit rows."""
    stance = random_stance(n, n, limits=False)
    m = wrench_coordinates(stance).matrix
    rays = np.vstack([c.wrench_cone(ReferenceFrame.WORLD).v.rays @ m.T for c in stance.contacts])
    return rays / np.linalg.norm(rays, axis=1, keepdims=True)


def qhull_facets(rays: np.ndarray) -> int:
    """Facets of cone(rays) by qhull on its slice s . u = 1; the number of distinct hyperplanes."""
    s = rays.mean(axis=0)
    s /= np.linalg.norm(s)
    basis = np.linalg.svd(np.eye(6) - np.outer(s, s))[0][:, :5]  # s-perpendicular plane
    points = (rays / (rays @ s)[:, None]) @ basis
    hull = ConvexHull(points)
    return int(np.unique(np.round(hull.equations, 9), axis=0).shape[0])


def run(*, rounds: int = 5) -> list[dict]:
    """One row per stance: times [ms] of ours and of qhull, and the facet counts."""
    rows = []
    for n in range(4, 9):
        rays = cone_rays(n)
        cone = VPolyhedron(np.zeros((1, 6)), rays)
        best = {"ours": np.inf, "qhull": np.inf}
        counts = {}
        for _ in range(rounds):
            for name, fn in (("ours", lambda c=cone: v_to_h(c).A.shape[0]),
                             ("qhull", lambda r=rays: qhull_facets(r))):
                start = time.perf_counter()
                counts[name] = fn()
                best[name] = min(best[name], time.perf_counter() - start)
        rows.append({"contacts": n, "gens": rays.shape[0], "ours": best["ours"] * 1e3,
                     "qhull": best["qhull"] * 1e3, "facets": (counts["ours"], counts["qhull"])})
    return rows


def report(rows: list[dict]) -> str:
    """The table and the goal line."""
    lines = ["V->H of the wrench cone, random 4-8 contact stances (min over rounds, ms; ratio = "
             "ours / qhull)",
             f"{'contacts':>8s} {'gens':>5s} {'facets ours/qhull':>18s} {'ours':>8s} "
             f"{'qhull':>8s} {'ratio':>6s}"]
    for r in rows:
        counts = f"{r['facets'][0]}/{r['facets'][1]}"
        lines.append(f"{r['contacts']:8d} {r['gens']:5d} {counts:>18s} "
                     f"{r['ours']:8.2f} {r['qhull']:8.2f} {r['ours'] / r['qhull']:6.2f}")
    ratios = [r["ours"] / r["qhull"] for r in rows]
    lines.append(goal_line(f"V->H of 4-8 contact cones <= {GOAL:g}x qhull: ratios "
                           f"{', '.join(f'{x:.2f}' for x in ratios)}",
                           met=max(ratios) <= GOAL))
    return "\n".join(lines)


if __name__ == "__main__":
    print(report(run()))
