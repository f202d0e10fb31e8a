"""The server binds 127.0.0.1 on a free port, frees it on stop, and gives each tab a session."""

from __future__ import annotations

import contextlib
import socket

import msgspec
import numpy as np
import pytest
import viser
from websockets.sync.client import connect

from feasibility.exceptions import InvalidInputError
from web.app import start_app
from web.edits import SetContactField
from web.settings import ServerSettings

FAST = ServerSettings(port=0, robustness=False, show_robot=False, graphics="full",
                      keep_edits=False)


def _port_is_free(port: int) -> bool:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        try:
            probe.bind(("127.0.0.1", port))
        except OSError:
            return False
    return True


_CAMERA = {"type": "ViewerCameraMessage", "wxyz": [1.0, 0.0, 0.0, 0.0],
           "position": [2.0, -2.0, 1.5], "fov": 1.0, "near": 0.01, "far": 100.0,
           "image_height": 600, "image_width": 800, "look_at": [0.0, 0.0, 0.5],
           "up_direction": [0.0, 0.0, 1.0]}


@contextlib.contextmanager
def _tab(app):
    """A minimal browser tab: Viser counts a client as connected after its first camera message."""
    with connect(app.websocket_url, subprotocols=[f"viser-v{viser.__version__}"],
                 origin=app.origin, open_timeout=10, max_size=None) as ws:
        ws.send(msgspec.msgpack.encode(_CAMERA))
        yield ws


def test_settings_defaults_and_validation() -> None:
    """Defaults bind this machine only; bad values are refused with the field named."""
    settings = ServerSettings()
    assert (settings.host, settings.port, settings.live_method) == ("127.0.0.1", 8080,
                                                                    "ray_shooting")
    with pytest.raises(InvalidInputError, match=r"^port must be in \[0, 65535\], got 70000$"):
        ServerSettings(port=70000)
    with pytest.raises(InvalidInputError, match="validation_duration must be > 0"):
        ServerSettings(validation_duration=0.0)


def test_server_uses_loopback_free_port_and_frees_it() -> None:
    """Port 0 binds a free loopback port; the URL names it; stop() releases it."""
    app = start_app("flat_double_support", settings=FAST)
    try:
        port = app.port
        assert port > 0
        assert app.url == (f"http://127.0.0.1:{port}/?websocket=ws://127.0.0.1:{port}/"
                           f"{app.token}")
        assert len(app.token) >= 40
        assert not _port_is_free(port)
    finally:
        app.stop()
    assert _port_is_free(port)


def test_two_tabs_get_separate_sessions() -> None:
    """Two connections get two sessions; an edit in one leaves the other's scene as loaded."""
    app = start_app("flat_double_support", settings=FAST)
    try:
        with _tab(app), _tab(app):
            first, second = app.wait_for_sessions(2)
            assert first is not second
            assert first.submit(SetContactField("left_foot", "friction", 0.3))
            assert first.scene.contact("left_foot").friction == 0.3
            assert second.scene.contact("left_foot").friction == 0.7
            assert second.snapshot()["area"] == pytest.approx(0.2 * 0.27, rel=1e-6)
    finally:
        app.stop()


def test_invalid_edit_keeps_last_valid_scene_and_shows_message() -> None:
    """A rejected edit leaves the scene and polygon as they were and sets the message."""
    app = start_app("flat_double_support", settings=FAST)
    try:
        with _tab(app):
            (session,) = app.wait_for_sessions(1)
            before = session.snapshot()
            assert not session.submit(SetContactField("left_foot", "friction", -0.1))
            after = session.snapshot()
            assert after["scene"] == before["scene"]
            assert (after["polygon"] == before["polygon"]).all()
            assert after["message"] == "contacts[0].friction: must be >= 0, got -0.1"
            assert after["message_is_error"]
            assert session.stance_panel.message.content == (
                "**Rejected:** contacts[0].friction: must be >= 0, got -0.1")
    finally:
        app.stop()


def test_gizmo_move_updates_polygon_and_panel() -> None:
    """A gizmo drag (update, then end) moves the contact; the polygon is the feet's hull
    (flat, fmin = 0, Def. 3.5) and the panel's position field follows."""
    from scipy.spatial import ConvexHull

    from web.edits import MoveContact

    app = start_app("flat_double_support", settings=FAST)
    try:
        with _tab(app):
            (session,) = app.wait_for_sessions(1)
            session.on_gizmo(MoveContact("left_foot", (0.1, 0.1, 0.0), (1, 0, 0, 0)), "update")
            session.on_gizmo(MoveContact("left_foot", (0.2, 0.1, 0.0), (1, 0, 0, 0)), "end")
            assert session.scene.contact("left_foot").position == (0.2, 0.1, 0.0)
            corners = np.vstack([c.outline_world()[:, :2] for c in session.scene.contacts])
            assert session.snapshot()["area"] == pytest.approx(ConvexHull(corners).volume,
                                                               rel=1e-5)
            assert session.contact_panel.position.values == (0.2, 0.1, 0.0)
            assert session.contact_panel.position.handle.value == "0.2, 0.1, 0"
            assert session.polygon_view.ground.points.shape[1:] == (2, 3)
    finally:
        app.stop()


def test_loading_another_scene_replaces_contacts_and_gizmos() -> None:
    """Loading a scene swaps the gizmos and panel choices to its contacts and re-analyses it."""
    from scenes import load_scene_reference
    from web.live_analysis import LiveAnalyzer

    app = start_app("flat_double_support", settings=FAST)
    try:
        with _tab(app):
            (session,) = app.wait_for_sessions(1)
            wall = load_scene_reference("hand_on_wall")
            session.load_scene(wall)
            assert session.scene == wall
            assert session.gizmo_names == ("left_foot", "right_foot", "right_hand")
            assert tuple(session.contact_panel.selected.options) == (
                "left_foot", "right_foot", "right_hand")
            from web.camera import frame_scene

            assert np.allclose(session.client.camera.look_at, frame_scene(wall)[1])
            expected = LiveAnalyzer().analyse(wall)
            assert session.snapshot()["area"] == pytest.approx(expected.polygon.area, rel=1e-9)
    finally:
        app.stop()


def test_the_optimal_com_is_marked_on_the_ground() -> None:
    """flat-double-support (symmetric feet): the marker of the most robust CoM (min sum 1/d_k)
    sits at the polygon's centre (0, 0) on the ground, as `check` reports it."""
    app = start_app("flat_double_support", settings=FAST)
    try:
        with _tab(app):
            (session,) = app.wait_for_sessions(1)
            marker = session.polygon_view.optimal
            assert marker.visible
            np.testing.assert_allclose(marker.position[:2], [0.0, 0.0], atol=1e-6)
    finally:
        app.stop()
