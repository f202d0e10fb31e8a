"""Scene -> Stance: contact classes, world poses, extents, loads, and error wrapping."""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.contacts import PointContact, PolygonContact, RectangleContact
from feasibility.exceptions import InvalidInputError
from scenes import SceneError, scene_from_text, scene_to_stance
from scenes.contacts import point_scene_contact as point_module

TEXT = """\
name: mix
mass: 20.0
contacts:
  - name: foot
    type: rectangle
    position: [0.1, 0.2, 0.0]
    extent: {x: [-0.08, 0.13], y: [-0.045, 0.05]}
    friction: 0.6
    fmin: 50.0
    fmax: 400.0
  - name: hand
    type: point
    position: [0.3, -0.4, 1.2]
    rpy: [-1.5707963267948966, 0.0, 0.0]
    friction: 0.0
  - name: palm
    type: polygon
    position: [0.3, 0.0, 0.8]
    vertices: [[0, 0], [0.1, 0], [0, 0.1]]
    friction: 0.5
    pyramid: {kind: outer, edges: 5}
loads:
  - {name: box, point: [0.3, 0.0, 1.0], wrench: [0, 0, -100, 0, 0, 0]}
"""


def test_each_type_becomes_its_contact_class_with_the_scene_values():
    """rectangle/point/polygon map to their classes; extent, fmin, fmax, pyramid are kept."""
    stance = scene_to_stance(scene_from_text(TEXT))
    foot, hand, palm = stance.contacts
    assert isinstance(foot, RectangleContact) and isinstance(hand, PointContact)
    assert isinstance(palm, PolygonContact)
    assert foot.extent_x == (-0.08, 0.13) and foot.extent_y == (-0.045, 0.05)
    assert foot.model == "thesis" and (foot.fmin, foot.fmax) == (50.0, 400.0)
    assert (palm.pyramid.kind, palm.pyramid.edges) == ("outer", 5)
    assert palm.vertices.tolist() == [[0, 0], [0.1, 0], [0, 0.1]]
    assert stance.mass == 20.0


def test_world_pose_puts_the_normal_into_the_robot():
    """A wall contact with rpy (-pi/2, 0, 0) has its normal along world +y, origin at position."""
    stance = scene_to_stance(scene_from_text(TEXT))
    hand = stance.contacts[1]
    assert hand.position == pytest.approx([0.3, -0.4, 1.2])
    assert hand.normal == pytest.approx([0.0, 1.0, 0.0], abs=1e-15)


def test_loads_are_external_loads_about_their_point():
    """A load keeps its point and wrench; about the origin its torque is r x f."""
    stance = scene_to_stance(scene_from_text(TEXT))
    (box,) = stance.loads
    assert box.point.tolist() == [0.3, 0.0, 1.0]
    assert box.wrench_at_origin() == pytest.approx([0, 0, -100, 0.0, 30.0, 0.0])


def test_contact_world_outline_matches_the_transform():
    """The scene contact's world outline is its extent's corners moved by the contact pose."""
    scene = scene_from_text(TEXT)
    outline = scene.contacts[0].outline_world()
    expected = np.array([[0.02, 0.155, 0], [0.23, 0.155, 0], [0.23, 0.25, 0], [0.02, 0.25, 0]])
    assert outline == pytest.approx(expected, abs=1e-15)


def test_a_contact_model_rejection_names_the_contact(monkeypatch):
    """An InvalidInputError from a contact constructor becomes a SceneError at contacts[i]."""
    scene = scene_from_text(TEXT, build_stance=False)

    def reject(*args, **kwargs):
        raise InvalidInputError("friction must be >= 0, got -1")

    monkeypatch.setattr(point_module, "PointContact", reject)
    with pytest.raises(SceneError) as info:
        scene_to_stance(scene)
    assert str(info.value) == "<scene>: contacts[1]: friction must be >= 0, got -1"
