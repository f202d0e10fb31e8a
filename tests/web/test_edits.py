"""Pure edit logic of the web app: every edit either gives a valid scene or a one-line reason."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial import ConvexHull

from scenes import load_scene_reference
from scenes.scene import SceneLoad
from web.edits import (
    AddContact,
    AddLoad,
    EditRejected,
    MoveContact,
    RemoveContact,
    RemoveLoad,
    SetCom,
    SetContactField,
    SetLoad,
    SetMass,
    SetRobot,
    apply_edit,
    parse_vertices,
)
from web.live_analysis import LiveAnalyzer


@pytest.fixture()
def flat():
    return load_scene_reference("flat_double_support")


REJECTIONS = [
    (SetContactField("left_foot", "friction", -0.1),
     "contacts[0].friction: must be >= 0, got -0.1"),
    (SetContactField("left_foot", "fmin", 10.0), None),  # valid on its own (fmax is None)
    (SetContactField("left_foot", "fmax", -5.0), "contacts[0].fmax: must be > 0, got -5"),
    (SetContactField("left_foot", "size", (0.0, 0.07)), "contacts[0].size[0]: must be > 0, got 0"),
    (SetContactField("left_foot", "pyramid_edges", 6),
     "contacts[0].pyramid.edges: the thesis rectangle model (3.42) needs 4 edges, got 6 "
     "(use model: corners)"),
    (SetContactField("left_foot", "type", "triangle"),
     "type: must be one of point, polygon, rectangle, got 'triangle'"),
    (SetMass(-3.0), "mass: must be > 0, got -3"),
    (RemoveContact("nose"), "no contact 'nose'; contacts are ['left_foot', 'right_foot']"),
    (SetLoad("push", (0.0, 0.0, 1.0), (0.0,) * 6), "loads: no load 'push'"),
]


@pytest.mark.parametrize(("edit", "message"), REJECTIONS)
def test_rejected_edits_give_the_scene_message(flat, edit, message) -> None:
    """Invalid edits return EditRejected with the scene layer's exact one-line message."""
    result = apply_edit(flat, edit)
    if message is None:
        assert not isinstance(result, EditRejected)
    else:
        assert result == EditRejected(message)


def test_fmin_above_fmax_is_rejected_and_scene_unchanged(flat) -> None:
    """fmin > fmax is refused naming fmax, and the input scene keeps its values."""
    with_fmax = apply_edit(flat, SetContactField("left_foot", "fmax", 5.0))
    result = apply_edit(with_fmax, SetContactField("left_foot", "fmin", 10.0))
    assert result == EditRejected("contacts[0].fmax: must be >= fmin (10 N), got 5")
    assert with_fmax.contact("left_foot").fmin == 0.0
    assert with_fmax.contact("left_foot").fmax == 5.0


def test_degenerate_polygon_contact_is_rejected(flat) -> None:
    """Collinear polygon vertices are refused with the convexity message."""
    polygon = apply_edit(flat, SetContactField("left_foot", "type", "polygon"))
    assert polygon.contact("left_foot").vertices is not None
    result = apply_edit(polygon, SetContactField("left_foot", "vertices",
                                                 ((0, 0), (0.1, 0), (0.2, 0))))
    assert result == EditRejected(
        "contacts[0].vertices: polygon is not convex: vertex 0 is collinear with its neighbours")


def test_type_switches_reset_geometry(flat) -> None:
    """Switching to a point clears size and model; back to a rectangle restores both."""
    point = apply_edit(flat, SetContactField("left_foot", "type", "point"))
    contact = point.contact("left_foot")
    assert contact.kind == "point" and not contact.has_area
    rect = apply_edit(point, SetContactField("left_foot", "type", "rectangle")).contact("left_foot")
    assert (rect.kind, rect.size, rect.model) == ("rectangle", (0.2, 0.1), "thesis")


def test_last_contact_cannot_be_removed(flat) -> None:
    """A scene keeps at least one contact."""
    one = apply_edit(flat, RemoveContact("right_foot"))
    assert [c.name for c in one.contacts] == ["left_foot"]
    assert apply_edit(one, RemoveContact("left_foot")) == EditRejected(
        "contacts: a scene needs at least one contact")


