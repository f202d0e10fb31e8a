"""The torque-limited support region of a scene: posture, torque rows, projection.

The scene is taken as :func:`balance.validate.prepare_validation` takes it (the same posture
the simulator starts from): the scene's robot (default g1), a library scene of another mass
scaled to the robot's (loads scaled, CoM height from the standing posture), a pure-force load
held by both hands, sole rectangles clipped to the robot's soles. At that posture q the joint
torque limits become rows on the contact wrenches (:mod:`balance.regions.torque_rows`) and the
region is their projection (:func:`feasibility.regions.torque_region.constrained_region`).
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from balance.dynamics.robot_model import RobotModel
from balance.posture.scene_posture import contact_frame_name, solve_scene_posture
from balance.regions.torque_rows import static_torque_rows
from balance.robots import resolve_profile
from balance.robots.profile import RobotProfile
from balance.robots.soles import DEFAULT_ROBOT, robot_scene
from feasibility.regions.torque_region import ConstrainedRegion, WrenchRows, constrained_region
from feasibility.stance.stance import Stance
from feasibility.support_polygon import SupportPolygon, compute_support_polygon
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances
from scenes.scene import Scene
from scenes.to_stance import scene_to_stance

__all__ = ["SceneTorqueRegion", "scene_torque_region"]


@dataclass(frozen=True)
class SceneTorqueRegion:
    """The torque-limited region of a scene and what it was computed from.

    Attributes:
        region: the region (world x-y [m]) and the joints binding each edge.
        static: the static polygon of the same (robot-scaled, sole-clipped) stance.
        stance: that stance (robot mass, scaled loads).
        rows: the torque rows on its stacked contact wrenches.
        robot: the robot's name.
        q: the posture (Pinocchio order).
        com: the robot's CoM at q [m], world frame.
        held: hand frame -> wrench on the robot [N, N·m] (a load held by both hands).
        posture_residuals: task -> residual of the posture.
        notes: decisions taken (scaling, held loads).
        seconds: wall time [s] of "posture", "rows" and "region".
    """

    region: ConstrainedRegion
    static: SupportPolygon
    stance: Stance
    rows: WrenchRows
    robot: str
    q: np.ndarray
    com: np.ndarray
    held: Mapping[str, np.ndarray]
    posture_residuals: Mapping[str, float]
    notes: tuple[str, ...]
    seconds: Mapping[str, float]


def _held_load(loads, profile: RobotProfile, frames: set[str], notes: list[str]):
    """Return (hand -> target point, hand -> force (3,)) of the pure-force loads, or None.

    A load whose ``link`` is a hand frame is held by that hand at its point (as ``validate``
    holds it); the first load without a ``link`` (when no contact is on a hand) is held by both
    hands 10 cm either side of its point, half the force each (the region's convention;
    ``validate`` applies such a load on the body nearest its point).
    """
    hands = profile.hand_frames
    targets: dict[str, np.ndarray] = {}
    forces: dict[str, np.ndarray] = {}
    for load in loads:
        if not np.allclose(load.wrench[3:], 0.0):
            continue
        point, force = np.array(load.point), np.array(load.wrench[:3])
        if load.link in hands:
            targets[load.link] = point
            forces[load.link] = forces.get(load.link, np.zeros(3)) + force
        elif load.link is None and not targets and not frames & set(hands):
            notes.append(f"load {load.name!r} is held by both hands at {point.round(3).tolist()}")
            targets = {hands[0]: point + [0.0, 0.1, 0.0], hands[1]: point - [0.0, 0.1, 0.0]}
            forces = {hand: force / 2.0 for hand in hands}
    return (targets, forces) if targets else None


def scene_torque_region(scene: Scene, *, robot: str | None = None, limit_fraction: float = 1.0,
                        load_factor: float = 1.0,
                        tolerances: Tolerances = DEFAULT_TOLERANCES) -> SceneTorqueRegion:
    """Return the torque-limited support region of `scene` at its solved posture.

    Args:
        scene: the scene (its CoM, or the polygon's most robust point, sets the posture).
        robot: robot name or profile file overriding the scene's.
        limit_fraction: fraction of each joint's torque limit allowed.
        load_factor: every load multiplied by this (a heavier box), after any mass scaling.
        tolerances: numerical thresholds.

    Raises:
        RobotModelError, PostureUnreachable: with a one-line reason.
    """
    start = time.perf_counter()
    notes: list[str] = []
    name = robot or scene.robot or DEFAULT_ROBOT
    profile = resolve_profile(name)
    model = RobotModel(profile)
    gravity = model.model.gravity  # g(q) with the scene's gravity, as the stance has it
    gravity.linear = np.asarray(scene.gravity, dtype=float)
    model.model.gravity = gravity
    scale, com_target = 1.0, None
    if (scene.robot is None and robot is None and not scene.mass_from_robot
            and abs(scene.mass - model.mass) > 0.05 * model.mass):
        scale = model.mass / scene.mass
        notes.append(f"scene mass {scene.mass:g} kg scaled to the robot's {model.mass:.1f} kg")
        if scene.com is not None:
            model.update(model.configuration(base_position=[0, 0, profile.base_height],
                                             base_quat_wxyz=[1, 0, 0, 0],
                                             joints=profile.standing_vector(model.joint_names)))
            height = float(model.com()[2]) + float(np.mean([c.position[2]
                                                             for c in scene.contacts]))
            com_target = np.array([scene.com[0], scene.com[1], height])
    scale *= load_factor
    loads = tuple(dataclasses.replace(ld, wrench=tuple((scale * np.array(ld.wrench)).tolist()))
                  for ld in scene.loads)
    frames = [contact_frame_name(c) for c in scene.contacts]
    held = _held_load(loads, profile, set(frames), notes)
    posture = solve_scene_posture(scene, model, com_target=com_target,
                                  hand_targets=held[0] if held else None)
    model.update(posture.q)
    posed = time.perf_counter()
    clipped = robot_scene(scene, name)
    stance = scene_to_stance(dataclasses.replace(clipped, mass=model.mass, loads=loads))
    held_wrenches = ({hand: np.concatenate([held[1][hand], np.zeros(3)]) for hand in held[0]}
                     if held else {})
    rows = static_torque_rows(model, stance, frames, held=held_wrenches,
                              limit_fraction=limit_fraction)
    built = time.perf_counter()
    region = constrained_region(stance, rows, tolerances=tolerances)
    done = time.perf_counter()
    static = compute_support_polygon(stance, tolerances=tolerances)
    return SceneTorqueRegion(region, static, stance, rows, profile.name, posture.q.copy(),
                             model.com(), held_wrenches, dict(posture.residuals), tuple(notes),
                             {"posture": posed - start, "rows": built - posed,
                              "region": done - built})
