"""A flat rectangular contact: the thesis's two-edge model (3.42) or the 4-corner CWC.

The rectangle is [x_min, x_max] x [y_min, y_max] in the contact frame (x the long side, z the
normal into the robot); the frame origin need not be its centre (TORO's foot: x in [-0.08, 0.13],
y in [-0.045, 0.05], thesis 3.4.2). Torques follow tau = r x f (A1 of thesis-ch3.md section 12),
so the CoP is p = (-tau_y / f_z, +tau_x / f_z).

Models (the ``model`` option):

- ``"thesis"``: (3.42) with the consistent CoP rows 2-5 of thesis-ch3.md section 4 and the
  rotational-friction rows 8-11 of two edge pyramids (front x = x_max, back x = x_min; width
  neglected). Needs a 4-edge pyramid: mu~ = mu / sqrt 2 (inner) or mu (outer). Its span form has
  16 rays at f_z = 1: f_x = +-mu~, tau_x in {y_min, y_max}, and an edge x_e with f_y = s mu~,
  tau_y = -x_e, tau_z = x_e f_y ("Derived V-representation").
- ``"corners"``: a friction pyramid at each corner (Caron et al. 2015). With 4 edges the face
  form is Caron's closed form (16 facets) moved from the centre to the frame origin; with other
  edge counts it is our double description of the span form.

:func:`thesis_printed_face_matrix` rebuilds (3.42) with the printed sign convention only to
document A1; it is not a contact model.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Literal

import numpy as np
import numpy.typing as npt

from feasibility.contacts.contact import (
    FRICTIONLESS_EQUALITIES,
    Contact,
    as_extent,
    cone_rows_by_double_description,
    cop_polygon_rows,
    point_force_generators,
    pyramid_forces,
)
from feasibility.contacts.friction_pyramid import PyramidSpec, as_real
from feasibility.exceptions import InvalidInputError
from feasibility.polyhedra.h_polyhedron import HPolyhedron
from feasibility.spatial import Transform, skew

__all__ = ["RectangleContact", "thesis_printed_face_matrix"]

_MODELS = ("corners", "thesis")


def _thesis_rows(ex: tuple[float, float], ey: tuple[float, float], mt: float) -> np.ndarray:
    """Rows 2-11 of (3.42), consistent convention (thesis-ch3.md section 4), shape (10, 6)."""
    (x0, x1), (y0, y1) = ex, ey
    return np.array([
        [0, 0, x0, 0, +1, 0],  # 2: p_x >= x_min  (x_min f_z + tau_y <= 0)
        [0, 0, -x1, 0, -1, 0],  # 3: p_x <= x_max
        [0, 0, y0, -1, 0, 0],  # 4: p_y >= y_min  (y_min f_z - tau_x <= 0)
        [0, 0, -y1, +1, 0, 0],  # 5: p_y <= y_max
        [+1, 0, -mt, 0, 0, 0],  # 6: f_x <= mu~ f_z
        [-1, 0, -mt, 0, 0, 0],  # 7: -f_x <= mu~ f_z
        [0, -x0, mt * x0, 0, mt, +1],  # 8-9: back edge pyramid (3.41), line 1
        [0, +x0, mt * x0, 0, mt, -1],
        [0, +x1, -mt * x1, 0, -mt, -1],  # 10-11: front edge pyramid (3.41), line 2
        [0, -x1, -mt * x1, 0, -mt, +1],
    ], dtype=float)


def _thesis_generators(
    ex: tuple[float, float], ey: tuple[float, float], mt: float
) -> np.ndarray:
    """The 16 rays of the thesis model at f_z = 1 (4 when mu~ = 0), shape (k, 6)."""
    signs = (-1.0, 1.0) if mt > 0 else (0.0,)
    rows = [
        [fx * mt, s * mt, 1.0, ty, -xe, xe * s * mt]
        for xe in (ex[1], ex[0]) for ty in ey for fx in signs for s in signs
    ]
    return np.array(rows)


def _caron_rows(ex: tuple[float, float], ey: tuple[float, float], mt: float) -> np.ndarray:
    """Caron et al. 2015's 16-facet CWC of a 4-corner rectangle, about the frame origin.

    About the centre c, with half-sizes X, Y and pyramid slope mu~: |f_x|, |f_y| <= mu~ f_z,
    |tau_x| <= Y f_z, |tau_y| <= X f_z and tau_min <= tau_z <= tau_max, where
    tau_min = -mu~ (X + Y) f_z + |Y f_x - mu~ tau_x| + |X f_y - mu~ tau_y| and
    tau_max = +mu~ (X + Y) f_z - |Y f_x + mu~ tau_x| - |X f_y + mu~ tau_y|. Rows are moved to
    the origin by tau_c = tau_o - c x f.
    """
    half_x, half_y = (ex[1] - ex[0]) / 2, (ey[1] - ey[0]) / 2
    m, big = mt, mt * (half_x + half_y)
    rows = [
        [1, 0, -m, 0, 0, 0], [-1, 0, -m, 0, 0, 0], [0, 1, -m, 0, 0, 0], [0, -1, -m, 0, 0, 0],
        [0, 0, -half_y, 1, 0, 0], [0, 0, -half_y, -1, 0, 0],
        [0, 0, -half_x, 0, 1, 0], [0, 0, -half_x, 0, -1, 0],
    ]
    for a in (-1, 1):
        for b in (-1, 1):
            rows.append([a * half_y, b * half_x, -big, -a * m, -b * m, -1])  # tau_z >= tau_min
            rows.append([a * half_y, b * half_x, -big, a * m, b * m, 1])  # tau_z <= tau_max
    centre = np.array([(ex[0] + ex[1]) / 2, (ey[0] + ey[1]) / 2, 0.0])
    to_centre = np.eye(6)
    to_centre[3:, :3] = -skew(centre)
    return np.array(rows, dtype=float) @ to_centre


def thesis_printed_face_matrix(
    *,
    extent_x: npt.ArrayLike,
    extent_y: npt.ArrayLike,
    mu_tilde: float,
    fmin: float = 0.0,
) -> HPolyhedron:
    """Return (3.42) with the printed CoP sign convention, only to reproduce A1.

    Rows 2-5 follow (3.31)/(3.36) as printed (p_x = +tau_y / f_z, p_y = -tau_x / f_z), with rows
    4-5 in the tau_x column as (3.36) requires (A2; the extracted table's tau_y column is a typo
    that would leave tau_x unbounded). Rows 1 and 6-11 equal the consistent model's. For an
    off-centre rectangle this set is wrong: TORO's x-CoP range shrinks to [-0.08, 0.08] m.

    Args:
        extent_x: (x_min, x_max) [m], contact frame.
        extent_y: (y_min, y_max) [m], contact frame.
        mu_tilde: pyramid slope mu~ >= 0 (3.37).
        fmin: unilateral bound f_z >= fmin [N] >= 0.

    Returns:
        The 11 rows A w <= b on the local wrench (f [N], tau [N·m]) about the contact origin.
    """
    ex, ey = as_extent(extent_x, "extent_x"), as_extent(extent_y, "extent_y")
    mt, low = as_real(mu_tilde, "mu_tilde"), as_real(fmin, "fmin")
    if not mt >= 0:
        raise InvalidInputError(f"mu_tilde must be >= 0, got {mu_tilde}")
    if not low >= 0:
        raise InvalidInputError(f"fmin must be >= 0, got {fmin}")
    rows = _thesis_rows(ex, ey, mt)
    (x0, x1), (y0, y1) = ex, ey
    rows[:4] = [[0, 0, x0, 0, -1, 0], [0, 0, -x1, 0, +1, 0],
                [0, 0, y0, +1, 0, 0], [0, 0, -y1, -1, 0, 0]]
    a = np.vstack([[0, 0, -1, 0, 0, 0], rows])
    b = np.zeros(11)
    b[0] = -low
    return HPolyhedron(a, b)


class RectangleContact(Contact):
    """A flat rectangular contact patch, model ``"thesis"`` (3.42) or ``"corners"``.

    Attributes (besides :class:`Contact`'s):
        extent_x: (x_min, x_max) [m] of the patch in the contact frame.
        extent_y: (y_min, y_max) [m] of the patch in the contact frame.
        model: ``"thesis"`` (two-edge rotational friction, (3.42)) or ``"corners"`` (a pyramid
            at each corner, Caron et al. 2015).
    """

    def __init__(
        self,
        name: str,
        transform_contact_to_world: Transform,
        *,
        extent_x: npt.ArrayLike,
        extent_y: npt.ArrayLike,
        friction: float,
        pyramid: PyramidSpec,
        model: Literal["thesis", "corners"] = "thesis",
        fmin: float = 0.0,
        fmax: float | None = None,
    ) -> None:
        super().__init__(name, transform_contact_to_world, friction=friction, pyramid=pyramid,
                         fmin=fmin, fmax=fmax)
        self._extent_x = as_extent(extent_x, "extent_x")
        self._extent_y = as_extent(extent_y, "extent_y")
        if model not in _MODELS:
            raise InvalidInputError(f"model must be one of {list(_MODELS)}, got {model!r}")
        if model == "thesis" and pyramid.edges != 4:
            raise InvalidInputError(
                "model 'thesis' needs a pyramid with 4 edges (mu~ of (3.37)), got "
                f"{pyramid.edges} edges; use model='corners'"
            )
        self._model = model

    @classmethod
    def centred(
        cls,
        name: str,
        transform_contact_to_world: Transform,
        *,
        size: npt.ArrayLike,
        friction: float,
        pyramid: PyramidSpec,
        model: Literal["thesis", "corners"] = "thesis",
        fmin: float = 0.0,
        fmax: float | None = None,
    ) -> RectangleContact:
        """Return a rectangle centred on the frame origin, size = (length_x, width_y) [m]."""
        s = np.array(size, dtype=float).ravel()
        if s.shape != (2,):
            raise InvalidInputError(f"Expected size to have shape (2,) but got {s.shape}")
        if not np.all(np.isfinite(s)) or not np.all(s > 0):
            raise InvalidInputError(
                f"size must be (length_x, width_y) with both > 0, got ({s[0]:g}, {s[1]:g})"
            )
        return cls(name, transform_contact_to_world, extent_x=(-s[0] / 2, s[0] / 2),
                   extent_y=(-s[1] / 2, s[1] / 2), friction=friction, pyramid=pyramid,
                   model=model, fmin=fmin, fmax=fmax)

    @property
    def extent_x(self) -> tuple[float, float]:
        """(x_min, x_max) [m] in the contact frame."""
        return self._extent_x

    @property
    def extent_y(self) -> tuple[float, float]:
        """(y_min, y_max) [m] in the contact frame."""
        return self._extent_y

    @property
    def model(self) -> Literal["thesis", "corners"]:
        """``"thesis"`` or ``"corners"``."""
        return self._model

    @property
    def mu_tilde(self) -> float:
        """Pyramid slope mu~ of (3.37): mu / sqrt 2 for the inner and mu for the outer 4-edge."""
        return self._pyramid.mu_tilde(self._friction)

    def corners(self) -> np.ndarray:
        """Return the corners [m] counter-clockwise from (x_min, y_min), contact frame, (4, 2)."""
        (x0, x1), (y0, y1) = self._extent_x, self._extent_y
        return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]])

    def force_points(self) -> np.ndarray:
        """Return the 4 corners [m] as points (x, y, 0) in the contact frame, shape (4, 3)."""
        return np.column_stack([self.corners(), np.zeros(4)])

    def _cone_rows(self) -> tuple[np.ndarray, np.ndarray]:
        if self._friction == 0:  # f_x = f_y = tau_z = 0 exactly, CoP in the rectangle
            return cop_polygon_rows(self.corners()), FRICTIONLESS_EQUALITIES.copy()
        return _ROWS[self._model](self), np.zeros((0, 6))

    def _cone_generators(self) -> np.ndarray:
        return _GENERATORS[self._model](self)


def _corner_rows(contact: RectangleContact) -> np.ndarray:
    if contact.pyramid.edges == 4:
        return _caron_rows(contact.extent_x, contact.extent_y, contact.mu_tilde)
    rows, _ = cone_rows_by_double_description(_corner_generators(contact))
    return rows


def _corner_generators(contact: RectangleContact) -> np.ndarray:
    return point_force_generators(contact.corners(),
                                  pyramid_forces(contact.pyramid, contact.friction))


_ROWS: dict[str, Callable[[RectangleContact], np.ndarray]] = {
    "thesis": lambda c: _thesis_rows(c.extent_x, c.extent_y, c.mu_tilde),
    "corners": _corner_rows,
}
_GENERATORS: dict[str, Callable[[RectangleContact], np.ndarray]] = {
    "thesis": lambda c: _thesis_generators(c.extent_x, c.extent_y, c.mu_tilde),
    "corners": _corner_generators,
}
