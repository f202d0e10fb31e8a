"""The 200-D simplex both ways: the simplicial fast path against the row-by-row method.

H -> V of the 201 facets {x >= 0, sum x <= 1} and V -> H of its 201 vertices, through the public
h_to_v / v_to_h, with the fast path of `simplex_fast_path.py` and with it switched off (the
general double description), in the same run.
Run: .venv/bin/python bench/bench_simplex_conversion.py
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from feasibility.polyhedra import HPolyhedron, VPolyhedron, cone_dd, h_to_v, v_to_h  # noqa: E402

DIM = 200


def _timed(call, repeats: int) -> tuple[float, float]:
    """Median wall and CPU seconds of `call()` over `repeats` runs."""
    wall, cpu = [], []
    for _ in range(repeats):
        w, c = time.perf_counter(), time.process_time()
        call()
        wall.append(time.perf_counter() - w)
        cpu.append(time.process_time() - c)
    return float(np.median(wall)), float(np.median(cpu))


def run(dim: int = DIM) -> list[dict[str, object]]:
    """Time both directions with and without the fast path; one row per (direction, path)."""
    h = HPolyhedron(np.vstack([-np.eye(dim), np.ones(dim)]), np.concatenate([np.zeros(dim), [1]]))
    v = VPolyhedron(np.vstack([np.zeros(dim), np.eye(dim)]))
    fast = cone_dd.simplicial_rays
    rows = []
    for label, off in (("fast path", False), ("general", True)):
        cone_dd.simplicial_rays = (lambda work, tol: None) if off else fast
        try:
            for name, call in (("H->V", lambda: h_to_v(h)), ("V->H", lambda: v_to_h(v))):
                wall, cpu = _timed(call, 1 if off else 5)
                rows.append({"direction": name, "path": label, "wall_s": wall, "cpu_s": cpu})
        finally:
            cone_dd.simplicial_rays = fast
    return rows


def report(rows: list[dict[str, object]]) -> str:
    lines = [f"{DIM}-D simplex (median wall / CPU seconds)", "direction  path        wall    cpu"]
    lines += [f"{r['direction']:<10} {r['path']:<10} {r['wall_s']:6.3f} {r['cpu_s']:6.3f}"
              for r in rows]
    return "\n".join(lines)


if __name__ == "__main__":
    print(report(run()))
