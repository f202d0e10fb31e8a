"""Pure parts of the panels: the status text, vertex text, names, slice and report inputs."""

from __future__ import annotations

import dataclasses

import pytest

from feasibility.exceptions import InvalidInputError
from scenes import load_scene_reference
from web.edits import SetContactField, apply_edit
from web.live_analysis import LiveAnalyzer
from web.panels.cone_slice_panel import compute_scene_slice
from web.panels.contact_panel import format_vertices, new_contact_name
from web.panels.stance_panel import status_markdown


def test_status_markdown_numbers() -> None:
    """The status shows verdict, margin in mm, polygon kind/vertices/area and timing."""
    flat = load_scene_reference("flat_double_support")
    analysis = LiveAnalyzer().analyse(flat)
    text = status_markdown(analysis, "23.4 N (optimal)")
    lines = text.split("  \n")
    assert lines[:4] == ["**Verdict:** feasible", "**CoM margin:** 100.0 mm",
                         f"**Polygon:** bounded, {analysis.polygon.vertices.shape[0]} vertices, "
                         "area 0.0540 m²", "**Force robustness:** 23.4 N (optimal)"]
    assert lines[4].endswith("ms (ray_shooting)")
    assert lines[5] == ("**Optimal CoM (min Σ 1/d_k):** (0.0000, 0.0000) m, min d_k 28.8 "
                        "(at the CoM 28.8)")  # MCB-ACT's potential (6.96)-(6.99)


def test_format_vertices_and_new_names() -> None:
    """Polygon vertices print as 'x, y; ...'; new names avoid existing ones."""
    flat = load_scene_reference("flat_double_support")
    polygon = apply_edit(flat, SetContactField("left_foot", "type", "polygon"))
    assert format_vertices(polygon.contact("left_foot")) == (
        "-0.05, -0.05; 0.05, -0.05; 0.05, 0.05; -0.05, 0.05")
    assert format_vertices(flat.contact("left_foot")) == ""
    assert new_contact_name(flat, "hand") == "hand"
    assert new_contact_name(flat, "left_foot") == "left_foot_2"
    assert new_contact_name(flat, "") == "contact"


def test_scene_slice_needs_a_com() -> None:
    """The wrench slice of a scene without CoM is refused with a message naming the panel."""
    scene = dataclasses.replace(load_scene_reference("flat_double_support"), com=None)
    with pytest.raises(InvalidInputError,
                       match="^the wrench slice needs a CoM; set one in the Stance panel$"):
        compute_scene_slice(scene, "force")


def test_scene_slice_scale() -> None:
    """The drawing scale maps the weight m g to 0.5 m."""
    scene = load_scene_reference("flat_double_support")
    cone, scale = compute_scene_slice(scene, "force")
    assert scale * scene.mass * 9.81 == pytest.approx(0.5)
    assert cone.contains_required
