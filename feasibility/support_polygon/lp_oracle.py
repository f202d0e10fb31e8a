r"""The per-CoM LP oracle of static balance and the (slow, reference) polygon built from it.

The oracle answers one question per CoM position c = (x, y): is there a wrench distribution
F_i in P_i with G F = w_req(c) (the WDP of thesis 3.3, the "brute-force" check of 3.6)? It
solves the margin LP

.. math:: \max_{F, t} t \quad \text{s.t.} \quad \hat a_r F + t \le \hat b_r,\ A_{eq} F = b_{eq},
          \ G F = w_0 + B c,\ t \le m g

where the rows a_r are the contact inequality rows normalised to unit norm on the scaled
wrench (f, tau / L), so t is a margin in newtons: positive strictly inside, negative outside
(the smallest uniform relaxation that makes c feasible). The verdict has an UNCERTAIN band of
``tolerances.margin_band`` [N].

The polygon is built from the same constraints, with nothing shared with ray shooting but the
final convex-hull clean-up: from an interior point c0 (the CoM of largest margin), the boundary
along a ray c0 + r u is the largest feasible r (one LP, r >= 0: the polygon is star-shaped about
c0). Rays start at 16 equal angles from +x; a sector between two rays is split in two while the
boundary point on its bisector lies more than ``tolerances.margin_band`` [m] beyond the chord of
its ends (by convexity, a bisector point on the chord means a flat sector). The boundary points
are exact to LP precision; the refinement cuts each corner by about two margin bands, so the
polygon is within about 2 ``margin_band`` of the exact one (the tests allow 3). Polygons without
area (a point, a segment) are recognised from support points in 8 directions.

Bisection along each ray with the yes/no oracle would find the same points; one LP maximising r
along the ray finds each exactly, with about 25 times fewer LPs.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from feasibility.exceptions import InvalidInputError, NumericalError
from feasibility.lp import LpStatus, solve_lp
from feasibility.stance.stance import Stance
from feasibility.stance.wrench_distribution import (
    ContactConstraints,
    build_contact_constraints,
)
from feasibility.support_polygon.ray_shooting import (
    CLIP_BOX_HALF_WIDTH,
    clip_box_centre,
    finish_polygon,
)
from feasibility.support_polygon.support_polygon import PolygonKind, SupportPolygon
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances
from feasibility.verdict import Verdict, verdict_from_margin

__all__ = ["OracleVerdict", "compute", "lp_oracle_contains", "lp_oracle_margin"]

INITIAL_RAYS = 16
"""Number of equally spaced rays (the first along +x) before adaptive refinement."""

MIN_SECTOR = 1e-9
"""Smallest sector [rad] the refinement splits."""


@dataclass(frozen=True)
class OracleVerdict:
    """The oracle's answer for one CoM position.

    Attributes:
        verdict: FEASIBLE, INFEASIBLE or UNCERTAIN (|margin| <= tolerances.margin_band).
        margin: the LP margin t [N] (capped at the weight m g); -inf when even relaxed
            inequalities cannot meet the equalities.
    """

    verdict: Verdict
    margin: float


class _Oracle:
    """The stance's contact rows, scaled and normalised once, with the affine required wrench."""

    def __init__(self, stance: Stance, tolerances: Tolerances) -> None:
        cons: ContactConstraints = build_contact_constraints(stance)
        scale = np.tile(np.r_[np.ones(3), np.full(3, tolerances.length_scale)], cons.n_contacts)
        norms = np.linalg.norm(cons.A_ub * scale, axis=1)
        vacuous = (norms < 1e-15) & (cons.b_ub >= 0)
        if np.any((norms < 1e-15) & (cons.b_ub < 0)):
            raise InvalidInputError("a contact has an infeasible row 0 <= b with b < 0")
        self.a_ub = cons.A_ub[~vacuous] / norms[~vacuous, None]
        self.b_ub = cons.b_ub[~vacuous] / norms[~vacuous]
        self.a_eq, self.b_eq, self.g = cons.A_eq, cons.b_eq, cons.contact_map
        self.w0, self.b_mat = stance.required_contact_wrench_affine()
        self.n6 = 6 * cons.n_contacts
        self.cap = stance.weight
        self.count = 0

    def _solve(self, cost: np.ndarray, a_ub: np.ndarray, b_ub: np.ndarray, a_eq: np.ndarray,
               b_eq: np.ndarray, bounds: list[tuple[float | None, float | None]]
               ) -> np.ndarray | None:
        self.count += 1
        res = solve_lp(cost, A_ub=a_ub, b_ub=b_ub, A_eq=a_eq, b_eq=b_eq, bounds=bounds)
        if res.status is LpStatus.INFEASIBLE:
            return None
        if res.x is None:
            raise NumericalError(f"oracle LP is {res.status.value}")
        return res.x

    def margin(self, com_xy: np.ndarray) -> float:
        """Return max t at a fixed CoM (x, y) [N], -inf if the equalities cannot hold."""
        n = self.n6 + 1
        cost = np.zeros(n)
        cost[-1] = -1.0
        a_ub = np.hstack([self.a_ub, np.ones((self.a_ub.shape[0], 1))])
        a_eq = np.vstack([np.hstack([self.a_eq, np.zeros((self.a_eq.shape[0], 1))]),
                          np.hstack([self.g, np.zeros((6, 1))])])
        b_eq = np.concatenate([self.b_eq, self.w0 + self.b_mat @ com_xy])
        x = self._solve(cost, a_ub, self.b_ub, a_eq, b_eq,
                        [(None, None)] * self.n6 + [(None, self.cap)])
        return -np.inf if x is None else float(x[-1])

    def deepest(self, centre: np.ndarray, box: float) -> tuple[np.ndarray, float] | None:
        """Return the CoM (x, y) of largest margin in the box and that margin, or None."""
        n = self.n6 + 3
        cost = np.zeros(n)
        cost[-1] = -1.0
        a_ub = np.hstack([self.a_ub, np.zeros((self.a_ub.shape[0], 2)),
                          np.ones((self.a_ub.shape[0], 1))])
        a_eq = np.vstack([np.hstack([self.a_eq, np.zeros((self.a_eq.shape[0], 3))]),
                          np.hstack([self.g, -self.b_mat, np.zeros((6, 1))])])
        b_eq = np.concatenate([self.b_eq, self.w0])
        bounds = ([(None, None)] * self.n6 + [(centre[k] - box, centre[k] + box) for k in (0, 1)]
                  + [(None, self.cap)])
        x = self._solve(cost, a_ub, self.b_ub, a_eq, b_eq, bounds)
        return None if x is None else (x[self.n6:self.n6 + 2].copy(), float(x[-1]))

    def _free_com_lp(self, extra_cols: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(A_ub, A_eq) with extra CoM columns: G F - extra_cols z = w0 + ..."""
        k = extra_cols.shape[1]
        a_ub = np.hstack([self.a_ub, np.zeros((self.a_ub.shape[0], k))])
        a_eq = np.vstack([np.hstack([self.a_eq, np.zeros((self.a_eq.shape[0], k))]),
                          np.hstack([self.g, -extra_cols])])
        return a_ub, a_eq

    def ray(self, c0: np.ndarray, u: np.ndarray, r_max: float) -> float:
        """Return the largest r in [0, r_max] with c0 + r u feasible [m]."""
        a_ub, a_eq = self._free_com_lp((self.b_mat @ u)[:, None])
        cost = np.zeros(self.n6 + 1)
        cost[-1] = -1.0
        b_eq = np.concatenate([self.b_eq, self.w0 + self.b_mat @ c0])
        x = self._solve(cost, a_ub, self.b_ub, a_eq, b_eq,
                        [(None, None)] * self.n6 + [(0.0, r_max)])
        return 0.0 if x is None else float(x[-1])  # None: c0 itself fails without the margin

    def support(self, d: np.ndarray, centre: np.ndarray, box: float) -> np.ndarray | None:
        """Return a CoM (x, y) [m] in the box maximising d . c, or None if there is none."""
        a_ub, a_eq = self._free_com_lp(self.b_mat)
        cost = np.zeros(self.n6 + 2)
        cost[-2:] = -d
        bounds = [(None, None)] * self.n6 + [(centre[k] - box, centre[k] + box) for k in (0, 1)]
        x = self._solve(cost, a_ub, self.b_ub, a_eq, np.concatenate([self.b_eq, self.w0]),
                        bounds)
        return None if x is None else x[-2:].copy()


def lp_oracle_margin(
    stance: Stance, com_xy: npt.ArrayLike, *, tolerances: Tolerances = DEFAULT_TOLERANCES
) -> OracleVerdict:
    """Return the oracle's verdict and margin [N] for a horizontal CoM position (thesis 3.6).

    Args:
        stance: contacts, mass, gravity and loads.
        com_xy: CoM (x, y) [m], world frame, shape (2,) (a (3,) CoM is accepted: z does not
            matter, (3.52)).
        tolerances: ``margin_band`` [N] is the UNCERTAIN band; ``length_scale`` scales torques.

    Returns:
        An :class:`OracleVerdict`.
    """
    xy = _com_xy(com_xy)
    margin = _Oracle(stance, tolerances).margin(xy)
    return OracleVerdict(verdict=verdict_from_margin(margin, tolerances.margin_band),
                         margin=margin)


def lp_oracle_contains(
    stance: Stance, com_xy: npt.ArrayLike, *, tolerances: Tolerances = DEFAULT_TOLERANCES
) -> Verdict:
    """Return whether the stance balances statically with its CoM over `com_xy` (a Verdict).

    See :func:`lp_oracle_margin`; com_xy is (x, y) [m] in the world frame.
    """
    return lp_oracle_margin(stance, com_xy, tolerances=tolerances).verdict


def compute(
    stance: Stance,
    *,
    tolerances: Tolerances = DEFAULT_TOLERANCES,
    clip_box: float = CLIP_BOX_HALF_WIDTH,
) -> SupportPolygon:
    """Return the static support polygon built from the LP oracle (slow; the reference).

    Args:
        stance: contacts, mass, gravity and loads.
        tolerances: ``margin_band`` [m] is the flatness tolerance of the angular refinement and
            the vertex merge tolerance.
        clip_box: half-width [m] of the clipping box around the contacts (as ray shooting).

    Returns:
        A :class:`SupportPolygon` in world x-y [m], method ``"lp"``, ccw vertices within about
        2 ``margin_band`` of the exact polygon; ``extras`` holds ``"lps"`` and
        ``"interior_point"`` (world x-y [m]).

    Raises:
        NumericalError: if the LPs contradict each other (e.g. an interior point that is not).
    """
    start = time.perf_counter()
    if not clip_box > 0:
        raise InvalidInputError(f"clip_box must be > 0, got {clip_box}")
    tol = tolerances.margin_band
    oracle = _Oracle(stance, tolerances)
    centre = clip_box_centre(stance)
    deepest = oracle.deepest(centre, clip_box)
    empty = SupportPolygon(PolygonKind.EMPTY, np.zeros((0, 2)), method="lp",
                           seconds=time.perf_counter() - start, extras={"lps": oracle.count})
    if deepest is None or deepest[1] < -tolerances.margin_band:
        return empty
    c0 = deepest[0]
    points = _star_boundary(oracle, c0, centre, clip_box, tol)
    if points is None:  # c0 is on the boundary: the polygon may have no area
        support = _spread(oracle, centre, clip_box, tol)
        if support is None:
            return empty
        if support.shape[0] <= 2:
            return finish_polygon(support, tol=tol, centre=centre, box=clip_box, method="lp",
                                  start=start, extras={"lps": oracle.count,
                                                       "interior_point": None})
        c0 = np.mean(support, axis=0)
        points = _star_boundary(oracle, c0, centre, clip_box, tol)
        if points is None:
            raise NumericalError("the oracle found no interior point of a polygon with area")
    return finish_polygon(points, tol=tol, centre=centre, box=clip_box, method="lp",
                          start=start, extras={"lps": oracle.count, "interior_point": c0})


def _spread(oracle: _Oracle, centre: np.ndarray, box: float,
            tol: float) -> np.ndarray | None:
    """Hull vertices of support points in 8 directions (and a segment's normals), or None."""
    directions = [np.array([np.cos(a), np.sin(a)]) for a in np.arange(8) * np.pi / 4]
    shots = [oracle.support(d, centre, box) for d in directions]
    if any(p is None for p in shots):
        return None
    points = np.array(shots)
    hull = finish_polygon(points, tol=tol, centre=centre, box=box, method="lp", start=0.0,
                          extras={}).vertices
    if hull.shape[0] == 2:  # a segment, or a polygon whose other vertices all 8 shots missed
        edge = hull[1] - hull[0]
        normal = np.array([-edge[1], edge[0]]) / np.linalg.norm(edge)
        more = [oracle.support(n, centre, box) for n in (normal, -normal)]
        points = np.vstack([points] + [p for p in more if p is not None])
        hull = finish_polygon(points, tol=tol, centre=centre, box=box, method="lp", start=0.0,
                              extras={}).vertices
    return hull


def _star_boundary(oracle: _Oracle, c0: np.ndarray, centre: np.ndarray, box: float,
                   tol: float) -> np.ndarray | None:
    """Boundary points ccw around c0, or None if some ray has no length (c0 not interior)."""

    def boundary(angle: float) -> np.ndarray:
        u = np.array([np.cos(angle), np.sin(angle)])
        limits = [((centre[k] + np.sign(u[k]) * box) - c0[k]) / u[k]
                  for k in (0, 1) if abs(u[k]) > 1e-15]  # distance to the box along u
        return c0 + oracle.ray(c0, u, float(min(limits))) * u

    angles = list(np.arange(INITIAL_RAYS) * 2.0 * np.pi / INITIAL_RAYS)
    points = [boundary(a) for a in angles]
    if min(float(np.linalg.norm(p - c0)) for p in points) <= tol:
        return None
    out: list[np.ndarray] = []
    for k in range(INITIAL_RAYS):
        a, b = angles[k], angles[k + 1] if k + 1 < INITIAL_RAYS else 2.0 * np.pi
        out.append(points[k])
        stack = [(a, points[k], b, points[(k + 1) % INITIAL_RAYS])]
        sector_points: list[tuple[float, np.ndarray]] = []
        while stack:
            lo, p_lo, hi, p_hi = stack.pop()
            if hi - lo < MIN_SECTOR:
                continue
            mid = 0.5 * (lo + hi)
            p_mid = boundary(mid)
            chord = p_hi - p_lo
            beyond = abs(chord[0] * (p_mid - p_lo)[1] - chord[1] * (p_mid - p_lo)[0])
            if beyond <= tol * float(np.linalg.norm(chord)):
                continue
            sector_points.append((mid, p_mid))
            stack.extend([(lo, p_lo, mid, p_mid), (mid, p_mid, hi, p_hi)])
        out.extend(p for _, p in sorted(sector_points, key=lambda item: item[0]))
    return np.array(out)


def _com_xy(com_xy: npt.ArrayLike) -> np.ndarray:
    arr = np.array(com_xy, dtype=float).ravel()
    if arr.shape not in ((2,), (3,)):
        raise InvalidInputError(f"Expected com_xy to have shape (2,) but got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise InvalidInputError(f"com_xy must be finite, got {arr.tolist()}")
    return arr[:2].copy()
