"""Linear friction pyramids approximating the Coulomb cone (thesis (3.33), (3.37), Fig. 3.6).

All quantities are in the contact frame: z is the surface normal into the robot, x the long
side. A pyramid is a named, explicit choice (house rule): ``inner`` is inscribed in the Coulomb
cone sqrt(f_x^2 + f_y^2) <= mu f_z (its edges lie on the cone: conservative), ``outer`` is
circumscribed (its faces are tangent to the cone). Both are regular n-sided pyramids with one face
normal along +x. With 4 edges:

- inner: |f_x| <= (mu / sqrt 2) f_z and |f_y| <= (mu / sqrt 2) f_z, the thesis's (3.37);
- outer: |f_x| <= mu f_z and |f_y| <= mu f_z.
"""

from __future__ import annotations

import numbers
from dataclasses import dataclass
from typing import Literal

import numpy as np

from feasibility.exceptions import InvalidInputError

__all__ = ["PyramidSpec"]

_KINDS = ("inner", "outer")


def as_real(value: object, name: str) -> float:
    """Return a real scalar `value` as a float, or raise "<name> must be a number, got ..."."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise InvalidInputError(f"{name} must be a number, got {value!r}")
    return float(value)


def check_friction(friction: float) -> float:
    """Return `friction` as a float, or raise "friction must be >= 0, got ..." (thesis (3.33))."""
    mu = as_real(friction, "friction")
    if not np.isfinite(mu):
        raise InvalidInputError(f"friction must be finite, got {friction}")
    if not mu >= 0:
        raise InvalidInputError(f"friction must be >= 0, got {friction}")
    return mu


def _snap(values: np.ndarray) -> np.ndarray:
    """Set round-off entries (|v| < 1e-15, e.g. cos(pi/2)) to exactly 0 for exact axis faces."""
    out = values.copy()
    out[np.abs(out) < 1e-15] = 0.0
    return out


@dataclass(frozen=True)
class PyramidSpec:
    """A regular n-sided friction pyramid, inscribed or circumscribed (thesis (3.37)).

    Face j (j = 0..n-1) has the outward tangential normal at angle theta_j = 2 pi j / n from the
    contact x axis, and edge j lies at angle theta_j + pi / n, so face 0 is normal to +x.

    Attributes:
        kind: ``"inner"`` (edges on the Coulomb cone, faces at mu cos(pi/n)) or ``"outer"``
            (faces tangent to the cone, edges at mu / cos(pi/n)).
        edges: number of edges n >= 3 (4 gives the square pyramid of the thesis).
    """

    kind: Literal["inner", "outer"]
    edges: int = 4

    def __post_init__(self) -> None:
        if self.kind not in _KINDS:
            raise InvalidInputError(
                f"pyramid kind must be one of {list(_KINDS)}, got {self.kind!r}"
            )
        if isinstance(self.edges, bool) or not isinstance(self.edges, (int, np.integer)):
            raise InvalidInputError(f"pyramid edges must be an integer, got {self.edges!r}")
        if self.edges < 3:
            raise InvalidInputError(f"pyramid edges must be >= 3, got {self.edges}")
        object.__setattr__(self, "edges", int(self.edges))

    def mu_tilde(self, friction: float) -> float:
        """Return the face slope mu~: each face is n_j . f_t <= mu~ f_z (dimensionless).

        inner: mu cos(pi/n); outer: mu. For 4 edges inner gives the thesis's mu~ = mu/sqrt(2)
        of (3.37).

        Args:
            friction: Coulomb coefficient mu >= 0 (3.33).
        """
        mu = check_friction(friction)
        if self.kind == "inner":
            return mu / np.sqrt(2.0) if self.edges == 4 else mu * np.cos(np.pi / self.edges)
        return mu

    def edge_slope(self, friction: float) -> float:
        """Return |f_t| / f_z along each edge (dimensionless): inner mu, outer mu / cos(pi/n)."""
        mu = check_friction(friction)
        if self.kind == "inner":
            return mu
        return mu * np.sqrt(2.0) if self.edges == 4 else mu / np.cos(np.pi / self.edges)

    def generators(self, friction: float) -> np.ndarray:
        """Return the edge directions, normalised to f_z = 1, in the contact frame.

        Edge j is (s cos phi_j, s sin phi_j, 1) with phi_j = (2 j + 1) pi / n and s the edge
        slope; friction 0 gives n copies of (0, 0, 1).

        Args:
            friction: Coulomb coefficient mu >= 0.

        Returns:
            Forces (f_x, f_y, f_z) [N per N of normal force], shape (n, 3).
        """
        s = self.edge_slope(friction)
        phi = (2 * np.arange(self.edges) + 1) * np.pi / self.edges
        if self.edges == 4:  # exact (+-s/sqrt2, +-s/sqrt2): the inner edge is (mu/sqrt2, mu/sqrt2)
            c = np.array([1.0, -1.0, -1.0, 1.0]) / np.sqrt(2.0)
            d = np.array([1.0, 1.0, -1.0, -1.0]) / np.sqrt(2.0)
        else:
            c, d = _snap(np.cos(phi)), _snap(np.sin(phi))
        return np.column_stack([s * c, s * d, np.ones(self.edges)])

    def face_rows(self, friction: float) -> np.ndarray:
        """Return the face inequalities of the pyramid: row_j . f <= 0, in the contact frame.

        Row j is (cos theta_j, sin theta_j, -mu~) with theta_j = 2 pi j / n; for 4 edges the rows
        are (+-1, 0, -mu~) and (0, +-1, -mu~), rows 6-7 of (3.42) and the f_y analogue.

        Args:
            friction: Coulomb coefficient mu >= 0.

        Returns:
            Rows acting on (f_x [N], f_y [N], f_z [N]), shape (n, 3); they imply f_z >= 0 only
            together with the unilateral row of the contact.
        """
        m = self.mu_tilde(friction)
        theta = 2 * np.arange(self.edges) * np.pi / self.edges
        return np.column_stack([_snap(np.cos(theta)), _snap(np.sin(theta)),
                                np.full(self.edges, -m)])
