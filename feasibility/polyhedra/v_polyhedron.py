"""V-representation: P = conv(vertices) + cone(rays) + span(lines) (thesis Def. 3.7, eq. 3.47)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from feasibility.exceptions import PolyhedronError
from feasibility.polyhedra._arrays import as_matrix

__all__ = ["VPolyhedron"]


@dataclass(frozen=True, init=False)
class VPolyhedron:
    """A polyhedron in V-form: points, rays and lines stored one per row.

    P = conv(vertices) + cone(rays) + span(lines). Lineality is kept apart from rays (a line is
    not written as two opposite rays). A non-empty P has at least one vertex; a cone has the
    origin as its only vertex. No vertex at all means the empty set.

    Attributes:
        vertices: points, shape (p, d).
        rays: recession directions, shape (r, d).
        lines: a basis of the lineality space, shape (l, d).
    """

    vertices: np.ndarray
    rays: np.ndarray
    lines: np.ndarray

    def __init__(
        self,
        vertices: npt.ArrayLike | None = None,
        rays: npt.ArrayLike | None = None,
        lines: npt.ArrayLike | None = None,
        *,
        dim: int | None = None,
    ) -> None:
        if dim is None:
            for candidate in (vertices, rays, lines):
                arr = np.asarray(candidate) if candidate is not None else None
                if arr is not None and arr.ndim == 2:
                    dim = arr.shape[1]
                    break
        v = as_matrix(vertices, "vertices", dim)
        dim = v.shape[1]
        r = as_matrix(rays, "rays", dim)
        ln = as_matrix(lines, "lines", dim)
        if v.shape[0] == 0 and (r.shape[0] or ln.shape[0]):
            raise PolyhedronError(
                "a V-polyhedron with rays or lines needs at least one vertex "
                "(use the origin for a cone)"
            )
        object.__setattr__(self, "vertices", v)
        object.__setattr__(self, "rays", r)
        object.__setattr__(self, "lines", ln)

    @classmethod
    def empty(cls, dim: int) -> VPolyhedron:
        """Return the empty set of R^dim."""
        return cls(np.zeros((0, dim)), dim=dim)

    @classmethod
    def cone(cls, rays: npt.ArrayLike, lines: npt.ArrayLike | None = None, *,
             dim: int | None = None) -> VPolyhedron:
        """Build a cone: the conic hull of the rays plus the span of the lines (apex at 0)."""
        r = np.atleast_2d(np.asarray(rays, dtype=float))
        d = dim if dim is not None else r.shape[1]
        return cls(np.zeros((1, d)), r.reshape(-1, d), lines, dim=d)

    @property
    def dim(self) -> int:
        """Ambient dimension d."""
        return int(self.vertices.shape[1])

    @property
    def is_empty(self) -> bool:
        """True when P has no point."""
        return self.vertices.shape[0] == 0

    @property
    def is_bounded(self) -> bool:
        """True when P is a polytope (no rays, no lines); the empty set is bounded."""
        return self.rays.shape[0] == 0 and self.lines.shape[0] == 0

    @property
    def is_cone(self) -> bool:
        """True when P is a cone with apex at the origin (its only vertex is 0)."""
        return self.vertices.shape[0] == 1 and not np.any(self.vertices)

    def linear_map(self, matrix: npt.ArrayLike) -> VPolyhedron:
        """Return {M x : x in P} for any M, shape (e, d): every generator is mapped by M."""
        m = np.asarray(matrix, dtype=float)
        if m.ndim != 2 or m.shape[1] != self.dim:
            raise PolyhedronError(f"matrix must have {self.dim} columns, got shape {m.shape}")
        return VPolyhedron(self.vertices @ m.T, self.rays @ m.T, self.lines @ m.T, dim=m.shape[0])

    def translate(self, offset: npt.ArrayLike) -> VPolyhedron:
        """Return P + offset."""
        t = np.asarray(offset, dtype=float).reshape(self.dim)
        return VPolyhedron(self.vertices + t, self.rays, self.lines, dim=self.dim)

    def scaled(self, factor: float) -> VPolyhedron:
        """Return factor * P for factor >= 0 (rays and lines unchanged)."""
        if factor < 0:
            raise PolyhedronError(f"factor must be >= 0, got {factor}")
        return VPolyhedron(self.vertices * factor, self.rays, self.lines, dim=self.dim)

    def __repr__(self) -> str:
        return (f"VPolyhedron(dim={self.dim}, vertices={self.vertices.shape[0]}, "
                f"rays={self.rays.shape[0]}, lines={self.lines.shape[0]})")
