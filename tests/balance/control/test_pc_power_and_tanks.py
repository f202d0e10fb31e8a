"""MCB-PC's pure parts: the power split (6.74)-(6.77), the rule (6.91), the tanks (6.92)-(6.93)
and the support-polygon guard, against closed forms on a two-foot stance."""

from __future__ import annotations

import numpy as np
import pytest

from balance.control.energy_tanks import GroupMotionTanks, group_motion_rule
from balance.control.pc_power import power_split, weighted_mean_twist_map
from balance.control.polygon_guard import PolygonGuard

MASS, G = 33.0, 9.81
FEET = np.array([[0.02, 0.1, -0.7], [0.02, -0.1, -0.7]])  # x_i - x_c [m], mirror-symmetric in y
Q_SUP = np.tile([1e-3, 1e-3, 1e-3, 3e-3, 3e-3, 3e-3], 2)


def _adjoint(offsets: np.ndarray) -> np.ndarray:
    """Ad_sup (6 psi, 6): v_i = v_c + omega x (x_i - x_c), omega_i = omega."""
    blocks = []
    for r in offsets:
        skew = np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])
        blocks.append(np.block([[np.eye(3), -skew], [np.zeros((3, 3)), np.eye(3)]]))
    return np.vstack(blocks)


AD = _adjoint(FEET)
GRAVITY = np.array([0, 0, MASS * G, 0, 0, 0])
EVEN_LOAD = np.tile([0, 0, MASS * G / 2, 0, 0, 0], 2)


def test_one_foot_up_gives_half_its_velocity_at_the_com():
    """Symmetric Q_sup, one foot rising at 0.1 m/s: v_bar_z = 0.05 m/s (the thesis's 2.8 of 5.6
    cm), and P_GM = -v_bar_z m g (the floor does work on the robot: dissipation)."""
    v_sup = np.concatenate([[0, 0, 0.1, 0, 0, 0], np.zeros(6)])
    split = power_split(EVEN_LOAD, v_sup, AD, Q_SUP, GRAVITY)
    assert split.mean_twist[2] == pytest.approx(0.05, abs=1e-12)
    assert split.mean_twist[0] == pytest.approx(0.0, abs=1e-12)
    # F_res at the CoM: m g up and the moment of the feet 2 cm ahead, tau_y = -0.02 m g
    np.testing.assert_allclose(split.resultant, [0, 0, MASS * G, 0, -0.02 * MASS * G, 0],
                               atol=1e-9)
    assert split.p_gm == pytest.approx(-0.05 * MASS * G, rel=1e-12)
    assert split.p_gm_gravity == pytest.approx(split.p_gm, rel=1e-12)
    assert split.p_gm_compliance == pytest.approx(0.0, abs=1e-9)
    # (6.76): P_act = P_GM + P_RM = -v_sup^T F_sup
    assert split.p_act == pytest.approx(-v_sup @ EVEN_LOAD, rel=1e-12)


def test_rigid_support_motion_is_all_group_motion():
    """Supports moving as one rigid body with the CoM twist v_c: v_bar = v_c, P_RM = 0."""
    rng = np.random.default_rng(3)
    v_c = rng.normal(size=6)
    f_sup = EVEN_LOAD + rng.normal(scale=20.0, size=12)
    split = power_split(f_sup, AD @ v_c, AD, Q_SUP, GRAVITY)
    np.testing.assert_allclose(split.mean_twist, v_c, atol=1e-12)
    assert split.p_rm == pytest.approx(0.0, abs=1e-9)
    # the internal stress has no resultant and the resultant part reproduces F_res
    np.testing.assert_allclose(AD.T @ split.internal, 0.0, atol=1e-9)
    np.testing.assert_allclose(weighted_mean_twist_map(AD, Q_SUP) @ AD, np.eye(6), atol=1e-12)


def test_weighted_mean_follows_the_weights():
    """Q_sup three times larger on foot 2 (stiffer in the cQP's eyes): v_bar_z = 3/4 of foot
    1's rise when only foot 1 moves and the feet are mirror images (weights Q^-1 1 : 1/3)."""
    q = np.concatenate([Q_SUP[:6], 3 * Q_SUP[6:]])
    v_sup = np.concatenate([[0, 0, 0.1, 0, 0, 0], np.zeros(6)])
    # the CoM above the weighted centre y = 0.05 of the feet (x - x_c = 0): exactly 3/4
    feet = np.array([[0.0, 0.05, -0.7], [0.0, -0.15, -0.7]])
    split = power_split(EVEN_LOAD, v_sup, _adjoint(feet), q, GRAVITY)
    assert split.mean_twist[2] == pytest.approx(0.075, abs=1e-12)


def test_rule_6_91_table():
    """Each line of (6.91) per DoF: injection follows v_bar; dissipation holds unless the move
    reduces |d|."""
    v = np.array([-0.1, 0.1, 0.1])
    force = np.array([0.0, 0.0, 300.0])
    # x: p = 0, d = 0 -> hold; y: p = 0, d < 0 and moving up -> return; z: p = -30 W -> hold
    np.testing.assert_array_equal(group_motion_rule(v, force, [0.0, -0.01, 0.0]), [0, 0.1, 0])
    # z going down under load: injection -> follow
    np.testing.assert_array_equal(group_motion_rule(-v, force, np.zeros(3)), [0, 0, -0.1])
    # z rising with d_z < 0: dissipation spent on the return
    np.testing.assert_array_equal(group_motion_rule(v, force, [0, 0, -0.02]), [0, 0.0, 0.1])


