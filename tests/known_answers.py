"""Known answers: (Stance, expected result) pairs, each with its source.

Every function returns a fresh stance and what it must give. Polygon answers are
:class:`ExpectedPolygon` (kind and ccw vertices [m], world x-y); the tolerance each method must
meet is stated in the tests. The numbers come from the project's thesis notes
on chapter 3 (thesis-ch3.md, section 8 "Scenarios in the range, as validation cases"; each value
is written out here, nothing is read from the notes) or from closed forms derived in the
docstrings.

Friction pyramids are explicit: every point contact here uses PyramidSpec("inner", 4), the
inscribed square pyramid |f_x|, |f_y| <= (mu / sqrt 2) f_z of thesis (3.37).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import ConvexHull

from feasibility.contacts import PointContact, PyramidSpec, RectangleContact
from feasibility.spatial import Transform
from feasibility.stance.stance import ExternalLoad, Stance
from feasibility.support_polygon.support_polygon import PolygonKind

INNER4 = PyramidSpec(kind="inner", edges=4)
"""The pyramid of every contact in this registry (thesis (3.37), mu~ = mu / sqrt 2)."""

G = 9.81
TORO_FOOT = {"extent_x": (-0.08, 0.13), "extent_y": (-0.045, 0.05)}
"""TORO's foot in its ankle frame (thesis 3.4.2 and Ch. 6: 21 cm x 9.5 cm, x_max = +13 cm)."""


@dataclass(frozen=True)
class ExpectedPolygon:
    """An expected support polygon: kind and ccw vertices [m] (world x-y), with its source."""

    kind: PolygonKind
    vertices: np.ndarray
    source: str


# -- geometry helpers used by the expectations and the tests ------------------------------------


def hull_ccw(points: np.ndarray) -> np.ndarray:
    """Vertices of the convex hull of 2-D points, ccw (scipy's Qhull), shape (k, 2)."""
    pts = np.asarray(points, dtype=float)
    return pts[ConvexHull(pts).vertices]


def distance_to_convex(point: np.ndarray, vertices: np.ndarray) -> float:
    """Euclidean distance [m] from a point to a convex polygon (0 inside), vertices ccw."""
    k = vertices.shape[0]
    if k >= 3:
        edges = np.roll(vertices, -1, axis=0) - vertices
        normals = np.column_stack([edges[:, 1], -edges[:, 0]])
        if np.all(np.einsum("ij,ij->i", normals, point - vertices) <= 0):
            return 0.0
    best = np.inf
    for i in range(k if k > 2 else 1):
        a, b = vertices[i], vertices[(i + 1) % k]
        ab = b - a
        t = 0.0 if not ab.any() else float(np.clip((point - a) @ ab / (ab @ ab), 0.0, 1.0))
        best = min(best, float(np.linalg.norm(point - (a + t * ab))))
    return best


def hausdorff(p: np.ndarray, q: np.ndarray) -> float:
    """Hausdorff distance [m] between two convex polygons given by vertices (attained at one)."""
    return max(max(distance_to_convex(v, q) for v in p), max(distance_to_convex(v, p) for v in q))


def offset_vertices(vertices: np.ndarray, delta: float) -> np.ndarray:
    """Points at distance exactly delta [m] outside a convex ccw polygon, one per vertex.

    Each vertex moves by delta along the unit bisector of its two edges' outward normals,
    which lies in the vertex's normal cone, so the vertex is the nearest polygon point.
    """
    edges = np.roll(vertices, -1, axis=0) - vertices
    normals = np.column_stack([edges[:, 1], -edges[:, 0]])
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    bisector = normals + np.roll(normals, 1, axis=0)
    bisector /= np.linalg.norm(bisector, axis=1, keepdims=True)
    return vertices + delta * bisector


def _rectangle_world(contact: RectangleContact) -> np.ndarray:
    (x0, x1), (y0, y1) = contact.extent_x, contact.extent_y
    corners = np.array([[x0, y0, 0.0], [x1, y0, 0.0], [x1, y1, 0.0], [x0, y1, 0.0]])
    return contact.transform_contact_to_world.apply(corners)[:, :2]


