"""Regions beyond the static polygon, timed side by side with the static polygon (same run).

- torque-limited region (``feasibility.regions.constrained_region`` with the G1 torque rows of
  ``balance.regions``) of three G1 stances (2, 3 and 4 contacts), against the static polygon of
  the same stance (``ray_shooting``, the default) and pypoman's Bretl-Lall on the same lifted LP
  with the torque rows added (the same set; Hausdorff distance to ours). The posture and the
  rows are built once, outside the timing.
- robust region (every CoM acceleration with |a_k| <= 0.5 m/s^2, CoM at 0.9 m) of the polygon
  benchmark's scenes, from scratch (P(A, b) built inside) and given P, against the static
  polygon by ``slice`` (which builds P the same way) and by ``ray_shooting``; and without P
  (``source="walk"``: the flat-ground closed form where it holds, else one walk per needed
  corner, 4 of the 8 for a cone stance, intersected by polar duality) against one static
  ``ray_shooting``; the ``corners`` column is how many corners that walked.

Times are the minimum over repeats, methods interleaved per round. Goals (bench/README.md):
torque region of the 4-contact G1 stance < 50 ms; robust polygon <= 2x the static polygon.
Run: .venv/bin/python bench/bench_regions.py
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from bench import peers  # noqa: E402
from bench.bench_support_polygon import hausdorff  # noqa: E402
from bench.scenes import polygon_scenes  # noqa: E402
from feasibility.regions import AccelerationBox, constrained_region, robust_region  # noqa: E402
from feasibility.regions.cone_corners import needed_corners  # noqa: E402
from feasibility.stance import build_stance_wrench_set  # noqa: E402
from feasibility.stance.wrench_distribution import build_contact_constraints  # noqa: E402
from feasibility.support_polygon import ray_shooting, slicing  # noqa: E402

TORQUE_SCENES = {"flat_double_support": 2, "hand_on_wall": 3, "ladder_hands_on_rungs": 4}
BOX = AccelerationBox.cube(0.5)
HEIGHT = 0.9


def _best(methods: dict[str, Callable[[], object]], repeat: int) -> dict[str, float]:
    best = {name: np.inf for name in methods}
    names = list(methods)
    for round_ in range(repeat):
        for name in names[round_ % len(names):] + names[:round_ % len(names)]:
            start = time.perf_counter()
            methods[name]()
            best[name] = min(best[name], time.perf_counter() - start)
    return best


def pypoman_constrained(projection, stance, rows) -> np.ndarray:
    """pypoman's Bretl-Lall on {contact rows, torque rows, G F = w0 + B c}; vertices (k, 2)."""
    cons = build_contact_constraints(stance)
    w0, b_mat = stance.required_contact_wrench_affine()
    n6 = 6 * cons.n_contacts
    a = np.hstack([np.vstack([cons.A_ub, rows.A]), np.zeros((cons.A_ub.shape[0]
                                                              + rows.A.shape[0], 2))])
    c = np.vstack([np.hstack([cons.A_eq, np.zeros((cons.A_eq.shape[0], 2))]),
                   np.hstack([cons.contact_map, -b_mat])])
    e = np.zeros((2, n6 + 2))
    e[0, -2] = e[1, -1] = 1.0
    return np.array(projection.project_polytope(
        (e, np.zeros(2)), (a, np.concatenate([cons.b_ub, rows.b])),
        (c, np.concatenate([cons.b_eq, w0])), method="bretl", init_angle=0.0))


def run_torque(*, repeat: int = 7) -> tuple[list[dict], list[str]]:
    """One row per G1 stance: torque region, static polygon and pypoman times [s]."""
    from balance.regions import scene_torque_region
    from scenes import load_scene_reference

    projection, skip = peers.pypoman_projection()
    notes = [skip] if skip else []
    rows_out = []
    for name, contacts in TORQUE_SCENES.items():
        prepared = scene_torque_region(load_scene_reference(name))
        stance, rows = prepared.stance, prepared.rows
        methods = {"torque region": lambda s=stance, r=rows: constrained_region(s, r),
                   "static ray_shooting": lambda s=stance: ray_shooting.compute(s)}
        if projection is not None:
            methods["pypoman torque"] = lambda s=stance, r=rows: pypoman_constrained(
                projection, s, r)
        best = _best(methods, repeat)
        region = constrained_region(stance, rows)
        row = {"scene": name, "contacts": contacts, "torque rows": rows.A.shape[0],
               "lps": region.lps, "area": region.polygon.area,
               "static area": prepared.static.area, **best}
        if projection is not None:
            row["hausdorff pypoman"] = hausdorff(region.polygon.vertices,
                                                 pypoman_constrained(projection, stance, rows))
        rows_out.append(row)
    return rows_out, notes


