"""P(A, b) against the wrench cone alone, and `check`'s default path against its parts.

Goals (issue 18, goal 1): P(A, b) (``build_stance_wrench_set``: force limits fmin > 0 and fmax
included) within 2x the time of the contact wrench cone of the same contacts alone (the same
call with fmin = 0 and no fmax), and within 50 ms for 4 contacts; ``analyse`` with its
default method (the whole `check` analysis: P(A, b), polygon, (3.51) check, robustness SOCP,
loads) within 1.5x the time of the ray-shooting polygon plus P(A, b). Inputs: every library
scene and seeded random 1-4 contact stances (rectangles with fmin > 0 and fmax, points,
polygons; tilted, non-coplanar); STANCELAB_BENCH_RANDOM_MAX=8 adds 5-8 contacts, where P is
larger still (random 4 alone: 3092 vertices, 8174 facets). Times: the minimum over rounds,
every quantity timed in each round (one call where it takes over 2 s).

Run: .venv/bin/python bench/bench_pipeline.py
"""

from __future__ import annotations

import os
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from bench.goals import goal_line  # noqa: E402
from bench.scenes import INNER4  # noqa: E402
from feasibility.contacts import PointContact, PolygonContact, RectangleContact  # noqa: E402
from feasibility.polyhedra import minkowski_sum_with_facets  # noqa: E402
from feasibility.spatial import ReferenceFrame, Transform  # noqa: E402
from feasibility.stance.stance import Stance  # noqa: E402
from feasibility.stance.wrench_set import (  # noqa: E402
    build_stance_wrench_set,
    wrench_coordinates,
)
from feasibility.support_polygon import compute_support_polygon  # noqa: E402

RATIO_GOAL = 2.0
FOUR_CONTACT_MS = 50.0
DEFAULT_PATH_GOAL = 1.5
_RANDOM_MAX = int(os.environ.get("STANCELAB_BENCH_RANDOM_MAX", "4"))  # largest random stance


def random_stance(seed: int, n: int, *, limits: bool = True) -> Stance:
    """n contacts around a 0.6 m box: rectangles (fmin > 0, fmax), points and polygons.

    With ``limits=False`` the same contacts without fmin and fmax (their wrench cone).
    """
    rng = np.random.default_rng(seed)
    contacts = []
    for i in range(n):
        pose = Transform.from_rpy(translation=(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3),
                                               rng.uniform(0.0, 0.4)),
                                  rpy=(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3),
                                       rng.uniform(-np.pi, np.pi)))
        common = {"friction": float(rng.uniform(0.4, 0.9)), "pyramid": INNER4}
        fmin, fmax = float(rng.uniform(5, 30)), float(rng.uniform(300, 800))
        bounds = {"fmin": fmin, "fmax": fmax} if limits else {}
        kind = i % 3
        if kind == 0:
            contacts.append(RectangleContact.centred(f"rect{i}", pose, size=(0.2, 0.1),
                                                     **bounds, **common))
        elif kind == 1:
            contacts.append(PointContact(f"point{i}", pose, **common))
        else:
            angles = np.sort(rng.uniform(0, 2 * np.pi, 5))
            outline = 0.06 * np.c_[np.cos(angles), np.sin(angles)]
            contacts.append(PolygonContact(f"poly{i}", pose, vertices=outline,
                                           **({"fmin": fmin} if limits else {}), **common))
    return Stance(contacts, mass=60.0)


def _best(fn, rounds: int, *, budget: float = 2.0) -> float:
    """Minimum wall time [ms] over `rounds` calls; one call only when it takes over `budget` s."""
    best = np.inf
    for _ in range(rounds):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
        if best > budget:
            break
    return best * 1e3


def _summands(stance: Stance) -> list:
    m = wrench_coordinates(stance).matrix
    return [c.wrench_cone(ReferenceFrame.WORLD).v.linear_map(m) for c in stance.contacts]


def _inputs():
    """(label, stance, the same stance without force limits, scene or None) per input."""
    from scenes import list_library, load_library_scene, scene_to_stance

    for entry in list_library():
        scene = load_library_scene(entry.name)
        free = replace(scene, contacts=tuple(replace(c, fmin=0.0, fmax=None)
                                             for c in scene.contacts))
        yield entry.name, scene_to_stance(scene), scene_to_stance(free), scene
    for n in range(1, _RANDOM_MAX + 1):
        yield (f"random {n} contacts", random_stance(n, n), random_stance(n, n, limits=False),
               None)


