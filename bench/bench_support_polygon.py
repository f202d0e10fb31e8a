"""Static support polygons: our methods against pypoman's Bretl-Lall, same stances, same run.

Every method starts from the same Stance and ends with polygon vertices:

- ours "ray_shooting" (the default: the flat-ground closed form where it applies, else the
  span-form LP walked around the polygon by a parametric simplex), "ray_shooting/no-closed" (the
  walk even on flat ground) and "ray_shooting/linprog" (face form, one cold HiGHS LP per shot);
- ours "slice" (the lead's wrench-set slice, Fig. 3.11 + (3.52)-(3.56)), when registered;
- pypoman.projection.project_polytope(..., method="bretl", init_angle=0) on the lifted LP
  {A_ub x <= b_ub, A_eq x = b_eq} with x = (F, c_xy), built from the stance by our
  build_contact_constraints (the building is inside pypoman's timing, as it is inside ours);
- the LP oracle polygon (feasibility.support_polygon.lp_oracle) is the accuracy reference.

Times are the minimum over repeats, each method measured interleaved with the others (the
order rotating from round to round) so that the machine's load and cold caches hit all alike;
after its first call a method runs a burst of up to 20 calls per round (as many as fit in
20 ms), the same rule for ours and the peer. Accuracy: Hausdorff distance [m] to the oracle polygon
(whose own accuracy is about 2e-6 m) and the relative area difference.
Run: .venv/bin/python bench/bench_support_polygon.py
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from bench import peers  # noqa: E402
from bench.scenes import polygon_scenes  # noqa: E402
from feasibility.exceptions import StancelabError  # noqa: E402
from feasibility.stance.wrench_distribution import (  # noqa: E402
    build_contact_constraints,
)
from feasibility.support_polygon import lp_oracle, ray_shooting  # noqa: E402


def _slice():
    try:
        from feasibility.support_polygon import slicing
    except ImportError:
        return None
    return slicing.compute


def pypoman_polygon(projection, stance) -> np.ndarray:
    """pypoman's Bretl-Lall on the lifted LP of `stance`; vertices (k, 2)."""
    cons = build_contact_constraints(stance)
    w0, b_mat = stance.required_contact_wrench_affine()
    n6 = 6 * cons.n_contacts
    a = np.hstack([cons.A_ub, np.zeros((cons.A_ub.shape[0], 2))])
    c = np.vstack([np.hstack([cons.A_eq, np.zeros((cons.A_eq.shape[0], 2))]),
                   np.hstack([cons.contact_map, -b_mat])])
    e = np.zeros((2, n6 + 2))
    e[0, -2] = e[1, -1] = 1.0
    vertices = projection.project_polytope((e, np.zeros(2)), (a, np.array(cons.b_ub)),
                                           (c, np.concatenate([cons.b_eq, w0])),
                                           method="bretl", init_angle=0.0)
    return np.array(vertices)


def _hull(points: np.ndarray) -> np.ndarray:
    """ccw convex hull (monotone chain) of 2-D points."""
    pts = np.unique(points, axis=0)
    if len(pts) < 3:
        return pts

    def half(seq):
        chain = []
        for p in seq:
            while len(chain) >= 2 and _turn(chain[-2], chain[-1], p) <= 0:
                chain.pop()
            chain.append(p)
        return chain

    return np.array(half(pts)[:-1] + half(pts[::-1])[:-1])


def _turn(o: np.ndarray, a: np.ndarray, p: np.ndarray) -> float:
    return float((a - o)[0] * (p - o)[1] - (a - o)[1] * (p - o)[0])


def _distance(point: np.ndarray, poly: np.ndarray) -> float:
    edges = np.roll(poly, -1, axis=0) - poly
    inside = np.all(edges[:, 0] * (point[1] - poly[:, 1]) - edges[:, 1] * (point[0] - poly[:, 0])
                    >= 0)
    if inside:
        return 0.0
    t = np.clip(np.einsum("ij,ij->i", point - poly, edges) / np.einsum("ij,ij->i", edges, edges),
                0.0, 1.0)
    return float(np.min(np.linalg.norm(point - (poly + t[:, None] * edges), axis=1)))


