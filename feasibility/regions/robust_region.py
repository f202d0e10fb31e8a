r"""Acceleration and robust static regions: slices of P(A, b) at the gravito-inertial wrench.

For one CoM acceleration a at CoM height z, the region is the CoM (x, y) for which the
gravito-inertial requirement w(c, a) (:mod:`feasibility.regions.gravito_inertial`) lies in the
stance's wrench set P(A, b):

.. math:: S(a, z) = \{c_{xy} : A (w_0(a, z) + W(a) c_{xy}) \le b\}

the static polygon's slice (thesis 3.53-3.56) with gravity replaced by g - a. For a box of
accelerations Q, the robust region (Del Prete et al. 2016; Audren & Kheddar 2018) asks the same
for every a in Q. For a fixed c the requirement is affine in a, and P is convex, so feasibility
at the corners of Q implies it for the whole box:

.. math:: S_{robust}(Q, z) = \bigcap_{a \in \mathrm{corners}(Q)} S(a, z)

exactly: the rows of every corner's slice stacked, one 2-D H-form, clipped to a polygon by
:func:`~feasibility.regions.planar_h.polygon_of_h2`. Given P, each corner costs one matrix
product. For contacts on one horizontal plane with enough friction
S(a, z) is the static polygon shifted by (z - z0) a_xy / (|g| + a_z) (the ZMP relation), so the
robust region is the polygon eroded by the box's shifts; the tests check that closed form.
"""

from __future__ import annotations

import itertools
import time
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from feasibility.exceptions import InvalidInputError
from feasibility.polyhedra.h_polyhedron import HPolyhedron
from feasibility.polyhedra.projection import affine_slice
from feasibility.regions.cone_corners import needed_corners
from feasibility.regions.flat_robust import flat_robust_rows
from feasibility.regions.gravito_inertial import as_acceleration, gravito_inertial_affine
from feasibility.regions.planar_h import polygon_of_h2
from feasibility.stance.stance import Stance
from feasibility.stance.wrench_set import StanceWrenchSet, build_stance_wrench_set
from feasibility.support_polygon.ray_shooting import clip_box_centre
from feasibility.support_polygon.support_polygon import SupportPolygon
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances

__all__ = ["AccelerationBox", "acceleration_region", "robust_region", "stacked_slices"]


@dataclass(frozen=True)
class AccelerationBox:
    """An axis-aligned box of CoM accelerations [m/s^2], world axes.

    Attributes:
        lower: smallest (a_x, a_y, a_z), shape (3,).
        upper: largest (a_x, a_y, a_z), shape (3,), >= lower.
    """

    lower: np.ndarray
    upper: np.ndarray

    def __post_init__(self) -> None:
        lo, hi = as_acceleration(self.lower, "lower"), as_acceleration(self.upper, "upper")
        if np.any(hi < lo):
            raise InvalidInputError(f"acceleration box upper {hi.tolist()} is below its lower "
                                    f"{lo.tolist()}")
        object.__setattr__(self, "lower", lo)
        object.__setattr__(self, "upper", hi)

    @classmethod
    def cube(cls, half_width: float, *, vertical: bool = True) -> AccelerationBox:
        """|a_x|, |a_y| (and |a_z| when `vertical`) <= `half_width` [m/s^2]."""
        if not (np.isfinite(half_width) and half_width >= 0):
            raise InvalidInputError(f"acceleration half-width must be >= 0, got {half_width}")
        h = np.array([half_width, half_width, half_width if vertical else 0.0])
        return cls(-h, h)

    def corners(self) -> np.ndarray:
        """The distinct corners, shape (k, 3), k in {1, 2, 4, 8}."""
        axes = [(lo,) if lo == hi else (lo, hi)
                for lo, hi in zip(self.lower.tolist(), self.upper.tolist(), strict=True)]
        return np.array(list(itertools.product(*axes)), dtype=float)


