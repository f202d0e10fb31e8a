"""The box scene as the controller tests stress it: its loads as bodies in the hands."""

from __future__ import annotations

import dataclasses

from balance.sim.world_builder import AttachedMass, build_world
from balance.validate import PreparedRun


def boxes_in_hands(prepared: PreparedRun) -> PreparedRun:
    """Return `prepared` with each load a box of its weight's mass fixed at its hand frame.

    MuJoCo only: the controller's model lacks the boxes and its feedforward carries them, as
    the validation built the box before loads became wrenches. With them the wrists reach their
    torque limits within 0.06 s (with the loads as wrenches at the hands they stay below 20 %),
    so that the torque rows bind. A run without loads is returned as it is.
    """
    if not prepared.loads:
        return prepared
    scene = prepared.scene
    boxes = [AttachedMass(load.frame, -load.wrench[2] / 9.81) for load in prepared.loads]
    world = build_world(scene, prepared.profile, prepared.world.data.qpos.copy(),
                        frame_of={c.name: c.link or c.name for c in scene.contacts},
                        attached=boxes)
    return dataclasses.replace(prepared, world=world)
