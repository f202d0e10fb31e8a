"""The nested-regions layer of the top-view figure: static polygon, robust, torque-limited.

Each region is drawn as an outline over the static polygon (filled by
:mod:`cli.figures.polygon_figure`), in its own colour and line style, labelled with its area;
the edges of a torque-limited region that a joint binds are drawn thicker and labelled with the
joints (docs/regions.md).
"""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.patches import Polygon as PolygonPatch

from feasibility.support_polygon import SupportPolygon

__all__ = ["REGION_STYLES", "draw_regions"]

REGION_STYLES = (("#d95f02", "-"), ("#7570b3", "--"), ("#e7298a", "-."), ("#66a61e", ":"))
"""(colour, line style) of the 1st, 2nd... region drawn."""


def draw_regions(ax: Axes, layers: list[tuple[str, SupportPolygon]],
                 binding: tuple[tuple[str, ...], ...] | None = None,
                 binding_layer: int | None = None) -> None:
    """Draw each (label, polygon) as an outline; label bound edges of layer `binding_layer`.

    Args:
        ax: the axes (world x-y [m]).
        layers: regions to draw, outermost first.
        binding: per edge of layer `binding_layer`, the joints that bind it.
        binding_layer: index into `layers` of the torque-limited region, or None.
    """
    for k, (label, polygon) in enumerate(layers):
        colour, style = REGION_STYLES[k % len(REGION_STYLES)]
        v = polygon.vertices
        text = f"{label}: {polygon.area:.4f} m²" if not polygon.empty else f"{label}: empty"
        if v.shape[0] >= 3:
            ax.add_patch(PolygonPatch(v, closed=True, fill=False, edgecolor=colour,
                                      linestyle=style, linewidth=1.6, zorder=3, label=text))
        elif v.shape[0] > 0:
            ax.plot(v[:, 0], v[:, 1], color=colour, marker="o", linestyle=style, label=text)
        else:
            ax.plot([], [], color=colour, linestyle=style, label=text)
        if k == binding_layer and binding and v.shape[0] >= 3:
            _label_binding(ax, v, binding, colour)


def _label_binding(ax: Axes, v: np.ndarray, binding: tuple[tuple[str, ...], ...],
                   colour: str) -> None:
    shown: set[str] = set()
    for i, joints in enumerate(binding):
        if not joints:
            continue
        a, b = v[i], v[(i + 1) % v.shape[0]]
        ax.plot([a[0], b[0]], [a[1], b[1]], color=colour, linewidth=3.0, zorder=3)
        names = ", ".join(j.removesuffix("_joint") for j in joints)
        if names in shown:
            continue
        shown.add(names)
        mid = 0.5 * (a + b)
        ax.annotate(names, mid, fontsize=6, color=colour, xytext=(3, 3),
                    textcoords="offset points")
