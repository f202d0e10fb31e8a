"""The online CoM wrench check (3.51): known margins and agreement with the brute-force LP."""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.contacts import PointContact, PyramidSpec, RectangleContact
from feasibility.exceptions import InvalidInputError
from feasibility.lp import LpStatus
from feasibility.spatial import Transform
from feasibility.stance import (
    Stance,
    build_stance_wrench_set,
    check_com_wrench,
    solve_wrench_distribution,
    wrench_at_com_to_origin,
)
from feasibility.verdict import Verdict

OUTER4 = PyramidSpec("outer", 4)
INNER4 = PyramidSpec("inner", 4)


def _point_at_origin() -> Stance:
    contact = PointContact("p", Transform.identity(), friction=1.0, pyramid=OUTER4)
    return Stance([contact], mass=10.0)


def test_wrench_at_com_to_origin_closed_form() -> None:
    """(f, tau_c) at c moves to the origin with tau_O = tau_c + c x f (thesis A4)."""
    moved = wrench_at_com_to_origin([0, 0, 10, 1, 0, 0], [1, 2, 3])
    np.testing.assert_allclose(moved, [0, 0, 10, 1 + 20, -10, 0])


def test_margin_to_friction_facet_closed_form() -> None:
    """Outer pyramid mu = 1: w = (0, 0, 100) lies 100/sqrt(2) N from the facet f_x <= f_z."""
    ws = build_stance_wrench_set(_point_at_origin())
    check = check_com_wrench(ws, [0, 0, 100, 0, 0, 0])
    assert check.verdict is Verdict.FEASIBLE
    assert check.margin == pytest.approx(100 / np.sqrt(2), rel=1e-9)
    assert check.margin_torque == pytest.approx(check.margin * check.lever, rel=1e-12)
    assert len(check.binding_rows) == 4  # the four friction faces are equally close


def test_binding_row_is_the_nearest_facet() -> None:
    """Pushing along +x leaves f_x <= f_z as the only binding row, at (100 - 50)/sqrt(2) N."""
    ws = build_stance_wrench_set(_point_at_origin())
    check = check_com_wrench(ws, [50, 0, 100, 0, 0, 0])
    assert check.margin == pytest.approx(50 / np.sqrt(2), rel=1e-9)
    (row,) = check.binding_rows
    normal = ws.h.A[row] / np.linalg.norm(ws.h.A[row])
    np.testing.assert_allclose(normal[:3], [1 / np.sqrt(2), 0, -1 / np.sqrt(2)], atol=1e-9)


def test_outside_and_on_the_boundary() -> None:
    """Beyond the cone the margin is negative; on a facet the verdict is UNCERTAIN."""
    ws = build_stance_wrench_set(_point_at_origin())
    outside = check_com_wrench(ws, [150, 0, 100, 0, 0, 0])
    assert outside.verdict is Verdict.INFEASIBLE
    assert outside.margin == pytest.approx(-50 / np.sqrt(2), rel=1e-9)
    on_facet = check_com_wrench(ws, [100, 0, 100, 0, 0, 0])
    assert on_facet.verdict is Verdict.UNCERTAIN
    off_hull = check_com_wrench(ws, [0, 0, 100, 0, 0, 5])  # a point contact carries no torque
    assert off_hull.verdict is Verdict.INFEASIBLE


def test_bad_shape_is_rejected() -> None:
    """A wrench must have six entries."""
    ws = build_stance_wrench_set(_point_at_origin())
    with pytest.raises(InvalidInputError, match=r"Expected wrench_at_origin to have shape \(6,\)"):
        check_com_wrench(ws, [0, 0, 1])


def _multi_contact() -> Stance:
    feet = [RectangleContact.centred(name, Transform.from_rpy(translation=[0, y, 0], rpy=[0, 0, 0]),
                                     size=(0.2, 0.08), friction=0.6, pyramid=INNER4,
                                     model="thesis", fmin=20.0)
            for name, y in (("left", 0.1), ("right", -0.1))]
    hand = PointContact("hand", Transform.from_rpy(translation=[0.45, 0.2, 1.0],
                                                   rpy=[0, -np.pi / 2, 0]),
                        friction=0.5, pyramid=INNER4)
    return Stance([*feet, hand], mass=35.0)


def test_agrees_with_wrench_distribution_lp() -> None:
    """For CoMs on a grid, (3.51) and the per-contact LP give the same verdict (sec. 8 case 6)."""
    stance = _multi_contact()
    ws = build_stance_wrench_set(stance)
    disagreements = []
    verdicts = {Verdict.FEASIBLE: 0, Verdict.INFEASIBLE: 0}
    for x in np.linspace(-0.3, 0.6, 10):
        for y in np.linspace(-0.3, 0.3, 7):
            com = np.array([x, y, 0.7])
            check = check_com_wrench(ws, stance.required_contact_wrench(com))
            if check.verdict is Verdict.UNCERTAIN or abs(check.margin) < 1e-4:
                continue
            verdicts[check.verdict] += 1
            lp = solve_wrench_distribution(stance, com, objective="feasibility")
            lp_feasible = lp.status is LpStatus.OPTIMAL
            if lp_feasible != (check.verdict is Verdict.FEASIBLE):
                disagreements.append((x, y, check.margin))
    assert not disagreements
    assert verdicts[Verdict.FEASIBLE] >= 10 and verdicts[Verdict.INFEASIBLE] >= 10
