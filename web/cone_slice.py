"""3-D slices of the total contact wrench set P(A, b), taken at the CoM, for display.

P(A, b) (thesis Fig. 3.11) holds the wrenches w = (f, tau_O) about the world origin O. About the
CoM c the torque is tau_c = tau_O - c x f (3.8), so w = (f, tau_c + S(c) f). Fixing one half
gives a 3-D polytope in the other:

- ``"force"``: the forces f [N] the contacts can apply at the CoM while producing the torque
  the stance requires about it: (A_f + A_tau S(c)) f <= b - A_tau tau_c;
- ``"torque"``: the torques tau_c [N·m] about the CoM that go with the required force:
  A_tau tau_c <= b - (A_f + A_tau S(c)) f.

The required point is inside the slice exactly when the (3.51) check passes, so the picture
shows why a stance fails: the required force (or torque) sticks out of the slice. Unbounded
slices are clipped by a box of half-width `clip` for drawing.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
import numpy.typing as npt
from scipy.spatial import ConvexHull, QhullError

from feasibility.exceptions import EmptySetError, NumericalError
from feasibility.polyhedra.double_description import h_to_v
from feasibility.polyhedra.h_polyhedron import HPolyhedron
from feasibility.spatial import skew
from feasibility.stance.wrench_set import StanceWrenchSet

__all__ = ["ConeSlice", "SliceKind", "slice_wrench_set"]

SliceKind = Literal["force", "torque"]


@dataclass(frozen=True)
class ConeSlice:
    """A 3-D slice of P(A, b) at the CoM.

    Attributes:
        kind: "force" (points are forces [N] at the CoM, world axes) or "torque" (torques
            [N·m] about the CoM, world axes).
        h: the slice {x : A x <= b} in those coordinates, clipped.
        vertices: (k, 3) vertices of the clipped slice; (0, 3) when it is empty.
        faces: (f, 3) triangles of its convex hull (indices into `vertices`).
        required: the required force [N] or torque [N·m] at the CoM, shape (3,).
        contains_required: True when `required` satisfies every row (to 1e-6 relative).
        clipped: True when a clip-box row is active at some vertex (the slice is unbounded or
            larger than the box).
    """

    kind: SliceKind
    h: HPolyhedron
    vertices: np.ndarray
    faces: np.ndarray
    required: np.ndarray
    contains_required: bool
    clipped: bool


def slice_wrench_set(wrench_set: StanceWrenchSet, required_origin: npt.ArrayLike,
                     com: npt.ArrayLike, *, kind: SliceKind, clip: float) -> ConeSlice:
    """Slice P(A, b) at the CoM, fixing the torque ("force" slice) or the force ("torque").

    Args:
        wrench_set: P(A, b) about the world origin, world axes.
        required_origin: the required contact wrench (f [N], tau [N·m]) about the world origin,
            shape (6,) (``Stance.required_contact_wrench``, (3.51)).
        com: CoM [m], world frame, shape (3,).
        kind: which half is the free variable.
        clip: half-width of the drawing box ([N] or [N·m]) centred on the origin.

    Returns:
        A :class:`ConeSlice` in the coordinates described there.

    Raises:
        NumericalError: the hull of the slice cannot be computed.
    """
    h = wrench_set.h
    a = np.vstack([h.A, h.A_eq, -h.A_eq]) if h.A_eq.size else h.A
    b = np.concatenate([h.b, h.b_eq, -h.b_eq]) if h.A_eq.size else h.b
    c = np.asarray(com, dtype=float).ravel()
    w = np.asarray(required_origin, dtype=float).ravel()
    f_req = w[:3]
    tau_c_req = w[3:] - np.cross(c, f_req)
    a_f, a_t = a[:, :3], a[:, 3:]
    a_force = a_f + a_t @ skew(c)
    if kind == "force":
        rows, rhs, required = a_force, b - a_t @ tau_c_req, f_req
    else:
        rows, rhs, required = a_t, b - a_force @ f_req, tau_c_req
    scale = np.maximum(np.linalg.norm(rows, axis=1), 1e-300)
    contains = bool(np.all(rows @ required - rhs <= 1e-6 * scale * max(1.0, clip)))
    box = np.vstack([np.eye(3), -np.eye(3)])
    sliced = HPolyhedron(np.vstack([rows, box]), np.concatenate([rhs, np.full(6, clip)]))
    try:
        vertices = h_to_v(sliced).vertices
    except EmptySetError:
        vertices = np.zeros((0, 3))
    faces = np.zeros((0, 3), dtype=np.int64)
    if vertices.shape[0] >= 4:
        try:
            faces = ConvexHull(vertices).simplices.astype(np.int64)
        except QhullError as exc:  # a flat slice: nothing to draw as a solid
            if np.linalg.matrix_rank(vertices - vertices.mean(axis=0), tol=1e-9) >= 3:
                raise NumericalError(f"cannot triangulate the wrench slice: {exc}") from exc
    clipped = bool(vertices.size and np.any(np.abs(np.abs(vertices) - clip) <= 1e-9 * clip))
    return ConeSlice(kind, sliced, vertices, faces, required, contains, clipped)