def run_robust(*, repeat: int = 7) -> list[dict]:
    """One row per polygon scene: robust region and static polygon times [s]."""
    out = []
    for name, stance in polygon_scenes().items():
        ws = build_stance_wrench_set(stance)
        methods = {
            "robust (builds P)": lambda s=stance: robust_region(s, BOX, height=HEIGHT),
            "robust (given P)": lambda s=stance, w=ws: robust_region(s, BOX, height=HEIGHT,
                                                                     wrench_set=w),
            "robust (walk)": lambda s=stance: robust_region(s, BOX, height=HEIGHT, source="walk"),
            "static slice": lambda s=stance: slicing.compute(s),
            "static ray_shooting": lambda s=stance: ray_shooting.compute(s),
        }
        best = _best(methods, repeat)
        walked = robust_region(stance, BOX, height=HEIGHT, source="walk")
        out.append({"scene": name, "area": robust_region(stance, BOX, height=HEIGHT).area,
                    "path": walked.extras["path"],
                    "corners": len(needed_corners(stance, BOX.corners())), **best})
    return out


def report(torque: list[dict], notes: list[str], robust: list[dict]) -> str:
    """Both tables and the goal lines."""
    lines = ["Torque-limited region, G1 (min over repeats, ms)", *notes,
             f"{'scene':<22} {'n':>2} {'rows':>4} {'LPs':>4} {'region':>8} {'static':>8} "
             f"{'pypoman':>8} {'Hausdorff':>10} {'area/static':>11}"]
    for r in torque:
        peer = r.get("pypoman torque", np.nan)
        lines.append(f"{r['scene']:<22} {r['contacts']:>2} {r['torque rows']:>4} {r['lps']:>4} "
                     f"{1e3 * r['torque region']:>8.2f} {1e3 * r['static ray_shooting']:>8.2f} "
                     f"{1e3 * peer:>8.2f} {r.get('hausdorff pypoman', np.nan):>10.2e} "
                     f"{r['area'] / r['static area']:>11.3f}")
    lines += ["", f"Robust region, |a_k| <= {BOX.upper[0]:g} m/s^2 at z = {HEIGHT} m "
              "(min over repeats, ms)",
              f"{'scene':<20} {'robust':>8} {'robust|P':>8} {'slice':>8} {'r.walk':>8} "
              f"{'walk':>8} {'robust/slice':>12} {'r.walk/walk':>11} {'path':>11} {'corners':>7}"]
    for r in robust:
        lines.append(f"{r['scene']:<20} {1e3 * r['robust (builds P)']:>8.2f} "
                     f"{1e3 * r['robust (given P)']:>8.2f} {1e3 * r['static slice']:>8.2f} "
                     f"{1e3 * r['robust (walk)']:>8.2f} {1e3 * r['static ray_shooting']:>8.2f} "
                     f"{r['robust (builds P)'] / r['static slice']:>12.2f} "
                     f"{r['robust (walk)'] / r['static ray_shooting']:>11.2f} "
                     f"{r['path']:>11} {r['corners']:>7}")
    four = next(r for r in torque if r["contacts"] == 4)
    worst = max(r["robust (builds P)"] / r["static slice"] for r in robust)
    walk = max(r["robust (walk)"] / r["static ray_shooting"] for r in robust)
    lines += ["", f"goal torque region, 4-contact G1 < 50 ms: {1e3 * four['torque region']:.1f} "
              f"ms: {'MET' if four['torque region'] < 0.05 else 'MISSED'}",
              f"goal robust polygon <= 2x static (slice, both build P): worst {worst:.2f}x: "
              f"{'MET' if worst <= 2.0 else 'MISSED'}",
              f"goal robust polygon <= 2x static (no P: closed form or the needed corners' "
              f"walks, vs ray_shooting): worst {walk:.2f}x: {'MET' if walk <= 2.0 else 'MISSED'}"]
    return "\n".join(lines)


if __name__ == "__main__":
    torque_rows, torque_notes = run_torque()
    print(report(torque_rows, torque_notes, run_robust()))
