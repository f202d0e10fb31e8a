"""Thesis 6.1.3 experiments on the G1 in MuJoCo, scaled to its mass (33.3 kg vs TORO's 76.4 kg).

Each run is a few seconds of simulated time at 1 kHz under the MCB controller.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from balance.sim.pushes import Push
from balance.validate import ValidationSettings, validate_scene
from feasibility.spatial import Transform
from scenes.controller_block import SceneController
from scenes.g1_samples import (
    SOLE_X,
    SOLE_Y,
    flat_feet_scene,
    hand_on_wall_scene,
    lift_box_scene,
)


def _at(trajectory, t: float) -> int:
    return int(np.searchsorted(trajectory.time, t))


@pytest.fixture(scope="module")
def hand_on_wall():
    """CoM 10 cm toward the wall (t 0.3-1.3 s; the feet reach y = -12.5 cm), hold, then 5 cm
    away from it (t 2.0-3.5 s)."""
    def schedule(t, controller):
        y = -0.10 * min(1.0, max(0.0, (t - 0.3) / 1.0))
        if t > 2.0:
            y = -0.10 + 0.15 * min(1.0, (t - 2.0) / 1.5)
        controller.set_com_target([controller.com_target[0], y, controller.com_target[2]])

    scene = hand_on_wall_scene()
    return scene, validate_scene(scene, settings=ValidationSettings(duration=4.5,
                                                                    schedule=schedule))


def test_hand_takes_load_as_the_com_approaches_it(hand_on_wall) -> None:
    """Exp. 1 (Fig. 6.3): the commanded hand normal force exceeds fmin by > 10 N with the CoM
    toward the wall, and sits at fmin (within 1 N) with the CoM away from it; the simulated hand
    force follows the commanded one (within 3 N) at both holds, both averaged over the 50 ms
    before the instant. The hand slides on the frictionless wall and its contact chatters
    (about 8 % of the steps from 1 to 2 s carry no force), so one step's simulated force can
    be 0 N."""
    scene, report = hand_on_wall
    tr = report.trajectory
    fmin = scene.contact("right_hand").fmin
    # the point contact (3.44) carries a force along the wall's normal only: |f| = f_n
    commanded = np.linalg.norm(tr.commanded[:, 2, :3], axis=1)
    measured = tr.measured[:, 2, :3] @ scene.contact("right_hand").transform_contact_to_world \
        .rotation[:, 2]

    def held(values, t):
        return float(values[_at(tr, t - 0.05):_at(tr, t) + 1].mean())

    assert held(commanded, 1.9) > fmin + 10.0
    assert abs(held(commanded, 4.4) - fmin) < 1.0
    assert abs(held(measured, 1.9) - held(commanded, 1.9)) < 3.0
    assert abs(held(measured, 4.4) - held(commanded, 4.4)) < 3.0
    assert report.metrics.qp_failures == 0 and not report.metrics.fell


def test_hand_force_stays_on_the_wall_normal(hand_on_wall) -> None:
    """Thesis 3.4.3 / Assumption 3.2: the point contact's rows are fixed in the wall's axes, so
    the commanded hand force stays within 1 degree of the wall normal (+y) at every step with a
    hand force above 1 N, however the hand turns; the simulated wall is frictionless (mu = 0,
    condim 1) and the run holds (no fall, no QP failure, feet slip < 5 mm)."""
    scene, report = hand_on_wall
    tr = report.trajectory
    normal = scene.contact("right_hand").transform_contact_to_world.rotation[:, 2]
    force = tr.commanded[:, 2, :3]
    size = np.linalg.norm(force, axis=1)
    loaded = size > 1.0
    assert loaded.mean() > 0.99
    cosine = force[loaded] @ normal / size[loaded]
    assert np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0))).max() < 1.0
    wall = report.model.geom("surface:right_hand")
    assert wall.friction[0] == 0.0 and wall.condim[0] == 1
    assert not report.metrics.fell and report.metrics.qp_failures == 0
    assert max(report.metrics.slip[n] for n in ("left_foot", "right_foot")) < 0.005


def test_feet_keep_their_cop_inside_and_the_com_on_target(hand_on_wall) -> None:
    """Exp. 1: every commanded foot CoP (in its sole frame) stays inside the sole rectangle
    shrunk by the validation's 5 mm sole margin (0.1 mm) at all times; at both static holds the
    simulated CoPs lie inside the hull of the foot's contact spheres (toe at y = +-3 cm, 1 mm);
    the static CoM error is < 1 cm at both holds, and the feet slip < 5 mm (without the margin
    the loaded foot pivoted about its heel sphere and slid 4 cm). The hand slides along the
    frictionless wall (3.44), which nothing in the model resists; that is not asserted."""
    _, report = hand_on_wall
    tr = report.trajectory
    after = tr.time > 0.2
    commanded = tr.cop_local("commanded")
    measured = tr.cop_local("measured")
    margin = 0.005
    for k in range(2):
        loaded = after & (tr.commanded[:, k, 2] > 5.0)
        local = commanded[loaded, k]
        assert local[:, 0].min() >= SOLE_X[0] + margin - 1e-4
        assert local[:, 0].max() <= SOLE_X[1] - margin + 1e-4
        assert np.abs(local[:, 1]).max() <= SOLE_Y[1] - margin + 1e-4
        assert report.metrics.slip[tr.support_names[k]] < 0.005
        for i in (_at(tr, 1.9), _at(tr, 4.4)):
            assert SOLE_X[0] - 1e-3 <= measured[i, k, 0] <= SOLE_X[1] + 1e-3
            assert abs(measured[i, k, 1]) <= 0.03 + 1e-3
    error = np.linalg.norm(tr.com - tr.com_target, axis=1)
    assert error[_at(tr, 1.9)] < 0.01 and error[_at(tr, 4.4)] < 0.01


def test_lifting_a_box_of_16_percent_mass_moves_the_com_less_than_1_cm() -> None:
    """Exp. 2 (Fig. 6.4): hands holding a 5.3 kg box (16 % of 33.3 kg, feedforward m g / 2 per
    hand) rise 10 cm; the CoM error grows by < 1 cm, the feet stay (< 1 cm) and the QP solves."""
    targets: dict[str, Transform] = {}

    def schedule(t, controller):
        if not targets:
            targets.update({task.name: task.transform_target_to_world
                            for task in controller.interactions})
        lift = 0.10 * min(1.0, max(0.0, (t - 0.5) / 1.5))
        for name, target in targets.items():
            controller.set_interaction_target(
                name, Transform(target.rotation, target.translation + [0.0, 0.0, lift]))

    report = validate_scene(lift_box_scene(), settings=ValidationSettings(duration=3.0,
                                                                          schedule=schedule))
    tr = report.trajectory
    error = np.linalg.norm(tr.com - tr.com_target, axis=1)
    assert error.max() - error[_at(tr, 0.5)] < 0.01
    assert report.metrics.slip_max < 0.01 and report.metrics.qp_failures == 0
    hands = np.array([tr.commanded[-1, 2, 2], tr.commanded[-1, 3, 2]])
    np.testing.assert_allclose(hands, -0.16 * 33.341142 * 9.81 / 2, rtol=0.15)


def test_kick_on_soft_ground_does_not_topple() -> None:
    """Exp. 3 (Fig. 6.5): on soft ground (solref timeconst 0.03 s) a 6 N·s kick from the left
    unloads the left foot toward fmin = 0 (below 60 % of its static share) but the robot stays
    up and its CoM returns within 1 cm."""
    scene = flat_feet_scene(0.02)
    kick = Push("torso_link", start=0.8, duration=0.1, impulse=[0.0, -6.0, 0.0])
    report = validate_scene(scene, settings=ValidationSettings(
        duration=2.5, soft_contacts=("left_foot", "right_foot"), pushes=(kick,)))
    m = report.metrics
    assert not m.fell and m.com_error_final < 0.01 and m.qp_failures == 0
    static_share = 33.341142 * 9.81 / 2
    assert m.min_commanded_normal_force["left_foot"] < 0.6 * static_share


def test_weighting_foot_torques_keeps_the_feet_cop_centred() -> None:
    """Exp. 1's observation with a Q_sup that weights foot torques (1.0) a thousand times above
    every force and the hand (1e-3), given in the scene's controller block: with the CoM 10 cm
    toward the wall the commanded feet CoPs stay within 2 mm of the sole frames' y = 0 (the
    default weights put them 2 cm off, at the sole's edge less its margin), the simulated ones
    follow (3 mm), and the hand carries more (> 35 N against the default's 31 N)."""
    def schedule(t, controller):
        y = -0.10 * min(1.0, max(0.0, (t - 0.3) / 1.0))
        controller.set_com_target([controller.com_target[0], y, controller.com_target[2]])

    weights = (("default", (1e-3, 1e-3, 1e-3, 1.0, 1.0, 1.0)), ("right_hand", (1e-3,) * 6))
    scene = dataclasses.replace(hand_on_wall_scene(), controller=SceneController(q_sup=weights))
    report = validate_scene(scene, settings=ValidationSettings(duration=2.0, schedule=schedule))
    tr = report.trajectory
    window = slice(_at(tr, 1.85), _at(tr, 1.9) + 1)
    commanded = tr.cop_local("commanded")[window, :2].mean(axis=0)
    measured = tr.cop_local("measured")[window, :2].mean(axis=0)
    assert np.abs(commanded[:, 1]).max() < 0.002
    assert np.abs(measured[:, 1]).max() < 0.003
    assert np.linalg.norm(tr.commanded[window, 2, :3], axis=1).mean() > 35.0
    assert report.metrics.qp_failures == 0 and not report.metrics.fell
