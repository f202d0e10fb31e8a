"""MCB-ACT's CoM potential on P(A, b): d_k (6.96), F_res affine in the CoM (6.98), V_P (6.99).

The resultant support wrench about the world origin, world axes, for a horizontal CoM (x, y) and
the interaction wrenches the robot exerts on its environment (F_int^cpl, moved to the origin) is

    F_res(x, y) = F_int,W + m|g0| (0, 0, 1, y, -x, 0)          (6.98; tau = r x f, Def. 3.2)

Its distance to facet k of P(A, b) is d_k = (b_k - a_k^T F_res) / |a_k| (6.96), V_P = sum 1/d_k
(6.99) and the gradient force (6.100) is F_Pc = -k_P grad V_P: the thesis prints the 6x2 matrix
with the opposite sign (AMB-15, +k_P grad V_P, an ascent); docs/conventions.md records the fix.

:class:`ResultantPolytope` is P(A, b) in its minimal H-form (implicit equalities split off,
redundant rows removed by LP, rows unit-norm in world coordinates [N, N·m mixed, as the thesis
writes (6.96)], duplicates merged), so that no face counts twice in V_P (AMB-17). The barrier,
its gradient and its minimiser are :mod:`feasibility.stance.optimal_com`'s (one implementation).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from feasibility.exceptions import EmptySetError, InvalidInputError
from feasibility.polyhedra.h_polyhedron import HPolyhedron
from feasibility.polyhedra.redundancy import canonical_h
from feasibility.stance.optimal_com import BarrierOptimum, facet_barrier, minimise_facet_barrier
from feasibility.stance.wrench_set import StanceWrenchSet
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances

__all__ = ["ComPotential", "PotentialState", "ResultantPolytope", "wrenches_at_origin"]

#: rows whose unit (a_k, b_k) agree to this are one face [-, N]
_DUPLICATE_TOL = 1e-9


def wrenches_at_origin(points: npt.ArrayLike, wrenches: npt.ArrayLike) -> np.ndarray:
    """Return sum_i (f_i, tau_i + p_i x f_i) (6,) [N, N·m] about the world origin.

    `wrenches` (k, 6) act about `points` (k, 3), world axes; each is moved to the origin
    (Ad(I, p)^-T) and they are summed.
    """
    p = np.asarray(points, float).reshape(-1, 3)
    w = np.asarray(wrenches, float).reshape(-1, 6)
    f, tau = w[:, :3].sum(axis=0), w[:, 3:].sum(axis=0)
    px, py, pz = p.T  # p x f written out: np.cross costs ~20 us per call, once a control step
    fx, fy, fz = w[:, 0], w[:, 1], w[:, 2]
    moment = np.array([py @ fz - pz @ fy, pz @ fx - px @ fz, px @ fy - py @ fx])
    return np.concatenate([f, tau + moment])


@dataclass(frozen=True)
class ResultantPolytope:
    """P(A, b) = {F_res,W : a F <= b, a_eq F = b_eq} in its minimal form, world frame.

    Attributes:
        a: (r, 6) facet rows, unit Euclidean norm in world coordinates (f [N], tau [N·m]
            about the world origin), no two alike, none redundant.
        b: (r,) [N mixed with N·m, as (6.96)].
        a_eq: (e, 6) implicit equalities (a flat P: a point contact, a line of them).
        b_eq: (e,).
    """

    a: np.ndarray
    b: np.ndarray
    a_eq: np.ndarray
    b_eq: np.ndarray

    @classmethod
    def from_wrench_set(cls, wrench_set: StanceWrenchSet, *,
                        tolerances: Tolerances = DEFAULT_TOLERANCES) -> ResultantPolytope:
        """Return the minimal H-form of `wrench_set`'s P(A, b) (about the world origin).

        Redundancy is removed by LP (:func:`canonical_h`) in the pipeline's scaled wrench
        coordinates (forces and torques of one magnitude), then the rows are mapped back and
        normalised in world coordinates.

        Raises:
            EmptySetError: P(A, b) is empty.
        """
        scale = wrench_set.coordinates.matrix
        minimal = canonical_h(wrench_set.h.linear_map(scale), tolerances=tolerances)
        if _is_empty_marker(minimal):
            raise EmptySetError("P(A, b) is empty: the contacts can apply no wrench")
        world = minimal.linear_map(np.linalg.inv(scale))
        return cls.from_rows(world.A, world.b, world.A_eq, world.b_eq)

    @classmethod
    def from_rows(cls, a: npt.ArrayLike, b: npt.ArrayLike, a_eq: npt.ArrayLike | None = None,
                  b_eq: npt.ArrayLike | None = None) -> ResultantPolytope:
        """Normalise rows (world coordinates) and merge duplicates; no redundancy test."""
        a_arr = np.asarray(a, float).reshape(-1, 6)
        b_arr = np.asarray(b, float).reshape(-1)
        norms = np.linalg.norm(a_arr, axis=1)
        keep = norms > 0.0
        rows = np.hstack([a_arr[keep], b_arr[keep, None]]) / norms[keep, None]
        _, first = np.unique(np.round(rows / _DUPLICATE_TOL), axis=0, return_index=True)
        rows = rows[np.sort(first)]
        eq_a = np.zeros((0, 6)) if a_eq is None else np.asarray(a_eq, float).reshape(-1, 6)
        eq_b = np.zeros(0) if b_eq is None else np.asarray(b_eq, float).reshape(-1)
        return cls(rows[:, :6].copy(), rows[:, 6].copy(), eq_a, eq_b)

    @property
    def n_facets(self) -> int:
        """Number of facet rows r."""
        return int(self.a.shape[0])

    def distances(self, wrench: npt.ArrayLike) -> np.ndarray:
        """d_k = b_k - a_k^T F (r,) (6.96; unit rows) for F (6,) about the world origin."""
        return self.b - self.a @ np.asarray(wrench, float)

    def intersect(self, other: ResultantPolytope) -> ResultantPolytope:
        """P ∩ Q (rows stacked, duplicates merged; a shared facet counts once)."""
        return ResultantPolytope.from_rows(np.vstack([self.a, other.a]),
                                           np.concatenate([self.b, other.b]),
                                           np.vstack([self.a_eq, other.a_eq]),
                                           np.concatenate([self.b_eq, other.b_eq]))


def _is_empty_marker(h: HPolyhedron) -> bool:
    """Whether `h` is :meth:`HPolyhedron.empty`'s marker (0^T x <= -1)."""
    return bool(h.n_inequalities and np.any((np.abs(h.A).max(axis=1) == 0.0) & (h.b < 0.0)))


