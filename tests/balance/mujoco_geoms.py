"""MuJoCo model queries the robot and world tests share."""

from __future__ import annotations

import mujoco


def body_geoms(model: mujoco.MjModel, body: str, geom_type: mujoco.mjtGeom) -> list[int]:
    """Return the ids of body `body`'s geoms of type `geom_type`, in model order."""
    body_id = model.body(body).id
    return [g for g in range(model.ngeom)
            if model.geom_bodyid[g] == body_id and model.geom_type[g] == geom_type]
