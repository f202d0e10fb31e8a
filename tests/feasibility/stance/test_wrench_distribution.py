"""Tests of the wrench distribution LP (thesis 3.3, the "brute-force" check of 3.6)."""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.contacts import RectangleContact, contact_map
from feasibility.exceptions import EmptySetError, InvalidInputError
from feasibility.lp import LpStatus
from feasibility.spatial import ReferenceFrame, Transform
from feasibility.stance.stance import ExternalLoad, Stance
from feasibility.stance.wrench_distribution import (
    build_contact_constraints,
    build_wrench_distribution,
    solve_wrench_distribution,
    solve_wrench_distribution_lp,
)
from tests.known_answers import INNER4, TORO_FOOT, G, flat_feet, ridge, slope_and_wall

VERIFY_TOL = 1e-7  # [N] after scaling torques by the length scale


def symmetric_feet(mass: float = 60.0) -> Stance:
    feet = [RectangleContact.centred(name, Transform.from_rpy(translation=(0.0, y, 0.0),
                                                              rpy=(0, 0, 0)),
                                     size=(0.21, 0.095), friction=0.8, pyramid=INNER4)
            for name, y in (("left", 0.1), ("right", -0.1))]
    return Stance(feet, mass=mass)


def test_contact_rows_are_the_world_face_rows_moved_to_each_contact():
    """Block i of the contact rows is contact i's WORLD face form times Ad(I, -x_i)^T."""
    stance = slope_and_wall()
    cons = build_contact_constraints(stance)
    g = contact_map(np.array([c.position for c in stance.contacts]), np.zeros(3))
    for i, contact in enumerate(stance.contacts):
        h = contact.wrench_cone(ReferenceFrame.WORLD).h
        rows = cons.A_ub[cons.ub_contact == i]
        np.testing.assert_array_equal(rows[:, 6 * i:6 * i + 6], h.A @ g[:, 6 * i:6 * i + 6])
        assert not np.any(np.delete(rows, np.s_[6 * i:6 * i + 6], axis=1))
        np.testing.assert_array_equal(cons.b_ub[cons.ub_contact == i], h.b)
        eq = cons.A_eq[cons.eq_contact == i]
        np.testing.assert_array_equal(eq[:, 6 * i:6 * i + 6], h.A_eq @ g[:, 6 * i:6 * i + 6])
    assert cons.ub_labels[0] == "left_foot.face[0]"
    assert cons.eq_labels[0] == "right_hand.eq[0]"  # the point contact's tau = 0 rows
    np.testing.assert_array_equal(cons.contact_map, g)


def test_built_lp_has_the_equilibrium_rows_and_the_required_wrench():
    """The last six equality rows are G F = w_req(com) (3.26), with loads in w_req."""
    load = ExternalLoad("box", (0.3, 0.0, 1.0), (0.0, 0.0, -100.0, 0.0, 0.0, 0.0))
    stance = Stance(symmetric_feet().contacts, mass=60.0, loads=[load])
    com = np.array([0.02, -0.03, 0.9])
    for objective in ("min_norm", "feasibility"):
        lp = build_wrench_distribution(stance, com, objective=objective)
        n6 = lp.n_wrench_variables
        np.testing.assert_array_equal(lp.A_eq[-6:, :n6], lp.constraints.contact_map)
        np.testing.assert_array_equal(lp.b_eq[-6:], stance.required_contact_wrench(com))
        assert lp.eq_labels[-6:] == tuple(f"equilibrium.{a}" for a in
                                          ("f_x", "f_y", "f_z", "tau_x", "tau_y", "tau_z"))
        assert len(lp.ub_labels) == lp.A_ub.shape[0]
    # the load adds 100 N down at x = 0.3: f_z = m g + 100, tau_y = -(m g c_x + 100 * 0.3)
    np.testing.assert_allclose(lp.required_wrench[[2, 4]],
                               [60 * G + 100.0, -(60 * G * 0.02 + 100.0 * 0.3)], rtol=1e-12)