def _point(name: str, position: tuple[float, float, float], *, rpy=(0.0, 0.0, 0.0),
           friction: float = 0.5, fmin: float = 0.0, fmax: float | None = None) -> PointContact:
    return PointContact(name, Transform.from_rpy(translation=position, rpy=rpy),
                        friction=friction, pyramid=INNER4, fmin=fmin, fmax=fmax)


# -- support polygons ---------------------------------------------------------------------------


def flat_feet(*, fmin: float = 0.0, mass: float = 60.0) -> tuple[Stance, ExpectedPolygon]:
    """Two flat TORO-sized feet (21 x 9.5 cm, centred frames) at (+-0.05, +-0.1, 0).

    Source: thesis-ch3.md section 8 case 1 (Def. 3.5, Fig. 3.10): with fmin = 0 the polygon is
    the convex hull of the contact areas; with fmin > 0 it is
    {sum w_i p_i : p_i in rect_i, w_i >= fmin / (m g), sum w_i = 1}. For two rectangles that is
    conv(a R_1 + (1 - a) R_2, (1 - a) R_1 + a R_2) with a = fmin / (m g), since
    w R_1 + (1 - w) R_2 is affine in w for convex R_i. The feet are offset in x so the hull is a
    hexagon, not a rectangle.
    """
    feet = [RectangleContact.centred(name, Transform.from_rpy(translation=p, rpy=(0, 0, 0)),
                                     size=(0.21, 0.095), friction=0.8, pyramid=INNER4,
                                     fmin=fmin)
            for name, p in (("left_foot", (0.05, 0.1, 0.0)), ("right_foot", (-0.05, -0.1, 0.0)))]
    r1, r2 = (_rectangle_world(f) for f in feet)
    a = fmin / (mass * G)
    sums = [w * p + (1 - w) * q for w in (a, 1 - a) for p in r1 for q in r2]
    return Stance(feet, mass=mass), ExpectedPolygon(
        PolygonKind.BOUNDED, hull_ccw(np.array(sums)), "thesis-ch3.md section 8 case 1")


def asymmetric_foot_off_origin() -> tuple[Stance, ExpectedPolygon]:
    """One TORO foot (x in [-0.08, 0.13] about the ankle) at (0.4, 0.3, 0), yawed 0.5 rad.

    Source: thesis-ch3.md section 8 case 2 (A1): the polygon is the foot rectangle in world
    coordinates, not its reflection through the origin and not the [-0.08, 0.08] x-range that the
    printed CoP rows of (3.42) would give.
    """
    foot = RectangleContact("foot", Transform.from_rpy(translation=(0.4, 0.3, 0.0),
                                                       rpy=(0.0, 0.0, 0.5)),
                            friction=0.8, pyramid=INNER4, **TORO_FOOT)
    return Stance([foot], mass=76.4), ExpectedPolygon(
        PolygonKind.BOUNDED, _rectangle_world(foot), "thesis-ch3.md section 8 case 2")


def four_flat_points() -> tuple[Stance, ExpectedPolygon]:
    """Four flat point contacts at (+-1, +-1, 0), mu = 0.5: the square [-1, 1]^2.

    Source: Def. 3.5 / Fig. 3.10 (flat ground: the convex hull of the contacts).
    """
    corners = [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)]
    contacts = [_point(f"p{k}", (x, y, 0.0)) for k, (x, y) in enumerate(corners)]
    square = np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]])
    return Stance(contacts, mass=50.0), ExpectedPolygon(PolygonKind.BOUNDED, square,
                                                        "Def. 3.5, hull of the contacts")


def four_points_and_ceiling() -> tuple[Stance, ExpectedPolygon]:
    """The four flat points plus a point contact at (0, 0, 1) with normal -z (a ceiling).

    Source: force closure: pushing up on the floor and down on the ceiling adds any floor
    moment about the ceiling point, so every CoM balances: the whole plane (UNBOUNDED; the
    expected vertices are the clipping box of the method, filled in by the test).
    """
    stance, _ = four_flat_points()
    ceiling = _point("ceiling", (0.0, 0.0, 1.0), rpy=(np.pi, 0.0, 0.0))
    return Stance([*stance.contacts, ceiling], mass=50.0), ExpectedPolygon(
        PolygonKind.UNBOUNDED, np.zeros((0, 2)), "force closure (floor + ceiling)")


