"""Every library scene has a G1 posture (the one `stancelab validate` starts from), or is a listed
expected-infeasible scene that the analysis indeed predicts infeasible.

The posture is checked on the robot itself (Pinocchio at the MuJoCo world's initial qpos), not only
through the solver's residuals: contact frames on their scene poses (1 mm; surfaces 0.01 rad,
points their normal 0.01 rad), the horizontal CoM on the target validate uses (3 mm), its height
within the posture solver's soft tolerance (0.1 m), the joints inside their limits.
"""

from __future__ import annotations

import numpy as np
import pytest

from balance.conventions import mujoco_to_pinocchio_q
from balance.exceptions import PostureUnreachable
from balance.motion_run import first_phase_scene
from balance.posture.scene_posture import contact_frame_name
from balance.validate import ValidationSettings, prepare_validation
from feasibility.verdict import Verdict
from scenes import list_library, load_library_scene
from scenes.evaluation import AnalysisOptions, analyse

EXPECTED_INFEASIBLE = frozenset({"infeasible-slope", "lean-too-far"})
"""Scenes meant to be infeasible: they may lack a posture, and must be predicted infeasible."""

POSITION_TOLERANCE = 1e-3
ANGLE_TOLERANCE = 1e-2
COM_TOLERANCE = 3e-3
HEIGHT_TOLERANCE = 0.1

ENTRIES = list_library()


def _angle(a: np.ndarray, b: np.ndarray) -> float:
    """Angle [rad] between the rotations a and b (3, 3)."""
    return float(np.arccos(np.clip((np.trace(a.T @ b) - 1.0) / 2.0, -1.0, 1.0)))


def test_the_expected_infeasible_scenes_are_predicted_infeasible() -> None:
    """The listed scenes exist, say `expect: infeasible`, and the analysis agrees; every other
    library scene expects and gets `feasible`."""
    names = {entry.name for entry in ENTRIES}
    assert names >= EXPECTED_INFEASIBLE
    for entry in ENTRIES:
        verdict = analyse(load_library_scene(entry.name), AnalysisOptions(robustness=False)).verdict
        expected = Verdict.INFEASIBLE if entry.name in EXPECTED_INFEASIBLE else Verdict.FEASIBLE
        assert entry.expect == expected.value, entry.name
        assert verdict is expected, entry.name


@pytest.mark.parametrize("entry", ENTRIES, ids=lambda e: e.name)
def test_library_scene_has_a_g1_posture(entry) -> None:
    """The validation posture puts every contact frame on its pose and the CoM on its target,
    within the tolerances above (PostureUnreachable only for the expected-infeasible scenes)."""
    scene = load_library_scene(entry.name)
    try:
        prepared = prepare_validation(scene, ValidationSettings())
    except PostureUnreachable:
        assert entry.name in EXPECTED_INFEASIBLE, f"{entry.name} has no G1 posture"
        return
    robot = prepared.robot
    assert robot.profile.name == "g1"
    q = mujoco_to_pinocchio_q(prepared.world.data.qpos[:robot.model.nq])  # less a table's
    robot.update(q)
    for contact in first_phase_scene(scene).contacts:  # a motion's later contacts: not yet
        pose = robot.frame_transform(contact_frame_name(contact))
        target = contact.transform_contact_to_world
        assert np.linalg.norm(pose.translation - target.translation) < POSITION_TOLERANCE, \
            contact.name
        if not contact.has_area:
            cosine = float(pose.rotation[:, 2] @ target.rotation[:, 2])
            assert np.arccos(np.clip(cosine, -1.0, 1.0)) < ANGLE_TOLERANCE, contact.name
        else:
            assert _angle(pose.rotation, target.rotation) < ANGLE_TOLERANCE, contact.name
    # validate keeps the scene's horizontal CoM; a TORO-scale scene's height is the G1's own
    assert np.linalg.norm(robot.com()[:2] - np.array(scene.com[:2])) < COM_TOLERANCE
    assert abs(prepared.posture_residuals["com_height"]) < HEIGHT_TOLERANCE
    if scene.robot is not None:
        assert abs(robot.com()[2] - scene.com[2]) < HEIGHT_TOLERANCE
    assert np.all(q[7:] >= robot.q_lower - 1e-9)
    assert np.all(q[7:] <= robot.q_upper + 1e-9)
