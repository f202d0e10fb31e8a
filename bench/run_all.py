"""Run every benchmark in one process and check the goals (benchmarks, not tests).

Goals (bench/README.md): our cone conversion no slower than pycddlib for 4 contacts; our
support polygon at least 10x faster than pypoman's Bretl-Lall at equal or better accuracy.
Ratios are ours / peer, measured in this same run. Run: make bench
"""

from __future__ import annotations

import platform
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from bench import (  # noqa: E402
    bench_cone_qhull,
    bench_cwc_conversion,
    bench_pipeline,
    bench_polygon_stances,
    bench_regions,
    bench_report,
    bench_small_polyhedra,
    bench_startup,
    bench_support_polygon,
    bench_web_update,
)


def _verdict(*, met: bool) -> str:
    return "MET" if met else "MISSED"


def main() -> None:
    """Print both tables, then one line per goal."""
    print(f"python {platform.python_version()}, numpy {np.__version__}, "
          f"{platform.machine()}, {platform.system()}")
    cwc = bench_cwc_conversion.run()
    print(bench_cwc_conversion.report(cwc))
    print()
    rows, notes = bench_support_polygon.run()
    print(bench_support_polygon.report(rows, notes))
    print()
    four = next((r for r in cwc if r["contacts"] == 4), {})
    if "cdd V->H" in four and "ours V->H" in four:
        vh = four["ours V->H"] / four["cdd V->H"]
        hv = four["ours H->V"] / four["cdd H->V"]
        print(f"goal cone conversion, 4 contacts, ours/cdd <= 1: V->H {vh:.2f}, H->V {hv:.2f}: "
              f"{_verdict(met=vh <= 1.0 and hv <= 1.0)}")
    else:
        print("goal cone conversion: not measured (pycddlib missing or our conversion failed)")
    peer = {r["scene"]: r for r in rows if r["method"] == "pypoman bretl" and "error" not in r}
    ours = [r for r in rows if r["method"] == "ray_shooting" and r["scene"] in peer
            and "error" not in r]
    if ours:
        ratios = [r["seconds"] / peer[r["scene"]]["seconds"] for r in ours]
        accurate = all(r["hausdorff"] <= peer[r["scene"]]["hausdorff"] + 1e-9 for r in ours)
        print(f"goal polygon, ray_shooting/pypoman <= 0.1 at equal or better accuracy: ratios "
              f"{', '.join(f'{x:.2f}' for x in ratios)} (worst {max(ratios):.2f}), accuracy "
              f"{'equal or better' if accurate else 'WORSE'}: "
              f"{_verdict(met=max(ratios) <= 0.1 and accurate)}")
    else:
        print("goal polygon: not measured (pypoman missing)")
    print()
    stances, skip = bench_polygon_stances.run()
    print(bench_polygon_stances.report(stances, skip))
    print("\n".join(bench_polygon_stances.goal_lines(stances)))
    print()
    print(bench_web_update.report(bench_web_update.run()))
    print()
    torque, notes = bench_regions.run_torque()
    print(bench_regions.report(torque, notes, bench_regions.run_robust()))
    print()
    small, skip = bench_small_polyhedra.run()
    print(bench_small_polyhedra.report(small, skip))
    print("\n".join(bench_small_polyhedra.goal_lines(small)))
    print()
    pipeline = bench_pipeline.run()
    print(bench_pipeline.report(pipeline))
    print("\n".join(bench_pipeline.goal_lines(pipeline)))
    print()
    print(bench_cone_qhull.report(bench_cone_qhull.run()))
    print()
    startup = bench_startup.run()
    print(bench_startup.report(startup))
    print("\n".join(bench_startup.goal_lines(startup)))
    print()
    print(bench_report.report(bench_report.run()))


if __name__ == "__main__":
    main()
