"""The most robust CoM: the minimiser of the facet barrier V_P on a slice of P(A, b) (6.96)-(6.99).

With the required support wrench affine in the horizontal CoM, w(x) = w0 + W x (thesis (6.98);
:meth:`Stance.required_contact_wrench_affine`), each facet a_k^T w <= b_k of P(A, b) is at the
distance (6.96)

    d_k(x) = (b_k - a_k^T (w0 + W x)) / |a_k|   [N, N·m mixed, as the thesis writes it]

and V_P(x) = sum_k 1 / d_k(x) (6.99) is convex on the slice's interior (each d_k is affine in x
and 1/d is convex for d > 0) and grows without bound at its boundary. :func:`minimise_facet_barrier`
finds its minimiser by damped Newton steps from the slice's Chebyshev centre (a strictly feasible
start), keeping every d_k > 0. Rows are normalised and duplicates removed first (the thesis
assumes no duplicate faces, its AMB-17). The function is pure (arrays in, arrays out) so that
MCB-ACT's gradient controller (6.100) can use the same potential.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt

from feasibility.exceptions import EmptySetError, NumericalError
from feasibility.polyhedra.chebyshev_center import chebyshev_center
from feasibility.polyhedra.h_polyhedron import HPolyhedron

if TYPE_CHECKING:
    from feasibility.stance.stance import Stance
    from feasibility.stance.wrench_set import StanceWrenchSet

__all__ = ["BarrierOptimum", "facet_barrier", "minimise_facet_barrier", "optimal_com"]

#: rows whose normalised (a_k, b_k) agree to this are one face
_DUPLICATE_TOL = 1e-9
#: a slice coordinate farther than this [m] from the start means V_P has no minimiser
_UNBOUNDED = 1e3


@dataclass(frozen=True)
class BarrierOptimum:
    """The minimiser of V_P over the slice.

    Attributes:
        point: argmin V_P (k,) in the slice's coordinates (the CoM's world x, y [m]).
        potential: V_P there [1/N] (6.99).
        distances: d_k there (r,) of the deduplicated facets (6.96).
        gradient: grad V_P there (k,) (~0 at convergence).
        start: the point the search started from (k,): the slice's Chebyshev centre, or the
            caller's guess when strictly inside.
        iterations: Newton steps taken.
    """

    point: np.ndarray
    potential: float
    distances: np.ndarray
    gradient: np.ndarray
    start: np.ndarray
    iterations: int


def _unique_rows(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    norms = np.linalg.norm(a, axis=1)
    keep = norms > 0.0
    rows = np.hstack([a[keep], b[keep, None]]) / norms[keep, None]
    _, first = np.unique(np.round(rows / _DUPLICATE_TOL), axis=0, return_index=True)
    first = np.sort(first)
    return rows[first, :-1], rows[first, -1]


def facet_barrier(a: np.ndarray, b: np.ndarray, offset: np.ndarray, gain: np.ndarray,
                  x: npt.ArrayLike) -> tuple[float, np.ndarray, np.ndarray, np.ndarray]:
    """Return (V_P, grad (k,), Hessian (k, k), d (r,)) at `x` for unit rows `a`, `b` (6.99).

    d_k = b_k - a_k^T (offset + gain x); V_P = sum 1/d_k, grad = sum c_k / d_k^2 and
    Hessian = sum 2 c_k c_k^T / d_k^3 with c_k = gain^T a_k. Infinite V_P where some d_k <= 0.
    """
    c = a @ gain
    d = b - a @ offset - c @ np.asarray(x, float)
    if np.any(d <= 0.0):
        return float("inf"), np.zeros(gain.shape[1]), np.zeros((gain.shape[1],) * 2), d
    inv = 1.0 / d
    grad = c.T @ inv**2
    hess = 2.0 * (c * inv[:, None] ** 3).T @ c
    return float(inv.sum()), grad, hess, d


def minimise_facet_barrier(a: npt.ArrayLike, b: npt.ArrayLike, offset: npt.ArrayLike,
                           gain: npt.ArrayLike, *, tolerance: float = 1e-15,
                           max_iterations: int = 100,
                           start: npt.ArrayLike | None = None) -> BarrierOptimum:
    """Return argmin_x sum_k 1/d_k(x), d_k = (b_k - a_k^T (offset + gain x)) / |a_k| (6.96).

    Args:
        a: facet rows (r, n) of P = {w : a w <= b} (the wrench set's inequalities).
        b: (r,).
        offset: w0 (n,), the slice's origin.
        gain: W (n, k), the slice's directions (k = 2: the CoM's x, y).
        tolerance: stop when the Newton decrement squared is below `tolerance` times V_P.
        max_iterations: Newton steps at most.
        start: a first guess (k,) (the last minimiser, for a controller tracking a slowly
            moving slice); used when strictly inside, else the Chebyshev centre is.

    Raises:
        EmptySetError: the slice has no interior (no strictly feasible x).
        NumericalError: V_P has no minimiser (the slice is unbounded along a direction where no
            facet approaches) or Newton did not converge.
    """
    a_unit, b_unit = _unique_rows(np.asarray(a, float), np.asarray(b, float))
    offset = np.asarray(offset, float)
    gain = np.asarray(gain, float)
    first = None if start is None else np.array(start, dtype=float).reshape(gain.shape[1])
    if first is None or not np.isfinite(facet_barrier(a_unit, b_unit, offset, gain, first)[0]):
        ball = chebyshev_center(HPolyhedron(a_unit @ gain, b_unit - a_unit @ offset))
        if not ball.radius > 0.0:
            raise EmptySetError("the slice of P(A, b) has no interior: no CoM is strictly "
                                "feasible")
        first = np.asarray(ball.centre, float)
    x = first.copy()
    value, grad, hess, d = facet_barrier(a_unit, b_unit, offset, gain, x)
    for iteration in range(1, max_iterations + 1):
        try:
            step = -np.linalg.solve(hess, grad)
        except np.linalg.LinAlgError as exc:
            raise NumericalError("V_P has no minimiser: the slice is unbounded") from exc
        decrement = float(-grad @ step)
        if decrement <= tolerance * value:
            return BarrierOptimum(x, value, d, grad, first, iteration - 1)
        t = 1.0
        while True:  # backtracking (Armijo) inside the slice
            trial = x + t * step
            trial_value, trial_grad, trial_hess, trial_d = facet_barrier(a_unit, b_unit, offset,
                                                                          gain, trial)
            if trial_value <= value - 0.25 * t * decrement:
                break
            t *= 0.5
            if t < 1e-12:
                return BarrierOptimum(x, value, d, grad, first, iteration - 1)
        x, value, grad, hess, d = trial, trial_value, trial_grad, trial_hess, trial_d
        if np.linalg.norm(x - first) > _UNBOUNDED:
            raise NumericalError("V_P has no minimiser: the slice is unbounded")
    raise NumericalError(f"V_P minimisation did not converge in {max_iterations} steps")


def optimal_com(stance: Stance, wrench_set: StanceWrenchSet) -> BarrierOptimum:
    """Return the horizontal CoM [m] (world x, y) minimising V_P over the stance's slice of P.

    `stance` is a :class:`~feasibility.stance.Stance` (mass, gravity, loads), `wrench_set` its
    :class:`~feasibility.stance.StanceWrenchSet`. The slice is the support polygon's (3.55),
    with loads; equality rows of P (a flat set) must hold at every x of the slice.

    Raises:
        EmptySetError, NumericalError: see :func:`minimise_facet_barrier`.
    """
    w0, w_xy = stance.required_contact_wrench_affine()
    h = wrench_set.h
    if h.n_equalities and np.abs(h.A_eq @ w_xy).max() > 1e-9 * max(1.0, np.abs(h.A_eq).max()):
        raise EmptySetError("P(A, b) is flat across the CoM's x-y: the slice has no interior")
    return minimise_facet_barrier(h.A, h.b, w0, w_xy)
