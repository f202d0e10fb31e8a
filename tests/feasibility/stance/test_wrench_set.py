"""P(A, b) by the thesis pipeline (Fig. 3.11) against independent computations."""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.contacts import PointContact, PyramidSpec, RectangleContact
from feasibility.exceptions import InvalidInputError, NumericalError
from feasibility.lp import LpStatus, solve_lp
from feasibility.polyhedra import HPolyhedron, VPolyhedron, h_contains_v, v_to_h
from feasibility.spatial import ReferenceFrame, Transform
from feasibility.stance.stance import Stance
from feasibility.stance.wrench_set import build_stance_wrench_set

INNER4 = PyramidSpec("inner", 4)


def _foot(name: str, y: float, fmin: float, rpy: tuple[float, float, float] = (0, 0, 0)):
    return RectangleContact(name, Transform.from_rpy(translation=[0.0, y, 0.0], rpy=rpy),
                            extent_x=(-0.08, 0.13), extent_y=(-0.045, 0.05), friction=0.7,
                            pyramid=INNER4, model="thesis", fmin=fmin)


def _hand(name: str, y: float, fmin: float):
    roll = np.pi / 2 if y > 0 else -np.pi / 2  # palm on a wall facing the robot
    return RectangleContact(name, Transform.from_rpy(translation=[0.4, y, 1.0], rpy=[roll, 0, 0]),
                            extent_x=(-0.05, 0.05), extent_y=(-0.04, 0.04), friction=0.5,
                            pyramid=INNER4, model="corners", fmin=fmin)


def _stances():
    for fmin in (0.0, 50.0):
        contacts = [_foot("left", 0.1, fmin), _foot("right", -0.1, fmin, (0.1, -0.05, 0.2)),
                    _hand("hand", 0.35, fmin)]
        for n in (1, 2, 3):
            yield pytest.param(Stance(contacts[:n], mass=76.4), id=f"fmin{fmin:g}-{n}contacts")


def _in_sum_by_lp(stance: Stance, wrench: np.ndarray) -> bool:
    """Brute force: is `wrench` a sum of per-contact wrenches, each in its own H-polyhedron?"""
    hs = [c.wrench_cone(ReferenceFrame.WORLD).h for c in stance.contacts]
    n = len(hs)
    a_ub = np.zeros((sum(h.n_inequalities for h in hs), 6 * n))
    b_ub = np.concatenate([h.b for h in hs])
    a_eq = [np.tile(np.eye(6), n)]
    b_eq = [wrench]
    row = 0
    for i, h in enumerate(hs):
        a_ub[row : row + h.n_inequalities, 6 * i : 6 * i + 6] = h.A
        row += h.n_inequalities
        if h.n_equalities:
            block = np.zeros((h.n_equalities, 6 * n))
            block[:, 6 * i : 6 * i + 6] = h.A_eq
            a_eq.append(block)
            b_eq.append(h.b_eq)
    res = solve_lp(np.zeros(6 * n), A_ub=a_ub, b_ub=b_ub, A_eq=np.vstack(a_eq),
                   b_eq=np.concatenate(b_eq))
    return res.status is LpStatus.OPTIMAL


@pytest.mark.parametrize("stance", list(_stances()))
def test_wrench_set_certifies_itself(stance: Stance) -> None:
    """Every facet of P against every generator: valid, minimal on both sides."""
    ws = build_stance_wrench_set(stance)
    report = ws.verify()
    assert report.ok, report


@pytest.mark.parametrize("stance", list(_stances()))
def test_wrench_set_agrees_with_brute_force_lp(stance: Stance) -> None:
    """(3.51) by one mat-vec agrees with the per-contact LP for random wrenches (sec. 8 case 6).

    Wrenches are drawn around the static gravity wrench; points within 1e-6 (relative) of the
    boundary are skipped, as the thesis notes' 1e-6 band allows.
    """
    ws = build_stance_wrench_set(stance)
    rng = np.random.default_rng(3)
    m = ws.coordinates.matrix
    scaled = ws.h.linear_map(m).normalized()
    centre = stance.required_contact_wrench([0.02, 0.0, 0.8])
    checked = 0
    for _ in range(150):
        w = centre + rng.normal(size=6) * np.array([150, 150, 400, 40, 40, 20])
        slack = scaled.b - scaled.A @ (m @ w)
        if np.abs(slack).min(initial=np.inf) < 1e-6 or (
            scaled.n_equalities and np.abs(scaled.A_eq @ (m @ w) - scaled.b_eq).max() < 1e-6
        ):
            continue
        inside = bool(np.all(slack >= 0)) and (
            scaled.n_equalities == 0 or np.abs(scaled.A_eq @ (m @ w) - scaled.b_eq).max() < 1e-9
        )
        assert inside == _in_sum_by_lp(stance, w)
        checked += 1
    assert checked >= 100