def test_min_norm_l1_rows_bound_the_scaled_wrenches():
    """The "min_norm" LP adds +-D F - s <= 0 rows with D = diag(1, 1, 1, 1/L, 1/L, 1/L)."""
    lp = build_wrench_distribution(symmetric_feet(), (0, 0, 1), objective="min_norm")
    n6 = lp.n_wrench_variables
    m = lp.constraints.A_ub.shape[0]
    d = np.diag(np.tile([1, 1, 1, 10, 10, 10], 2).astype(float))  # L = 0.1 m
    np.testing.assert_array_equal(lp.A_ub[m:m + n6], np.hstack([d, -np.eye(n6)]))
    np.testing.assert_array_equal(lp.c, np.r_[np.zeros(n6), np.ones(n6)])
    assert lp.ub_labels[m] == "l1[left.f_x]+"


def test_symmetric_feet_share_the_weight_with_no_torque():
    """CoM midway between two flat feet: min-norm gives m g / 2 each, zero torques (L1 optimum).

    Any other split needs a torque about a foot, which costs |tau| / L more.
    """
    stance = symmetric_feet()
    result = solve_wrench_distribution(stance, (0.0, 0.0, 0.9))
    assert result.status is LpStatus.OPTIMAL
    expected = np.zeros((2, 6))
    expected[:, 2] = 60 * G / 2
    np.testing.assert_allclose(result.wrenches, expected, atol=1e-9)
    assert result.objective_value == pytest.approx(60 * G, rel=1e-12)


def test_distribution_satisfies_every_row_and_equilibrium():
    """verify(): every contact row and the equilibrium hold to 1e-7 N on a tilted scene."""
    stance = slope_and_wall()
    com = (0.1, -0.02, 0.95)
    for objective in ("min_norm", "feasibility"):
        result = solve_wrench_distribution(stance, com, objective=objective)
        assert result.feasible
        report = result.verify()
        assert report.max_violation <= VERIFY_TOL
        assert report.row_violations.shape == (len(report.row_labels),)
        total = result.wrench_at_origin().sum(axis=0)
        np.testing.assert_allclose(total, stance.required_contact_wrench(com), atol=1e-7)
        np.testing.assert_allclose(result.residual, 0.0, atol=1e-7)


def test_cop_of_each_foot_stays_in_its_rectangle():
    """The flat feet's wrenches (about each foot) have their CoP inside the foot (3.32).

    The feet are flat and unrotated, so world axes are contact axes and p = (-tau_y, tau_x) / f_z.
    """
    stance, _ = flat_feet()
    result = solve_wrench_distribution(stance, (0.06, 0.08, 0.9), objective="feasibility")
    loaded = 0
    for w in result.wrenches:
        if w[2] > 1e-6:
            loaded += 1
            cop = np.array([-w[4], w[3]]) / w[2]
            assert np.all(np.abs(cop) <= np.array([0.105, 0.0475]) + 1e-9)
    assert loaded >= 1


def test_min_norm_objective_is_no_larger_than_any_other_distribution():
    """The min-norm optimum is <= the L1 norm of the feasibility LP's distribution."""
    stance = slope_and_wall()
    com = (0.05, 0.0, 0.9)
    best = solve_wrench_distribution(stance, com, objective="min_norm")
    other = solve_wrench_distribution(stance, com, objective="feasibility")
    scale = np.array([1, 1, 1, 10, 10, 10])
    assert best.objective_value <= float(np.abs(other.wrenches * scale).sum()) + 1e-7
    assert other.objective_value == 0.0


def test_com_outside_the_feet_is_infeasible():
    """A CoM 1 cm beyond the toes of two flat feet has no distribution; verify() refuses."""
    result = solve_wrench_distribution(symmetric_feet(), (0.115, 0.0, 0.9))
    assert result.status is LpStatus.INFEASIBLE
    assert not result.feasible
    assert result.wrenches is None and result.residual is None
    with pytest.raises(EmptySetError, match="no wrench distribution to use: the LP is infeasible"):
        result.verify()


def test_a_load_that_carries_the_weight_leaves_nothing_for_the_contacts():
    """An upward load m g at the CoM: min-norm contact wrenches are all zero."""
    com = np.array([0.3, 0.4, 1.0])
    load = ExternalLoad("crane", com, (0.0, 0.0, 60 * G, 0.0, 0.0, 0.0))
    stance = Stance(symmetric_feet().contacts, mass=60.0, loads=[load])
    result = solve_wrench_distribution(stance, com)
    assert result.feasible
    np.testing.assert_allclose(result.wrenches, 0.0, atol=1e-9)