def two_horizontal_normals() -> tuple[Stance, ExpectedPolygon]:
    """Point contacts at (-1, -1, 0) with normal +y and at (1, 1, 0) with normal +x, mu = 0.5.

    Source: closed form: with f_1 = (t_1x, n_1, t_1z), f_2 = (n_2, t_2y, t_2z) and the sum
    vertical, n_2 = -t_1x <= mu~ n_1 and n_1 = -t_2y <= mu~ n_2, so n_1 <= mu~^2 n_1: both
    normal forces vanish for mu~ < 1 and nothing carries the weight: EMPTY.
    """
    a = _point("a", (-1.0, -1.0, 0.0), rpy=(-np.pi / 2, 0.0, 0.0))
    b = _point("b", (1.0, 1.0, 0.0), rpy=(0.0, np.pi / 2, 0.0))
    return Stance([a, b], mass=50.0), ExpectedPolygon(PolygonKind.EMPTY, np.zeros((0, 2)),
                                                      "closed form, mu~^2 < 1")


def four_points_with_fmax(*, mass: float, fmax: float) -> tuple[Stance, ExpectedPolygon]:
    """Four flat point contacts at (+-1, +-1, 0) with f_z <= fmax each, 1/2 <= fmax/(m g) <= 1.

    Source: closed form: the CoM is sum w_k p_k with 0 <= w_k <= u = fmax / (m g), sum w_k = 1.
    For u >= 1/2 the vertices of that capped simplex are the permutations of (u, 1 - u, 0, 0),
    whose images u p_i + (1 - u) p_j have hull [-1, 1]^2 cut by |x| + |y| <= 2 u: an octagon
    with vertices (+-1, +-(2u - 1)), (+-(2u - 1), +-1) (a diamond at u = 1/2). The polygon
    depends on the mass.
    """
    u = fmax / (mass * G)
    if not 0.5 <= u <= 1.0:
        raise ValueError(f"the closed form needs 1/2 <= fmax/(m g) <= 1, got {u}")
    corners = [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)]
    contacts = [_point(f"p{k}", (x, y, 0.0), fmax=fmax) for k, (x, y) in enumerate(corners)]
    s = 2 * u - 1
    octagon = np.array([[1, -s], [1, s], [s, 1], [-s, 1], [-1, s], [-1, -s], [-s, -1], [s, -1]])
    return Stance(contacts, mass=mass), ExpectedPolygon(
        PolygonKind.BOUNDED, hull_ccw(octagon.astype(float)), "closed form, capped simplex")


def foot_with_push(*, push: float, height: float, mass: float = 60.0
                   ) -> tuple[Stance, ExpectedPolygon]:
    """One flat centred foot (0.2 x 0.1 m) at the origin, a horizontal push +x at (0, 0, height).

    Source: closed form: the contacts must apply (-F, 0, m g) and tau_y = -m g c_x - h F, so the
    ground CoP is c_x + h F / (m g): the polygon is the foot shifted by -h F / (m g) in x (as
    long as F <= mu~ m g, else EMPTY). The load enters through Stance.required_contact_wrench.
    """
    foot = RectangleContact.centred("foot", Transform.identity(), size=(0.2, 0.1),
                                    friction=0.8, pyramid=INNER4)
    load = ExternalLoad("push", (0.0, 0.0, height), (push, 0.0, 0.0, 0.0, 0.0, 0.0))
    shift = height * push / (mass * G)
    rect = np.array([[-0.1, -0.05], [0.1, -0.05], [0.1, 0.05], [-0.1, 0.05]]) - [shift, 0.0]
    mu_tilde = 0.8 / np.sqrt(2.0)
    if push > mu_tilde * mass * G:
        return Stance([foot], mass=mass, loads=[load]), ExpectedPolygon(
            PolygonKind.EMPTY, np.zeros((0, 2)), "closed form, friction exceeded")
    return Stance([foot], mass=mass, loads=[load]), ExpectedPolygon(
        PolygonKind.BOUNDED, rect, "closed form, moment balance with a push")


