"""The support polygon drawn twice (on the ground and at CoM height) and the CoM marker.

The marker is green when the CoM's ground projection is inside the polygon (FEASIBLE), red
outside (INFEASIBLE) and amber in the UNCERTAIN band (see
:mod:`feasibility.support_polygon.margins`). All handles are created once and updated by
property assignment.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from feasibility.verdict import Verdict
from web.geometry import closed_loop_segments, fan_mesh
from web.live_analysis import LiveAnalysis

__all__ = ["OPTIMAL_COLOR", "POLYGON_COLOR", "VERDICT_COLORS", "PolygonView"]

POLYGON_COLOR = (230, 0, 230)
"""RGB of the polygon outline (a colour nothing else in the view uses)."""
VERDICT_COLORS = {
    Verdict.FEASIBLE: (20, 200, 60),
    Verdict.INFEASIBLE: (230, 30, 30),
    Verdict.UNCERTAIN: (240, 180, 0),
}
"""RGB of the CoM marker per verdict."""
PENDING_COLOR = (150, 150, 150)
"""RGB of the CoM marker while the verdict is pending (a contact is being dragged)."""
OPTIMAL_COLOR = (0, 120, 255)
"""RGB of the optimal-CoM marker (the CoM minimising V_P = sum 1/d_k, thesis 6.99)."""
GROUND_LIFT = 0.003
"""Height [m] above the lowest contact at which the ground copy of the polygon is drawn."""


class PolygonView:
    """Polygon outlines, a translucent fill on the ground, and the CoM marker of one tab.

    Args:
        scene_api: the tab's Viser scene API.
    """

    def __init__(self, scene_api: Any) -> None:
        empty = np.zeros((1, 2, 3), np.float32)
        self.ground = scene_api.add_line_segments("/polygon/ground", empty, POLYGON_COLOR,
                                                  thickness=4.0, thickness_units="screen")
        self.at_com = scene_api.add_line_segments("/polygon/com_height", empty, POLYGON_COLOR,
                                                  thickness=2.0, thickness_units="screen")
        vertices, faces = fan_mesh(np.array([[0, 0], [1e-3, 0], [0, 1e-3]]))
        self.fill = scene_api.add_mesh_simple("/polygon/fill", vertices, faces,
                                              color=POLYGON_COLOR, opacity=0.25, side="double")
        self.com = scene_api.add_icosphere("/com", radius=0.03,
                                           color=VERDICT_COLORS[Verdict.FEASIBLE])
        self.drop = scene_api.add_line_segments("/com_drop", empty, (90, 90, 90), thickness=1.5,
                                                thickness_units="screen")
        # the most robust CoM (min sum 1/d_k over P(A, b)'s slice, 6.99) on the ground
        self.optimal = scene_api.add_icosphere("/optimal_com", radius=0.015,
                                               color=OPTIMAL_COLOR)

    def show(self, analysis: LiveAnalysis) -> None:
        """Redraw for a new analysis (polygon [m] world x-y, CoM [m] world)."""
        scene = analysis.scene
        ground_z = min(c.position[2] for c in scene.contacts) + GROUND_LIFT
        vertices = analysis.polygon.vertices
        visible = vertices.shape[0] > 0
        if visible:
            self.ground.points = closed_loop_segments(vertices, z=ground_z)
            self.fill.vertices, self.fill.faces = fan_mesh(vertices, z=ground_z - 0.001)
        self.ground.visible = visible
        self.fill.visible = visible and vertices.shape[0] >= 3
        evaluation = analysis.evaluation
        best = None if evaluation is None else evaluation.optimal_com
        self.optimal.visible = best is not None
        if best is not None:
            self.optimal.position = np.array([best[0], best[1], ground_z], dtype=float)
        has_com = scene.com is not None
        self.com.visible = self.drop.visible = has_com
        self.at_com.visible = has_com and visible
        if not has_com:
            return
        com = np.array(scene.com, dtype=float)
        if visible:
            self.at_com.points = closed_loop_segments(vertices, z=float(com[2]))
        self.com.position = com
        self.com.color = (PENDING_COLOR if analysis.verdict is None
                          else VERDICT_COLORS[analysis.verdict])
        self.drop.points = np.array([[com, [com[0], com[1], ground_z]]], np.float32)
