"""The robust region's fast paths against the slow ones they replace: the corners a cone
stance needs (the others are implied), and the half-plane intersection by polar duality."""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.contacts import PointContact
from feasibility.regions import AcceleratedStance, AccelerationBox, robust_region
from feasibility.regions.cone_corners import needed_corners
from feasibility.regions.planar_h import clip_square, intersect_around
from feasibility.stance import Stance
from feasibility.support_polygon import PolygonKind, ray_shooting
from tests.known_answers import TILTED_SCENES, hausdorff


def test_the_needed_corners_of_a_box() -> None:
    """|a| <= 0.5 m/s^2: a cone stance keeps the 4 corners with a_z = -0.5 (largest |u|), so
    does a stance with fmin (the knee's 50 N: upward closed) while the box's (a_x, a_y) range
    holds 0; a box beside 0 keeps the cone's extreme u (6 of 8 here) and all 8 with fmin;
    fmax keeps all 8; without a vertical range, 4."""
    corners = AccelerationBox.cube(0.5).corners()
    cone = TILTED_SCENES["slope_and_wall"]()
    knee = TILTED_SCENES["knee_foot_hand"]()
    assert all(c.fmin == 0.0 and c.fmax is None for c in cone.contacts) and not cone.loads
    assert any(c.fmin > 0.0 for c in knee.contacts) and not knee.loads
    for stance in (cone, knee):
        kept = needed_corners(stance, corners)
        assert kept.size == 4
        assert np.all(corners[kept, 2] == -0.5)
    beside = AccelerationBox(np.array([0.2, -0.5, -0.5]), np.array([0.8, 0.5, 0.5])).corners()
    assert needed_corners(knee, beside).size == 8
    assert needed_corners(cone, beside).size == 6
    limited = _with_fmax(knee)
    assert needed_corners(limited, corners).size == 8
    flat_box = AccelerationBox.cube(0.5, vertical=False).corners()
    assert needed_corners(cone, flat_box).size == 4


def _with_fmax(stance: Stance) -> Stance:
    """The same stance with fmax = 2000 N on its point contacts (no longer upward closed)."""
    contacts = [PointContact(c.name, c.transform_contact_to_world, friction=c.friction,
                             pyramid=c.pyramid, fmin=c.fmin, fmax=2000.0)
                if isinstance(c, PointContact) else c for c in stance.contacts]
    assert any(c.fmax is not None for c in contacts)
    return Stance(contacts, mass=stance.mass, gravity=stance.gravity, loads=stance.loads)


@pytest.mark.parametrize("name", ["slope_and_wall", "two_hands_on_walls", "knee_foot_hand"])
def test_the_dropped_corners_are_implied(name: str) -> None:
    """Each of the 8 corners' regions, walked and intersected by plain clipping, gives the
    same robust region as the walk of the 4 needed corners (1e-9 m), and every dropped
    corner's region contains it."""
    stance, box, height = TILTED_SCENES[name](), AccelerationBox.cube(0.5), 0.9
    fast = robust_region(stance, box, height=height, source="walk")
    assert fast.extras["path"] == "walk" and fast.kind is PolygonKind.BOUNDED
    regions = [ray_shooting.compute(AcceleratedStance(stance, a, height), closed_form=False)
               for a in box.corners()]
    a = np.vstack([r.A for r in regions])
    b = np.concatenate([r.b for r in regions])
    every = clip_square(a, b, box=5.0, centre=np.zeros(2))
    assert hausdorff(fast.vertices, every) < 1e-9
    for k in set(range(8)) - set(needed_corners(stance, box.corners()).tolist()):
        assert np.all(fast.vertices @ regions[k].A.T <= regions[k].b + 1e-9)


@pytest.mark.parametrize("seed", range(6))
def test_polar_intersection_equals_clipping(seed: int) -> None:
    """Random half-planes around a known interior point: the polar hull's polygon equals
    Sutherland-Hodgman clipping (1e-12 m); a point outside a row gives None."""
    rng = np.random.default_rng(seed)
    angles = rng.uniform(0.0, 2.0 * np.pi, 60)
    a = np.column_stack([np.cos(angles), np.sin(angles)])
    interior = rng.uniform(-0.2, 0.2, 2)
    b = a @ interior + rng.uniform(0.05, 0.5, 60)
    centre = np.zeros(2)
    polar = intersect_around(a, b, interior, box=2.0, centre=centre)
    clipped = clip_square(a, b, box=2.0, centre=centre)
    assert polar is not None
    assert hausdorff(polar, clipped) < 1e-12
    outside = interior + 2.0 * a[0] * (b[0] - a[0] @ interior)
    assert intersect_around(a, b, outside, box=2.0, centre=centre) is None