def single_point() -> tuple[Stance, ExpectedPolygon]:
    """One point contact at (0.3, 0.2, 0): the polygon is that point (no torque about it)."""
    return Stance([_point("p", (0.3, 0.2, 0.0))], mass=50.0), ExpectedPolygon(
        PolygonKind.POINT, np.array([[0.3, 0.2]]), "moment balance about a point contact")


def two_points() -> tuple[Stance, ExpectedPolygon]:
    """Two flat point contacts at (0.3, 0.2, 0) and (-0.5, 0.1, 0): the segment between them."""
    contacts = [_point("p", (0.3, 0.2, 0.0)), _point("q", (-0.5, 0.1, 0.0))]
    return Stance(contacts, mass=50.0), ExpectedPolygon(
        PolygonKind.SEGMENT, np.array([[-0.5, 0.1], [0.3, 0.2]]),
        "Def. 3.5, hull of two point contacts")


KNOWN_POLYGONS = {
    "flat_feet": flat_feet,
    "flat_feet_fmin": lambda: flat_feet(fmin=80.0),
    "asymmetric_foot": asymmetric_foot_off_origin,
    "four_flat_points": four_flat_points,
    "ceiling": four_points_and_ceiling,
    "horizontal_normals": two_horizontal_normals,
    "fmax_octagon": lambda: four_points_with_fmax(mass=50.0, fmax=0.75 * 50.0 * G),
    "fmax_diamond": lambda: four_points_with_fmax(mass=50.0, fmax=0.5 * 50.0 * G),
    "push": lambda: foot_with_push(push=60.0, height=1.0),
    "push_too_hard": lambda: foot_with_push(push=400.0, height=1.0),
    "single_point": single_point,
    "two_points": two_points,
}
"""Every polygon known answer by name (the tests parametrise over this table)."""


# -- the ridge (thesis Fig. 3.3) ----------------------------------------------------------------


def ridge(*, theta: float = np.radians(30.0), friction: float = 0.5, mass: float = 60.0
          ) -> Stance:
    """Two TORO feet on a ridge: planes inclined by +-theta about world x, feet at y = +-0.15.

    Source: thesis Fig. 3.3 and thesis-ch3.md section 8 case 3. The left foot's normal is
    (0, sin theta, cos theta). With tan theta > mu~ no foot alone holds a vertical load; together
    they do with internal stress: equal and opposite y-forces of at least
    (m g / 2) tan(theta - atan mu~) each (the world force (0, s, F) is in the left foot's pyramid
    iff F sin theta - s cos theta <= mu~ (s sin theta + F cos theta)).
    """
    z = -0.15 * np.tan(theta)
    feet = [RectangleContact.centred(name, Transform.from_rpy(translation=(0.0, y, z),
                                                              rpy=(roll, 0.0, 0.0)),
                                     size=(0.21, 0.095), friction=friction, pyramid=INNER4)
            for name, y, roll in (("left_foot", 0.15, -theta), ("right_foot", -0.15, theta))]
    return Stance(feet, mass=mass)


# -- tilted multi-contact scenes with hands (no closed form: cross-checks) ----------------------


def slope_and_wall() -> Stance:
    """Left foot on a 15 deg slope, right foot flat and yawed, a hand on a wall in front.

    Source: none (no closed form); used for the shrink/grow and ray-vs-oracle cross-checks.
    """
    left = RectangleContact("left_foot", Transform.from_rpy(translation=(0.05, 0.12, 0.03),
                                                            rpy=(0.0, np.radians(-15), 0.1)),
                            friction=0.7, pyramid=INNER4, **TORO_FOOT)
    right = RectangleContact("right_foot", Transform.from_rpy(translation=(-0.1, -0.12, 0.0),
                                                              rpy=(0.0, 0.0, -0.3)),
                             friction=0.7, pyramid=INNER4, **TORO_FOOT)
    hand = _point("right_hand", (0.55, -0.25, 1.1), rpy=(0.0, -np.pi / 2, 0.0), friction=0.6)
    return Stance([left, right, hand], mass=60.0)


