"""Contact wrench cone conversions: ours (double description) against pycddlib, same inputs.

For 1 to 4 rectangular contacts (thesis model, fmin = 0, so each is a cone of 16 rays) the
generators of the total cone are the union of the contacts' rays, moved to the world origin and
scaled as in feasibility.stance.wrench_set (wrench_coordinates). Timed on identical arrays:

- V->H: feasibility.polyhedra.v_to_h vs cdd (GENERATOR matrix -> copy_inequalities);
- H->V: feasibility.polyhedra.h_to_v on our facets vs cdd (INEQUALITY matrix -> copy_generators);
  ours with its default method "auto" (the LP-grown cone of cone_rays_by_lp from 20 rows per
  dimension, i.e. at 2-4 contacts here; else the double description), and the double
  description alone (method="dd") for comparison;
- ours also: the whole pipeline build_stance_wrench_set (Minkowski sum + facets, Fig. 3.11).

Accuracy: facet counts (ours vs cdd), extreme-ray counts (ours vs cdd vs a reference: the input
generators that no LP can write as a conic combination of the others), and the largest
violation of our facets by cdd's rays. Run: .venv/bin/python bench/bench_cwc_conversion.py
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from bench import peers  # noqa: E402
from bench.scenes import cwc_stance  # noqa: E402
from feasibility.exceptions import StancelabError  # noqa: E402
from feasibility.lp import LpStatus, solve_lp  # noqa: E402
from feasibility.polyhedra.double_description import h_to_v, v_to_h  # noqa: E402
from feasibility.polyhedra.h_polyhedron import HPolyhedron  # noqa: E402
from feasibility.polyhedra.v_polyhedron import VPolyhedron  # noqa: E402
from feasibility.spatial import ReferenceFrame  # noqa: E402
from feasibility.stance.wrench_set import build_stance_wrench_set, wrench_coordinates  # noqa: E402


def timed(fn, repeat: int) -> tuple[float, object]:
    """Median wall time [s] of `repeat` calls, and the last result."""
    times, result = [], None
    for _ in range(repeat):
        start = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times), result


def cone_generators(n_contacts: int) -> np.ndarray:
    """The scaled rays of the total wrench cone of the first n bench contacts, shape (16 n, 6)."""
    stance = cwc_stance(n_contacts)
    m = wrench_coordinates(stance).matrix
    return np.vstack([c.wrench_cone(ReferenceFrame.WORLD).v.rays @ m.T for c in stance.contacts])


def extreme_ray_count(rays: np.ndarray) -> int:
    """Reference: how many generators are not a conic combination of the others (one LP each)."""
    count = 0
    for k in range(len(rays)):
        others = np.delete(rays, k, axis=0)
        res = solve_lp(np.zeros(len(others)), A_eq=others.T, b_eq=rays[k], bounds=(0.0, None))
        count += res.status is not LpStatus.OPTIMAL
    return count


def cdd_v_to_h(cdd, rays: np.ndarray):
    """cdd V->H of cone(rays): (A, A_eq) with A x <= 0 (the trivial row dropped)."""
    rows = np.vstack([np.r_[1.0, np.zeros(rays.shape[1])], np.hstack([np.zeros((len(rays), 1)),
                                                                       rays])])
    mat = cdd.matrix_from_array(rows.tolist(), rep_type=cdd.RepType.GENERATOR)
    out = cdd.copy_inequalities(cdd.polyhedron_from_matrix(mat))
    arr = np.array(out.array, dtype=float)
    lin = sorted(out.lin_set)
    ineq = [i for i in range(len(arr)) if i not in out.lin_set and np.any(arr[i, 1:])]
    return -arr[ineq, 1:], -arr[lin, 1:]


def cdd_h_to_v(cdd, h: HPolyhedron) -> np.ndarray:
    """cdd H->V of {A x <= b, A_eq x = b_eq}: the rays (vertices and lines counted apart)."""
    rows = np.vstack([np.hstack([h.b[:, None], -h.A]), np.hstack([h.b_eq[:, None], -h.A_eq])])
    lin = range(h.n_inequalities, h.n_inequalities + h.n_equalities)
    mat = cdd.matrix_from_array(rows.tolist(), lin_set=lin, rep_type=cdd.RepType.INEQUALITY)
    out = cdd.copy_generators(cdd.polyhedron_from_matrix(mat))
    arr = np.array(out.array, dtype=float)
    return arr[[i for i in range(len(arr)) if arr[i, 0] == 0 and i not in out.lin_set], 1:]


def run(*, repeat: int = 5) -> list[dict]:
    """Run the conversion benchmark; return one row per contact count."""
    cdd, skip = peers.cdd()
    if cdd is None:
        print(skip)
    rows = []
    for n in (1, 2, 3, 4):
        rays = cone_generators(n)
        cone = VPolyhedron.cone(rays)
        row: dict = {"contacts": n, "generators": len(rays), "reference rays":
                     extreme_ray_count(rays)}
        try:
            t_vh, h = timed(lambda cone=cone: v_to_h(cone), repeat)
            t_hv, v = timed(lambda h=h: h_to_v(h), repeat)
            t_hv_dd, v_dd = timed(lambda h=h: h_to_v(h, method="dd"), repeat)
            if v_dd.rays.shape != v.rays.shape:
                raise AssertionError("H->V: method dd and auto disagree on the ray count")
            t_pipe, _ = timed(lambda n=n: build_stance_wrench_set(cwc_stance(n)),
                              max(1, repeat // 2))
        except StancelabError as exc:  # report, do not hide, a failure of our conversion
            row["error"] = f"{type(exc).__name__}: {exc}"
            rows.append(row)
            continue
        row.update({"facets": h.n_inequalities, "equalities": h.n_equalities,
                    "rays": v.rays.shape[0], "ours V->H": t_vh, "ours H->V": t_hv,
                    "ours H->V dd": t_hv_dd,
                    "pipeline": t_pipe})
        if cdd is not None:
            t_cvh, (a_cdd, a_eq_cdd) = timed(lambda rays=rays: cdd_v_to_h(cdd, rays), repeat)
            t_chv, rays_cdd = timed(lambda h=h: cdd_h_to_v(cdd, h), repeat)
            scale = np.linalg.norm(rays_cdd, axis=1, keepdims=True)
            worst = float(np.max(rays_cdd / scale @ h.A.T)) if len(rays_cdd) else 0.0
            row.update({"cdd V->H": t_cvh, "cdd H->V": t_chv, "cdd facets": len(a_cdd),
                        "cdd equalities": len(a_eq_cdd), "cdd rays": len(rays_cdd),
                        "cdd ray violation": worst})
        rows.append(row)
    return rows


def report(rows: list[dict]) -> str:
    """The table: times [ms], ratios ours / cdd, and the count checks."""
    nan = float("nan")
    head = (f"{'contacts':>8} {'gens':>5} {'facets ours/cdd':>16} {'rays ours/cdd/ref':>18} "
            f"{'V->H ours':>10} {'cdd':>7} {'ratio':>6} {'H->V ours':>10} {'cdd':>7} "
            f"{'ratio':>6} {'DD only':>8} {'ratio':>6} {'pipeline':>9} {'cdd ray viol.':>13}")
    lines = ["Contact wrench cone conversion (median of repeats; times in ms; ratio = ours / cdd;"
             " ref = LP count of extreme generators; H->V ours = default method, DD only ="
             " method 'dd')", head]
    for r in rows:
        if "error" in r:
            lines.append(f"{r['contacts']:>8} {r['generators']:>5}  ours FAILED: {r['error']}")
            continue
        cdd = "cdd V->H" in r
        facets = f"{r['facets']}/{r.get('cdd facets', '-')}"
        rays = f"{r['rays']}/{r.get('cdd rays', '-')}/{r['reference rays']}"
        lines.append(
            f"{r['contacts']:>8} {r['generators']:>5} {facets:>16} {rays:>18} "
            f"{1e3 * r['ours V->H']:>10.2f} {1e3 * r.get('cdd V->H', nan):>7.2f} "
            f"{r['ours V->H'] / r['cdd V->H'] if cdd else nan:>6.2f} "
            f"{1e3 * r['ours H->V']:>10.2f} {1e3 * r.get('cdd H->V', nan):>7.2f} "
            f"{r['ours H->V'] / r['cdd H->V'] if cdd else nan:>6.2f} "
            f"{1e3 * r['ours H->V dd']:>8.2f} "
            f"{r['ours H->V dd'] / r['cdd H->V'] if cdd else nan:>6.2f} "
            f"{1e3 * r['pipeline']:>9.2f} {r.get('cdd ray violation', nan):>13.1e}")
    return "\n".join(lines)


if __name__ == "__main__":
    print(report(run()))
