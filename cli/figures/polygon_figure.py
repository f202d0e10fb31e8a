"""Top view of a stance: contact patches, support polygon, CoM and its margin (matplotlib, Agg).

Everything is drawn in the world x-y plane [m] with equal aspect: each contact from its world
corners (a point contact as a marker, with the horizontal part of its normal as an arrow when it
is not vertical), the static support polygon filled, the CoM coloured by the verdict and a line to
the nearest polygon edge labelled with the signed margin. No pyplot: figures are plain
``matplotlib.figure.Figure`` objects, so nothing global changes.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Polygon as PolygonPatch

from cli.output_files import write_bytes_output
from feasibility.verdict import Verdict
from scenes.evaluation import SceneEvaluation

__all__ = ["nearest_boundary_point", "polygon_figure", "save_polygon_figure"]

_VERDICT_COLOURS = {
    Verdict.FEASIBLE: "#1a9850",
    Verdict.INFEASIBLE: "#d73027",
    Verdict.UNCERTAIN: "#fdae61",
}
_POLYGON_COLOUR = "#4575b4"


def nearest_boundary_point(vertices: np.ndarray, point: np.ndarray) -> np.ndarray | None:
    """Return the point of the polygon boundary closest to `point` [m], or None if no vertex.

    Args:
        vertices: ccw vertices [m], world x-y, shape (k, 2) (k = 1, 2 allowed).
        point: a world x-y point [m], shape (2,).
    """
    if vertices.shape[0] == 0:
        return None
    if vertices.shape[0] == 1:
        return vertices[0].copy()
    best, best_distance = vertices[0], np.inf
    k = vertices.shape[0]
    for i in range(k if k > 2 else 1):
        a, b = vertices[i], vertices[(i + 1) % k]
        ab = b - a
        t = float(np.clip(np.dot(point - a, ab) / max(float(np.dot(ab, ab)), 1e-300), 0, 1))
        candidate = a + t * ab
        distance = float(np.linalg.norm(point - candidate))
        if distance < best_distance:
            best, best_distance = candidate, distance
    return np.asarray(best, dtype=float)


def _draw_contacts(ax: Axes, evaluation: SceneEvaluation) -> None:
    for contact in evaluation.scene.contacts:
        world = contact.outline_world()
        centre = world[:, :2].mean(axis=0)
        if not contact.has_area:
            ax.plot(*centre, marker="s", color="0.25", markersize=6, linestyle="none")
        else:
            patch = PolygonPatch(world[:, :2], closed=True, facecolor="0.85", edgecolor="0.25",
                                 linewidth=1.0, zorder=1)
            ax.add_patch(patch)
        normal = contact.transform_contact_to_world.rotation[:, 2]
        if np.linalg.norm(normal[:2]) > 0.05:
            ax.annotate("", xy=centre + 0.08 * normal[:2], xytext=centre,
                        arrowprops={"arrowstyle": "->", "color": "0.35"})
        ax.annotate(contact.name, centre, fontsize=7, color="0.2", ha="center", va="bottom",
                    xytext=(0, 4), textcoords="offset points")


def _draw_polygon(ax: Axes, evaluation: SceneEvaluation) -> None:
    polygon = evaluation.polygon
    vertices = polygon.vertices
    label = f"support polygon ({evaluation.method})"
    if not polygon.bounded:
        label += ", unbounded: clipped"
    if vertices.shape[0] >= 3:
        patch = PolygonPatch(vertices, closed=True, facecolor=_POLYGON_COLOUR, alpha=0.25,
                             edgecolor=_POLYGON_COLOUR, linewidth=1.5, zorder=2, label=label,
                             hatch=None if polygon.bounded else "//")
        ax.add_patch(patch)
    elif vertices.shape[0] > 0:
        ax.plot(vertices[:, 0], vertices[:, 1], color=_POLYGON_COLOUR, marker="o", label=label)
    else:
        ax.text(0.5, 0.95, "empty support polygon: no CoM balances", transform=ax.transAxes,
                ha="center", va="top", color=_VERDICT_COLOURS[Verdict.INFEASIBLE])


def _draw_com(ax: Axes, evaluation: SceneEvaluation) -> None:
    if evaluation.com is None:
        return
    com = evaluation.com[:2]
    colour = _VERDICT_COLOURS[evaluation.verdict]
    ax.plot(*com, marker="o", markersize=8, color=colour, linestyle="none", zorder=5,
            label=f"CoM: {evaluation.verdict.value}")
    nearest = nearest_boundary_point(evaluation.polygon.vertices, com)
    margin = evaluation.com_margin
    if nearest is not None and margin is not None and np.isfinite(margin.distance):
        ax.plot([com[0], nearest[0]], [com[1], nearest[1]], color=colour, linewidth=1,
                linestyle="--", zorder=4)
        ax.annotate(f"margin {evaluation.com_margin.distance:+.3f} m", com, fontsize=8,
                    color=colour, xytext=(6, -12), textcoords="offset points")


def _draw_loads(ax: Axes, evaluation: SceneEvaluation) -> None:
    for load in evaluation.scene.loads:
        ax.plot(load.point[0], load.point[1], marker="x", color="#762a83", linestyle="none")
        ax.annotate(load.name, load.point[:2], fontsize=7, color="#762a83",
                    xytext=(4, 4), textcoords="offset points")


def _stance_box(evaluation: SceneEvaluation, pad: float = 0.5) -> tuple[np.ndarray, np.ndarray]:
    """World x-y box [m] around the contacts, CoM and loads, padded by `pad` [m]."""
    points = [c.outline_world()[:, :2] for c in evaluation.scene.contacts]
    points += [np.array([ld.point[:2]]) for ld in evaluation.scene.loads]
    if evaluation.com is not None:
        points.append(evaluation.com[None, :2])
    stacked = np.vstack(points)
    return stacked.min(axis=0) - pad, stacked.max(axis=0) + pad


def polygon_figure(evaluation: SceneEvaluation, regions: object = None) -> Figure:
    """Return the top-view figure of one evaluation (world x-y [m], equal aspect).

    `regions` (a :class:`cli.region_report.RegionResults`) adds the nested regions' outlines
    (:mod:`cli.figures.regions_layer`) and, with heights, a 3-D view of the region over them
    (:mod:`cli.figures.polytope_view`) on the right.
    """
    heights = getattr(regions, "heights", None)
    figure = Figure(figsize=(11.0, 5.0) if heights is not None else (6.0, 5.0),
                    layout="constrained")
    FigureCanvasAgg(figure)
    ax = figure.add_subplot(1, 2 if heights is not None else 1, 1)
    if heights is not None:
        from cli.figures.polytope_view import add_polytope_axes

        add_polytope_axes(figure, heights, (1, 2, 2))
    _draw_polygon(ax, evaluation)
    if regions is not None:
        from cli.region_report import draw_region_layers

        draw_region_layers(ax, regions)
    _draw_contacts(ax, evaluation)
    _draw_loads(ax, evaluation)
    _draw_com(ax, evaluation)
    if evaluation.polygon.bounded:
        ax.set_aspect("equal", adjustable="datalim")
        ax.autoscale_view()
        ax.margins(0.15)
    else:  # the clipping box is arbitrary: frame the stance instead
        low, high = _stance_box(evaluation)
        ax.set_xlim(low[0], high[0])
        ax.set_ylim(low[1], high[1])
        ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(visible=True, linewidth=0.3)
    ax.set_title(f"{evaluation.scene.name}: {evaluation.verdict.value}", fontsize=10)
    ax.legend(loc="best", fontsize=7, framealpha=0.8)
    return figure


def save_polygon_figure(evaluation: SceneEvaluation, path: Path, regions: object = None) -> None:
    """Write the figure to `path` atomically; the format follows the suffix (.svg or .png).

    `regions` as for :func:`polygon_figure`.

    Raises:
        CliInputError: the file cannot be written (a full disk): nothing is left behind.
    """
    figure = polygon_figure(evaluation, regions)
    kind = path.suffix.lower().lstrip(".") or "svg"  # a device such as /dev/stdout
    metadata = {"Date": None} if kind == "svg" else None
    buffer = io.BytesIO()
    figure.savefig(buffer, format=kind, metadata=metadata, dpi=150)
    write_bytes_output(path, buffer.getvalue())
