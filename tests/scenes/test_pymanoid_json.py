"""pymanoid stance JSON: detection and translation (half-sizes, rpy, corner model)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from feasibility.spatial import rpy_to_matrix
from scenes import load_scene
from scenes.pymanoid_json import is_pymanoid_stance

# pymanoid's examples/contact_stability/stances/double.json (S. Caron), verbatim values.
DOUBLE = {
    "com": {"pos": [0.0, 0.0, 0.9], "mass": 62.0},
    "left_foot": {"shape": [0.12, 0.065], "friction": 0.5, "pos": [0.20, 0.15, 0.1],
                  "robot_link": 20, "rpy": [0.4, 0, 0]},
    "right_foot": {"shape": [0.12, 0.065], "friction": 0.5, "pos": [-0.2, -0.195, 0.0],
                   "robot_link": 13, "rpy": [-0.4, 0.0, 0.0]},
}


def test_pymanoid_stance_is_read_unchanged(tmp_path):
    """Each contact becomes a rectangle twice pymanoid's half-sizes, corner model, inner pyramid."""
    path = tmp_path / "double.json"
    path.write_text(json.dumps(DOUBLE))
    scene = load_scene(path)
    assert scene.name == "double"
    assert scene.mass == 62.0 and scene.com == (0.0, 0.0, 0.9)
    left = scene.contact("left_foot")
    assert left.kind == "rectangle" and left.size == (0.24, 0.13)
    assert left.model == "corners" and left.fmin == 0.0 and left.friction == 0.5
    assert (left.pyramid.kind, left.pyramid.edges) == ("inner", 4)
    assert left.position == (0.20, 0.15, 0.1)
    rotation = left.transform_contact_to_world.rotation
    assert rotation == pytest.approx(rpy_to_matrix([0.4, 0.0, 0.0]), abs=1e-15)
    assert rotation[:, 2] == pytest.approx([0.0, -np.sin(0.4), np.cos(0.4)], abs=1e-15)


def test_detection_tells_pymanoid_from_our_json():
    """A `contacts` list means our format; `com.pos` or contacts with `shape` mean pymanoid."""
    assert is_pymanoid_stance(DOUBLE)
    assert is_pymanoid_stance({"left_foot": {"pos": [0, 0, 0], "shape": [0.1, 0.05]}})
    assert not is_pymanoid_stance({"name": "x", "contacts": []})
    assert not is_pymanoid_stance([1, 2])
