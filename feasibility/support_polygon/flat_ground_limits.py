r"""Closed-form support polygon on one horizontal plane with force limits and vertical loads.

:mod:`~feasibility.support_polygon.flat_ground` covers contacts on one horizontal plane without
fmin, fmax or loads. This module adds per-contact limits fmin_i <= f_zi <= fmax_i and loads
whose required wrench w0 + B c keeps f_x = f_y = tau_z = 0 for every CoM (vertical gravity,
vertical point loads). Then the contact forces can be vertical: horizontal forces at the plane
must sum to zero and add no moment about the plane's horizontal axes, so they change neither
the total f_z nor (tau_x, tau_y), and zero is always inside the friction cones (and needed only
for tau_z, which is zero). With CoPs q_i in the contact areas A_i, balance (3.52) reads

.. math:: \sum_i f_i = F_z, \qquad \sum_i f_i q_i = S(c) = (-\tau_y(c),\ \tau_x(c)),

so the set of feasible first moments is
:math:`\mathcal S = \bigcup_{f \in \Phi} \sum_i f_i A_i` over
:math:`\Phi = \{f : fmin \le f \le fmax, \sum f = F_z\}`. Its support function is
max over f in Phi of sum f_i h_{A_i}(d), a linear program whose optimum lies at a vertex of Phi
(at most one f_i strictly between its bounds), so S is the hull of the Minkowski sums
sum f_i A_i at Phi's vertices, and the polygon is its image under the affine map c(S) (the
inverse of the torque rows of B). The hull of those points is exact; the walk and the oracle
check it in the tests.
"""

from __future__ import annotations

import itertools
import math

import numpy as np

from feasibility.stance.stance import Stance
from feasibility.support_polygon.flat_ground import plane_areas

__all__ = ["MAX_POINTS", "flat_ground_limited_points"]

MAX_POINTS = 4096
"""Largest number of candidate points (Phi's vertices times the area corner combinations)
before the closed form declines (the LP walk is then faster)."""

_ZERO = 1e-12  # |f_x|, |f_y|, |tau_z| of the requirement, relative to its f_z (and per metre)


def _phi_vertices(lower: list[float], upper: list[float | None], total: float
                  ) -> list[list[float]]:
    """Vertices of {f : lower <= f <= upper, sum f = total} (at most one f_i free)."""
    n = len(lower)
    scale = max(1.0, abs(total))
    out: list[list[float]] = []
    for free in range(n):
        others = [i for i in range(n) if i != free]
        choices: list[tuple[float, ...]] = []
        for i in others:
            high_i = upper[i]
            choices.append((lower[i],) if high_i is None else (lower[i], high_i))
        for combo in itertools.product(*choices):
            value = total - sum(combo)
            high = upper[free]
            if value < lower[free] - 1e-12 * scale or (high is not None
                                                        and value > high + 1e-12 * scale):
                continue
            f = list(combo)
            f.insert(free, min(max(value, lower[free]), value if high is None else high))
            if f not in out:
                out.append(f)
    return out


def flat_ground_limited_points(stance: Stance) -> np.ndarray | None:
    """Return world x-y points [m] whose convex hull is the static polygon, or None.

    None when the closed form does not apply (not one horizontal plane, a requirement with a
    horizontal force or a tau_z, or more than ``MAX_POINTS`` candidates); an array of shape
    (0, 2) when no CoM balances (the limits cannot sum to the required f_z).
    """
    areas = plane_areas(stance)
    if areas is None:
        return None
    w0, b_mat = stance.required_contact_wrench_affine()
    f0, f1, fz, t0, t1, t2 = w0.tolist()
    b = b_mat.tolist()
    if not fz > 0.0:
        return None
    size = _ZERO * fz
    if max(abs(f0), abs(f1), abs(t2), *map(abs, b[0] + b[1] + b[2] + b[5])) > size:
        return None
    lower = [c.fmin for c in stance.contacts]
    upper = [c.fmax for c in stance.contacts]
    vertices = _phi_vertices(lower, upper, fz)
    if not vertices:
        return np.zeros((0, 2))
    if len(vertices) * math.prod(a.shape[0] for a in areas) > MAX_POINTS:
        return None
    forces = np.array(vertices)  # (V, n): every Phi vertex at once
    total = np.zeros((forces.shape[0], 1, 2))
    for i, area in enumerate(areas):  # the Minkowski sums, as all corner combinations
        total = (total[:, :, None, :] + forces[:, i, None, None, None] * area[None, None, :, :]
                 ).reshape(forces.shape[0], -1, 2)
    s = total.reshape(-1, 2)
    # S = (-tau_y, tau_x), tau = w0 + B c: c = M^-1 ((S_y, -S_x) - (t0, t1)), M = B[3:5],
    # written as c = S K + k0 for the rows S of s
    (a, bb), (c, d) = b[3], b[4]
    det = a * d - bb * c
    m_inv = ((d / det, -bb / det), (-c / det, a / det))
    k = np.array(((-m_inv[0][1], -m_inv[1][1]), (m_inv[0][0], m_inv[1][0])))
    k0 = np.array((-(m_inv[0][0] * t0 + m_inv[0][1] * t1), -(m_inv[1][0] * t0 + m_inv[1][1] * t1)))
    return s @ k + k0

