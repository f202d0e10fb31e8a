"""finish_polygon's plain-float path for small rings against its numpy path (the same rows)."""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.support_polygon import ray_shooting
from feasibility.support_polygon.support_polygon import PolygonKind


@pytest.mark.parametrize("seed", range(8))
@pytest.mark.parametrize("ordered", [False, True])
def test_small_rings_give_the_numpy_rows(seed: int, ordered: bool, monkeypatch) -> None:
    """Random convex rings of 3-16 vertices (and clouds around them), some with near-collinear
    vertices to merge: the same vertices, kind, normals and offsets (1e-15) either way."""
    rng = np.random.default_rng(seed)
    k = int(rng.integers(3, 17))
    angles = np.sort(rng.uniform(0.0, 2.0 * np.pi, k))
    ring = np.column_stack([np.cos(angles), np.sin(angles)]) * rng.uniform(0.05, 0.6)
    ring += rng.uniform(-0.3, 0.3, 2)
    if k > 4:  # a vertex 1e-9 m off its neighbours' segment: merged by the 1e-6 band
        ring = np.insert(ring, 2, 0.5 * (ring[1] + ring[2]) + 1e-9, axis=0)
    points = ring if ordered else np.vstack([ring, ring.mean(axis=0) + 0.01 * rng.normal(
        size=(20, 2))])
    centre = np.zeros(2)
    fast = ray_shooting.finish_polygon(points, tol=1e-6, centre=centre, box=2.0, method="x",
                                       start=0.0, extras={}, ordered=ordered)
    monkeypatch.setattr(ray_shooting, "_SMALL_RING", 0)
    slow = ray_shooting.finish_polygon(points, tol=1e-6, centre=centre, box=2.0, method="x",
                                       start=0.0, extras={}, ordered=ordered)
    assert fast.kind is slow.kind is PolygonKind.BOUNDED
    assert np.array_equal(fast.vertices, slow.vertices)
    assert np.allclose(fast.A, slow.A, rtol=0.0, atol=1e-15)
    assert np.allclose(fast.b, slow.b, rtol=0.0, atol=1e-15)


def test_a_small_ring_on_the_box_is_unbounded() -> None:
    """A ring reaching the clipping box is UNBOUNDED on the plain-float path too, without the
    box's sides among its rows."""
    square = np.array([[-2.0, -1.0], [2.0, -1.0], [2.0, 1.0], [-2.0, 1.0]])
    polygon = ray_shooting.finish_polygon(square, tol=1e-9, centre=np.zeros(2), box=2.0,
                                          method="x", start=0.0, extras={}, ordered=True)
    assert polygon.kind is PolygonKind.UNBOUNDED
    assert polygon.A.shape == (2, 2)
    assert np.allclose(sorted(polygon.A[:, 1].tolist()), [-1.0, 1.0])
