"""The 3-D region over CoM heights (a prism for static balance, sections equal to the robust
region at each height) and ZMP support areas (the contact hull on flat ground, the LP oracle
on tilted contacts)."""

from __future__ import annotations

import numpy as np

from feasibility.regions import AcceleratedStance, AccelerationBox, robust_region
from feasibility.regions.height_region import height_region
from feasibility.regions.zmp_area import zmp_support_area
from feasibility.stance import build_stance_wrench_set
from feasibility.support_polygon import PolygonKind, lp_oracle_margin, ray_shooting
from tests.feasibility.regions.test_robust_region import G, _flat_feet, _hull, _hull_area
from tests.known_answers import TILTED_SCENES, edge_probes, hausdorff


def test_static_balance_over_heights_is_a_prism() -> None:
    """a = 0: every section is the static polygon and the vertices are it at z1 and z2."""
    stance = TILTED_SCENES["two_hands_on_walls"]()
    static = ray_shooting.compute(stance)
    region = height_region(stance, np.zeros((1, 3)), (0.6, 1.0), sections=3)
    for _, section in region.sections:
        assert hausdorff(section.vertices, static.vertices) < 1e-6
    for z in (0.6, 1.0):
        at = region.vertices[np.abs(region.vertices[:, 2] - z) < 1e-9, :2]
        assert hausdorff(at, static.vertices) < 1e-6
    assert region.vertices.shape[0] == 2 * static.vertices.shape[0]


def test_sections_are_the_robust_regions_at_their_heights() -> None:
    """A box: the 3-D polytope's sections equal robust_region at each height (1e-9 m); they
    shrink with height (a taller CoM turns the same acceleration into a larger moment)."""
    stance = TILTED_SCENES["slope_and_wall"]()
    box = AccelerationBox.cube(0.6)
    ws = build_stance_wrench_set(stance)
    region = height_region(stance, box.corners(), (0.7, 1.1), sections=3, wrench_set=ws)
    areas = []
    for z, section in region.sections:
        expected = robust_region(stance, box, height=z, wrench_set=ws)
        assert hausdorff(section.vertices, expected.vertices) < 1e-9
        areas.append(section.area)
    assert areas[0] > areas[1] > areas[2] > 0.0
    slack = region.h.b - region.vertices @ region.h.A.T
    assert slack.min() > -1e-7


def test_flat_ground_zmp_area_is_the_contact_hull() -> None:
    """Enough friction: the ZMP can be anywhere in the hull of the feet, whatever the CoM."""
    stance = _flat_feet(friction=5.0)
    for com in ([0.02, 0.0, 0.9], [0.3, -0.2, 1.2]):
        area = zmp_support_area(stance, com)
        assert area.kind is PolygonKind.BOUNDED
        assert hausdorff(area.vertices, _hull(stance)) < 1e-9


def test_low_friction_cuts_the_zmp_area_around_the_com() -> None:
    """mu = 0.1: |a_xy| <= mu g bounds the ZMP to c_xy +- h mu (outer pyramid, 1e-9 m)."""
    stance = _flat_feet(friction=0.1)
    com = np.array([0.02, 0.0, 0.6])
    area = zmp_support_area(stance, com)
    reach = (com[2] - 0.05) * 0.1
    lo, hi = com[:2] - reach, com[:2] + reach
    hull = _hull(stance)
    assert np.all(area.vertices >= np.maximum(lo, hull.min(axis=0)) - 1e-9)
    assert np.all(area.vertices <= np.minimum(hi, hull.max(axis=0)) + 1e-9)
    assert 0.0 < area.area < 0.9 * _hull_area(hull)


def test_zmp_area_agrees_with_the_lp_oracle() -> None:
    """Tilted contacts: the ZMP area's vertices map back to accelerations the oracle accepts
    1 mm (of ZMP) inside and rejects 1 mm outside."""
    stance, com = TILTED_SCENES["knee_foot_hand"](), np.array([0.2, 0.1, 0.8])
    area = zmp_support_area(stance, com)
    z0 = area.extras["plane_height"]
    v = area.vertices
    assert v.shape[0] >= 3

    def margin(p: np.ndarray) -> float:
        acc = np.r_[(com[:2] - p) * G / (com[2] - z0), 0.0]
        return lp_oracle_margin(AcceleratedStance(stance, acc, com[2]), com[:2]).margin

    for inside, outside in edge_probes(v):
        assert margin(inside) > 0.0
        assert margin(outside) < 0.0
