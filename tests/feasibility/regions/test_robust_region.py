"""Acceleration and robust regions: ZMP closed forms on flat feet, an independent LP walk and
the LP oracle 1 mm either side of every edge on stances without a closed form."""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.contacts import RectangleContact
from feasibility.contacts.friction_pyramid import PyramidSpec
from feasibility.regions import (
    AcceleratedStance,
    AccelerationBox,
    acceleration_region,
    robust_region,
)
from feasibility.spatial import Transform
from feasibility.stance import Stance, build_stance_wrench_set
from feasibility.support_polygon import PolygonKind, lp_oracle_margin, ray_shooting
from feasibility.support_polygon.support_polygon import polygon_from_halfplanes
from tests.known_answers import TILTED_SCENES, edge_probes, hausdorff, hull_ccw

G = 9.81
OUTER4 = PyramidSpec(kind="outer", edges=4)  # faces |f_x|, |f_y| <= mu f_z: axis-aligned
Z0 = 0.05  # the feet's plane


def _flat_feet(friction: float = 1.0) -> Stance:
    """Two rectangles (corner-force model: each corner a friction pyramid) on the plane z0."""
    feet = [RectangleContact(name, Transform.from_rpy(translation=(x, y, Z0), rpy=(0, 0, 0)),
                             extent_x=(-0.08, 0.13), extent_y=(-0.05, 0.05), friction=friction,
                             pyramid=OUTER4, model="corners")
            for name, x, y in (("left", 0.03, 0.11), ("right", -0.03, -0.11))]
    return Stance(feet, mass=35.0)


def _hull(stance: Stance) -> np.ndarray:
    corners = [c.transform_contact_to_world.apply(c.force_points())[:, :2]
               for c in stance.contacts]
    return hull_ccw(np.concatenate(corners))


@pytest.mark.parametrize("acc", [(0.8, -0.5, 0.0), (-1.5, 0.7, 2.0), (0.0, 1.2, -3.0)])
def test_one_acceleration_shifts_the_flat_polygon(acc) -> None:
    """Flat feet, enough friction: S(a, z) = hull + (z - z0) a_xy / (g + a_z) (ZMP), 1e-9 m."""
    stance, height = _flat_feet(), 0.95
    region = acceleration_region(stance, acc, height=height)
    shift = (height - Z0) * np.array(acc[:2]) / (G + acc[2])
    assert region.kind is PolygonKind.BOUNDED
    assert hausdorff(region.vertices, _hull(stance) + shift) < 1e-9


def test_too_little_friction_for_the_acceleration_is_empty() -> None:
    """a_x / (g + a_z) above mu (outer pyramid, faces at mu): no CoM position can push that."""
    stance = _flat_feet(friction=0.1)
    assert acceleration_region(stance, (0.9, 0.0, 0.0), height=0.9).kind is PolygonKind.BOUNDED
    assert acceleration_region(stance, (0.1 * G * 1.01, 0.0, 0.0), height=0.9).empty


@pytest.mark.parametrize("source", ["slice", "walk"])
@pytest.mark.parametrize(("half", "vertical"), [(0.6, False), (0.6, True), (0.9, True)])
def test_robust_region_is_the_polygon_eroded_by_the_shifts(half: float, vertical: bool,
                                                            source: str) -> None:
    """Box |a_x|, |a_y| <= A (and |a_z| <= A): hull rows moved in by (z - z0) A (|n_x| + |n_y|)
    / (g - A_z), the erosion by the square of shifts (Minkowski difference), 1e-9 m; by the
    slices of P, and without P by the closed form of flat_robust (the "walk" source)."""
    stance, height = _flat_feet(), 0.9
    region = robust_region(stance, AccelerationBox.cube(half, vertical=vertical), height=height,
                           source=source)
    assert region.extras["path"] == ("flat_ground" if source == "walk" else "slice")
    hull = _hull(stance)
    edges = np.roll(hull, -1, axis=0) - hull
    normals = np.column_stack([edges[:, 1], -edges[:, 0]])
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    reach = (height - Z0) * half / (G - (half if vertical else 0.0))
    offsets = np.einsum("ij,ij->i", normals, hull) - reach * np.abs(normals).sum(axis=1)
    expected = polygon_from_halfplanes(normals, offsets, box=5.0, centre=np.zeros(2))
    assert region.kind is PolygonKind.BOUNDED
    assert hausdorff(region.vertices, expected) < 1e-9
    assert region.area < _hull_area(hull)