def knee_foot_hand() -> Stance:
    """Thesis Fig. 1.1-like: a flat foot, a knee on the ground (fmin 50 N), a hand on a table.

    Source: none (cf. thesis-ch3.md section 8 case 4 and section 13: mu~ = 0.4, fmin_knee =
    50 N); used for the cross-checks.
    """
    mu = 0.4 * np.sqrt(2.0)  # mu~ = 0.4 with the inner 4-edge pyramid
    foot = RectangleContact("foot", Transform.from_rpy(translation=(0.0, 0.1, 0.0),
                                                       rpy=(0.0, 0.0, 0.0)),
                            friction=mu, pyramid=INNER4, **TORO_FOOT)
    knee = RectangleContact.centred("knee", Transform.from_rpy(translation=(0.25, -0.12, 0.0),
                                                               rpy=(0.0, 0.0, 0.2)),
                                    size=(0.1, 0.08), friction=mu, pyramid=INNER4, fmin=50.0)
    hand = _point("left_hand", (0.6, 0.35, 0.75), rpy=(0.2, -0.3, 0.0), friction=0.5)
    return Stance([foot, knee, hand], mass=76.4)


def two_hands_on_walls() -> Stance:
    """Two flat feet, yawed, and both hands pushing forward on a wall tilted 10 degrees.

    Source: none; used for the cross-checks.
    """
    feet = [RectangleContact(name, Transform.from_rpy(translation=(x, y, 0.0), rpy=(0, 0, yaw)),
                             friction=0.6, pyramid=INNER4, **TORO_FOOT)
            for name, x, y, yaw in (("left_foot", 0.0, 0.11, 0.2), ("right_foot", 0.08, -0.11,
                                                                     -0.2))]
    hands = [_point(name, (0.7, y, 1.2), rpy=(0.0, -np.pi / 2 + np.radians(10), 0.0),
                    friction=0.4, fmin=5.0)
             for name, y in (("left_hand", 0.3), ("right_hand", -0.3))]
    return Stance([*feet, *hands], mass=60.0)


TILTED_SCENES = {
    "slope_and_wall": slope_and_wall,
    "knee_foot_hand": knee_foot_hand,
    "two_hands_on_walls": two_hands_on_walls,
    "ridge": ridge,
}
"""Multi-contact scenes without a closed form, for cross-checks between methods."""


# -- force robustness ---------------------------------------------------------------------------


def robustness_four_points() -> tuple[Stance, np.ndarray, float]:
    """Four flat points at (+-0.05, +-0.1, 0), 54 kg, mu 0.3, CoM over their centroid.

    Source: closed form (style guide, known answers): each point carries m g / 4 along its
    normal, at distance (m g / 4) sin(atan mu) from the exact cone's surface, and no
    distribution raises the smallest: rho = m g sin(atan mu) / 4 = 38.055 N.

    Returns:
        (stance, CoM [m], rho [N]).
    """
    corners = [(0.05, 0.1), (-0.05, 0.1), (-0.05, -0.1), (0.05, -0.1)]
    contacts = [_point(f"p{k}", (x, y, 0.0), friction=0.3) for k, (x, y) in enumerate(corners)]
    rho = 54.0 * G * np.sin(np.arctan(0.3)) / 4
    return Stance(contacts, mass=54.0), np.array([0.0, 0.0, 0.9]), rho


def edge_probes(vertices: np.ndarray, delta: float = 1e-3, min_edge: float = 5e-3):
    """Yield (inside, outside) points `delta` [m] either side of each edge's midpoint.

    Edges shorter than `min_edge` [m] are skipped (their midpoint is within a few delta of a
    vertex, where the 1 mm test says nothing about the edge).
    """
    k = vertices.shape[0]
    for i in range(k):
        a, b = vertices[i], vertices[(i + 1) % k]
        edge = b - a
        length = float(np.linalg.norm(edge))
        if length < min_edge:
            continue
        normal = np.array([edge[1], -edge[0]]) / length
        mid = 0.5 * (a + b)
        yield mid - delta * normal, mid + delta * normal
