"""Every support-polygon method against the known answers of tests/known_answers.py.

Stated tolerances (Hausdorff distance to the exact polygon, with the default margin_band of
1e-6 m): ray shooting 1e-9 m (its vertices are LP vertices, exact to solver precision); the LP
oracle 3e-6 m (3 margin bands: its refinement cuts each corner by about two bands). The lead's
"slice" method joins the table through ``feasibility.support_polygon.METHODS`` once registered.
"""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.contacts import PointContact, RectangleContact
from feasibility.spatial import Transform
from feasibility.stance.stance import Stance
from feasibility.support_polygon import lp_oracle, ray_shooting
from feasibility.support_polygon.support_polygon import PolygonKind, polygon_from_halfplanes
from feasibility.verdict import Verdict
from tests.known_answers import (
    KNOWN_POLYGONS,
    TILTED_SCENES,
    asymmetric_foot_off_origin,
    flat_feet,
    four_points_with_fmax,
    hausdorff,
    offset_vertices,
)

METHODS = {"ray_shooting": ray_shooting.compute, "lp": lp_oracle.compute}
TOLERANCE = {"ray_shooting": 1e-9, "lp": 3e-6, "slice": 1e-6}
try:  # the lead's registry, when present, adds "slice"
    from feasibility.support_polygon import METHODS as _REGISTERED
except ImportError:  # pragma: no cover - before the lead registers the methods
    _REGISTERED = {}
METHODS.update({name: fn for name, fn in _REGISTERED.items() if name == "slice"})

_POLYGONS = {}


def polygon(method: str, scene: str):
    """Each (method, scene) polygon once per test session (the LP oracle is slow)."""
    key = (method, scene)
    if key not in _POLYGONS:
        stance = TILTED_SCENES[scene]() if scene in TILTED_SCENES else KNOWN_POLYGONS[scene]()[0]
        _POLYGONS[key] = METHODS[method](stance)
    return _POLYGONS[key]


def check_vertices_against_halfplanes(poly) -> None:
    """Every vertex satisfies every half-plane of the polygon (to 1e-9 m)."""
    if poly.A is not None and poly.A.size:
        np.testing.assert_allclose(np.linalg.norm(poly.A, axis=1), 1.0)
        assert float(np.max(poly.vertices @ poly.A.T - poly.b)) <= 1e-9


@pytest.mark.parametrize("scene", sorted(KNOWN_POLYGONS))
@pytest.mark.parametrize("method", sorted(METHODS))
def test_method_matches_the_known_polygon(method, scene):
    """Kind equal and vertices within the method's stated Hausdorff tolerance."""
    _, expected = KNOWN_POLYGONS[scene]()
    poly = polygon(method, scene)
    assert poly.kind is expected.kind
    assert poly.method == method
    if expected.kind is PolygonKind.UNBOUNDED:  # the whole plane, clipped to the box
        c, box = np.zeros(2), ray_shooting.CLIP_BOX_HALF_WIDTH
        expected_vertices = c + box * np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]])
        assert poly.clip_box == box
        assert poly.A.shape == (0, 2)  # no half-plane but the box's
        assert poly.signed_distance((123.0, -45.0)) == np.inf
    else:
        expected_vertices = expected.vertices
    if expected.kind is PolygonKind.EMPTY:
        assert poly.vertices.shape == (0, 2)
        return
    assert poly.vertices.shape == expected_vertices.shape or method == "lp"
    assert hausdorff(poly.vertices, expected_vertices) <= TOLERANCE[method]
    if poly.vertices.shape[0] >= 3:
        assert poly.area > 0  # ccw
    check_vertices_against_halfplanes(poly)


def test_asymmetric_foot_is_not_mirrored():
    """Section 8 case 2: the polygon is the foot itself, far from its mirror image and from the
    printed-convention x-range [-0.08, 0.08] about the ankle."""
    stance, expected = asymmetric_foot_off_origin()
    poly = ray_shooting.compute(stance)
    assert hausdorff(poly.vertices, expected.vertices) <= 1e-9
    assert hausdorff(poly.vertices, -expected.vertices) > 0.5
    foot = stance.contacts[0]
    printed = foot.transform_contact_to_world.apply(
        np.array([[x, y, 0] for x, y in ((-0.08, -0.045), (0.08, -0.045), (0.08, 0.05),
                                         (-0.08, 0.05))]))[:, :2]
    assert hausdorff(poly.vertices, printed) == pytest.approx(0.05, abs=1e-9)