def _hull_area(v: np.ndarray) -> float:
    x, y = v[:, 0], v[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def test_a_zero_box_is_the_static_polygon() -> None:
    """A box of zero width gives the static polygon of every method (1e-6 m)."""
    stance = TILTED_SCENES["two_hands_on_walls"]()
    static = ray_shooting.compute(stance)
    region = robust_region(stance, AccelerationBox.cube(0.0), height=0.9)
    assert hausdorff(region.vertices, static.vertices) < 1e-6


@pytest.mark.parametrize("name", ["slope_and_wall", "knee_foot_hand", "two_hands_on_walls"])
def test_acceleration_region_equals_the_lp_walk(name: str) -> None:
    """Tilted contacts (no closed form): the slice of P equals the span-LP walk run on the same
    gravito-inertial requirement (an independent method, no P), 1e-6 m."""
    stance, acc, height = TILTED_SCENES[name](), np.array([0.7, -0.4, 0.5]), 0.85
    region = acceleration_region(stance, acc, height=height)
    walk = ray_shooting.compute(AcceleratedStance(stance, acc, height), closed_form=False)
    assert region.kind is walk.kind is PolygonKind.BOUNDED
    assert hausdorff(region.vertices, walk.vertices) < 1e-6


@pytest.mark.parametrize("name", ["slope_and_wall", "two_hands_on_walls"])
def test_robust_region_agrees_with_the_lp_oracle_within_1mm(name: str) -> None:
    """1 mm inside each edge's midpoint every box corner balances (oracle margin > 0); 1 mm
    outside, at least one corner fails: the robust region is exact for the whole box."""
    stance, height = TILTED_SCENES[name](), 0.9
    box = AccelerationBox.cube(0.8)
    ws = build_stance_wrench_set(stance)
    region = robust_region(stance, box, height=height, wrench_set=ws)
    assert region.kind is PolygonKind.BOUNDED
    views = [AcceleratedStance(stance, a, height) for a in box.corners()]
    v = region.vertices
    for inside, outside in edge_probes(v):
        inside_m = [lp_oracle_margin(s, inside).margin for s in views]
        outside_m = [lp_oracle_margin(s, outside).margin for s in views]
        assert min(inside_m) > 0.0
        assert min(outside_m) < 0.0


@pytest.mark.parametrize("name", ["slope_and_wall", "knee_foot_hand", "two_hands_on_walls"])
def test_walked_corners_give_the_sliced_robust_region(name: str) -> None:
    """The corners' regions by the span-LP walk, intersected, equal the slices of P (1e-6 m)."""
    stance, box = TILTED_SCENES[name](), AccelerationBox.cube(0.5)
    sliced = robust_region(stance, box, height=0.9)
    walked = robust_region(stance, box, height=0.9, source="walk")
    assert walked.extras["source"] == "walk"
    assert hausdorff(walked.vertices, sliced.vertices) < 1e-6


def test_flat_closed_form_declines_where_friction_shapes_the_region() -> None:
    """The thesis model (3.42) has no rotational friction with its CoP at a corner: a uniform
    lateral force fails its face rows there, so the closed form declines and the corners are
    walked; they agree with the slices of P (1e-6 m) and the region is not the eroded hull."""
    feet = [RectangleContact(name, Transform.from_rpy(translation=(x, y, Z0), rpy=(0, 0, 0)),
                             extent_x=(-0.08, 0.13), extent_y=(-0.05, 0.05), friction=1.0,
                             pyramid=OUTER4, model="thesis")
            for name, x, y in (("left", 0.03, 0.11), ("right", -0.03, -0.11))]
    stance, box = Stance(feet, mass=35.0), AccelerationBox.cube(0.6, vertical=False)
    walked = robust_region(stance, box, height=0.9, source="walk")
    sliced = robust_region(stance, box, height=0.9)
    assert walked.extras["path"] == "walk"
    assert hausdorff(walked.vertices, sliced.vertices) < 1e-6
    closed = robust_region(_flat_feet(), box, height=0.9, source="walk")
    assert closed.extras["path"] == "flat_ground"
    # same hull and box: the thesis model cuts the corners (8 vertices, not 4), by 1.6 mm
    assert walked.vertices.shape[0] == 8 and closed.vertices.shape[0] == 4
    assert walked.area < closed.area
    assert hausdorff(walked.vertices, closed.vertices) > 1e-3


def test_flat_closed_form_reports_the_binding_corner_of_each_edge() -> None:
    """Each edge of the eroded hull binds at the corner that moves it in most: the one whose
    shift (z - z0) a_xy / (g + a_z) has the smallest component along the edge's outward normal."""
    stance, height = _flat_feet(), 0.9
    box = AccelerationBox.cube(0.6, vertical=False)
    region = robust_region(stance, box, height=height, source="walk")
    v = region.vertices
    binding = region.extras["binding_acceleration"]
    assert len(binding) == v.shape[0]
    for i, acc in enumerate(binding):
        edge = v[(i + 1) % v.shape[0]] - v[i]
        normal = np.array([edge[1], -edge[0]]) / np.linalg.norm(edge)
        shifts = [(height - Z0) * np.array(a[:2]) / (G + a[2]) for a in box.corners()]
        assert acc is not None
        assert normal @ shifts[int(np.argmin([normal @ s for s in shifts]))] == pytest.approx(
            normal @ ((height - Z0) * np.array(acc[:2]) / (G + acc[2])), abs=1e-12)
