"""cddlib's text formats: ``.ine`` (H-representation) and ``.ext`` (V-representation).

An H row ``b a1 ... ad`` means ``b + a . x >= 0``; a V row ``1 v1 ... vd`` is a point and
``0 r1 ... rd`` a ray. ``linearity k i1 ... ik`` lists the 1-based rows that are equalities (H)
or lines (V). ``integer`` and ``rational`` entries (``p/q``) are read exactly into floats.

Strict reading: a file holds one representation, exactly the declared number of rows (a row
beyond them is an error, not dropped), at least two columns, and numbers of at most
:data:`MAX_NUMBER_CHARS` characters and magnitude at most :data:`MAX_MAGNITUDE` (so that products
and norms of the double description stay finite). A V file with no rows is the empty set. Every
error names the line.

This module parses and formats text only; reading and writing files is the caller's job.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from feasibility.exceptions import PolyhedronError
from feasibility.polyhedra.h_polyhedron import HPolyhedron
from feasibility.polyhedra.v_polyhedron import VPolyhedron

__all__ = ["MAX_MAGNITUDE", "MAX_NUMBER_CHARS", "CddData", "format_cdd", "parse_cdd"]

MAX_NUMBER_CHARS = 1000
"""Longest number token read (a float has 17 significant digits; more is not a float)."""
MAX_MAGNITUDE = 1e100
"""Largest |x| of an entry: squares and products of a few entries stay far from overflow."""

_DECIMAL = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")
_RATIONAL = re.compile(r"([+-]?\d+)/(\d+)")


@dataclass(frozen=True)
class CddData:
    """A parsed cddlib file.

    Attributes:
        polyhedron: the H- or V-polyhedron it describes. A V file with rays or lines but no
            point is read as a cone (the origin is added as its vertex), as cddlib does.
        number_type: the declared number type ("integer", "rational" or "real").
        comments: the comment and name lines before the representation keyword.
        vertex_free_cone: True for a V file that lists no point (cddlib's homogeneous cone).
    """

    polyhedron: HPolyhedron | VPolyhedron
    number_type: str
    comments: tuple[str, ...] = ()
    vertex_free_cone: bool = False


def _shown(token: str) -> str:
    return repr(token) if len(token) <= 40 else f"{token[:20]!r}... ({len(token)} characters)"


def _number(token: str, line_no: int) -> float:
    """The float of a decimal or ``p/q`` token (exactly rounded)."""
    if len(token) > MAX_NUMBER_CHARS:
        raise PolyhedronError(f"line {line_no}: number {_shown(token)} is longer than "
                              f"{MAX_NUMBER_CHARS} characters")
    rational = _RATIONAL.fullmatch(token)
    try:
        if rational is not None:
            value = float(Fraction(int(rational.group(1)), int(rational.group(2))))
        elif _DECIMAL.fullmatch(token):
            value = float(token)
        else:
            raise PolyhedronError(f"line {line_no}: cannot read number {_shown(token)}")
    except ZeroDivisionError as exc:
        raise PolyhedronError(f"line {line_no}: number {_shown(token)} divides by zero") from exc
    except OverflowError:  # int/int too large for a float
        value = math.inf
    if not abs(value) <= MAX_MAGNITUDE:
        raise PolyhedronError(f"line {line_no}: number {_shown(token)} is larger in magnitude "
                              f"than {MAX_MAGNITUDE:g}, the most the conversion computes with")
    return value


@dataclass
class _Block:
    kind: str | None = None
    number_type: str = "real"
    linearity: tuple[int, ...] = ()
    comments: tuple[str, ...] = ()
    size: tuple[int, int] | None = None
    rows: tuple[tuple[float, ...], ...] = ()


def _read_linearity(raw: str, line_no: int) -> tuple[int, ...]:
    parts = raw.split()
    try:
        count = int(parts[1])
        rows = tuple(int(p) for p in parts[2 : 2 + count])
    except (IndexError, ValueError) as exc:
        raise PolyhedronError(f"line {line_no}: malformed linearity line {raw!r}") from exc
    if len(rows) != count:
        raise PolyhedronError(f"line {line_no}: linearity announces {count} rows")
    return rows


def _read_matrix(lines: list[str], i: int, block: _Block) -> int:
    """Read the size line and the rows after 'begin' into `block`; return the next line index."""
    if i >= len(lines):
        raise PolyhedronError(f"line {i}: 'begin' is not followed by a size line")
    header = lines[i].split()
    i += 1
    size_line = i
    if len(header) < 2 or not all(t.isdigit() and len(t) <= 12 for t in header[:2]):
        raise PolyhedronError(f"line {i}: expected 'm n numbertype' with counts m >= 0 and "
                              f"n >= 2, got {_shown(lines[i - 1].strip())}")
    block.size = (int(header[0]), int(header[1]))
    if block.size[1] < 2:
        raise PolyhedronError(f"line {i}: a matrix has at least 2 columns (the constant and one "
                              f"coordinate), got {block.size[1]}")
    block.number_type = header[2].lower() if len(header) > 2 else "real"
    rows: list[tuple[float, ...]] = []
    while len(rows) < block.size[0]:
        if i >= len(lines):
            raise PolyhedronError(f"line {size_line}: declares {block.size[0]} rows, the file "
                                  f"holds {len(rows)}")
        tokens = lines[i].split()
        i += 1
        if not tokens:
            continue
        if tokens[0].lower() == "end":
            raise PolyhedronError(f"line {i}: 'end' after {len(rows)} rows; line {size_line} "
                                  f"declares {block.size[0]}")
        if len(tokens) != block.size[1]:
            raise PolyhedronError(f"line {i}: expected {block.size[1]} numbers, got {len(tokens)}")
        rows.append(tuple(_number(t, i) for t in tokens))
    block.rows = tuple(rows)
    while i < len(lines) and not lines[i].strip():
        i += 1
    if i < len(lines) and lines[i].strip().lower() != "end":
        raise PolyhedronError(f"line {i + 1}: expected 'end' after the {block.size[0]} rows "
                              f"declared on line {size_line}")
    return i


def _scan(text: str) -> _Block:
    lines = text.splitlines()
    block = _Block()
    comments: list[str] = []
    i = 0
    while i < len(lines):
        raw = lines[i].strip()
        i += 1
        low = raw.lower()
        if low.startswith(("h-representation", "v-representation")):
            kind = low[0].upper()
            if block.kind is not None and block.kind != kind:
                raise PolyhedronError(f"line {i}: a second representation ({raw.split()[0]}); "
                                      "a file holds either H- or V-representation")
            block.kind = kind
        elif low.startswith("linearity"):
            block.linearity = _read_linearity(raw, i)
        elif low == "begin":
            i = _read_matrix(lines, i, block)
        elif low == "end":
            break
        elif block.kind is None and raw:
            comments.append(raw)
    block.comments = tuple(comments)
    return block


def parse_cdd(text: str) -> CddData:
    """Parse cddlib ``.ine``/``.ext`` text (options after ``end`` are ignored, as cddlib does).

    Returns:
        A :class:`CddData` whose polyhedron is in the file's coordinates (x in R^d, d = n - 1).

    Raises:
        PolyhedronError: with the line number, when the text is not a valid cddlib file.
    """
    block = _scan(text)
    if block.kind is None or block.size is None:
        raise PolyhedronError("no 'H-representation'/'V-representation' block with 'begin'")
    m, n = block.size
    matrix = np.array(block.rows, dtype=float).reshape(m, n)
    lin = np.zeros(m, dtype=bool)
    for k in block.linearity:
        if not 1 <= k <= m:
            raise PolyhedronError(f"linearity row {k} is outside 1..{m}")
        lin[k - 1] = True
    d = n - 1
    if block.kind == "H":
        b, a = matrix[:, 0], -matrix[:, 1:]  # b + A' x >= 0  <=>  (-A') x <= b
        poly = HPolyhedron(a[~lin], b[~lin], a[lin], b[lin], dim=d)  # b + A' x = 0 on lin
        return CddData(poly, block.number_type, block.comments)
    if m == 0:  # no point and no ray: the empty set (not the cone {0})
        return CddData(VPolyhedron.empty(d), block.number_type, block.comments)
    kind_col = matrix[:, 0]
    if np.any((kind_col != 0) & (kind_col != 1)):
        raise PolyhedronError("V rows must start with 1 (point) or 0 (ray)")
    if np.any(kind_col[lin] != 0):
        raise PolyhedronError("a linearity row of a V-representation must be a ray (start with 0)")
    points = matrix[(kind_col == 1) & ~lin, 1:]
    rays = matrix[(kind_col == 0) & ~lin, 1:]
    cone = points.shape[0] == 0
    if cone:
        points = np.zeros((1, d))
    return CddData(VPolyhedron(points, rays, matrix[lin, 1:], dim=d), block.number_type,
                   block.comments, cone)


def _fmt(value: float) -> str:
    if value == 0:
        return "0"
    if float(value).is_integer() and abs(value) < 1e15:
        return str(int(value))
    return repr(float(value))


def format_cdd(poly: HPolyhedron | VPolyhedron, *, comments: tuple[str, ...] = (),
               vertex_free_cone: bool = False) -> str:
    """Format a polyhedron as cddlib text (``real`` number type, equalities/lines as linearity).

    Args:
        poly: the polyhedron.
        comments: lines written first, each prefixed by ``*``.
        vertex_free_cone: for a cone V-polyhedron, omit the origin (cddlib's homogeneous output).
    """
    out = [f"* {c}" for c in comments]
    if isinstance(poly, HPolyhedron):
        body = np.vstack([
            np.hstack([poly.b_eq[:, None], -poly.A_eq]),
            np.hstack([poly.b[:, None], -poly.A]),
        ])
        n_lin = poly.n_equalities
        out.append("H-representation")
    else:
        verts = poly.vertices
        if vertex_free_cone and poly.is_cone and (poly.rays.shape[0] or poly.lines.shape[0]):
            verts = verts[:0]
        body = np.vstack([
            np.hstack([np.zeros((poly.lines.shape[0], 1)), poly.lines]),
            np.hstack([np.ones((verts.shape[0], 1)), verts]),
            np.hstack([np.zeros((poly.rays.shape[0], 1)), poly.rays]),
        ])
        n_lin = poly.lines.shape[0]
        out.append("V-representation")
    if n_lin:
        out.append("linearity " + " ".join(str(k) for k in [n_lin, *range(1, n_lin + 1)]))
    out.append("begin")
    out.append(f" {body.shape[0]} {poly.dim + 1} real")
    out.extend(" " + " ".join(_fmt(v) for v in row) for row in body)
    out.append("end")
    return "\n".join(out) + "\n"