def test_two_feet_cone_is_the_sum_of_the_contact_cones() -> None:
    """With fmin = 0 P is the cone of all 32 contact generators, and each contact cone is inside."""
    stance = Stance([_foot("left", 0.1, 0.0), _foot("right", -0.1, 0.0)], mass=76.4)
    ws = build_stance_wrench_set(stance)
    assert ws.v.is_cone and ws.v.rays.shape[0] == 32
    for contact in stance.contacts:
        assert h_contains_v(ws.h, contact.wrench_cone(ReferenceFrame.WORLD).v)
    direct = v_to_h(VPolyhedron.cone(np.vstack(
        [c.wrench_cone(ReferenceFrame.WORLD).v.rays for c in stance.contacts])))
    assert direct.n_inequalities == ws.n_facets == 20


def test_frictionless_point_contact_set_is_a_ray() -> None:
    """A frictionless point contact (3.44) gives the half-line f = f_z n, tau = x x f only."""
    normal_up = PointContact("toe", Transform.from_rpy(translation=[0.3, 0.1, 0.0], rpy=[0, 0, 0]),
                             friction=0.0, pyramid=INNER4, fmin=20.0)
    ws = build_stance_wrench_set(Stance([normal_up], mass=10.0))
    assert ws.v.vertices.shape[0] == 1 and ws.v.rays.shape[0] == 1
    np.testing.assert_allclose(ws.v.vertices[0], [0, 0, 20, 0.1 * 20, -0.3 * 20, 0], atol=1e-9)
    assert ws.h.n_equalities == 5


def test_empty_stance_is_rejected() -> None:
    """A stance without contacts has no wrench set, and says so."""
    with pytest.raises(InvalidInputError, match="no contact"):
        build_stance_wrench_set(Stance([], mass=10.0))


def test_whole_space_under_force_closure() -> None:
    """Feet plus hands pressing on two opposite walls (fmin = 0) can produce any wrench."""
    contacts = [_foot("left", 0.1, 0.0), _foot("right", -0.1, 0.0), _hand("lh", 0.35, 0.0),
                _hand("rh", -0.35, 0.0)]
    ws = build_stance_wrench_set(Stance(contacts, mass=76.4))
    assert ws.v.lines.shape[0] == 6 and ws.n_facets == 0
    assert isinstance(ws.h, HPolyhedron) and ws.h.n_equalities == 0


@pytest.mark.parametrize("roll", [np.pi / 2, 1.57, 1.5707963])
def test_rounded_right_angles_are_right_or_loud(roll: float) -> None:
    """A wall contact at a rounded pi/2 certifies, or (3e-8 off: nearly degenerate) raises
    NumericalError; exact and 1.57 (8e-4 off, not degenerate) must convert. Scenes snap typed
    right angles before they get here (tests/scenes/test_load.py)."""
    feet = [_foot("left", 0.1, 50.0), _foot("right", -0.1, 50.0)]
    hand = PointContact("hand", Transform.from_rpy(translation=[0.1, -0.45, 1.42],
                                                   rpy=[-roll, 0.0, 0.0]),
                        friction=0.0, pyramid=INNER4, fmin=20.0)
    try:
        ws = build_stance_wrench_set(Stance([*feet, hand], mass=76.4))
    except NumericalError:
        assert roll == 1.5707963
        return
    assert ws.verify().ok


def test_chimney_slice_is_unbounded() -> None:
    """Two rectangles pressing on opposite walls (y = ±0.5 m) hold any CoM: UNBOUNDED polygon."""
    from feasibility.support_polygon import PolygonKind, compute_support_polygon

    walls = [RectangleContact.centred(name, Transform.from_rpy(translation=[0, y, 1.0],
                                                               rpy=[roll, 0, 0]),
                                      size=(0.2, 0.1), friction=0.8, pyramid=INNER4,
                                      model="thesis")
             for name, y, roll in (("left", 0.5, np.pi / 2), ("right", -0.5, -np.pi / 2))]
    polygon = compute_support_polygon(Stance(walls, mass=30.0), method="slice")
    assert polygon.kind is PolygonKind.UNBOUNDED