def hausdorff(p: np.ndarray, q: np.ndarray) -> float:
    """Hausdorff distance [m] between two convex polygons (vertices, any order)."""
    p, q = _hull(p), _hull(q)
    return max(max(_distance(v, q) for v in p), max(_distance(v, p) for v in q))


def area(vertices: np.ndarray) -> float:
    """Area [m^2] of the convex hull of the vertices."""
    h = _hull(vertices)
    x, y = h[:, 0], h[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def run(*, repeat: int = 7) -> tuple[list[dict], list[str]]:
    """Run the polygon benchmark; one row per (scene, method), and the skip messages."""
    projection, skip = peers.pypoman_projection()
    notes = [skip] if skip else [f"pypoman LP solver: {peers.pypoman_lp_solver()}"]
    methods = {
        "ray_shooting": lambda s: ray_shooting.compute(s).vertices,
        "ray_shooting/no-closed": lambda s: ray_shooting.compute(s, closed_form=False).vertices,
        "ray_shooting/linprog": lambda s: ray_shooting.compute(s, lp_backend="linprog").vertices,
    }
    slice_compute = _slice()
    if slice_compute is not None:
        methods["slice"] = lambda s: slice_compute(s).vertices
    if projection is not None:
        methods["pypoman bretl"] = lambda s: pypoman_polygon(projection, s)
    rows = []
    for scene, stance in polygon_scenes().items():
        start = time.perf_counter()
        reference = lp_oracle.compute(stance)
        t_ref = time.perf_counter() - start
        best = {name: np.inf for name in methods}
        result: dict[str, object] = {}
        names = list(methods)
        for round_ in range(repeat):  # interleaved, the order rotating: every method once per
            # round and each in turn first (the method after a peer runs on cold caches)
            for name in names[round_ % len(names):] + names[:round_ % len(names)]:
                fn = methods[name]
                if isinstance(result.get(name), str):
                    continue
                # a burst of calls per round for fast methods (the same rule for every
                # method): sub-millisecond times vary by 2x between single calls
                burst = 1 if best[name] == np.inf else max(1, min(20, int(0.02 / best[name])))
                try:
                    for _ in range(burst):
                        start = time.perf_counter()
                        vertices = fn(stance)
                        best[name] = min(best[name], time.perf_counter() - start)
                except StancelabError as exc:
                    result[name] = f"{type(exc).__name__}: {exc}"
                    continue
                result[name] = vertices
        for name in methods:
            row = {"scene": scene, "method": name, "seconds": best[name]}
            if isinstance(result[name], str):
                row["error"] = result[name]
            else:
                vertices = result[name]
                row["vertices"] = len(_hull(vertices))
                row["hausdorff"] = hausdorff(vertices, reference.vertices)
                row["area error"] = abs(area(vertices) - reference.area) / reference.area
            rows.append(row)
        rows.append({"scene": scene, "method": "lp oracle (reference)", "seconds": t_ref,
                     "vertices": len(reference.vertices), "hausdorff": 0.0, "area error": 0.0})
    return rows, notes


def report(rows: list[dict], notes: list[str]) -> str:
    """The table: time [ms], ratio to pypoman in the same run, and accuracy vs the oracle."""
    peer = {r["scene"]: r["seconds"] for r in rows
            if r["method"] == "pypoman bretl" and "error" not in r}
    lines = ["Static support polygon (min over repeats, ms; ratio = ours / pypoman bretl; "
             "accuracy vs the LP oracle)", *notes,
             f"{'scene':<20} {'method':<22} {'ms':>9} {'ratio':>7} {'vertices':>8} "
             f"{'Hausdorff [m]':>13} {'area rel.err':>12}"]
    for r in rows:
        if "error" in r:
            lines.append(f"{r['scene']:<20} {r['method']:<22} FAILED: {r['error']}")
            continue
        ratio = r["seconds"] / peer[r["scene"]] if r["scene"] in peer else float("nan")
        lines.append(f"{r['scene']:<20} {r['method']:<22} {1e3 * r['seconds']:>9.2f} "
                     f"{ratio:>7.3f} {r['vertices']:>8} {r['hausdorff']:>13.2e} "
                     f"{r['area error']:>12.2e}")
    return "\n".join(lines)


if __name__ == "__main__":
    print(report(*run()))