def stacked_slices(stance: Stance, wrench_set: StanceWrenchSet, accelerations: np.ndarray,
                   height: float) -> tuple[HPolyhedron, np.ndarray]:
    """Rows of every acceleration's slice on the CoM (x, y), stacked, and each row's source.

    Returns:
        (H-form on world (x, y) [m], the index into `accelerations` of each inequality row).
    """
    a_rows, b_rows, a_eq, b_eq, owner = [], [], [], [], []
    for k, acc in enumerate(accelerations):
        w0, w = gravito_inertial_affine(stance, acc, height)
        h2 = affine_slice(wrench_set.h, w, w0)
        a_rows.append(h2.A)
        b_rows.append(h2.b)
        a_eq.append(h2.A_eq)
        b_eq.append(h2.b_eq)
        owner.append(np.full(h2.A.shape[0], k))
    return (HPolyhedron(np.vstack(a_rows), np.concatenate(b_rows), np.vstack(a_eq),
                        np.concatenate(b_eq), dim=2), np.concatenate(owner))


def walked_slices(stance: Stance, accelerations: np.ndarray, height: float,
                  tolerances: Tolerances) -> tuple[HPolyhedron, np.ndarray, np.ndarray] | None:
    """The same rows from each acceleration's own region by the span-LP walk (no P(A, b)).

    Each corner's region is :func:`~feasibility.support_polygon.ray_shooting.compute` on the
    :class:`AcceleratedStance` (``closed_form=False``); its edges' half-planes are stacked.
    Only the corners that the others do not imply are walked
    (:func:`~feasibility.regions.cone_corners.needed_corners`: 4 of a box's 8 for a stance
    without fmax and loads).
    Returns None if a corner's region is not a polygon with area (the caller slices P), else
    the rows, the index into `accelerations` of each row, and the mean of the corners'
    vertex centroids [m] (a candidate interior point of the intersection).
    """
    from feasibility.regions.gravito_inertial import AcceleratedStance
    from feasibility.support_polygon import ray_shooting
    from feasibility.support_polygon.support_polygon import PolygonKind

    a_rows, b_rows, owner, centroids = [], [], [], []
    for k in needed_corners(stance, accelerations).tolist():
        polygon = ray_shooting.compute(AcceleratedStance(stance, accelerations[k], height),
                                       tolerances=tolerances, closed_form=False)
        if polygon.kind is not PolygonKind.BOUNDED or polygon.A is None or polygon.b is None:
            return None
        a_rows.append(polygon.A)
        b_rows.append(polygon.b)
        owner.append(np.full(polygon.b.shape[0], k))
        centroids.append(polygon.vertices.mean(axis=0))
    return (HPolyhedron(np.vstack(a_rows), np.concatenate(b_rows)), np.concatenate(owner),
            np.mean(centroids, axis=0))


def _region(stance: Stance, accelerations: np.ndarray, height: float,
            wrench_set: StanceWrenchSet | None, tolerances: Tolerances,
            method: str, source: str = "slice") -> SupportPolygon:
    start = time.perf_counter()
    walked, path, interior = None, "slice", None
    if source == "walk" and wrench_set is None:
        walked, path = flat_robust_rows(stance, accelerations, height), "flat_ground"
        if walked is None:
            corners = walked_slices(stance, accelerations, height, tolerances)
            if corners is not None:
                walked, path, interior = (corners[0], corners[1]), "walk", corners[2]
    if walked is None:
        path = "slice"
        ws = wrench_set if wrench_set is not None else build_stance_wrench_set(
            stance, tolerances=tolerances)
        built = time.perf_counter()
        h2, owner = stacked_slices(stance, ws, accelerations, height)
    else:
        built = time.perf_counter()
        h2, owner = walked
    extras: dict[str, Any] = {"accelerations": accelerations, "height": float(height),
                              "source": "walk" if walked is not None else "slice", "path": path}
    polygon = polygon_of_h2(h2, centre=clip_box_centre(stance), tol=tolerances.margin_band,
                            method=method, start=start, extras=extras, interior=interior)
    extras["binding_acceleration"] = _binding(polygon, h2, owner, accelerations)
    extras["seconds"] = {"wrench_set": built - start, "slices": time.perf_counter() - built}
    return polygon


