"""Thesis 7.2.3's HMCB experiments on the G1 (scaled by mass): scenes and short runs for the tests.

The feet stance of the thesis (f_min 50 N and mu~ 0.4, scaled 33.3 / 76.4) with both hands as
interaction tasks 30 cm in front (scene loads on the hand frames). V1 hangs 5 kg (scaled) at each
hand; V2 steps the CoM set point +5 cm up, V3 both hands' set points +10 cm up (hand stiffness
300 N/m, so that the step's 30 N stays within the G1's shoulder torques).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from balance.sim.harness import run
from balance.validate import ValidationSettings, prepare_validation
from feasibility.spatial import Transform, matrix_to_quat_wxyz
from scenes.controller_block import SceneController
from scenes.g1_samples import G1_MASS, SCALE, feet
from scenes.scene import Scene, SceneLoad

CONTROLLERS = (("mcb", None), ("hmcb", "int-over-com"), ("hmcb", "com-over-int"))
HAND_WEIGHT = 5.0 * SCALE * 9.81  # thesis 7.2.3: 5 kg per hand, scaled by mass [N]
STEP_TIME = 0.2


def hands_scene(weight: float, *, com_height: float = 0.6, hand_stiffness: float = 300.0
                ) -> Scene:
    """The G1 on its feet, each hand an interaction task carrying `weight` [N] downwards."""
    loads = tuple(SceneLoad(name=f"hand_{side}", point=(0.3, y, 0.8), link=f"{side}_hand",
                            wrench=(0.0, 0.0, -weight, 0.0, 0.0, 0.0))
                  for side, y in (("left", 0.1), ("right", -0.1)))
    block = SceneController(gains=(("int_stiffness", (hand_stiffness,) * 3 + (20.0,) * 3),))
    return Scene(name="g1-hands", contacts=feet(fmin=50.0 * SCALE, friction=0.5657),
                 mass=G1_MASS, com=(0.0, 0.0, com_height), robot="g1", loads=loads,
                 controller=block)


@dataclass(frozen=True)
class Outcome:
    """One run: the controller after it, the trajectory, the loads and the hand errors."""

    controller: object
    trajectory: object
    loads: tuple
    hand_error: np.ndarray  # (T,) |x_hand - x_hand,d| [m] of the right hand, per step


def run_experiment(scene: Scene, controller: str, hierarchy: str | None, *, duration: float,
                   com_step: float = 0.0, hand_step: float = 0.0,
                   friction_feedforward: bool = False) -> Outcome:
    """Run `scene` for `duration` s; at STEP_TIME step the CoM and/or hand set points up.

    `friction_feedforward`: ValidationSettings' friction_compensation "acceleration" (the
    controller wrapped in FrictionFeedforward with the simulated model's joint friction).
    """
    prepared = prepare_validation(scene, ValidationSettings(
        controller=controller, hierarchy=hierarchy,
        friction_compensation="acceleration" if friction_feedforward else None))
    ctl = prepared.controller
    n_sup = len(ctl.supports)
    com0 = ctl.com_target.copy()
    hands0 = [t.transform_target_to_world for t in ctl.interactions]
    errors: list[float] = []
    stepped = [False]

    def schedule(t: float, c) -> None:
        if t >= STEP_TIME and not stepped[0]:
            stepped[0] = True
            c.set_com_target(com0 + [0.0, 0.0, com_step])
            for task, target in zip(list(c.interactions), hands0, strict=True):
                c.set_interaction_target(task.name, Transform(
                    target.rotation, target.translation + [0.0, 0.0, hand_step]))
        if t > 0.0:  # the kinematics of the last step
            target = c.interactions[1].transform_target_to_world.translation
            errors.append(float(np.linalg.norm(c.kinematics.positions[n_sup + 1] - target)))

    trajectory = run(prepared.world, ctl, duration=duration, loads=prepared.loads,
                     schedule=schedule)
    return Outcome(ctl, trajectory, prepared.loads, np.array([0.0, *errors]))


def rotation_angle(rotation: np.ndarray) -> float:
    """Return the angle [rad] of a rotation matrix."""
    q = matrix_to_quat_wxyz(rotation)
    return float(2.0 * np.arctan2(np.linalg.norm(q[1:]), abs(q[0])))


def commanded_rows_hold(controller, trajectory, *, tol: float = 1e-4) -> float:
    """Return the largest violation of A_i F_i <= b_i (N) by the commanded support wrenches."""
    worst = 0.0
    rotations = controller.surface_rotations
    for k, support in enumerate(controller.supports):
        a, b = support.stacked_rows()
        wrench = trajectory.commanded[:, k]
        local = np.hstack([wrench[:, :3] @ rotations[k], wrench[:, 3:] @ rotations[k]])
        worst = max(worst, float((local @ a.T - b).max()))
    return worst
