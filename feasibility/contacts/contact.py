"""The contact family's base: a contact's wrench set in face (H) and span (V) form (thesis 3.4).

Every contact model is a pointed polyhedral cone C = cone{g_k} of local wrenches (f, tau) about
the contact origin in contact axes, with every generator normalised to f_z = 1, cut by the
unilateral bound f_z >= fmin (3.27) and an optional f_z <= fmax:

- face form: the unilateral row -f_z <= -fmin first (row 1 of (3.42)), then the model's
  homogeneous rows (and equality rows where the set is flat, e.g. no friction), then
  f_z <= fmax if given;
- span form: fmin = 0 and no fmax: the cone (origin vertex, rays g_k); fmin > 0: vertices
  fmin g_k plus rays g_k; with fmax: the polytope with vertices fmin g_k (or the origin) and
  fmax g_k. This holds because every nonzero element of C has f_z > 0.

Subclasses supply the cone (``_cone_rows``, ``_cone_generators``) and ``force_points``.
Torques follow tau = r x f (thesis (3.29), the recommendation of thesis-ch3.md A1), so the CoP
is p = (-tau_y / f_z, +tau_x / f_z).
"""

from __future__ import annotations

import abc
from dataclasses import dataclass
from functools import cached_property

import numpy as np
import numpy.typing as npt

from feasibility.contacts.friction_pyramid import PyramidSpec, as_real, check_friction
from feasibility.exceptions import InvalidInputError, NumericalError
from feasibility.polyhedra.double_description import v_to_h
from feasibility.polyhedra.h_polyhedron import HPolyhedron
from feasibility.polyhedra.v_polyhedron import VPolyhedron
from feasibility.spatial import ReferenceFrame, Transform
from feasibility.wrench import wrench_to_contact_matrix, wrench_to_world_matrix

__all__ = ["Contact", "ContactWrenchCone"]

_E_FZ = np.eye(6)[2]


@dataclass(frozen=True)
class ContactWrenchCone:
    """The wrenches one contact can apply to the robot, in both forms, in one frame.

    Attributes:
        h: face form A w <= b, A_eq w = b_eq (w = (f [N], tau [N·m])).
        v: span form (vertices, rays) of the same set.
        frame: CONTACT (about the contact origin, contact axes) or WORLD (about the world
            origin, world axes).
    """

    h: HPolyhedron
    v: VPolyhedron
    frame: ReferenceFrame


