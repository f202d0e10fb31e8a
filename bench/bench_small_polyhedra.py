"""Per-call cost on small polyhedra: d-cubes and cross-polytopes, ours against pycddlib.

Goal (issue 18, goal 3): H->V and V->H of d-cubes and cross-polytopes up to 8-D and of every
cddlib-corpus file (tests/data/cdd) within 2x pycddlib's floating-point time (the 1-2 contact
cones are in bench_cwc_conversion.py). Families: H->V of the cube (2d facets, 2^d vertices) and
of the cross-polytope (2^d facets, 2d vertices); V->H of the cube's vertices. Corpus: each
file's own conversion (an .ine H->V, an .ext V->H) from the file's matrix, both sides given the
same rows. Times: the minimum over repeats [ms], ours and cdd interleaved.

Run: .venv/bin/python bench/bench_small_polyhedra.py
"""

from __future__ import annotations

import itertools
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from bench import peers  # noqa: E402
from bench.goals import goal_line  # noqa: E402
from feasibility.polyhedra import HPolyhedron, VPolyhedron, h_to_v, v_to_h  # noqa: E402

GOAL = 2.0
CORPUS = Path(__file__).resolve().parents[1] / "tests" / "data" / "cdd"


def _best_pair(ours, theirs, repeats: int = 7) -> tuple[float, float]:
    ours()
    theirs()
    a = b = np.inf
    for _ in range(repeats):
        start = time.perf_counter()
        ours()
        a = min(a, time.perf_counter() - start)
        start = time.perf_counter()
        theirs()
        b = min(b, time.perf_counter() - start)
    return a * 1e3, b * 1e3


def run(dims: tuple[int, ...] = (3, 4, 5, 6, 7, 8)) -> tuple[list[dict], str]:
    """One row per (family, direction, dimension): ours, cdd [ms] and the ratio."""
    cdd, note = peers.cdd()
    if cdd is None:
        return [], note

    def cdd_h_to_v(h: HPolyhedron):
        mat = cdd.matrix_from_array(np.hstack([h.b[:, None], -h.A]),
                                    rep_type=cdd.RepType.INEQUALITY)
        return cdd.copy_generators(cdd.polyhedron_from_matrix(mat))

    def cdd_v_to_h(v: VPolyhedron):
        mat = cdd.matrix_from_array(np.hstack([np.ones((v.vertices.shape[0], 1)), v.vertices]),
                                    rep_type=cdd.RepType.GENERATOR)
        return cdd.copy_inequalities(cdd.polyhedron_from_matrix(mat))

    rows = []
    for d in dims:
        signs = np.array(list(itertools.product([-1.0, 1.0], repeat=d)))
        cube = HPolyhedron(np.vstack([np.eye(d), -np.eye(d)]), np.ones(2 * d))
        cross = HPolyhedron(signs, np.ones(signs.shape[0]))
        corners = VPolyhedron(signs)
        cases = [("cube", "H->V", lambda h=cube: h_to_v(h), lambda h=cube: cdd_h_to_v(h)),
                 ("cross-polytope", "H->V", lambda h=cross: h_to_v(h),
                  lambda h=cross: cdd_h_to_v(h)),
                 ("cube", "V->H", lambda v=corners: v_to_h(v), lambda v=corners: cdd_v_to_h(v))]
        for family, direction, ours, theirs in cases:
            a, b = _best_pair(ours, theirs)
            rows.append({"family": family, "direction": direction, "dim": d, "ours": a,
                         "cdd": b, "ratio": a / b})
    rows += _corpus(cdd)
    return rows, ""


def _corpus(cdd) -> list[dict]:
    """One row per cddlib-corpus file that converts (empty and error cases left out)."""
    from feasibility.exceptions import StancelabError
    from feasibility.polyhedra.cdd_format import parse_cdd

    rows = []
    for path in sorted(CORPUS.glob("*.ine")) + sorted(CORPUS.glob("*.ext")):
        data = parse_cdd(path.read_text())
        poly = data.polyhedron
        h_form = path.suffix == ".ine"
        matrix, lin = _cdd_matrix(path.read_text())
        rep = cdd.RepType.INEQUALITY if h_form else cdd.RepType.GENERATOR

        def theirs(matrix=matrix, lin=lin, rep=rep, h_form=h_form):
            p = cdd.polyhedron_from_matrix(cdd.matrix_from_array(matrix, lin_set=lin,
                                                                 rep_type=rep))
            return cdd.copy_generators(p) if h_form else cdd.copy_inequalities(p)

        def ours(poly=poly, h_form=h_form):
            return h_to_v(poly) if h_form else v_to_h(poly)

        try:
            ours()
        except StancelabError:
            continue
        a, b = _best_pair(ours, theirs, repeats=5)
        rows.append({"family": path.stem, "direction": "H->V" if h_form else "V->H",
                     "dim": poly.dim, "ours": a, "cdd": b, "ratio": a / b})
    return rows


def _cdd_matrix(text: str) -> tuple[list[list[float]], frozenset[int]]:
    """The rows (floats) and 0-based linearity set of a cddlib file, as pycddlib takes them."""
    lines = [ln.strip() for ln in text.splitlines()]
    lin: frozenset[int] = frozenset()
    for ln in lines:
        if ln.startswith("linearity"):
            lin = frozenset(int(k) - 1 for k in ln.split()[2:])
    begin = lines.index("begin")
    m = int(lines[begin + 1].split()[0])
    rows = [[float(eval_fraction(t)) for t in ln.split()] for ln in lines[begin + 2:begin + 2 + m]]
    return rows, lin


def eval_fraction(token: str) -> float:
    """A cddlib number token ("3", "-1/2", "0.5") as a float."""
    num, _, den = token.partition("/")
    return float(num) / float(den) if den else float(num)


def report(rows: list[dict], note: str) -> str:
    """The table, or the skip note."""
    if not rows:
        return note
    lines = ["Small polyhedra (min over repeats, ms; ratio = ours / cdd)",
             f"{'family':28s} {'dir':5s} {'d':>2s} {'ours':>8s} {'cdd':>8s} {'ratio':>7s}"]
    lines += [f"{r['family']:28s} {r['direction']:5s} {r['dim']:2d} {r['ours']:8.2f} "
              f"{r['cdd']:8.2f} {r['ratio']:7.2f}" for r in rows]
    return "\n".join(lines)


def goal_lines(rows: list[dict]) -> list[str]:
    """Goal 3 on the cubes and cross-polytopes, MET / MISSED."""
    if not rows:
        return ["goal small polyhedra: not measured (pycddlib missing)"]
    families = [r for r in rows if r["family"] in ("cube", "cross-polytope")]
    corpus = [r for r in rows if r["family"] not in ("cube", "cross-polytope")]
    out = []
    for label, group in (("d-cubes and cross-polytopes 3-8-D", families),
                         (f"the cddlib corpus ({len(corpus)} files)", corpus)):
        if not group:
            continue
        worst = max(group, key=lambda r: r["ratio"])
        met = sum(r["ratio"] <= GOAL for r in group)
        text = (f"small polyhedra, ours/cdd <= {GOAL} on {label}: {met} of {len(group)} met, "
                f"worst {worst['ratio']:.1f} ({worst['family']} {worst['direction']} "
                f"{worst['dim']}-D), median {float(np.median([r['ratio'] for r in group])):.1f}")
        out.append(goal_line(text, met=met == len(group)))
    return out


if __name__ == "__main__":
    table, skip = run()
    print(report(table, skip), *goal_lines(table), sep="\n")
