"""Rank of the support Jacobian (7.31) and the controller's blind force directions (7.32).

Offline at the validation posture, and in MuJoCo on the kneeling stance (7.3.2 E2): a push
along the thigh goes unseen, a vertical push on the hand does not.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from balance.sim.pushes import Push
from balance.stance_analysis import stance_analysis
from balance.validate import ValidationSettings, prepare_validation, validate_scene
from scenes import load_library_scene
from scenes.contacts import DEFAULT_PYRAMID, PointSceneContact
from scenes.g1_samples import flat_feet_scene


def _analysis(prepared):
    return stance_analysis(prepared.robot, prepared.controller, prepared.profile)


@pytest.fixture(scope="module")
def kneeling():
    scene = load_library_scene("knees_confined_space")  # its kind is hmcb: (7.32) is the MCB's
    prepared = prepare_validation(scene, ValidationSettings(controller="mcb"))
    return scene, prepared, *_analysis(prepared)


def test_feet_are_full_rank_and_a_second_contact_on_a_foot_is_redundant() -> None:
    """Two soles: rank 12 of 12. A point contact with friction on the left sole's own frame
    adds 3 rows that the sole's 6 already hold (Fig. 7.5 a): rank 12 of 15, the pair named."""
    rank, _ = _analysis(prepare_validation(flat_feet_scene(0.02), ValidationSettings()))
    assert (rank.rank, rank.rows, rank.full, rank.redundant) == (12, 12, True, ())
    toe = PointSceneContact(name="left_toe", link="left_foot", position=(0.0, 0.1, 0.0),
                            friction=0.5, pyramid=DEFAULT_PYRAMID)
    scene = flat_feet_scene(0.02)
    scene = dataclasses.replace(scene, contacts=(*scene.contacts, toe))
    rank, _ = _analysis(prepare_validation(scene, ValidationSettings()))
    assert (rank.rank, rank.rows, rank.full) == (12, 15, False)
    assert rank.redundant == (("left_foot", "left_toe"),)


def test_kneeling_is_blind_along_the_thighs_and_not_at_the_hands(kneeling) -> None:
    """Feet (6 rows each) and frictionless knees (their normal each): rank 14 of 14. At each
    hip (the thigh's top) one force direction is blind, along the thigh (within 1 deg of the
    hip-to-knee axis); the hands, free to move, have none."""
    _, prepared, rank, blind = kneeling
    assert (rank.rank, rank.rows, rank.full) == (14, 14, True)
    by_body = {b.body: b.directions for b in blind}
    model, data = prepared.world.model, prepared.world.data
    for side in ("left", "right"):
        directions = by_body[f"{side}_hip_yaw_link"]
        axis = data.xpos[model.body(f"{side}_knee_link").id] - data.xpos[
            model.body(f"{side}_hip_yaw_link").id]
        axis /= np.linalg.norm(axis)
        assert directions.shape == (1, 3)
        assert np.degrees(np.arccos(min(1.0, abs(directions[0] @ axis)))) < 1.0
        assert by_body[f"{side}_wrist_yaw_link"].shape[0] == 0


def test_a_thigh_push_goes_unseen_and_a_hand_push_does_not(kneeling) -> None:
    """Under the MCB, 30 N from 0.6 s: along the blind thigh direction, the simulated support
    forces differ from the commanded ones by the push (25-32 N, mean over 1.1-1.4 s); a
    vertical push on the left hand is seen (gap < 5 N). Neither run falls."""
    scene, _, _, blind = kneeling
    thigh = next(b for b in blind if b.body == "left_hip_yaw_link").directions[0]
    thigh = -thigh if thigh[2] > 0 else thigh  # down the thigh, into the knee
    gaps = {}
    for label, push in (("thigh", Push("left_hip_yaw_link", start=0.6, duration=1.0,
                                       force=30.0 * thigh)),
                        ("hand", Push("left_wrist_yaw_link", start=0.6, duration=1.0,
                                      force=[0.0, 0.0, -30.0]))):
        report = validate_scene(scene, settings=ValidationSettings(duration=1.4, pushes=(push,),
                                                                   controller="mcb"))
        tr = report.trajectory
        n = len(tr.support_names)
        window = tr.time >= 1.1
        total = tr.measured[window, :, :3].sum(axis=1) - tr.commanded[window, :n, :3].sum(axis=1)
        gaps[label] = float(np.linalg.norm(total.mean(axis=0)))
        assert not report.metrics.fell
    assert 25.0 < gaps["thigh"] < 32.0
    assert gaps["hand"] < 5.0
    assert report.to_dict()["support_rank"]["full"] is True


def test_the_knee_stance_validates_with_commanded_forces(kneeling) -> None:
    """7.3.2 E1: the knees as frictionless point contacts on their surfaces (one constrained
    row each: J_sup of rank 14 of 14, not overdetermined). Over 1-2 s of a 2 s hold, each
    contact's mean simulated force is within 10 % (or 15 N) of the commanded one (measured
    < 1 N), the RMS gap under 15 N, and the knees carry more than their fmin (20 N)."""
    scene = kneeling[0]
    report = validate_scene(scene, settings=ValidationSettings(duration=2.0))
    assert report.passed and report.support_rank.full
    tr = report.trajectory
    window = tr.time > 1.0
    for k, name in enumerate(tr.support_names):
        commanded = tr.commanded[window, k, :3].mean(axis=0)
        measured = tr.measured[window, k, :3].mean(axis=0)
        gap = float(np.linalg.norm(measured - commanded))
        assert gap < max(0.1 * float(np.linalg.norm(commanded)), 15.0), name
        assert report.metrics.force_error_rms[name] < 15.0
    for knee in ("left_knee", "right_knee"):
        assert report.metrics.min_normal_force[knee] > 20.0


def test_named_disturbance_bodies_are_the_ones_reported(kneeling) -> None:
    """`disturbance_bodies` restricts the analysis to the bodies a user names: the thigh's
    blind direction is the same as in the default analysis; an unknown body or one carrying a
    support is a one-line RobotModelError naming it."""
    from balance.exceptions import RobotModelError

    _, prepared, _, blind = kneeling
    default = next(b for b in blind if b.body == "left_hip_yaw_link").directions
    _, named = stance_analysis(prepared.robot, prepared.controller, prepared.profile,
                               ["left_hip_yaw_link"])
    assert [b.body for b in named] == ["left_hip_yaw_link"]
    np.testing.assert_allclose(np.abs(named[0].directions), np.abs(default), atol=1e-9)
    with pytest.raises(RobotModelError, match="'elbow_of_nobody' is not a body of robot g1"):
        stance_analysis(prepared.robot, prepared.controller, prepared.profile,
                        ["elbow_of_nobody"])
    carrying = prepared.profile.frame(prepared.controller.supports[0].frame).body
    with pytest.raises(RobotModelError, match="carries a support"):
        stance_analysis(prepared.robot, prepared.controller, prepared.profile, [carrying])
