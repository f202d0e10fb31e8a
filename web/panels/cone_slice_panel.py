"""The wrench-slice panel: draw a 3-D slice of P(A, b) at the CoM and the required point.

The slice (see :mod:`web.cone_slice`) is drawn at the CoM, scaled so that the weight m g spans
:data:`SLICE_LENGTH` [m] (forces) or m g x 1 m does (torques); the required force or torque is
an arrow from the CoM, green when inside the slice and red when outside, which is why a stance
fails. P(A, b) is rebuilt (double description, up to a few tenths of a second) when asked and
after each finished drag while the slice is shown.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from feasibility.exceptions import InvalidInputError, StancelabError
from feasibility.stance import build_stance_wrench_set
from scenes.scene import Scene
from web.cone_slice import ConeSlice, slice_wrench_set

__all__ = ["SLICE_CHOICES", "SLICE_LENGTH", "ConeSlicePanel", "compute_scene_slice"]

SLICE_LENGTH = 0.5
"""Drawn length [m] of a force of m g (or a torque of m g x 1 m)."""
SLICE_CHOICES = {"off": None, "forces at the CoM (required torque)": "force",
                 "torques about the CoM (required force)": "torque"}
"""Dropdown label -> slice kind."""
_CLIP = 1.5  # clip box half-width, in units of m g ([N]) or m g x 1 m ([N·m])


def compute_scene_slice(scene: Scene, kind: str) -> tuple[ConeSlice, float]:
    """Build P(A, b) of `scene` and slice it at its CoM.

    Returns:
        (the slice, the drawing scale [m per N or per N·m]).

    Raises:
        StancelabError: the scene has no CoM or the pipeline fails.
    """
    if scene.com is None:
        raise InvalidInputError("the wrench slice needs a CoM; set one in the Stance panel")
    stance = scene.stance
    weight = scene.mass * float(np.linalg.norm(scene.gravity))
    wrench_set = build_stance_wrench_set(stance)
    required = stance.required_contact_wrench(scene.com)
    cone = slice_wrench_set(wrench_set, required, scene.com, kind=kind,  # type: ignore[arg-type]
                            clip=_CLIP * weight)
    return cone, SLICE_LENGTH / weight


class ConeSlicePanel:
    """Slice choice, result line and the drawn slice of one tab.

    Args:
        gui: the tab's Viser GUI API.
        scene_api: the tab's scene API.
        request: called (no arguments) to recompute the slice in the background.
    """

    def __init__(self, gui: Any, scene_api: Any, request: Any) -> None:
        with gui.add_folder("Wrench slice", expand_by_default=False):
            self.choice = gui.add_dropdown("Slice", tuple(SLICE_CHOICES))
            self.show = gui.add_button("Show slice")
            self.result = gui.add_markdown("")
        vertices = np.array([[0, 0, 0], [1e-3, 0, 0], [0, 1e-3, 0]], np.float32)
        self.mesh = scene_api.add_mesh_simple("/slice/mesh", vertices,
                                              np.array([[0, 1, 2]], np.uint32),
                                              color=(60, 160, 255), opacity=0.35,
                                              side="double", visible=False)
        self.arrow = scene_api.add_arrows("/slice/required", np.zeros((1, 2, 3), np.float32),
                                          (20, 200, 60), shaft_radius=0.01, head_radius=0.025,
                                          head_length=0.05, visible=False)
        self.show.on_click(lambda _: request())
        self.choice.on_update(lambda event: request() if event.client is not None else None)

    @property
    def kind(self) -> str | None:
        """The chosen slice kind ("force", "torque") or None when off."""
        return SLICE_CHOICES[self.choice.value]

    def hide(self, message: str = "") -> None:
        """Hide the drawn slice and show `message`."""
        self.mesh.visible = self.arrow.visible = False
        self.result.content = message

    def draw(self, scene: Scene, cone: ConeSlice, scale: float) -> None:
        """Draw `cone` at the CoM with `scale` [m per N or N·m]."""
        com = np.array(scene.com, dtype=float)
        unit = "N" if cone.kind == "force" else "N·m"
        inside = "inside" if cone.contains_required else "OUTSIDE"
        self.result.content = (
            f"{cone.vertices.shape[0]} vertices{' (clipped)' if cone.clipped else ''}; "
            f"required {cone.kind} ({', '.join(f'{v:.1f}' for v in cone.required)}) {unit} "
            f"is **{inside}** the slice")
        if cone.faces.shape[0]:
            self.mesh.vertices = (com + scale * cone.vertices).astype(np.float32)
            self.mesh.faces = cone.faces.astype(np.uint32)
            self.mesh.visible = True
        else:
            self.mesh.visible = False
        tip = com + scale * cone.required
        self.arrow.points = np.array([[com, tip]], np.float32)
        color = (20, 200, 60) if cone.contains_required else (230, 30, 30)
        self.arrow.colors = np.array([[color, color]], np.uint8)
        self.arrow.visible = bool(np.linalg.norm(cone.required) > 0)

    def update(self, scene: Scene) -> None:
        """Recompute and draw for `scene` (blocking; run it off the GUI thread)."""
        kind = self.kind
        if kind is None:
            self.hide()
            return
        try:
            cone, scale = compute_scene_slice(scene, kind)
        except StancelabError as exc:
            self.hide(f"**Slice not available:** {exc}")
            return
        self.draw(scene, cone, scale)
