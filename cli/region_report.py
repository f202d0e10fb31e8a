"""Regions beyond the static polygon for `check` and `polygon`: compute, JSON, text, layers.

``--json`` keys (present only when the option is given; vertices ccw [m], world x-y):

- ``acceleration_region`` (``--acceleration``): ``acceleration`` [m/s^2], ``height`` [m] (the
  CoM's), ``vertices``, ``area`` [m^2], ``kind``, ``com_margin`` [m] (signed, + inside);
- ``robust_region`` (``--accel-box``): ``box`` {``lower``, ``upper``} [m/s^2], ``height``,
  ``vertices``, ``area``, ``kind``, ``com_margin``, ``binding_acceleration`` (per edge, vertex
  i to i + 1, the box corner that gives it, or null);
- ``height_region`` (``--heights``): ``heights`` [z1, z2], ``accelerations`` (held for),
  ``vertices`` [[x, y, z], ...] of the 3-D polytope (empty with ``vertices_error`` set when the
  enumeration is numerically ambiguous), ``sections`` [{``height``, ``vertices``, ``area``,
  ``kind``}];
- ``zmp_area`` (``--zmp``): ``plane_height`` [m], ``vertices``, ``area``, ``kind``;
- ``torque_region`` (``--torque-limits``): ``robot``, ``limit_fraction``, ``vertices``,
  ``area``, ``kind``, ``com_margin``, ``static_area`` (the same robot stance's static polygon),
  ``edges`` [{``from``, ``to``, ``binding``: [joint, ...]}], ``binding_joints`` (all edges),
  ``posture_residuals``, ``notes``, ``seconds``; or only ``error`` (the one-line reason) when
  the robot's posture for the scene cannot be solved.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from rich.console import Console
from rich.table import Table

from cli.exceptions import CliInputError
from cli.region_options import RegionRequest
from feasibility.regions import acceleration_region, robust_region
from feasibility.regions.height_region import HeightRegion, height_region
from feasibility.regions.zmp_area import zmp_support_area
from feasibility.support_polygon import SupportPolygon
from scenes.evaluation import SceneEvaluation
from scenes.to_stance import scene_to_stance

__all__ = ["RegionResults", "compute_regions", "draw_region_layers", "print_regions",
           "region_layers", "regions_to_json"]


@dataclass
class RegionResults:
    """The requested regions of one evaluation (None where not requested)."""

    request: RegionRequest
    com: np.ndarray | None
    acceleration: SupportPolygon | None = None
    robust: SupportPolygon | None = None
    heights: HeightRegion | None = None
    zmp: SupportPolygon | None = None
    torque: Any = None  # balance.regions.SceneTorqueRegion
    torque_error: str | None = None
    timings: dict[str, float] = field(default_factory=dict)


def _height(evaluation: SceneEvaluation, option: str) -> float:
    if evaluation.com is None:
        raise CliInputError(option, "needs the CoM height: the scene has no com; give --com X,Y,Z")
    return float(evaluation.com[2])


def compute_regions(evaluation: SceneEvaluation, request: RegionRequest) -> RegionResults:
    """Compute every requested region of an evaluated scene (reusing its P(A, b)).

    Raises:
        CliInputError: a region needs the CoM and the scene has none.

    A posture that cannot be reached or a robot model that cannot be built leaves the torque
    region out, with the reason in ``torque_error``.
    """
    results = RegionResults(request, evaluation.com)
    if not request.any:
        return results
    stance = scene_to_stance(evaluation.scene)
    ws = evaluation.wrench_set
    source = "slice" if ws is not None else "walk"  # without P at hand, walk each corner
    if request.acceleration is not None:
        results.acceleration = acceleration_region(
            stance, request.acceleration, height=_height(evaluation, "--acceleration"),
            wrench_set=ws, source=source)
    if request.box is not None:
        results.robust = robust_region(stance, request.box,
                                       height=_height(evaluation, "--accel-box"), wrench_set=ws,
                                       source=source)
    if request.heights is not None:
        z1, z2, n = request.heights
        if request.box is not None:
            held = request.box.corners()
        elif request.acceleration is not None:
            held = request.acceleration[None, :]
        else:
            held = np.zeros((1, 3))
        results.heights = height_region(stance, held, (z1, z2), sections=n, wrench_set=ws)
    if request.zmp:
        _height(evaluation, "--zmp")
        results.zmp = zmp_support_area(stance, evaluation.com, wrench_set=ws)
    if request.torque_limits:
        from balance.exceptions import PostureUnreachable, RobotModelError
        from balance.regions import scene_torque_region

        try:
            results.torque = scene_torque_region(evaluation.scene,
                                                 limit_fraction=request.torque_fraction)
        except (PostureUnreachable, RobotModelError) as exc:  # the static results still stand
            results.torque_error = " ".join(str(exc).split())
    return results


def _margin(polygon: SupportPolygon, com: np.ndarray | None) -> float | None:
    if com is None or polygon.empty:
        return None
    return float(polygon.signed_distance(com[:2]))


def _polygon_json(polygon: SupportPolygon, com: np.ndarray | None) -> dict[str, Any]:
    return {"vertices": polygon.vertices, "area": float(polygon.area),
            "kind": polygon.kind.value, "com_margin": _margin(polygon, com)}


def regions_to_json(results: RegionResults) -> dict[str, Any]:
    """Return the region keys of the `check` document (module docstring)."""
    out: dict[str, Any] = {}
    com = results.com
    if results.acceleration is not None:
        out["acceleration_region"] = {"acceleration": results.request.acceleration,
                                      "height": results.acceleration.extras["height"],
                                      **_polygon_json(results.acceleration, com)}
    if results.robust is not None:
        box = results.request.box
        out["robust_region"] = {"box": {"lower": box.lower, "upper": box.upper},
                                "height": results.robust.extras["height"],
                                **_polygon_json(results.robust, com),
                                "binding_acceleration": results.robust.extras.get(
                                    "binding_acceleration", [])}
    if results.heights is not None:
        h = results.heights
        out["height_region"] = {
            "heights": [h.sections[0][0], h.sections[-1][0]], "accelerations": h.accelerations,
            "vertices": h.vertices, "vertices_error": h.vertices_error,
            "sections": [{"height": z, "vertices": p.vertices, "area": float(p.area),
                          "kind": p.kind.value} for z, p in h.sections]}
    if results.zmp is not None:
        out["zmp_area"] = {"plane_height": results.zmp.extras.get("plane_height"),
                           "vertices": results.zmp.vertices, "area": float(results.zmp.area),
                           "kind": results.zmp.kind.value}
    if results.torque_error is not None:
        out["torque_region"] = {"error": results.torque_error}
    if results.torque is not None:
        t = results.torque
        polygon, v = t.region.polygon, t.region.polygon.vertices
        edges = [{"from": v[i], "to": v[(i + 1) % v.shape[0]], "binding": list(b)}
                 for i, b in enumerate(t.region.binding)]
        out["torque_region"] = {
            "robot": t.robot, "limit_fraction": results.request.torque_fraction,
            **_polygon_json(polygon, com), "static_area": float(t.static.area),
            "edges": edges,
            "binding_joints": sorted({j for b in t.region.binding for j in b}),
            "posture_residuals": dict(t.posture_residuals), "notes": list(t.notes),
            "seconds": dict(t.seconds)}
    return out


def _fmt(value: float | None, unit: str) -> str:
    return "-" if value is None else f"{value:+.4f} {unit}"


def print_regions(console: Console, results: RegionResults) -> None:
    """Print one table row per computed region: area, CoM margin and what binds."""
    rows = []
    com = results.com
    if results.acceleration is not None:
        a = results.request.acceleration
        rows.append((f"acceleration ({a[0]:g}, {a[1]:g}, {a[2]:g}) m/s^2",
                     results.acceleration, _margin(results.acceleration, com), ""))
    if results.robust is not None:
        box = results.request.box
        rows.append((f"robust |a| <= {tuple(round(float(x), 3) for x in box.upper)} m/s^2",
                     results.robust, _margin(results.robust, com), ""))
    if results.zmp is not None:
        rows.append(("ZMP support area", results.zmp, None,
                     f"plane z = {results.zmp.extras.get('plane_height', 0.0):.3f} m"))
    if results.torque is not None:
        t = results.torque
        joints = sorted({j for b in t.region.binding for j in b})
        note = ", ".join(joints) if joints else "no joint binds"
        rows.append((f"torque-limited ({t.robot}, x{results.request.torque_fraction:g})",
                     t.region.polygon, _margin(t.region.polygon, com), note))
    if results.torque_error is not None:
        rows.append(("torque-limited", None, None, results.torque_error))
    if rows:
        table = Table(title="Regions", box=None, pad_edge=False, padding=(0, 1))
        for header in ("region", "kind", "area m^2", "CoM margin", "binds"):
            table.add_column(header)
        for label, polygon, margin, note in rows:
            if polygon is None:
                table.add_row(label, "-", "-", "-", note)
                continue
            table.add_row(label, polygon.kind.value, f"{polygon.area:.4f}", _fmt(margin, "m"),
                          note)
        console.print(table)
        if results.torque is not None:
            for note in results.torque.notes:
                console.print(f"torque-limited region: {note}", soft_wrap=True)
    if results.heights is not None:
        table = Table(title="Sections over CoM heights", box=None, pad_edge=False,
                      padding=(0, 1))
        for header in ("height m", "kind", "area m^2"):
            table.add_column(header)
        for z, polygon in results.heights.sections:
            table.add_row(f"{z:.3f}", polygon.kind.value, f"{polygon.area:.4f}")
        console.print(table)
        h = results.heights
        console.print(f"3-D region: {h.vertices.shape[0]} vertices" if h.vertices_error is None
                      else f"3-D region: vertices not enumerated ({h.vertices_error})",
                      soft_wrap=True)


def region_layers(results: RegionResults) -> list[tuple[str, SupportPolygon]]:
    """(label, polygon) of each planar region, for the nested-regions figure."""
    layers = []
    if results.robust is not None:
        layers.append(("robust (acceleration box)", results.robust))
    if results.acceleration is not None:
        layers.append(("one acceleration", results.acceleration))
    if results.torque is not None:
        layers.append((f"torque-limited ({results.torque.robot})",
                       results.torque.region.polygon))
    if results.zmp is not None:
        layers.append(("ZMP support area", results.zmp))
    if results.heights is not None:
        layers.extend((f"section z = {z:.2f} m", polygon)
                      for z, polygon in results.heights.sections)
    return layers


def draw_region_layers(ax: Any, results: RegionResults) -> None:
    """Draw the regions of `results` on a top-view axes, torque-limited edges labelled."""
    from cli.figures.regions_layer import draw_regions

    layers = region_layers(results)
    torque = next((k for k, (label, _) in enumerate(layers) if label.startswith("torque")),
                  None)
    draw_regions(ax, layers, results.torque.region.binding if torque is not None else None,
                 torque)
