"""A 3-D view of the CoM region over a range of heights (feasibility.regions.height_region).

The polytope is drawn from its vertices: the triangles of their convex hull (scipy's Qhull, for
drawing only; the vertices themselves come from our double description), translucent, with the
sections at the requested heights as outlines.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from mpl_toolkits.mplot3d.art3d import Poly3DCollection
from scipy.spatial import ConvexHull, QhullError

from feasibility.regions.height_region import HeightRegion

__all__ = ["add_polytope_axes"]

_COLOUR = "#7570b3"


def add_polytope_axes(figure: Figure, region: HeightRegion, position: tuple[int, int, int]):
    """Add a 3-D axes at `position` (rows, cols, index) showing `region` (world frame [m])."""
    ax = figure.add_subplot(*position, projection="3d")
    v = region.vertices
    if v.shape[0] >= 4:
        try:
            hull = ConvexHull(v)
        except QhullError:  # a flat polytope (one height): the sections show it
            hull = None
        if hull is not None:
            ax.add_collection3d(Poly3DCollection(v[hull.simplices], alpha=0.15,
                                                 facecolor=_COLOUR, edgecolor="none"))
    for z, section in region.sections:
        p = section.vertices
        if p.shape[0] >= 2:
            loop = np.vstack([p, p[:1]])
            ax.plot(loop[:, 0], loop[:, 1], np.full(loop.shape[0], z), color=_COLOUR,
                    linewidth=1.2)
    points = np.vstack([v] + [np.column_stack([s.vertices, np.full(s.vertices.shape[0], z)])
                              for z, s in region.sections if s.vertices.shape[0]])
    if points.shape[0]:
        low, high = points.min(axis=0), points.max(axis=0)
        ax.set_xlim(low[0], high[0])
        ax.set_ylim(low[1], high[1])
        ax.set_zlim(low[2], high[2])
    ax.set_xlabel("x [m]", fontsize=7)
    ax.set_ylabel("y [m]", fontsize=7)
    ax.set_zlabel("CoM z [m]", fontsize=7)
    ax.tick_params(labelsize=6)
    note = "" if region.vertices_error is None else " (vertices not enumerated)"
    ax.set_title(f"CoM region over heights: {v.shape[0]} vertices{note}", fontsize=9)
    return ax
