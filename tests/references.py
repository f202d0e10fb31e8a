"""Slow, obviously correct references used to check the fast algorithms."""

from __future__ import annotations

import itertools
from fractions import Fraction

import numpy as np


def _solve_exact(a: list[list[Fraction]], b: list[Fraction]) -> list[Fraction] | None:
    """Gaussian elimination in rationals; None when the square system is singular."""
    n = len(a)
    m = [row[:] + [rhs] for row, rhs in zip(a, b, strict=True)]
    for col in range(n):
        pivot = next((r for r in range(col, n) if m[r][col] != 0), None)
        if pivot is None:
            return None
        m[col], m[pivot] = m[pivot], m[col]
        for r in range(n):
            if r != col and m[r][col] != 0:
                factor = m[r][col] / m[col][col]
                m[r] = [x - factor * y for x, y in zip(m[r], m[col], strict=True)]
    return [m[i][n] / m[i][i] for i in range(n)]


def exact_polytope_vertices(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Vertices of the bounded polytope {A x <= b}, by brute force in exact rational arithmetic.

    Every d-subset of rows is solved exactly (the float inputs are converted to Fractions
    exactly), kept if it satisfies every row exactly, and duplicates are merged exactly. Only
    for small inputs (d <= 4, m <= 14).
    """
    m, d = a.shape
    fa = [[Fraction(float(x)) for x in row] for row in a]
    fb = [Fraction(float(x)) for x in b]
    found: set[tuple[Fraction, ...]] = set()
    for rows in itertools.combinations(range(m), d):
        x = _solve_exact([fa[i] for i in rows], [fb[i] for i in rows])
        if x is None:
            continue
        if all(sum(ai * xi for ai, xi in zip(fa[j], x, strict=True)) <= fb[j] for j in range(m)):
            found.add(tuple(x))
    return np.array([[float(c) for c in v] for v in sorted(found)]).reshape(-1, d)


def minkowski_brute_force(points_a: np.ndarray, points_b: np.ndarray) -> np.ndarray:
    """All pairwise sums of two point sets (no pruning), shape (p*q, d)."""
    return (points_a[:, None, :] + points_b[None, :, :]).reshape(-1, points_a.shape[1])