def _binding(polygon: SupportPolygon, h2: HPolyhedron, owner: np.ndarray,
             accelerations: np.ndarray) -> list[list[float] | None]:
    """Per edge (vertex i to i + 1), the acceleration whose slice has the edge as a facet."""
    v = polygon.vertices
    if v.shape[0] < 3 or h2.A.shape[0] == 0:
        return []
    mids = 0.5 * (v + np.roll(v, -1, axis=0))
    norms = np.maximum(np.linalg.norm(h2.A, axis=1), 1e-300)
    slack = (h2.b[None, :] - mids @ h2.A.T) / norms[None, :]  # (edges, rows) [m]
    rows = slack.argmin(axis=1)
    scale = max(1.0, float(np.abs(v).max()))
    return [accelerations[owner[r]].tolist() if slack[e, r] <= 1e-7 * scale else None
            for e, r in enumerate(rows)]


def acceleration_region(
    stance: Stance,
    acceleration: npt.ArrayLike,
    *,
    height: float,
    wrench_set: StanceWrenchSet | None = None,
    tolerances: Tolerances = DEFAULT_TOLERANCES,
    source: str = "slice",
) -> SupportPolygon:
    """CoM (x, y) [m], world frame, balanced while the CoM accelerates at `acceleration`.

    Args:
        stance: contacts, mass, gravity, loads.
        acceleration: CoM acceleration a [m/s^2], world axes, shape (3,).
        height: CoM height z [m], world frame (the torque of m a depends on it).
        wrench_set: the stance's P(A, b) if already built.
        tolerances: numerical thresholds.
        source: ``"slice"`` (slice P) or ``"walk"`` (the span-LP walk, no P), as for
            :func:`robust_region`.

    Returns:
        A :class:`SupportPolygon`, method ``"acceleration"``; ``extras`` holds
        ``"accelerations"`` (1, 3), ``"height"`` and the step timings.
    """
    acc = as_acceleration(acceleration)[None, :]
    _check_source(source)
    return _region(stance, acc, height, wrench_set, tolerances, "acceleration", source)


def _check_source(source: str) -> None:
    if source not in ("slice", "walk"):
        raise InvalidInputError(f"source must be 'slice' or 'walk', got {source!r}")


def robust_region(
    stance: Stance,
    box: AccelerationBox,
    *,
    height: float,
    wrench_set: StanceWrenchSet | None = None,
    tolerances: Tolerances = DEFAULT_TOLERANCES,
    source: str = "slice",
) -> SupportPolygon:
    """CoM (x, y) [m], world frame, balanced for every CoM acceleration in `box` (module doc).

    `source` ``"slice"`` slices P(A, b) (built unless given); ``"walk"`` walks each corner's
    region with the span LP instead (no P; faster when P is not at hand), falling back to the
    slices when a corner's region has no area. Both give the same polygon (the tests check).
    With ``"walk"``, contacts on one horizontal plane with enough friction for every corner
    take the closed form of :mod:`~feasibility.regions.flat_robust` instead of the walks.

    Returns:
        A :class:`SupportPolygon`, method ``"robust"``; ``extras`` holds ``"accelerations"``
        (the box corners, (k, 3)), ``"height"``, ``"binding_acceleration"`` (per edge, vertex i
        to i + 1, the corner whose slice gives that edge, or None), ``"source"`` and the step
        timings, and ``"path"``: ``"flat_ground"`` (the closed form), ``"walk"`` or ``"slice"``.
    """
    _check_source(source)
    return _region(stance, box.corners(), height, wrench_set, tolerances, "robust", source)
