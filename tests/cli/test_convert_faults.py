"""`stancelab convert` on hostile cddlib files: the right answer, or one line naming the file and
the line, exit 2, no warning, within a CPU-time and memory budget (tests/cli/bounded.py)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from feasibility.polyhedra import HPolyhedron, VPolyhedron, parse_cdd
from tests.cli.bounded import run_bounded


def _matrix(kind: str, rows: list[list[object]], *, declared: int | None = None,
            width: int | None = None) -> str:
    m = len(rows) if declared is None else declared
    n = len(rows[0]) if width is None else width
    body = "\n".join(" " + " ".join(str(v) for v in row) for row in rows)
    return f"{kind}-representation\nbegin\n {m} {n} real\n{body}\nend\n"


SQUARE = [[1, 1, 0], [1, -1, 0], [1, 0, 1], [1, 0, -1]]


def _simplex(d: int) -> str:
    rows = [[0] * (i + 1) + [1] + [0] * (d - i - 1) for i in range(d)] + [[1] + [-1] * d]
    return _matrix("H", rows)


def _cube(d: int) -> str:
    rows = []
    for i in range(d):
        for sign in (1, -1):
            row = [1] + [0] * d
            row[i + 1] = sign
            rows.append(row)
    return _matrix("H", rows)


# name -> (file text, the exact stderr after "error: FILE: ")
REFUSED = {
    "more_rows_than_declared": (_matrix("H", SQUARE, declared=3),
                                "line 7: expected 'end' after the 3 rows declared on line 3"),
    "fewer_rows_than_declared": (_matrix("H", SQUARE, declared=5),
                                 "line 8: 'end' after 4 rows; line 3 declares 5"),
    "both_h_and_v": ("H-representation\nV-representation\nbegin\n 1 3 real\n 1 0 0\nend\n",
                     "line 2: a second representation (V-representation); a file holds either "
                     "H- or V-representation"),
    "1e400": (_matrix("H", [[1, "1e400", 0], *SQUARE[1:]]),
              "line 4: number '1e400' is larger in magnitude than 1e+100, the most the "
              "conversion computes with"),
    "1e308": (_matrix("V", [[1, "1e308", 0], [1, "-1e308", 0], [1, 0, "1e308"]]),
              "line 4: number '1e308' is larger in magnitude than 1e+100, the most the "
              "conversion computes with"),
    "huge_rational": (_matrix("H", [[1, "1" + "0" * 400 + "/3", 0], *SQUARE[1:]]),
                      f"line 4: number {('1' + '0' * 19)!r}... (403 characters) is larger in "
                      "magnitude than 1e+100, the most the conversion computes with"),
    "rational_over_zero": (_matrix("H", [[1, "1/0", 0], *SQUARE[1:]]),
                           "line 4: number '1/0' divides by zero"),
    "5000_digits": (_matrix("H", [[1, "7" * 5000, 0], *SQUARE[1:]]),
                    f"line 4: number {('7' * 20)!r}... (5000 characters) is longer than 1000 "
                    "characters"),
    "nan": (_matrix("H", [[1, "nan", 0], *SQUARE[1:]]), "line 4: cannot read number 'nan'"),
    "negative_rows": ("H-representation\nbegin\n -3 3 real\n 1 1 0\nend\n",
                      "line 3: expected 'm n numbertype' with counts m >= 0 and n >= 2, got "
                      "'-3 3 real'"),
    "one_column": ("H-representation\nbegin\n 2 1 real\n 1\n 2\nend\n",
                   "line 3: a matrix has at least 2 columns (the constant and one coordinate), "
                   "got 1"),
    "200_cube": (_cube(200), "the output may have up to 8.3e+81 rows (upper bound theorem for "
                 "400 inequalities in dimension 200); convert refuses inputs whose bound "
                 "exceeds 1e+09"),
}


@pytest.fixture(scope="module")
def refused(tmp_path_factory) -> dict[str, tuple[Path, dict]]:
    folder = tmp_path_factory.mktemp("convert")
    files = {}
    for name, (text, _) in REFUSED.items():
        files[name] = folder / f"{name}.{'ext' if text.startswith('V') else 'ine'}"
        files[name].write_text(text)
    results = run_bounded([["convert", str(path)] for path in files.values()])
    return {name: (files[name], result) for name, result in zip(files, results, strict=True)}


@pytest.mark.parametrize("name", REFUSED)
def test_bad_cdd_files_give_one_line_naming_the_file_and_line(refused, name):
    path, result = refused[name]
    assert not result["out_of_time"]
    assert result["exit_code"] == 2, result
    assert result["stderr"] == f"error: {path}: {REFUSED[name][1]}\n"
    assert result["stdout"] == ""


def test_an_ext_without_rows_is_the_empty_set(run_cli, tmp_path):
    """Zero generators: the empty set (exit 1, an infeasible H-representation), not {0}."""
    path = tmp_path / "none.ext"
    path.write_text("V-representation\nbegin\n 0 3 real\nend\n")
    result = run_cli("convert", path)
    assert result.exit_code == 1, result.output
    out = parse_cdd(result.stdout).polyhedron
    assert isinstance(out, HPolyhedron)
    assert out.dim == 2
    # infeasible: some row reads 0 x <= b with b < 0 (cddlib writes the empty set as -1 >= 0)
    assert np.any((np.abs(out.A).max(axis=1) == 0) & (out.b < 0))


def test_the_200_simplex_converts_in_bounded_time_and_memory(tmp_path):
    """201 facets in R^200: the 201 vertices (0 and the unit vectors), well inside the budget."""
    path = tmp_path / "simplex.ine"
    path.write_text(_simplex(200))
    out = tmp_path / "simplex.ext"
    [result] = run_bounded([["convert", str(path), "-o", str(out)]], cpu_s=60)
    assert not result["out_of_time"]
    assert result["exit_code"] == 0, result
    assert result["stderr"] == f"wrote {out}\n"
    v = parse_cdd(out.read_text()).polyhedron
    assert isinstance(v, VPolyhedron)
    expected = np.vstack([np.zeros(200), np.eye(200)])
    got = v.vertices[np.lexsort(v.vertices.T[::-1])]
    assert np.allclose(got, expected[np.lexsort(expected.T[::-1])], atol=1e-12)
