"""The contact map (grasp/stance matrix) and its internal-stress null space (3.25, 3.45).

The contact map Ad_sup^T = [Ad_1^T ... Ad_n^T] moves every contact wrench (world axes, about its
contact point x_i) rigidly to one point x_c, with blocks Ad(I, x_c - x_i)^T (3.21)-(3.26):
f_c = f_i and tau_c = tau_i + (x_i - x_c) x f_i (3.8). Its null space holds the internal
stress: contact wrenches that add up to zero at x_c (thesis 3.3, Fig. 3.3); any basis of it can
play the role of E in (3.45).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from feasibility.exceptions import InvalidInputError
from feasibility.spatial import skew
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances

__all__ = ["contact_map", "internal_stress_basis"]


def contact_map(contact_points: npt.ArrayLike, point: npt.ArrayLike) -> np.ndarray:
    """Return the contact map Ad_sup^T that sums contact wrenches about `point` (3.25).

    Args:
        contact_points: x_i [m], world frame, shape (n, 3), n >= 1.
        point: x_c [m], world frame, shape (3,), e.g. the CoM or the world origin.

    Returns:
        G, shape (6, 6n): G @ (F_1; ...; F_n) is the total wrench (f [N], tau [N·m]) about
        `point` in world axes, where each F_i = (f_i, tau_i) is about x_i in world axes. Block i
        is Ad(I, x_c - x_i)^T = [[I, 0], [S(x_i - x_c), I]].
    """
    p = np.array(contact_points, dtype=float)
    if p.ndim != 2 or p.shape[1] != 3 or p.shape[0] < 1:
        raise InvalidInputError(
            f"Expected contact_points to have shape (n, 3) with n >= 1 but got {p.shape}"
        )
    c = np.array(point, dtype=float).ravel()
    if c.shape != (3,):
        raise InvalidInputError(f"Expected point to have shape (3,) but got {c.shape}")
    if not (np.all(np.isfinite(p)) and np.all(np.isfinite(c))):
        raise InvalidInputError("contact_points and point must be finite")
    g = np.zeros((6, 6 * p.shape[0]))
    for i, x_i in enumerate(p):
        g[:, 6 * i:6 * i + 6] = np.eye(6)
        g[3:, 6 * i:6 * i + 3] = skew(x_i - c)
    return g


def internal_stress_basis(
    contact_map_matrix: npt.ArrayLike, *, tolerances: Tolerances = DEFAULT_TOLERANCES
) -> np.ndarray:
    """Return an orthonormal basis E of the null space of a contact map, by SVD (3.45).

    Args:
        contact_map_matrix: G from :func:`contact_map`, shape (6, 6n).
        tolerances: ``rank`` is the relative singular-value threshold.

    Returns:
        E, shape (6n, 6(n - 1)), with orthonormal columns and G @ E = 0: stacked contact
        wrenches (world axes, each about its contact point) that add up to zero.

    Raises:
        InvalidInputError: if G is not (6, 6n) or not of rank 6 (every contact map is).
    """
    g = np.array(contact_map_matrix, dtype=float)
    if g.ndim != 2 or g.shape[0] != 6 or g.shape[1] < 6 or g.shape[1] % 6:
        raise InvalidInputError(
            f"Expected contact_map_matrix to have shape (6, 6n) with n >= 1 but got {g.shape}"
        )
    if not np.all(np.isfinite(g)):
        raise InvalidInputError("contact_map_matrix must be finite")
    _, sigma, vt = np.linalg.svd(g, full_matrices=True)
    rank = int(np.sum(sigma > tolerances.rank * max(1.0, float(sigma[0]))))
    if rank != 6:
        raise InvalidInputError(f"contact_map_matrix must have rank 6, got rank {rank}")
    return vt[6:].T.copy()