@dataclass(frozen=True)
class PotentialState:
    """V_P and its derivatives at one CoM (6.99)-(6.100).

    Attributes:
        value: V_P = sum 1/d_k [1/N] (inf outside the slice).
        gradient: grad V_P (2,) with respect to the CoM's world x, y [1/(N·m)].
        hessian: (2, 2).
        distances: d_k (r,) [N, N·m mixed].
    """

    value: float
    gradient: np.ndarray
    hessian: np.ndarray
    distances: np.ndarray

    @property
    def min_distance(self) -> float:
        """min_k d_k: > 0 inside P(A, b)."""
        return float(self.distances.min()) if self.distances.size else float("inf")


@dataclass(frozen=True)
class ComPotential:
    """V_P over the CoM's horizontal position for one contact set (6.96)-(6.99).

    Attributes:
        polytope: P(A, b) minimal (:class:`ResultantPolytope`).
        weight: m |g0| [N] (robot plus anything it carries rigidly).
    """

    polytope: ResultantPolytope
    weight: float

    def __post_init__(self) -> None:
        if not self.weight > 0.0:
            raise InvalidInputError(f"weight m|g0| must be > 0, got {self.weight}")
        if self.polytope.a_eq.shape[0] and np.abs(self.polytope.a_eq @ self.gain).max() > 1e-9:
            raise EmptySetError("P(A, b) is flat across the CoM's x-y: the slice has no interior")

    @property
    def gain(self) -> np.ndarray:
        """dF_res / d(x, y) (6, 2) [N·m/m] (6.98): rows tau_x = +m|g0| y, tau_y = -m|g0| x."""
        g = np.zeros((6, 2))
        g[3, 1] = self.weight
        g[4, 0] = -self.weight
        return g

    def offset(self, interaction: npt.ArrayLike | None = None) -> np.ndarray:
        """F_res at (x, y) = 0 (6,): F_int,W (robot on environment, about the origin) + m g0."""
        out = np.zeros(6) if interaction is None else np.array(interaction, float).reshape(6)
        out[2] += self.weight
        return out

    def resultant(self, xy: npt.ArrayLike, interaction: npt.ArrayLike | None = None
                  ) -> np.ndarray:
        """F_res,W (6,) [N, N·m] about the world origin, world axes (6.98)."""
        return self.offset(interaction) + self.gain @ np.asarray(xy, float).reshape(2)

    def evaluate(self, xy: npt.ArrayLike, interaction: npt.ArrayLike | None = None
                 ) -> PotentialState:
        """V_P, grad V_P, its Hessian and d_k at the CoM (x, y) [m] (6.96)-(6.99)."""
        value, grad, hess, d = facet_barrier(self.polytope.a, self.polytope.b,
                                             self.offset(interaction), self.gain, xy)
        return PotentialState(value, grad, hess, d)

    def descent_force(self, xy: npt.ArrayLike, interaction: npt.ArrayLike | None = None, *,
                      k_p: float) -> np.ndarray:
        """F_Pc = -k_P grad V_P (2,) [N] (6.100 with the sign corrected, AMB-15).

        Raises:
            EmptySetError: the CoM is outside the slice (some d_k <= 0): V_P is infinite there.
        """
        state = self.evaluate(xy, interaction)
        if not np.isfinite(state.value):
            raise EmptySetError("the CoM is outside the slice of P(A, b): V_P is infinite")
        return -k_p * state.gradient

    def minimiser(self, interaction: npt.ArrayLike | None = None, *,
                  start: npt.ArrayLike | None = None) -> BarrierOptimum:
        """Return argmin V_P (6.102) over the CoM's x, y [m] for these interaction wrenches.

        `start`: a first guess (e.g. the last minimiser), used when strictly inside the slice.

        Raises:
            EmptySetError, NumericalError: see :func:`minimise_facet_barrier`.
        """
        return minimise_facet_barrier(self.polytope.a, self.polytope.b,
                                      self.offset(interaction), self.gain, start=start)

    def matched_gain(self, stiffness: float, interaction: npt.ArrayLike | None = None, *,
                     at: npt.ArrayLike | None = None, softest: bool = True) -> float:
        """Return k_P [N^2·m] giving -k_P grad V_P the stiffness `stiffness` [N/m] at a point.

        The thesis gives no k_P (AMB-16): k_P times the smallest (`softest`, else the largest)
        eigenvalue of V_P's Hessian at `at` (default argmin V_P) equals `stiffness`, so the
        gradient controller is as stiff as a CoM compliance near its rest point.
        """
        point = self.minimiser(interaction).point if at is None else at
        eig = np.linalg.eigvalsh(self.evaluate(point, interaction).hessian)
        return float(stiffness / (eig.min() if softest else eig.max()))
