"""Chebyshev centre: the largest ball inside a polyhedron, by LP."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from feasibility.exceptions import EmptySetError
from feasibility.lp import LpStatus, solve_lp
from feasibility.polyhedra.h_polyhedron import HPolyhedron

__all__ = ["ChebyshevBall", "chebyshev_center"]


@dataclass(frozen=True)
class ChebyshevBall:
    """Centre (shape (d,)) and radius of the largest ball in P within its affine hull.

    The radius is inf for an unbounded ball (e.g. a half-space), 0 for a set with no relative
    interior in the equality subspace.
    """

    centre: np.ndarray
    radius: float


def chebyshev_center(h: HPolyhedron) -> ChebyshevBall:
    """Largest ball inside P = {A x <= b, A_eq x = b_eq}, measured within {A_eq x = b_eq}.

    LP: max r s.t. a_i x + r |P a_i| <= b_i, A_eq x = b_eq, where P projects onto null(A_eq).
    Coordinates and frame of the result are those of `h`.

    Raises:
        EmptySetError: if P is empty.
    """
    d = h.dim
    a = h.A
    if h.n_equalities:
        q, _ = np.linalg.qr(h.A_eq.T)
        a_proj = a - (a @ q) @ q.T
    else:
        a_proj = a
    norms = np.linalg.norm(a_proj, axis=1)
    c = np.concatenate([np.zeros(d), [-1.0]])
    res = solve_lp(
        c,
        A_ub=np.hstack([a, norms[:, None]]) if a.shape[0] else None,
        b_ub=h.b if a.shape[0] else None,
        A_eq=np.hstack([h.A_eq, np.zeros((h.n_equalities, 1))]) if h.n_equalities else None,
        b_eq=h.b_eq if h.n_equalities else None,
        bounds=[(None, None)] * d + [(0.0, None)],
    )
    if res.status is LpStatus.INFEASIBLE:
        raise EmptySetError("the polyhedron is empty: it has no Chebyshev centre")
    if res.status is LpStatus.UNBOUNDED:
        res2 = solve_lp(np.zeros(d), A_ub=a if a.shape[0] else None,
                        b_ub=h.b if a.shape[0] else None,
                        A_eq=h.A_eq if h.n_equalities else None,
                        b_eq=h.b_eq if h.n_equalities else None)
        return ChebyshevBall(res2.solution(), float("inf"))
    return ChebyshevBall(res.solution()[:d], float(res.solution()[d]))
