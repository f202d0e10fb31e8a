"""MCB-ACT's transition planner (thesis 6.102-6.105) on the G1: both feet -> left foot and
right palm. The via point lies in P_before ∩ P_after, the path in the union; a path through a
point outside fails the check; disjoint contact sets have no via point."""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.exceptions import EmptySetError
from feasibility.stance import Stance, build_stance_wrench_set
from feasibility.stance.com_potential import ComPotential, ResultantPolytope
from feasibility.stance.com_transition import TransitionPlan, plan_transition, switch_force
from scenes import load_library_scene


def _potential(stance: Stance) -> ComPotential:
    polytope = ResultantPolytope.from_wrench_set(build_stance_wrench_set(stance))
    return ComPotential(polytope, stance.mass * 9.81)


@pytest.fixture(scope="module")
def switch():
    """Potentials of the G1 (33.34 kg) on both feet and on the left foot and right palm."""
    before = load_library_scene("flat_double_support").stance
    after = load_library_scene("one_foot_and_hand").stance
    assert before.mass == after.mass
    return _potential(before), _potential(after), before, after


def test_plan_goes_through_the_intersection(switch) -> None:
    """x_before, x_after are the minimisers, x_via is strictly inside both slices, the path is
    piecewise linear at 5 cm/s, and every sample of it lies strictly inside the union."""
    before, after, _, _ = switch
    plan = plan_transition(before, after, start=1.0, speed=0.05)
    np.testing.assert_allclose(plan.before, before.minimiser().point, atol=1e-12)
    np.testing.assert_allclose(plan.after, after.minimiser().point, atol=1e-12)
    np.testing.assert_allclose(plan.before, [0.0, 0.0], atol=1e-9)  # symmetric feet
    np.testing.assert_allclose(plan.after, [0.0402, 0.0508], atol=1e-4)
    assert before.evaluate(plan.via).min_distance > 10.0
    assert after.evaluate(plan.via).min_distance > 10.0
    assert plan.switch_time - plan.start == pytest.approx(
        np.linalg.norm(plan.via - plan.before) / 0.05)
    assert plan.end - plan.switch_time == pytest.approx(0.5)  # the short leg: min_duration
    np.testing.assert_allclose(plan.position(0.0), plan.before)
    np.testing.assert_allclose(plan.position(plan.switch_time), plan.via, atol=1e-12)
    np.testing.assert_allclose(plan.position(plan.end + 1.0), plan.after)
    middle = 0.5 * (plan.start + plan.switch_time)
    np.testing.assert_allclose(plan.position(middle), 0.5 * (plan.before + plan.via))
    assert plan.union_margin(before, after) > 10.0


def test_union_check_fails_for_a_path_outside(switch) -> None:
    """A via point 30 cm ahead of the feet puts F_res outside both polytopes: margin < 0."""
    before, after, _, _ = switch
    plan = plan_transition(before, after)
    bad = TransitionPlan(plan.before, np.array([0.3, 0.0]), plan.after, 0.0, 1.0, 2.0,
                         plan.interaction)
    assert bad.union_margin(before, after) < 0.0


def test_disjoint_contact_sets_have_no_via_point(switch) -> None:
    """The left foot alone and the right foot alone: slices 13 cm apart, no intersection."""
    _, _, both, _ = switch
    left = Stance([both.contacts[0]], mass=both.mass)
    right = Stance([both.contacts[1]], mass=both.mass)
    with pytest.raises(EmptySetError, match="no via point"):
        plan_transition(_potential(left), _potential(right))


def test_switch_force_is_the_spring_6_105() -> None:
    """F_sw = k_sw (x_ipol - x_c): 200 N/m times (3, -1) cm."""
    np.testing.assert_allclose(switch_force([0.05, 0.0], [0.02, 0.01], k_sw=200.0), [6.0, -2.0])