class Contact(abc.ABC):
    """A unilateral frictional contact with a pose in the world (thesis 3.4, Fig. 3.11).

    Attributes:
        name: label, unique within a stance.
        friction: Coulomb coefficient mu >= 0 (3.33); the pyramid turns it into linear rows.
        pyramid: the friction pyramid used at each force point.
        fmin: smallest normal force f_z [N] >= 0 (3.27).
        fmax: largest normal force f_z [N] > fmin, or None for no bound.
        transform_contact_to_world: pose of the contact frame (z = surface normal into the
            robot, x = long side) in the world frame.
    """

    def __init__(
        self,
        name: str,
        transform_contact_to_world: Transform,
        *,
        friction: float,
        pyramid: PyramidSpec,
        fmin: float = 0.0,
        fmax: float | None = None,
    ) -> None:
        if not isinstance(name, str) or not name:
            raise InvalidInputError(f"name must be a non-empty string, got {name!r}")
        if not isinstance(transform_contact_to_world, Transform):
            raise InvalidInputError(
                "transform_contact_to_world must be a Transform, got "
                f"{type(transform_contact_to_world).__name__}"
            )
        if not isinstance(pyramid, PyramidSpec):
            raise InvalidInputError(f"pyramid must be a PyramidSpec, got {pyramid!r}")
        fmin_value = as_real(fmin, "fmin")
        if not fmin_value >= 0:
            raise InvalidInputError(f"fmin must be >= 0, got {fmin}")
        if not np.isfinite(fmin_value):
            raise InvalidInputError(f"fmin must be finite, got {fmin}")
        fmax_value = None if fmax is None else as_real(fmax, "fmax")
        if fmax_value is not None:
            if not np.isfinite(fmax_value):
                raise InvalidInputError(f"fmax must be finite or None, got {fmax}")
            if not fmax_value > fmin_value:
                raise InvalidInputError(f"fmax must be > fmin, got fmax={fmax} <= fmin={fmin}")
        self._name = name
        self._transform = transform_contact_to_world  # immutable (read-only arrays)
        self._friction = check_friction(friction)
        self._pyramid = pyramid
        self._fmin = fmin_value
        self._fmax = fmax_value

    # -- attributes -------------------------------------------------------------------------

    @property
    def name(self) -> str:
        """Label of the contact."""
        return self._name

    @property
    def friction(self) -> float:
        """Coulomb coefficient mu (dimensionless)."""
        return self._friction

    @property
    def pyramid(self) -> PyramidSpec:
        """The friction pyramid at each force point."""
        return self._pyramid

    @property
    def fmin(self) -> float:
        """Lower bound of the normal force f_z [N]."""
        return self._fmin

    @property
    def fmax(self) -> float | None:
        """Upper bound of the normal force f_z [N], or None."""
        return self._fmax

    @property
    def transform_contact_to_world(self) -> Transform:
        """Pose of the contact frame in the world frame."""
        return self._transform

    @property
    def position(self) -> np.ndarray:
        """Contact-frame origin [m] in the world frame, shape (3,)."""
        return self._transform.translation.copy()

    @property
    def normal(self) -> np.ndarray:
        """Contact z axis (surface normal into the robot) in world axes, unit, shape (3,)."""
        return self._transform.rotation[:, 2].copy()

    @cached_property
    def _world_force_points(self) -> np.ndarray:
        points = self._transform.apply(self.force_points())
        points.setflags(write=False)
        return points

    def world_force_points(self) -> np.ndarray:
        """Return :meth:`force_points` in the world frame [m], shape (k, 3), read-only."""
        return self._world_force_points

    # -- the model (subclasses) ---------------------------------------------------------------

    @abc.abstractmethod
    def force_points(self) -> np.ndarray:
        """Return the points [m] where point forces act, in the contact frame, shape (k, 3)."""

    @abc.abstractmethod
    def _cone_rows(self) -> tuple[np.ndarray, np.ndarray]:
        """Return the homogeneous rows (A (m, 6), A_eq (e, 6)) of the cone C, contact frame."""

    @abc.abstractmethod
    def _cone_generators(self) -> np.ndarray:
        """Return the distinct extreme rays of C with f_z = 1, contact frame, shape (k, 6)."""

    # -- face and span forms --------------------------------------------------------------------

    @cached_property
    def _face(self) -> HPolyhedron:
        a_cone, a_eq = self._cone_rows()
        rows = [-_E_FZ[None, :], a_cone]
        rhs = [np.array([-self._fmin]), np.zeros(a_cone.shape[0])]
        if self._fmax is not None:
            rows.append(_E_FZ[None, :])
            rhs.append(np.array([self._fmax]))
        return HPolyhedron(np.vstack(rows), np.concatenate(rhs), a_eq, np.zeros(a_eq.shape[0]),
                           dim=6)

    @cached_property
    def _span(self) -> VPolyhedron:
        g = self._cone_generators()
        low = self._fmin * g if self._fmin > 0 else np.zeros((1, 6))
        if self._fmax is None:
            return VPolyhedron(low, g, dim=6)
        return VPolyhedron(np.vstack([low, self._fmax * g]), dim=6)

    def face_matrix(self) -> HPolyhedron:
        """Return the face form {w : A w <= b, A_eq w = b_eq} of the contact's wrench set.

        Returns:
            Rows acting on the local wrench w = (f [N], tau [N·m]) about the contact origin, in
            contact axes: row 0 is -f_z <= -fmin (3.34), then the model rows (b = 0), then
            f_z <= fmax if given. Rows are not guaranteed irredundant (e.g. (3.42) keeps its
            CoP-x rows).
        """
        return self._face

    def span_matrix(self) -> VPolyhedron:
        """Return the span form of the same set as :meth:`face_matrix`, contact frame.

        Returns:
            Vertices and rays of local wrenches (f [N], tau [N·m]) about the contact origin,
            contact axes; rays are normalised to f_z = 1 (see the module docstring).
        """
        return self._span

    def wrench_cone(self, frame: ReferenceFrame = ReferenceFrame.WORLD) -> ContactWrenchCone:
        """Return the contact's wrench set in both forms, in `frame` (Fig. 3.11 step 1).

        Args:
            frame: CONTACT gives :meth:`face_matrix` and :meth:`span_matrix` unchanged; WORLD
                gives wrenches about the world origin in world axes: generators map by
                Ad(R, x)^{-T} and rows by A Ad(R, x)^T with b unchanged (thesis Fig. 3.11 step
                1 with the rotation kept, thesis-ch3.md A3).

        Returns:
            A :class:`ContactWrenchCone` with ``h``, ``v`` and ``frame``.
        """
        if frame is ReferenceFrame.CONTACT:
            return ContactWrenchCone(self._face, self._span, frame)
        if frame is not ReferenceFrame.WORLD:
            raise InvalidInputError(
                f"frame must be a ReferenceFrame (CONTACT or WORLD), got {frame!r}"
            )
        h = self._face
        to_contact = wrench_to_contact_matrix(self._transform)
        world_h = HPolyhedron(h.A @ to_contact, h.b, h.A_eq @ to_contact, h.b_eq, dim=6)
        world_v = self._span.linear_map(wrench_to_world_matrix(self._transform))
        return ContactWrenchCone(world_h, world_v, frame)

    def __repr__(self) -> str:
        return (f"{type(self).__name__}(name={self._name!r}, friction={self._friction}, "
                f"pyramid={self._pyramid}, fmin={self._fmin}, fmax={self._fmax})")


