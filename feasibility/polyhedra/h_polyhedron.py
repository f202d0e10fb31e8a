"""H-representation: P = {x : A x <= b, A_eq x = b_eq} (thesis Def. 3.6, eq. 3.46)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from feasibility.exceptions import PolyhedronError
from feasibility.polyhedra._arrays import as_matrix, as_vector

__all__ = ["HPolyhedron"]


@dataclass(frozen=True, init=False)
class HPolyhedron:
    """A polyhedron in H-form, with equality rows kept apart from inequalities.

    P = {x in R^d : A x <= b, A_eq x = b_eq}. Arrays are stored as read-only float64 copies.
    The frame of x is whatever the producer says (contact frame, world frame about the origin...).

    Attributes:
        A: inequality rows, shape (m, d).
        b: right-hand sides, shape (m,).
        A_eq: equality rows, shape (k, d).
        b_eq: right-hand sides, shape (k,).
    """

    A: np.ndarray
    b: np.ndarray
    A_eq: np.ndarray
    b_eq: np.ndarray

    def __init__(
        self,
        A: npt.ArrayLike | None = None,  # noqa: N803 (standard notation)
        b: npt.ArrayLike | None = None,
        A_eq: npt.ArrayLike | None = None,  # noqa: N803
        b_eq: npt.ArrayLike | None = None,
        *,
        dim: int | None = None,
    ) -> None:
        if dim is None:
            for candidate in (A, A_eq):
                arr = np.asarray(candidate) if candidate is not None else None
                if arr is not None and arr.ndim == 2:
                    dim = arr.shape[1]
                    break
        a = as_matrix(A, "A", dim)
        dim = a.shape[1]
        a_eq = as_matrix(A_eq, "A_eq", dim)
        object.__setattr__(self, "A", a)
        object.__setattr__(self, "b", as_vector(b, "b", a.shape[0]))
        object.__setattr__(self, "A_eq", a_eq)
        object.__setattr__(self, "b_eq", as_vector(b_eq, "b_eq", a_eq.shape[0]))

    @classmethod
    def whole_space(cls, dim: int) -> HPolyhedron:
        """Return R^dim (no rows)."""
        return cls(np.zeros((0, dim)), np.zeros(0))

    @classmethod
    def empty(cls, dim: int) -> HPolyhedron:
        """Return the empty set of R^dim, written as the single row 0 x <= -1."""
        return cls(np.zeros((1, dim)), -np.ones(1))

    @property
    def dim(self) -> int:
        """Ambient dimension d."""
        return int(self.A.shape[1])

    @property
    def n_inequalities(self) -> int:
        """Number of inequality rows m."""
        return int(self.A.shape[0])

    @property
    def n_equalities(self) -> int:
        """Number of equality rows k."""
        return int(self.A_eq.shape[0])

    @property
    def is_homogeneous(self) -> bool:
        """True when every right-hand side is zero, i.e. P is a cone."""
        return bool(not np.any(self.b) and not np.any(self.b_eq))

    def violations(self, points: npt.ArrayLike) -> np.ndarray:
        """Return the largest constraint violation of each point, shape (n,), in the units of b.

        Positive means outside; inequality rows give max(A x - b), equality rows |A_eq x - b_eq|.
        """
        x = np.atleast_2d(np.asarray(points, dtype=float))
        if x.shape[1] != self.dim:
            raise PolyhedronError(f"points must have {self.dim} columns, got shape {x.shape}")
        worst = np.full(x.shape[0], -np.inf)
        if self.n_inequalities:
            worst = np.maximum(worst, np.max(x @ self.A.T - self.b, axis=1))
        if self.n_equalities:
            worst = np.maximum(worst, np.max(np.abs(x @ self.A_eq.T - self.b_eq), axis=1))
        return worst

    def contains(self, points: npt.ArrayLike, *, tol: float = 1e-9) -> np.ndarray:
        """Return a boolean array, shape (n,): does each point satisfy every row within `tol`?

        `tol` is absolute, in the units of b, applied after rows are normalised to unit norm.
        """
        x = np.atleast_2d(np.asarray(points, dtype=float))
        normalized = self.normalized()
        return normalized.violations(x) <= tol

    def normalized(self) -> HPolyhedron:
        """Return the same set with every nonzero row scaled to unit Euclidean norm."""
        def scale(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
            norms = np.linalg.norm(a, axis=1)
            norms[norms == 0] = 1.0
            return a / norms[:, None], b / norms
        a, b = scale(self.A, self.b)
        a_eq, b_eq = scale(self.A_eq, self.b_eq)
        return HPolyhedron(a, b, a_eq, b_eq, dim=self.dim)

    def linear_map(self, matrix: npt.ArrayLike) -> HPolyhedron:
        """Return {M x : x in P} for an invertible M, shape (d, d).

        Rows map as A -> A M^{-1}; b is unchanged (thesis Fig. 3.11 step 1 uses this with
        M^{-1} = Ad(R_i, x_i)^T).
        """
        m = np.asarray(matrix, dtype=float)
        if m.shape != (self.dim, self.dim):
            raise PolyhedronError(
                f"matrix must have shape ({self.dim}, {self.dim}), got {m.shape}"
            )
        m_inv = np.linalg.inv(m)
        return HPolyhedron(self.A @ m_inv, self.b, self.A_eq @ m_inv, self.b_eq, dim=self.dim)

    def translate(self, offset: npt.ArrayLike) -> HPolyhedron:
        """Return P + offset."""
        t = as_vector(offset, "offset", self.dim)
        return HPolyhedron(self.A, self.b + self.A @ t, self.A_eq, self.b_eq + self.A_eq @ t,
                           dim=self.dim)

    def intersect(self, other: HPolyhedron) -> HPolyhedron:
        """Return P ∩ Q by stacking rows (no redundancy removal; see ``canonical``)."""
        if other.dim != self.dim:
            raise PolyhedronError(f"dimensions differ: {self.dim} and {other.dim}")
        return HPolyhedron(
            np.vstack([self.A, other.A]), np.concatenate([self.b, other.b]),
            np.vstack([self.A_eq, other.A_eq]), np.concatenate([self.b_eq, other.b_eq]),
            dim=self.dim,
        )

    def __repr__(self) -> str:
        return f"HPolyhedron(dim={self.dim}, inequalities={self.n_inequalities}, " \
               f"equalities={self.n_equalities})"