def test_ridge_needs_internal_stress():
    """Thesis Fig. 3.3 / section 8 case 3: feasible only with cancelling y-forces.

    (a) each foot alone cannot carry the weight; (b) both can; (c) equilibrium to 1e-8 relative;
    (d) the y-forces are equal and opposite and, at the min-norm optimum, exactly
    (m g / 2) tan(theta - atan mu~).
    """
    theta, mu = np.radians(30.0), 0.5
    stance = ridge(theta=theta, friction=mu)
    com = np.array([0.0, 0.0, 0.8])
    for foot in stance.contacts:
        alone = Stance([foot], mass=60.0)
        above = np.r_[foot.position[:2], 0.8]
        assert solve_wrench_distribution(alone, above).status is LpStatus.INFEASIBLE
    result = solve_wrench_distribution(stance, com)
    assert result.feasible
    assert np.max(np.abs(result.residual)) <= 1e-8 * 60 * G
    f_left, f_right = result.wrenches[0, :3], result.wrenches[1, :3]
    assert f_left[1] == pytest.approx(-f_right[1], abs=1e-8)
    expected = 60 * G / 2 * np.tan(theta - np.arctan(mu / np.sqrt(2.0)))
    assert f_left[1] == pytest.approx(expected, rel=1e-9)


def test_required_wrench_is_affine_in_the_horizontal_com():
    """required_contact_wrench(c) = w0 + B c_xy for any height (3.52), loads included."""
    load = ExternalLoad("push", (0.1, 0.2, 1.3), (15.0, -4.0, 2.0, 0.5, 0.0, -1.0))
    stance = Stance(symmetric_feet().contacts, mass=42.0, loads=[load])
    w0, b = stance.required_contact_wrench_affine()
    rng = np.random.default_rng(3)
    for c in rng.uniform(-2, 2, size=(5, 3)):
        np.testing.assert_allclose(w0 + b @ c[:2], stance.required_contact_wrench(c),
                                   atol=1e-12)
    np.testing.assert_allclose(b[3:5], [[0.0, 42 * G], [-42 * G, 0.0]])


def test_solving_a_built_problem_twice_gives_the_same_wrenches():
    """Build and solve are separate: solving the same built LP is deterministic."""
    lp = build_wrench_distribution(slope_and_wall(), (0.1, 0.0, 0.9))
    first, second = solve_wrench_distribution_lp(lp), solve_wrench_distribution_lp(lp)
    np.testing.assert_array_equal(first.wrenches, second.wrenches)
    assert first.names == ("left_foot", "right_foot", "right_hand")


def test_results_are_read_only_copies():
    """The LP matrices and the wrenches are read-only arrays."""
    result = solve_wrench_distribution(symmetric_feet(), (0, 0, 1))
    with pytest.raises(ValueError, match="read-only"):
        result.wrenches[0, 0] = 1.0
    with pytest.raises(ValueError, match="read-only"):
        result.problem.A_eq[0, 0] = 1.0


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"com": (0, 0, 1), "objective": "l2"},
         "objective must be one of ['feasibility', 'min_norm'], got 'l2'"),
        ({"com": (0, 0)}, "Expected com to have shape (3,) but got (2,)"),
    ],
)
def test_bad_input_is_rejected_with_its_message(kwargs, message):
    """Unknown objectives and wrong CoM shapes raise InvalidInputError, message verbatim."""
    with pytest.raises(InvalidInputError) as info:
        solve_wrench_distribution(symmetric_feet(), **kwargs)
    assert str(info.value) == message


def test_a_stance_without_contacts_is_rejected():
    """No contacts: InvalidInputError with its message."""
    with pytest.raises(InvalidInputError, match="stance must have at least one contact, got none"):
        build_contact_constraints(Stance([], mass=1.0))


def test_toro_foot_off_centre_uses_the_physical_cop_convention():
    """A TORO foot (x in [-0.08, 0.13]) takes a CoM 12 cm ahead of the ankle but not 9 cm behind.

    With the printed rows of (3.42) (A1) the range would be [-0.08, 0.08] and 0.12 infeasible.
    """
    foot = RectangleContact("foot", Transform.identity(), friction=0.8, pyramid=INNER4,
                            **TORO_FOOT)
    stance = Stance([foot], mass=76.4)
    assert solve_wrench_distribution(stance, (0.12, 0.0, 0.9)).feasible
    assert not solve_wrench_distribution(stance, (-0.09, 0.0, 0.9)).feasible