# -- helpers shared by the models ---------------------------------------------------------------


def point_force_generators(points_xy: np.ndarray, forces: np.ndarray) -> np.ndarray:
    """Return the wrenches (g, p x g) of each force g at each point p = (x, y, 0), contact frame.

    Args:
        points_xy: points [m] in the contact plane, shape (k, 2).
        forces: force directions, shape (n, 3).

    Returns:
        Wrenches about the contact origin, point-major order, shape (k n, 6).
    """
    k, n = points_xy.shape[0], forces.shape[0]
    p = np.column_stack([points_xy, np.zeros(k)])
    f = np.tile(forces, (k, 1))
    return np.hstack([f, np.cross(np.repeat(p, n, axis=0), f)])


def pyramid_forces(pyramid: PyramidSpec, friction: float) -> np.ndarray:
    """Return the distinct pyramid edges at f_z = 1: shape (n, 3), or (1, 3) for friction 0."""
    if friction == 0:
        return np.array([[0.0, 0.0, 1.0]])
    return pyramid.generators(friction)


def cop_polygon_rows(vertices_xy: np.ndarray) -> np.ndarray:
    """Return homogeneous rows that keep the CoP in a convex ccw polygon (thesis (3.32)).

    With p = (-tau_y / f_z, tau_x / f_z) (tau = r x f, A1) and edge e = v_{j+1} - v_j, the CoP
    is left of every edge: e x (p - v_j) >= 0, i.e. multiplied by f_z > 0, row . w <= 0 with
    row = (0, 0, e_x v_jy - e_y v_jx, -e_x, -e_y, 0) / |e|. For a rectangle these are the
    consistent rows 2-5 of (3.42).

    Returns:
        Rows acting on (f, tau), shape (k, 6).
    """
    nxt = np.roll(vertices_xy, -1, axis=0)
    e = nxt - vertices_xy
    rows = np.zeros((vertices_xy.shape[0], 6))
    rows[:, 2] = e[:, 0] * vertices_xy[:, 1] - e[:, 1] * vertices_xy[:, 0]
    rows[:, 3] = -e[:, 0]
    rows[:, 4] = -e[:, 1]
    return rows / np.linalg.norm(e, axis=1)[:, None]


FRICTIONLESS_EQUALITIES = np.eye(6)[[0, 1, 5]]
"""Equality rows f_x = f_y = tau_z = 0 of a frictionless area contact, shape (3, 6)."""


def cone_rows_by_double_description(generators: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Return the facets (A, A_eq) of cone{generators} by our double description (v_to_h).

    Args:
        generators: extreme rays, shape (k, 6).

    Returns:
        Unit inequality rows A (A w <= 0) and orthonormal equality rows (A_eq w = 0).

    Raises:
        NumericalError: if the computed facets do not pass through the origin.
    """
    h = v_to_h(VPolyhedron.cone(generators, dim=6))
    offsets = np.concatenate([h.b, h.b_eq])
    if offsets.size and float(np.max(np.abs(offsets))) > 1e-9:
        raise NumericalError(
            f"facets of a contact cone miss the origin by {float(np.max(np.abs(offsets))):.1e}"
        )
    return np.array(h.A), np.array(h.A_eq)


def as_extent(value: npt.ArrayLike, name: str) -> tuple[float, float]:
    """Return `value` as (min, max) with min < max, or raise naming `name`."""
    arr = np.array(value, dtype=float).ravel()
    if arr.shape != (2,):
        raise InvalidInputError(f"Expected {name} to have shape (2,) but got {arr.shape}")
    if not np.all(np.isfinite(arr)) or not arr[0] < arr[1]:
        raise InvalidInputError(
            f"{name} must be (min, max) with min < max, got ({arr[0]:g}, {arr[1]:g})"
        )
    return float(arr[0]), float(arr[1])
