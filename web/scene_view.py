"""The 3D view of a scene: robot, surfaces, contact patches, frames, pyramids, load arrows.

One :class:`SceneView` per browser tab draws into that tab's scene API. Contact parts are
children of the contact's gizmo node (:func:`web.gizmos.contact_node`), in the contact frame;
their handles are kept and updated by property assignment when a contact's geometry changes.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import numpy.typing as npt

from scenes.contacts import SceneContact
from scenes.scene import Scene
from web.geometry import PATCH_THICKNESS, fan_mesh, patch_outline, pyramid_mesh, slab_mesh
from web.gizmos import contact_node
from web.robot_meshes import RobotMeshes

__all__ = ["CONE_COLOR", "LOAD_ARROW_SCALE", "LOAD_COLOR", "PATCH_COLOR", "ROBOT_OPACITY",
           "SceneView"]

LOAD_ARROW_SCALE = 0.004
"""Drawn length of a load arrow per newton [m/N]."""
ROBOT_OPACITY = 0.5
"""Initial opacity of the robot's meshes (the CoM and polygon stay visible through it)."""
PATCH_COLOR = (40, 110, 230)
"""RGB of the contact patches."""
_SURFACE_COLOR = (180, 180, 170)
CONE_COLOR = (250, 170, 30)
"""RGB of the friction pyramids."""
LOAD_COLOR = (200, 30, 160)
"""RGB of the load arrows."""


class _ContactHandles:
    def __init__(self, scene_api: Any, contact: SceneContact) -> None:
        root = contact_node(contact.name)
        outline = patch_outline(contact)
        vertices, faces = fan_mesh(outline, z=PATCH_THICKNESS)
        self.patch = scene_api.add_mesh_simple(f"{root}/patch", vertices, faces,
                                               color=PATCH_COLOR, side="double")
        vertices, faces = slab_mesh(outline, margin=0.08, depth=0.02)
        self.surface = scene_api.add_mesh_simple(f"{root}/surface", vertices, faces,
                                                 color=_SURFACE_COLOR, opacity=0.6)
        self.frame = scene_api.add_frame(f"{root}/frame", axes_length=0.08, axes_radius=0.004)
        vertices, faces = pyramid_mesh(contact.pyramid.generators(max(contact.friction, 1e-3)))
        self.cone = scene_api.add_mesh_simple(f"{root}/cone", vertices, faces,
                                              color=CONE_COLOR, opacity=0.45, side="double")
        self.label = scene_api.add_label(f"{root}/label", contact.name, position=(0, 0, 0.03),
                                         anchor="bottom-center")
        self.contact = contact

    def update(self, contact: SceneContact) -> None:
        if contact == self.contact:
            return
        outline = patch_outline(contact)
        self.patch.vertices, self.patch.faces = fan_mesh(outline, z=PATCH_THICKNESS)
        self.surface.vertices, self.surface.faces = slab_mesh(outline, margin=0.08, depth=0.02)
        vertices, faces = pyramid_mesh(contact.pyramid.generators(max(contact.friction, 1e-3)))
        self.cone.vertices, self.cone.faces = vertices, faces
        self.contact = contact

    def remove(self) -> None:
        for handle in (self.patch, self.surface, self.frame, self.cone, self.label):
            handle.remove()


class SceneView:
    """The drawn scene of one tab.

    Args:
        scene_api: the tab's Viser scene API (``client.scene``).
        poses: forward kinematics ``poses(meshes, qpos)`` (the app's thread-safe
            :meth:`web.robot_meshes.RobotMeshCache.poses`).
    """

    def __init__(self, scene_api: Any, *, poses: Callable[..., list[Any]]) -> None:
        self._api = scene_api
        self._poses = poses
        self._contacts: dict[str, _ContactHandles] = {}
        self._robot: list[Any] = []
        self._robot_meshes: RobotMeshes | None = None
        self._robot_opacity = ROBOT_OPACITY
        self._drawn_loads: tuple = ()
        scene_api.add_grid("/ground", width=6.0, height=6.0, plane="xy", cell_size=0.25,
                           position=(0.0, 0.0, -0.001))
        self._loads = scene_api.add_arrows("/loads", np.zeros((1, 2, 3), np.float32),
                                           LOAD_COLOR, shaft_radius=0.01, head_radius=0.025,
                                           head_length=0.05, visible=False)

    def remove_missing(self, scene: Scene) -> None:
        """Remove the parts of contacts that `scene` no longer has (before their gizmos go)."""
        names = {c.name for c in scene.contacts}
        for name in list(self._contacts):
            if name not in names:
                self._contacts.pop(name).remove()

    def draw_contacts(self, scene: Scene) -> None:
        """Create, update or remove contact parts so they match `scene` (gizmos exist already)."""
        self.remove_missing(scene)
        for contact in scene.contacts:
            if contact.name in self._contacts:
                self._contacts[contact.name].update(contact)
            else:
                self._contacts[contact.name] = _ContactHandles(self._api, contact)

    def draw_loads(self, scene: Scene) -> None:
        """Draw each load's force as an arrow from its point (length LOAD_ARROW_SCALE [m/N])."""
        if scene.loads == self._drawn_loads:
            return  # nothing changed: send nothing
        self._drawn_loads = scene.loads
        if not scene.loads:
            self._loads.visible = False
            return
        points = np.array([[ld.point, np.add(ld.point, LOAD_ARROW_SCALE *
                                             np.array(ld.wrench[:3]))] for ld in scene.loads])
        self._loads.points = points.astype(np.float32)
        self._loads.colors = np.array(LOAD_COLOR, np.uint8)  # one colour for every arrow
        self._loads.visible = True

    def draw(self, scene: Scene) -> None:
        """Redraw contacts and loads for `scene`."""
        self.draw_contacts(scene)
        self.draw_loads(scene)

    def set_robot(self, meshes: RobotMeshes | None) -> None:
        """Replace the drawn robot (None removes it); it stands in the default pose."""
        for handle in self._robot:
            handle.remove()
        self._robot = []
        self._robot_meshes = meshes
        if meshes is None:
            return
        for geom, (position, wxyz) in zip(meshes.geoms, self._poses(meshes, None), strict=True):
            self._robot.append(self._api.add_mesh_simple(
                f"/robot/{geom.name}", geom.vertices.astype(np.float32),
                geom.faces.astype(np.uint32), color=geom.color, position=position, wxyz=wxyz,
                opacity=self._robot_opacity))

    def set_robot_opacity(self, opacity: float) -> None:
        """Make the robot see-through (0 invisible, 1 opaque) so the CoM and polygon show."""
        self._robot_opacity = float(min(max(opacity, 0.0), 1.0))
        for handle in self._robot:
            handle.opacity = self._robot_opacity
            handle.visible = self._robot_opacity > 0.0

    def set_robot_pose(self, qpos: npt.ArrayLike | None) -> None:
        """Move the robot's meshes to configuration `qpos` (MuJoCo order) by property assignment."""
        if self._robot_meshes is None:
            return
        for handle, (position, wxyz) in zip(self._robot, self._poses(self._robot_meshes, qpos),
                                            strict=True):
            handle.position = position
            handle.wxyz = wxyz

    @property
    def robot_positions(self) -> np.ndarray:
        """The drawn robot geoms' positions (k, 3) [m], world frame (empty without a robot)."""
        return np.array([handle.position for handle in self._robot], dtype=float).reshape(-1, 3)

    @property
    def robot(self) -> RobotMeshes | None:
        """The drawn robot's meshes, or None."""
        return self._robot_meshes
