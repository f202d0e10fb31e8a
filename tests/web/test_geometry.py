"""Drawing geometry: fans, loops, slabs and pyramids have the shapes and values Viser needs."""

from __future__ import annotations

import numpy as np

from feasibility.contacts.friction_pyramid import PyramidSpec
from scenes import load_scene_reference
from web.geometry import (
    POINT_PATCH_RADIUS,
    closed_loop_segments,
    fan_mesh,
    patch_outline,
    pyramid_mesh,
    slab_mesh,
)


def _mesh_area(vertices: np.ndarray, faces: np.ndarray) -> float:
    a, b, c = (vertices[faces[:, i]].astype(float) for i in range(3))
    return float(0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1).sum())


def test_fan_mesh_covers_the_outline_once() -> None:
    """A fan of a 0.2 x 0.1 rectangle has area 0.02 m^2, ccw faces (normals +z), height z."""
    outline = np.array([[0, 0], [0.2, 0], [0.2, 0.1], [0, 0.1]])
    vertices, faces = fan_mesh(outline, z=0.5)
    assert vertices.shape == (5, 3) and faces.shape == (4, 3)
    assert np.allclose(vertices[:, 2], 0.5)
    assert abs(_mesh_area(vertices, faces) - 0.02) < 1e-7
    a, b, c = (vertices[faces[:, i]].astype(float) for i in range(3))
    assert np.all(np.cross(b - a, c - a)[:, 2] > 0)


def test_fan_mesh_of_fewer_than_three_points_is_empty() -> None:
    """Segments and points give an empty mesh."""
    vertices, faces = fan_mesh([[0, 0], [1, 0]])
    assert vertices.shape == (0, 3) and faces.shape == (0, 3)


def test_closed_loop_segments() -> None:
    """k >= 3 points give k segments closing the loop; 2 points one segment; none, none."""
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=float)
    segments = closed_loop_segments(square, z=0.7)
    assert segments.shape == (4, 2, 3)
    assert np.allclose(segments[-1], [[0, 1, 0.7], [0, 0, 0.7]])
    assert np.allclose(segments[:, 1, :2], np.roll(square, -1, axis=0))
    assert closed_loop_segments(square[:2], z=0).shape == (1, 2, 3)
    assert closed_loop_segments(np.zeros((0, 2)), z=0).shape == (0, 2, 3)


def test_slab_is_a_box_below_the_patch() -> None:
    """The slab spans the outline's box grown by the margin, from -depth to 0."""
    vertices, faces = slab_mesh([[-0.1, -0.05], [0.1, 0.05]], margin=0.02, depth=0.03)
    assert np.allclose(vertices.min(axis=0), [-0.12, -0.07, -0.03])
    assert np.allclose(vertices.max(axis=0), [0.12, 0.07, 0.0])
    box_area = 2 * (0.24 * 0.14 + 0.24 * 0.03 + 0.14 * 0.03)
    assert abs(_mesh_area(vertices, faces) - box_area) < 1e-6
    assert faces.shape == (12, 3)


def test_pyramid_mesh_edges_lie_on_the_friction_pyramid() -> None:
    """Each base vertex is height * generator: |x| = mu~ h for the inner 4-edge pyramid (3.37)."""
    spec = PyramidSpec(kind="inner", edges=4)
    vertices, faces = pyramid_mesh(spec.generators(0.8), height=0.1)
    assert faces.shape == (4, 3)
    assert np.allclose(vertices[0], 0.0)
    base = vertices[1:].astype(float)
    assert np.allclose(base[:, 2], 0.1)
    radius = np.linalg.norm(base[:, :2], axis=1)
    assert np.allclose(radius, 0.1 * 0.8, atol=1e-6)  # inscribed: edges on the cone


def test_patch_outline_of_point_and_rectangle() -> None:
    """A point is drawn as a small disc; a rectangle as its four corners (contact frame)."""
    scene = load_scene_reference("hand_on_wall")
    hand = patch_outline(scene.contact("right_hand"))
    assert hand.shape == (12, 2)
    assert np.allclose(np.linalg.norm(hand, axis=1), POINT_PATCH_RADIUS)
    foot = patch_outline(scene.contact("left_foot"))
    assert np.allclose(foot, [[-0.05, -0.025], [0.12, -0.025], [0.12, 0.025], [-0.05, 0.025]])