def run(*, rounds: int = 3) -> list[dict]:
    """One row per input: times [ms] of the cone, P(A, b) (default and pairwise), ray shooting
    and the default path, and the size of P; a failed quantity is recorded as its error."""
    from scenes.evaluation import AnalysisOptions, analyse

    rows = []
    for label, stance, cone_stance, scene in _inputs():
        row: dict = {"input": label, "contacts": len(stance.contacts)}
        summands = _summands(stance)
        jobs = {
            "cone": lambda s=cone_stance: build_stance_wrench_set(s),
            "P": lambda s=stance: build_stance_wrench_set(s),
            "pairwise": lambda s=summands: minkowski_sum_with_facets(s, method="pairwise"),
            "ray": lambda s=stance: compute_support_polygon(s),
        }
        if scene is not None:
            jobs["default"] = lambda s=scene: analyse(s, AnalysisOptions())
        for key, fn in jobs.items():
            try:
                row[key] = _best(fn, rounds)
            except Exception as exc:  # noqa: BLE001 (a benchmark row records any failure)
                row.setdefault("errors", {})[key] = f"{type(exc).__name__}: {exc}"
        if "P" in row:
            p = build_stance_wrench_set(stance)
            row["size"] = (p.v.vertices.shape[0], p.v.rays.shape[0], p.n_facets)
        rows.append(row)
    return rows


def _cell(row: dict, key: str, width: int, digits: int = 1) -> str:
    if key in row:
        return f"{row[key]:{width}.{digits}f}"
    return f"{'ERR' if key in row.get('errors', {}) else '':>{width}s}"


def report(rows: list[dict]) -> str:
    """The table: times [ms], P's size and the ratios of goal 1; then the errors, one line each."""
    lines = ["P(A, b) and check's default path (min over rounds, ms; P = build_stance_wrench_set, "
             "default method; pair = the pairwise Minkowski sum it replaced; P/cone = P over the "
             "cone of the same contacts without force limits; default/(ray+P) = analyse over "
             "ray shooting + P; size = vertices/rays/facets of P)",
             f"{'input':22s} {'n':>2s} {'cone':>7s} {'P':>8s} {'pair':>8s} {'P/cone':>7s} "
             f"{'P/pair':>7s} {'ray':>6s} {'default':>8s} {'def/(ray+P)':>11s}  size"]
    errors = []
    for r in rows:
        ratio = (f"{r['P'] / r['cone']:7.2f}" if "P" in r and "cone" in r else f"{'':7s}")
        vs_pair = (f"{r['P'] / r['pairwise']:7.2f}" if "P" in r and "pairwise" in r
                   else f"{'':7s}")
        path = (f"{r['default'] / (r['ray'] + r['P']):11.2f}"
                if "default" in r and "ray" in r and "P" in r else f"{'':11s}")
        size = "/".join(str(x) for x in r["size"]) if "size" in r else ""
        lines.append(f"{r['input']:22s} {r['contacts']:2d} {_cell(r, 'cone', 7)} "
                     f"{_cell(r, 'P', 8)} {_cell(r, 'pairwise', 8)} {ratio} {vs_pair} "
                     f"{_cell(r, 'ray', 6, 2)} {_cell(r, 'default', 8)} {path}  {size}")
        errors += [f"  {r['input']}, {key}: {msg[:150]}" for key, msg in
                   r.get("errors", {}).items()]
    return "\n".join(lines + (["errors:"] + errors if errors else []))


def goal_lines(rows: list[dict]) -> list[str]:
    """Goal 1's three conditions, MET / MISSED."""
    ok = [r for r in rows if "P" in r and "cone" in r]
    ratios = [r["P"] / r["cone"] for r in ok]
    four = [r["P"] for r in ok if r["contacts"] == 4]
    paths = [r["default"] / (r["ray"] + r["P"]) for r in ok if "default" in r and "ray" in r]
    failed = len(rows) - len(ok)
    return [
        goal_line(f"P(A, b) <= {RATIO_GOAL}x the cone alone: worst {max(ratios):.2f}x, median "
                  f"{float(np.median(ratios)):.2f}x over {len(ok)} stances ({failed} failed)",
                  met=max(ratios) <= RATIO_GOAL and not failed),
        goal_line(f"P(A, b) <= {FOUR_CONTACT_MS:.0f} ms for 4 contacts: worst {max(four):.1f} ms",
                  met=max(four) <= FOUR_CONTACT_MS and not failed),
        goal_line(f"check's default path <= {DEFAULT_PATH_GOAL}x ray shooting + P(A, b): worst "
                  f"{max(paths):.2f}x on the library", met=max(paths) <= DEFAULT_PATH_GOAL),
    ]


if __name__ == "__main__":
    table = run()
    print(report(table), *goal_lines(table), sep="\n")