def test_fmin_shrinks_the_flat_feet_polygon():
    """Section 8 case 1: fmin = 80 N narrows the polygon; its area follows the closed form."""
    _, hull = flat_feet()
    _, shrunk = flat_feet(fmin=80.0)
    wide = polygon("ray_shooting", "flat_feet")
    narrow = polygon("ray_shooting", "flat_feet_fmin")
    assert narrow.area < wide.area
    assert narrow.area == pytest.approx(_shoelace(shrunk.vertices), rel=1e-9)
    assert wide.area == pytest.approx(_shoelace(hull.vertices), rel=1e-9)


def test_fmax_makes_the_polygon_depend_on_the_mass():
    """Same contacts with fmax = 367.875 N: 50 kg gives the octagon |x| + |y| <= 1.5, 75 kg the
    diamond |x| + |y| <= 1 (closed form of four_points_with_fmax)."""
    fmax = 0.75 * 50.0 * 9.81
    for mass, corner in ((50.0, 1.5), (75.0, 1.0)):
        stance, expected = four_points_with_fmax(mass=mass, fmax=fmax)
        poly = ray_shooting.compute(stance)
        assert hausdorff(poly.vertices, expected.vertices) <= 1e-9
        assert float(np.max(np.abs(poly.vertices).sum(axis=1))) == pytest.approx(corner)


@pytest.mark.parametrize("scene", sorted(TILTED_SCENES))
def test_ray_shooting_agrees_with_the_lp_oracle(scene):
    """On tilted multi-contact scenes the two polygons are within the oracle's 3e-6 m."""
    fast, slow = polygon("ray_shooting", scene), polygon("lp", scene)
    assert fast.kind is slow.kind is PolygonKind.BOUNDED
    assert hausdorff(fast.vertices, slow.vertices) <= TOLERANCE["lp"]
    check_vertices_against_halfplanes(fast)


@pytest.mark.parametrize("scene", sorted(TILTED_SCENES))
def test_shrink_by_1_mm_feasible_grow_by_1_mm_infeasible(scene):
    """Every vertex of the ray-shooting polygon shrunk by 1 mm is FEASIBLE by the LP oracle, every
    vertex grown by 1 mm INFEASIBLE, and every vertex itself lies on the boundary (|margin| tiny).
    """
    stance = TILTED_SCENES[scene]()
    poly = polygon("ray_shooting", scene)
    inner = polygon_from_halfplanes(poly.A, poly.b - 1e-3, box=10.0,
                                    centre=np.mean(poly.vertices, axis=0))
    outer = offset_vertices(poly.vertices, 1e-3)
    assert inner.shape[0] >= 3
    for point in inner:
        assert lp_oracle.lp_oracle_contains(stance, point) is Verdict.FEASIBLE
    for point in outer:
        assert lp_oracle.lp_oracle_contains(stance, point) is Verdict.INFEASIBLE
    for vertex in poly.vertices:
        assert abs(lp_oracle.lp_oracle_margin(stance, vertex).margin) <= 1e-6


def _moved(contact, motion: Transform):
    """The same contact with its pose composed with a rigid motion of the whole scene."""
    common = {"friction": contact.friction, "pyramid": contact.pyramid, "fmin": contact.fmin,
              "fmax": contact.fmax}
    pose = motion.compose(contact.transform_contact_to_world)
    if isinstance(contact, RectangleContact):
        return RectangleContact(contact.name, pose, extent_x=contact.extent_x,
                                extent_y=contact.extent_y, model=contact.model, **common)
    assert isinstance(contact, PointContact)
    return PointContact(contact.name, pose, **common)


@pytest.mark.parametrize("yaw", [0.7, -2.4])
@pytest.mark.parametrize("scene", ["slope_and_wall", "knee_foot_hand", "ridge"])
def test_polygon_moves_with_a_yawed_and_translated_scene(scene, yaw):
    """Rigid-motion invariance: yawing by psi about z and translating the whole scene maps the
    polygon by the same planar motion (gravity is along z, so nothing else changes)."""
    stance = TILTED_SCENES[scene]()
    motion = Transform.from_rpy(translation=(1.5, -2.0, 0.3), rpy=(0.0, 0.0, yaw))
    moved = Stance([_moved(c, motion) for c in stance.contacts], mass=stance.mass)
    rotation = motion.rotation[:2, :2]
    expected = polygon("ray_shooting", scene).vertices @ rotation.T + motion.translation[:2]
    assert hausdorff(ray_shooting.compute(moved).vertices, expected) <= 1e-9


def _shoelace(vertices: np.ndarray) -> float:
    x, y = vertices[:, 0], vertices[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))