def test_duplicate_contact_name_is_rejected(flat) -> None:
    """Adding a contact whose name exists is refused by the unique-name rule."""
    result = apply_edit(flat, AddContact(flat.contact("left_foot")))
    assert isinstance(result, EditRejected)
    assert "left_foot" in result.message


def _hull_of_feet(scene) -> tuple[float, np.ndarray]:
    corners = np.vstack([c.outline_world()[:, :2] for c in scene.contacts])
    hull = ConvexHull(corners)
    return hull.volume, corners[hull.vertices]


def test_move_contact_updates_polygon_as_hull_of_feet(flat) -> None:
    """Flat feet, fmin = 0: after a move the polygon is the convex hull of the feet (Def. 3.5)."""
    moved = apply_edit(flat, MoveContact("left_foot", (0.12, 0.15, 0.0), (1.0, 0.0, 0.0, 0.0)))
    assert moved.contact("left_foot").position == (0.12, 0.15, 0.0)
    analyzer = LiveAnalyzer()
    before, after = analyzer.analyse(flat), analyzer.analyse(moved)
    assert before.polygon.area == pytest.approx(0.2 * 0.27, rel=1e-6)
    area, hull = _hull_of_feet(moved)
    assert after.polygon.area == pytest.approx(area, rel=1e-5)
    for vertex in hull:  # every hull corner is a polygon vertex
        assert np.min(np.linalg.norm(after.polygon.vertices - vertex, axis=1)) < 1e-5
    assert before.margin.distance == pytest.approx(0.1, abs=1e-6)  # CoM at 0: edge x = -0.1


def test_rigid_motion_of_all_contacts_translates_polygon(flat) -> None:
    """Moving every contact by (dx, dy) moves the polygon by (dx, dy), area unchanged."""
    scene = flat
    for contact in flat.contacts:
        x, y, z = contact.position
        scene = apply_edit(scene, MoveContact(contact.name, (x + 0.3, y - 0.2, z), (1, 0, 0, 0)))
    analyzer = LiveAnalyzer()
    a, b = analyzer.analyse(flat).polygon, analyzer.analyse(scene).polygon
    assert b.area == pytest.approx(a.area, rel=1e-6)
    shifted = a.vertices + [0.3, -0.2]
    for vertex in b.vertices:
        assert np.min(np.linalg.norm(shifted - vertex, axis=1)) < 1e-5


def test_move_contact_normalises_quaternion(flat) -> None:
    """A gizmo quaternion is stored normalised, and rpy is dropped."""
    moved = apply_edit(flat, MoveContact("left_foot", (0, 0.1, 0), (2.0, 0.0, 0.0, 0.0)))
    contact = moved.contact("left_foot")
    assert contact.quat_wxyz == (1.0, 0.0, 0.0, 0.0)
    assert contact.rpy is None


def test_whole_scene_edits(flat) -> None:
    """Mass, CoM, robot and load edits change exactly those fields."""
    scene = apply_edit(flat, SetMass(50.0))
    assert (scene.mass, scene.mass_from_robot) == (50.0, False)
    scene = apply_edit(scene, SetCom((0.01, 0.02, 0.8)))
    assert scene.com == (0.01, 0.02, 0.8)
    scene = apply_edit(scene, SetRobot(None))
    assert scene.robot is None
    load = SceneLoad(name="push", point=(0.0, 0.0, 1.0), wrench=(10.0, 0, 0, 0, 0, 0))
    scene = apply_edit(scene, AddLoad(load))
    scene = apply_edit(scene, SetLoad("push", (0.0, 0.0, 1.2), (0.0, 5.0, 0, 0, 0, 0)))
    assert scene.loads[0].point == (0.0, 0.0, 1.2)
    assert scene.loads[0].wrench == (0.0, 5.0, 0.0, 0.0, 0.0, 0.0)
    assert apply_edit(scene, RemoveLoad("push")).loads == ()


def test_parse_vertices() -> None:
    """'x, y; x, y' text parses to pairs; a malformed pair is named."""
    assert parse_vertices("0, 0; 0.1, 0; 0.1, 0.1") == ((0.0, 0.0), (0.1, 0.0), (0.1, 0.1))
    assert parse_vertices("0 0; 1") == EditRejected(
        "vertices: expected 'x, y; x, y; ...' in metres, got '1'")
