"""The regions panel: draw the robust and torque-limited regions beside the support polygon.

Off by default. "Draw regions" computes, for the current scene, the robust region (every CoM
acceleration with |a_k| <= the chosen bound, at the CoM's height;
:func:`feasibility.regions.robust_region`) and, when ticked, the torque-limited region of the
scene's robot at its solved posture (:func:`balance.regions.scene_torque_region`, a few tenths
of a second), and outlines them on the ground next to the static polygon in their own colours
(docs/regions.md). They are redrawn only on request: after an edit the button says "stale".
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from feasibility.exceptions import InvalidInputError, StancelabError
from feasibility.regions import AccelerationBox, robust_region
from feasibility.support_polygon import SupportPolygon
from scenes.scene import Scene
from scenes.to_stance import scene_to_stance
from web.geometry import closed_loop_segments

__all__ = ["REGION_COLORS", "RegionsPanel", "SceneRegions", "compute_scene_regions",
           "regions_markdown"]

REGION_COLORS = {"robust": (230, 120, 0), "torque": (110, 90, 200)}
"""RGB of each region's outline (distinct from the polygon's magenta)."""
_LIFT = 0.006  # [m] above the lowest contact: over the polygon's ground copy


@dataclass(frozen=True)
class SceneRegions:
    """The regions of one scene (None where not computed)."""

    robust: SupportPolygon | None
    torque: SupportPolygon | None
    binding: tuple[str, ...]


def compute_scene_regions(scene: Scene, *, accel_bound: float,
                          torque_limits: bool) -> SceneRegions:
    """Compute the robust region (|a_k| <= `accel_bound` [m/s^2]) and the torque region.

    Raises:
        StancelabError: no CoM for the robust region, or the pipeline/posture fails.
    """
    if scene.com is None:
        raise InvalidInputError("the regions need a CoM; set one in the Stance panel")
    robust = robust_region(scene_to_stance(scene), AccelerationBox.cube(accel_bound),
                           height=float(scene.com[2]))
    torque, binding = None, ()
    if torque_limits:
        from balance.regions import scene_torque_region

        result = scene_torque_region(scene)
        torque = result.region.polygon
        binding = tuple(sorted({j for b in result.region.binding for j in b}))
    return SceneRegions(robust, torque, binding)


def regions_markdown(regions: SceneRegions, accel_bound: float) -> str:
    """One line per region: area [m^2] and what binds."""
    lines = [f"**Robust (|a| <= {accel_bound:g} m/s²):** {regions.robust.kind.value}, "
             f"area {regions.robust.area:.4f} m²"]
    if regions.torque is not None:
        joints = ", ".join(regions.binding) or "no joint binds"
        lines.append(f"**Torque-limited:** {regions.torque.kind.value}, area "
                     f"{regions.torque.area:.4f} m² ({joints})")
    return "  \n".join(lines)


class RegionsPanel:
    """Region toggles, a result line and the drawn outlines of one tab.

    Args:
        gui: the tab's Viser GUI API.
        scene_api: the tab's scene API.
        request: called (no arguments) to compute the regions in the background.
    """

    def __init__(self, gui: Any, scene_api: Any, request: Any) -> None:
        with gui.add_folder("Regions", expand_by_default=False):
            self.bound = gui.add_slider("|a| bound m/s²", min=0.0, max=3.0, step=0.1,
                                        initial_value=0.5)
            self.torque = gui.add_checkbox("Torque limits (robot)", initial_value=False)
            self.draw = gui.add_button("Draw regions")
            self.result = gui.add_markdown("")
        empty = np.zeros((1, 2, 3), np.float32)
        self.lines = {name: scene_api.add_line_segments(f"/regions/{name}", empty, colour,
                                                        thickness=3.0, thickness_units="screen",
                                                        visible=False)
                      for name, colour in REGION_COLORS.items()}
        self.draw.on_click(lambda _: request())

    def update(self, scene: Scene) -> None:
        """Compute and draw the regions of `scene` (runs in the session's background thread)."""
        bound = float(self.bound.value)
        self.result.content = "computing..."
        try:
            regions = compute_scene_regions(scene, accel_bound=bound,
                                            torque_limits=bool(self.torque.value))
        except StancelabError as exc:
            self.result.content = f"*{exc}*"
            for line in self.lines.values():
                line.visible = False
            return
        z = min(c.position[2] for c in scene.contacts) + _LIFT
        for name, polygon in (("robust", regions.robust), ("torque", regions.torque)):
            line = self.lines[name]
            shown = polygon is not None and polygon.vertices.shape[0] >= 2
            if shown:
                line.points = closed_loop_segments(polygon.vertices, z=z)
            line.visible = shown
        self.result.content = regions_markdown(regions, bound)
