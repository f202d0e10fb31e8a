"""The HMCB's null-space algebra (thesis 7.1-7.2, (7.3)-(7.14)): random and G1 checks."""

from __future__ import annotations

import numpy as np
import pytest

from balance.control.hierarchy import consistent_jacobian, dc_pinv, decompose, projector
from balance.control.hmcb_controller import HmcbController, HmcbOptions
from balance.control.hmcb_tasks import HIERARCHIES
from balance.validate import ValidationSettings, prepare_validation
from scenes.g1_samples import lift_box_scene


def _random_problem(seed: int, n: int = 12, sizes=(4, 3, 2, 3)):
    rng = np.random.default_rng(seed)
    a = rng.normal(size=(n, n))
    return a @ a.T + n * np.eye(n), [rng.normal(size=(m, n)) for m in sizes]


def _blocks(sizes):
    edges = np.concatenate([[0], np.cumsum(sizes)])
    return [slice(edges[k], edges[k + 1]) for k in range(len(sizes))]


def _check_structure(mass, levels, *, atol):
    """J_breve J_breve^-1 = I, Lambda_breve block-diagonal, J_breve^-T J_aug^T block upper
    triangular with I first (7.7)-(7.13); Xi's blocks equal N_k J_k^T of (7.11)."""
    j_breve, j_inv, lam = consistent_jacobian(mass, levels)
    n = mass.shape[0]
    np.testing.assert_allclose(j_breve @ j_inv, np.eye(n), atol=atol)
    ranks = decompose(mass, levels).ranks
    rows = _blocks(ranks)
    cols = _blocks([j.shape[0] for j in levels])
    for a, ra in enumerate(rows):
        for b, rb in enumerate(rows):
            if a != b:
                assert np.abs(lam[ra, rb]).max() < atol * np.abs(lam).max()
    coupling = j_inv.T @ np.vstack(levels).T
    np.testing.assert_allclose(coupling[rows[0], cols[0]], np.eye(levels[0].shape[0]),
                               atol=atol)
    for a, ra in enumerate(rows):
        for b in range(a):
            assert np.abs(coupling[ra, cols[b]]).max() < atol * np.abs(coupling).max()
    dec = decompose(mass, levels)
    for k in range(1, len(levels)):
        expected = projector(np.vstack(levels[:k]), mass) @ levels[k].T
        np.testing.assert_allclose(dec.xi[k], expected, atol=atol * np.abs(expected).max())
        # (7.3): the base of level k moves none of the levels above
        z = dec.null_space_base(k)
        assert np.abs(np.vstack(levels[:k]) @ z.T).max() < atol * np.abs(z).max()


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_random_hierarchy_algebra(seed):
    """n = 12, m = (4, 3, 2, 3) (thesis-ch7-11 section 1.2's check), random SPD M."""
    mass, levels = _random_problem(seed)
    _check_structure(mass, levels, atol=1e-10)


def test_conflicting_level_keeps_only_its_free_directions():
    """A level repeating a row of a level above loses that direction: rank(Z_k) < m_k, and its
    Xi column for that row is zero (the task cannot act against the higher one)."""
    mass, (j1, j2, j3, j4) = _random_problem(3)
    j2 = np.vstack([j2, j1[:1]])  # row 4 of level 2 conflicts with level 1
    dec = decompose(mass, [j1, j2, j3, j4])
    assert dec.ranks == (4, 3, 2, 3)
    assert np.abs(dec.xi[1][:, 3]).max() < 1e-10 * np.abs(dec.xi[1]).max()


def test_dc_pinv_is_the_weighted_inverse():
    """J^{M+} = M^-1 J^T (J M^-1 J^T)^-1 (7.9): J J^{M+} = I."""
    mass, (j1, *_) = _random_problem(4)
    np.testing.assert_allclose(j1 @ dc_pinv(j1, mass), np.eye(4), atol=1e-12)


@pytest.fixture(scope="module")
def box_controller():
    """The HMCB ('com-over-int') of the box-holding G1 stance after one step at its posture."""
    prepared = prepare_validation(lift_box_scene(), ValidationSettings())
    mcb = prepared.controller
    hmcb = HmcbController(mcb.robot, supports=mcb.supports, interactions=mcb.interactions,
                          com_target=mcb.com_target.copy(),
                          base_rotation_target=mcb.base_rotation_target.copy(),
                          joint_targets=mcb.joint_targets,
                          options=HmcbOptions(gains=mcb.gains,
                                              levels=HIERARCHIES["com-over-int"]))
    hmcb.step(prepared.world.data.qpos, prepared.world.data.qvel)
    return hmcb


def test_com_coordinates_of_the_g1(box_controller):
    """T_bc (3.19): every frame's J_i T_bc = [Ad_i J'_i] (3.21)-(3.22), the x_c rows are
    [I 0], M_bar = T^T M T has m I in its linear block, no linear-angular or linear-joint
    coupling, and M_qq = the workspace's joint inertia."""
    hmcb = box_controller
    robot, kin = hmcb.robot, hmcb.kinematics
    t, m_bar = hmcb.com_coordinates(), hmcb.mass_matrix()
    for k, frame in enumerate(hmcb.frames):
        expected = np.hstack([kin.wrench_map[:, 6 * k:6 * k + 6].T, kin.joint[6 * k:6 * k + 6]])
        np.testing.assert_allclose(robot.frame_jacobian(frame) @ t, expected, atol=1e-10)
    np.testing.assert_allclose(robot.data.Jcom @ t, np.eye(3, t.shape[0]), atol=1e-10)
    np.testing.assert_allclose(m_bar[:3, :3], robot.mass * np.eye(3), atol=1e-9)
    assert np.abs(m_bar[:3, 3:]).max() < 1e-9
    np.testing.assert_allclose(m_bar[6:, 6:], kin.joint_inertia(robot.mass_matrix_view()),
                               atol=1e-9)


def test_g1_hierarchy_algebra(box_controller):
    """The G1's four levels (support, com, interaction, posture) in CoM coordinates: the same
    structure as the random case, J_breve square (35 x 35)."""
    hmcb = box_controller
    jac = hmcb.task_jacobians()
    levels = [jac[t] for t in ("support", "com", "interaction", "posture")]
    _check_structure(hmcb.mass_matrix(), levels, atol=1e-8)
    assert sum(decompose(hmcb.mass_matrix(), levels).ranks) == hmcb.robot.model.nv
