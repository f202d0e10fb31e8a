"""Camera framing: a view from the front-right that fits every contact and the CoM."""

from __future__ import annotations

import numpy as np

from scenes.scene import Scene

__all__ = ["VIEW_DIRECTION", "frame_scene", "stance_points"]

VIEW_DIRECTION = np.array([1.0, -1.35, 0.95]) / np.linalg.norm([1.0, -1.35, 0.95])
"""Unit vector from the look-at point towards the camera (world frame)."""
_HALF_FOV = np.radians(25.0)  # a conservative half field of view of Viser's camera


def stance_points(scene: Scene) -> np.ndarray:
    """Contact outlines (world) and the CoM: every point the view must show, shape (k, 3) [m]."""
    points = [c.outline_world() for c in scene.contacts]
    if scene.com is not None:
        points.append(np.array([scene.com], dtype=float))
    points.extend(np.array([ld.point], dtype=float) for ld in scene.loads)
    return np.vstack(points)


def frame_scene(scene: Scene) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """Camera position and look-at point [m], world frame, framing the whole stance.

    The look-at point is the centre of the points' bounding box; the distance puts its
    bounding sphere (at least 0.4 m across) inside a 50 degree field of view.
    """
    points = stance_points(scene)
    low, high = points.min(axis=0), points.max(axis=0)
    centre = 0.5 * (low + high)
    radius = max(0.5 * float(np.linalg.norm(high - low)), 0.4)
    position = centre + VIEW_DIRECTION * (radius / np.sin(_HALF_FOV))
    return (tuple(float(v) for v in position),  # type: ignore[return-value]
            tuple(float(v) for v in centre))
