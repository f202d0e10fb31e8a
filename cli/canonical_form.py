"""A canonical text layout for cddlib output: equal polyhedra print the same rows, same order.

Entries are rounded to 12 significant digits, then rows sorted lexicographically: inequalities
``(b, A)``, vertices and rays by their coordinates. Equality and lineality blocks are brought to
reduced row echelon form, the one basis of their span that does not depend on how it was found.
"""

from __future__ import annotations

import numpy as np

from feasibility.polyhedra import HPolyhedron, VPolyhedron

__all__ = ["canonical_layout"]

_DIGITS = 12


def _round(rows: np.ndarray) -> np.ndarray:
    """Round each entry to _DIGITS significant digits.

    Entries below 1e-13 of their row's largest entry (round-off) become exactly 0, as does -0.
    """
    if rows.size == 0:
        return rows
    scale = np.max(np.abs(rows), axis=1, keepdims=True)
    out = np.where(np.abs(rows) <= 1e-13 * scale, 0.0, rows)
    magnitude = np.where(out == 0, 1.0, np.abs(out))
    factor = 10.0 ** (_DIGITS - 1 - np.floor(np.log10(magnitude)))
    out = np.round(out * factor) / factor
    out[out == 0] = 0.0
    return out


def _sorted(rows: np.ndarray) -> np.ndarray:
    rows = _round(rows)
    if rows.shape[0] <= 1:
        return rows
    order = np.lexsort(rows.T[::-1])
    return rows[order]


def _rref(rows: np.ndarray, tol: float = 1e-9) -> np.ndarray:
    """Reduced row echelon form (pivots scaled to 1), rank rows only."""
    m = rows.astype(float).copy()
    pivot_row = 0
    for col in range(m.shape[1]):
        if pivot_row >= m.shape[0]:
            break
        best = pivot_row + int(np.argmax(np.abs(m[pivot_row:, col])))
        if abs(m[best, col]) <= tol:
            continue
        m[[pivot_row, best]] = m[[best, pivot_row]]
        m[pivot_row] /= m[pivot_row, col]
        others = np.arange(m.shape[0]) != pivot_row
        m[others] -= np.outer(m[others, col], m[pivot_row])
        pivot_row += 1
    return _round(m[:pivot_row])


def canonical_layout(poly: HPolyhedron | VPolyhedron) -> HPolyhedron | VPolyhedron:
    """Return the same polyhedron with its rows in the canonical layout (see module docstring)."""
    if isinstance(poly, HPolyhedron):
        ineq = _sorted(np.column_stack([poly.b, poly.A]))
        eq = _rref(np.column_stack([poly.A_eq, poly.b_eq]))
        return HPolyhedron(ineq[:, 1:], ineq[:, 0], eq[:, :-1], eq[:, -1], dim=poly.dim)
    rays = poly.rays
    if rays.shape[0]:
        rays = rays / np.max(np.abs(rays), axis=1, keepdims=True)
    return VPolyhedron(_sorted(poly.vertices), _sorted(rays), _rref(poly.lines), dim=poly.dim)