def test_tank_absorbs_then_drains_only_at_zero():
    """T_z = 5 J absorbing p = 30 W: frozen set point for 5 / 30 s (167 steps at 1 ms), then
    the drain follows v_bar with the level held at 0."""
    tanks = GroupMotionTanks((3.0, 0.2, 5.0))
    v, force, dt = np.array([0, 0, -0.1]), np.array([0, 0, 300.0]), 1e-3
    levels, moving = [], []
    for _ in range(300):
        step = tanks.step(v, force, np.zeros(3), dt)
        levels.append(step.levels[2])
        moving.append(step.moving[2])
        assert np.all(step.levels >= 0.0) and np.all(step.levels <= tanks.capacity)
        assert not step.moving[2] or step.levels[2] == 0.0  # never moving with energy left
    first_move = moving.index(True)
    assert first_move == 167  # 5 J / 30 W = 0.1667 s: empty after step 166, drains from 167
    assert levels[first_move - 1] == 0.0 and levels[first_move - 2] > 0.0
    assert all(moving[first_move:]) and max(levels[first_move:]) == 0.0
    np.testing.assert_array_equal(tanks.levels[:2], [3.0, 0.2])  # x, y untouched


def test_tank_refills_saturates_and_returns():
    """Dissipation refills up to T_max (extra is just dissipated); at zero with d != 0 the
    return stops exactly at d = 0 and keeps the level."""
    tanks = GroupMotionTanks((3.0, 0.2, 5.0), initial=(0.0, 0.0, 4.9))
    step = tanks.step([0, 0, 0.1], [0, 0, 300.0], np.zeros(3), 0.01)  # p = -30 W for 10 ms
    assert step.levels[2] == pytest.approx(5.0)  # 4.9 + 0.3, saturated at 5
    # x empty, d_x = -1 mm, v_bar_x = +0.2 m/s, no force: the return is cut to 1 mm / 10 ms
    step = tanks.step([0.2, 0, 0], np.zeros(3), [-0.001, 0, 0], 0.01)
    assert step.velocity[0] == pytest.approx(0.1)
    assert step.levels[0] == 0.0
    with pytest.raises(ValueError, match="initial tank levels"):
        GroupMotionTanks((3.0, 0.2, 5.0), initial=(4.0, 0.0, 0.0))


def test_zero_capacity_is_the_rule_without_tanks():
    rng = np.random.default_rng(5)
    tanks = GroupMotionTanks((0.0, 0.0, 0.0))
    for _ in range(50):
        v, force, d = rng.normal(size=3), rng.normal(scale=100, size=3), rng.normal(size=3)
        step = tanks.step(v, force, d, 1e-3)
        expected = group_motion_rule(v, force, d)
        big = np.abs(d) > 1e-2  # a return move shorter than |d| is not clipped
        np.testing.assert_array_equal(step.velocity[big], expected[big])
        assert np.all(step.levels == 0.0)


def test_polygon_guard_slows_down_to_the_shrunk_edges():
    """Square +-0.1 m, margin 0.02 m, time constant 0.3 s: the outward speed toward each edge is
    at most the slack to x, y = +-0.08 over 0.3 s; at a corner the horizontal velocity stops;
    the vertical is never cut; driven at 1 m/s the set point creeps up to the edge, not past."""
    guard = PolygonGuard([[-0.1, -0.1], [0.1, -0.1], [0.1, 0.1], [-0.1, 0.1]], margin=0.02)
    assert guard.distance([0.0, 0.0]) == pytest.approx(0.08)
    velocity, clipped = guard.cut([0.0795, 0.0, 0.9], [1.0, 0.5, -0.3], 1e-3)
    np.testing.assert_allclose(velocity, [0.0005 / 0.3, 0.08 / 0.3, -0.3])
    assert clipped
    velocity, clipped = guard.cut([0.0, 0.0, 0.9], [0.1, 0.05, -0.3], 1e-3)
    np.testing.assert_allclose(velocity, [0.1, 0.05, -0.3])
    assert not clipped
    velocity, _ = guard.cut([0.08, 0.0, 0.9], [1.0, 0.05, 0.0], 1e-3)
    np.testing.assert_allclose(velocity, [0.0, 0.05, 0.0], atol=1e-15)  # slides along
    velocity, _ = guard.cut([0.08, 0.08, 0.9], [1.0, 1.0, 0.2], 1e-3)
    np.testing.assert_allclose(velocity, [0.0, 0.0, 0.2], atol=1e-15)  # the corner
    position = np.zeros(3)
    for _ in range(2000):
        velocity, _ = guard.cut(position, [1.0, 0.0, 0.0], 1e-3)
        position = position + velocity * 1e-3
        assert position[0] <= 0.08
    # the discrete exponential approach: slack_{n+1} = slack_n (1 - dt / tau)
    assert position[0] == pytest.approx(0.08 * (1 - (1 - 1e-3 / 0.3) ** 2000), rel=1e-9)
