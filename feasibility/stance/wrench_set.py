"""The overall support wrench set P(A, b) of a stance (thesis 3.6, Fig. 3.11).

Pipeline: each contact's polyhedron in the world frame (step 1), in V-form (step 2, the span form
every contact provides), Minkowski sum and its facets (steps 3-4: grown from support queries by
the double description, or pairwise with pruning; docs/minkowski.md). The result is the set of
total wrenches (f, tau) about the world origin, world axes, that the contacts can apply to the
robot.

Scaling: the whole computation runs in wrench coordinates about the centroid of the contacts,
with torques divided by a lever length L (the contacts' spread, at least
``Tolerances.length_scale``) and everything divided by a force scale, so the double description
compares numbers of one magnitude; the results are mapped back exactly (a linear change of
coordinates).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from feasibility.exceptions import InvalidInputError
from feasibility.polyhedra.certificates import CertificateReport, verify_pair
from feasibility.polyhedra.h_polyhedron import HPolyhedron
from feasibility.polyhedra.minkowski_sum import minkowski_sum_with_facets
from feasibility.polyhedra.v_polyhedron import VPolyhedron
from feasibility.spatial import ReferenceFrame, skew
from feasibility.stance.stance import Stance
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances

__all__ = ["StanceWrenchSet", "build_stance_wrench_set", "wrench_coordinates"]


@dataclass(frozen=True)
class WrenchCoordinates:
    """The scaled wrench coordinates w' = S T w used inside the pipeline.

    T shifts a wrench about the world origin to the reference point (torque about it), S divides
    forces by `force_scale` [N] and torques by force_scale * lever [N·m].
    """

    point: np.ndarray
    lever: float
    force_scale: float

    @property
    def matrix(self) -> np.ndarray:
        """S T, shape (6, 6): world-origin wrench -> scaled wrench about `point`."""
        s = np.diag(np.concatenate([np.full(3, 1.0 / self.force_scale),
                                    np.full(3, 1.0 / (self.force_scale * self.lever))]))
        shift = np.eye(6)
        shift[3:, :3] = skew(-self.point)  # tau_p = tau_O + (O - p) x f  (3.8)
        return s @ shift


def wrench_coordinates(stance: Stance, tolerances: Tolerances = DEFAULT_TOLERANCES
                       ) -> WrenchCoordinates:
    """Reference point (contact centroid [m]), lever [m] and force scale [N] for a stance."""
    points = np.array([c.position for c in stance.contacts]).reshape(-1, 3)
    centre = points.mean(axis=0)
    spread = float(np.max(np.linalg.norm(points - centre, axis=1))) if points.shape[0] else 0.0
    forces = [c.fmin for c in stance.contacts if c.fmin > 0]
    force_scale = float(np.mean(forces)) if forces else 1.0
    return WrenchCoordinates(centre, max(spread, tolerances.length_scale), force_scale)


@dataclass(frozen=True)
class StanceWrenchSet:
    """P(A, b): the total wrenches the contacts can apply to the robot (thesis Fig. 3.11).

    Attributes:
        h: facets {w : A w <= b, A_eq w = b_eq}, w = (f [N], tau [N·m]) about the world origin,
            world axes. Rows are unit-norm in the scaled coordinates (see ``scaled_rows``).
        v: vertices and extreme rays of the same set, same frame.
        coordinates: the scaling used inside the pipeline.
        seconds: wall time [s] of each step ("contacts", "minkowski_and_facets").
    """

    h: HPolyhedron
    v: VPolyhedron
    coordinates: WrenchCoordinates
    seconds: dict[str, float]

    @property
    def n_facets(self) -> int:
        """Number of facet (inequality) rows of P."""
        return self.h.n_inequalities

    @property
    def n_generators(self) -> int:
        """Number of vertices plus extreme rays (plus lineality directions) of P."""
        return self.v.vertices.shape[0] + self.v.rays.shape[0] + self.v.lines.shape[0]

    def verify(self, *, tolerances: Tolerances = DEFAULT_TOLERANCES) -> CertificateReport:
        """Check every facet against every generator in the scaled coordinates."""
        m = self.coordinates.matrix
        return verify_pair(self.h.linear_map(m), self.v.linear_map(m), tolerances=tolerances)


def build_stance_wrench_set(
    stance: Stance, *, tolerances: Tolerances = DEFAULT_TOLERANCES
) -> StanceWrenchSet:
    """Compute P(A, b) for a stance by the thesis pipeline (Fig. 3.11).

    Returns:
        A :class:`StanceWrenchSet` in the world frame, about the world origin.

    Raises:
        InvalidInputError: if the stance has no contact.
        NumericalError: if the double description meets an ambiguous sign test.
    """
    if not stance.contacts:
        raise InvalidInputError("the stance has no contact: there is no wrench set to build")
    t0 = time.perf_counter()
    coords = wrench_coordinates(stance, tolerances)
    m = coords.matrix
    summands = [c.wrench_cone(ReferenceFrame.WORLD).v.linear_map(m) for c in stance.contacts]
    t1 = time.perf_counter()
    v_scaled, h_scaled = minkowski_sum_with_facets(summands, tolerances=tolerances)
    t2 = time.perf_counter()
    m_inv = np.linalg.inv(m)
    h = HPolyhedron(h_scaled.A @ m, h_scaled.b, h_scaled.A_eq @ m, h_scaled.b_eq, dim=6)
    v = v_scaled.linear_map(m_inv)
    return StanceWrenchSet(h, v, coords, {"contacts": t1 - t0, "minkowski_and_facets": t2 - t1})
