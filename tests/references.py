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


def robustness_by_cvxpy(stance, com: np.ndarray) -> tuple[str, float]:
    """The force-robustness SOCP written in cvxpy (solved on Clarabel through cvxpy's reduction).

    The reference for :func:`feasibility.stance.robustness.force_robustness`, which builds the
    same problem directly in Clarabel's conic form. Returns (cvxpy status, rho [N]).
    """
    import cvxpy as cp

    required = stance.required_contact_wrench(np.asarray(com, dtype=float))
    forces, rho, constraints = [], cp.Variable(), []
    total_f, total_tau = 0, 0
    for c in stance.contacts:
        rotation = c.transform_contact_to_world.rotation
        points = c.transform_contact_to_world.apply(c.force_points())
        normal_sum = 0
        for x in points:
            f = cp.Variable(3)
            local = rotation.T @ f
            constraints.append(cp.SOC(c.friction * local[2] - rho * np.sqrt(1 + c.friction**2),
                                      local[:2]))
            total_f = total_f + f
            total_tau = total_tau + cp.hstack([x[1] * f[2] - x[2] * f[1],
                                               x[2] * f[0] - x[0] * f[2],
                                               x[0] * f[1] - x[1] * f[0]])
            normal_sum = normal_sum + local[2]
            forces.append(f)
        constraints.append(normal_sum >= c.fmin)
        if c.fmax is not None:
            constraints.append(normal_sum <= c.fmax)
    constraints += [total_f == required[:3], total_tau == required[3:]]
    problem = cp.Problem(cp.Maximize(rho), constraints)
    problem.solve(solver=cp.CLARABEL)
    return problem.status, (float(rho.value) if rho.value is not None else float("nan"))
