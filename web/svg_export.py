"""The support polygon figure as SVG: top view (world x right, y up) of the polygon, contacts, CoM.

Written directly (no plotting library): the polygon (filled, magenta), each contact's outline
projected on the ground with its name, the CoM ground point coloured by verdict, a 10 cm
scale bar, and a title line with the verdict and the margin. Coordinates are metres, mapped
to pixels with one uniform scale (so distances and angles are true).
"""

from __future__ import annotations

from xml.sax.saxutils import escape

import numpy as np

from web.live_analysis import LiveAnalysis
from web.polygon_view import PENDING_COLOR, POLYGON_COLOR, VERDICT_COLORS
from web.scene_view import PATCH_COLOR

__all__ = ["polygon_svg"]

_SIZE = 560  # drawing area [px]
_PAD = 40


def _rgb(color: tuple[int, int, int]) -> str:
    return f"rgb({color[0]},{color[1]},{color[2]})"


def polygon_svg(analysis: LiveAnalysis) -> str:
    """The SVG document of `analysis` (polygon [m] in world x-y)."""
    scene = analysis.scene
    outlines = [c.outline_world()[:, :2] for c in scene.contacts]
    polygon = analysis.polygon.vertices
    finite = polygon[np.all(np.isfinite(polygon), axis=1)] if polygon.size else polygon
    points = np.vstack([*outlines, finite.reshape(-1, 2)] + (
        [np.array([scene.com[:2]])] if scene.com is not None else []))
    low, high = points.min(axis=0), points.max(axis=0)
    span = max(float(np.max(high - low)), 0.1)
    scale = _SIZE / span
    centre = 0.5 * (low + high)

    def xy(p: np.ndarray) -> tuple[float, float]:
        return (_PAD + _SIZE / 2 + scale * (p[0] - centre[0]),
                _PAD + _SIZE / 2 - scale * (p[1] - centre[1]))

    def path(ring: np.ndarray) -> str:
        return " ".join(f"{x:.2f},{y:.2f}" for x, y in (xy(p) for p in ring))

    width = height = _SIZE + 2 * _PAD
    margin = analysis.margin
    verdict = "pending" if analysis.verdict is None else analysis.verdict.value
    title = f"{scene.name}: {verdict}" + (
        f", CoM margin {1000 * margin.distance:.1f} mm" if margin is not None else "")
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height + 30}" '
             f'viewBox="0 0 {width} {height + 30}" font-family="sans-serif" font-size="12">',
             '<rect width="100%" height="100%" fill="white"/>',
             f'<text x="{_PAD}" y="22" font-size="14">{escape(title)}</text>',
             '<g transform="translate(0,30)">']
    if finite.shape[0] >= 3:
        parts.append(f'<polygon class="support-polygon" points="{path(finite)}" '
                     f'fill="{_rgb(POLYGON_COLOR)}" fill-opacity="0.25" '
                     f'stroke="{_rgb(POLYGON_COLOR)}" stroke-width="2"/>')
    for contact, ring in zip(scene.contacts, outlines, strict=True):
        parts.append(f'<polygon class="contact" points="{path(ring)}" fill="none" '
                     f'stroke="{_rgb(PATCH_COLOR)}" stroke-width="1.5"/>')
        x, y = xy(ring.mean(axis=0))
        parts.append(f'<text x="{x:.2f}" y="{y:.2f}" text-anchor="middle" '
                     f'fill="{_rgb(PATCH_COLOR)}">{escape(contact.name)}</text>')
    if scene.com is not None:
        color = (PENDING_COLOR if analysis.verdict is None
                 else VERDICT_COLORS[analysis.verdict])
        x, y = xy(np.array(scene.com[:2]))
        parts.append(f'<circle class="com" cx="{x:.2f}" cy="{y:.2f}" r="6" '
                     f'fill="{_rgb(color)}"/>')
    bar = 0.1 * scale
    parts.append(f'<line x1="{_PAD}" y1="{height - 12}" x2="{_PAD + bar:.2f}" y2="{height - 12}" '
                 f'stroke="black" stroke-width="2"/><text x="{_PAD}" y="{height - 18}">10 cm'
                 f'</text><text x="{width - _PAD}" y="{height - 12}" text-anchor="end">'
                 f'top view: world x right, y up [m]</text>')
    parts.append("</g></svg>")
    return "\n".join(parts) + "\n"
