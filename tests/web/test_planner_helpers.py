"""Pure helpers of the app: admission rule, robot switch, plausibility, history, camera, SVG."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from scenes import load_scene_reference
from web.camera import VIEW_DIRECTION, frame_scene, stance_points
from web.edits import SetRobot, apply_edit
from web.guard import ConnectionGuard, app_url
from web.history import HISTORY_LIMIT, EditHistory
from web.live_analysis import LiveAnalyzer
from web.plausibility import plausibility_warnings
from web.robot_switch import link_words, map_link
from web.svg_export import polygon_svg

TOKEN = "t" * 43


@pytest.fixture(scope="module")
def flat():
    return load_scene_reference("flat_double_support")


def _headers(origin, host="127.0.0.1:8765"):
    return {"Host": host} | ({} if origin is None else {"Origin": origin})


@pytest.mark.parametrize(("path", "origin", "host", "reason"), [
    (f"/{TOKEN}", "http://127.0.0.1:8765", "127.0.0.1:8765", None),
    (f"/{TOKEN}", "http://localhost:8765", "localhost:8765", None),
    ("/", "http://127.0.0.1:8765", "127.0.0.1:8765", "missing or wrong token"),
    (f"/{TOKEN}x", "http://127.0.0.1:8765", "127.0.0.1:8765", "missing or wrong token"),
    (f"/{TOKEN}", None, "127.0.0.1:8765", "no origin"),
    (f"/{TOKEN}", "null", "127.0.0.1:8765", "no origin"),
    (f"/{TOKEN}", "http://evil.example.com", "127.0.0.1:8765",
     "cross-origin request from http://evil.example.com"),
    (f"/{TOKEN}", "http://127.0.0.1:9000", "127.0.0.1:8765",
     "cross-origin request from http://127.0.0.1:9000"),
    (f"/{TOKEN}", "http://evil.example.com:8765", "evil.example.com:8765",
     "unknown host name evil.example.com"),  # DNS rebinding
])
def test_guard_admits_only_the_token_and_the_own_origin(path, origin, host, reason) -> None:
    """Token and same origin, on a loopback name, or the socket is refused (with why)."""
    guard = ConnectionGuard(TOKEN, "127.0.0.1", 8765)
    assert guard.refusal(path, _headers(origin, host)) == reason


def test_app_url_carries_the_token() -> None:
    """The page URL tells Viser's client the websocket address with the token."""
    assert app_url("127.0.0.1", 8765, TOKEN, dpr=0.5) == (
        f"http://127.0.0.1:8765/?websocket=ws://127.0.0.1:8765/{TOKEN}&fixedDpr=0.5")


def test_link_matching() -> None:
    """Sides are spelled out and 'link' ignored, so left_foot is l_foot_link."""
    assert link_words("left_foot") == link_words("l_foot_link") == {"left", "foot"}
    frames = frozenset({"l_foot_link", "r_foot_link", "l_foot_fl"})
    assert map_link("left_foot", frames) == "l_foot_link"
    assert map_link("left_hand", frames) is None


def test_robot_switch_keeps_the_scene_valid(flat) -> None:
    """apollo: links mapped, mass from apollo's model; h1 is refused naming the link; a mass
    the user set is kept."""
    apollo = apply_edit(flat, SetRobot("apollo"))
    assert [c.link for c in apollo.contacts] == ["l_foot_link", "r_foot_link"]
    assert apollo.mass == pytest.approx(80.8978, abs=1e-3) and apollo.mass_from_robot
    refused = apply_edit(flat, SetRobot("h1"))
    assert refused.message == ("contacts[0].link: h1 has no frame for left_foot's link "
                               "'left_foot'; clear the link or pick another robot")
    mine = dataclasses.replace(flat, mass=50.0, mass_from_robot=False)
    assert apply_edit(mine, SetRobot("apollo")).mass == 50.0


def test_plausibility_warnings(flat) -> None:
    """Valid but suspicious: CoM below the feet, a far contact; a normal scene has none."""
    assert plausibility_warnings(flat) == []
    below = flat.with_com((0.0, 0.0, -0.2))
    assert plausibility_warnings(below) == [
        "the CoM (z = -0.2 m) is below every contact (lowest z = 0 m)"]
    far = dataclasses.replace(flat, contacts=(
        flat.contacts[0], dataclasses.replace(flat.contacts[1], position=(1000.0, 0.0, 0.0))))
    assert any("right_foot is" in w and "from the other contacts" in w
               for w in plausibility_warnings(far))


def test_history_is_bounded_and_redo_clears(flat) -> None:
    """100 steps are kept; a new edit after an undo drops the redo steps."""
    history = EditHistory()
    scenes = [flat.with_com((0.0, 0.0, 0.5 + 0.001 * i)) for i in range(HISTORY_LIMIT + 5)]
    for scene in scenes:
        history.record(scene)
    assert history.steps == (HISTORY_LIMIT, 0)
    assert history.undo(flat) == scenes[-1]
    assert history.redo(scenes[-1]) == flat
    history.undo(flat)
    history.record(scenes[0])
    assert history.steps[1] == 0


def test_camera_frames_every_contact_and_the_com(flat) -> None:
    """Each stance point lies within 25 degrees of the view axis."""
    for name in ("flat_double_support", "ladder_hands_on_rungs", "hand_on_wall"):
        scene = load_scene_reference(name)
        position, look_at = frame_scene(scene)
        axis = np.subtract(look_at, position)
        assert np.allclose(axis / np.linalg.norm(axis), -VIEW_DIRECTION)
        rays = stance_points(scene) - np.array(position)
        cosines = rays @ axis / (np.linalg.norm(rays, axis=1) * np.linalg.norm(axis))
        assert np.degrees(np.arccos(np.clip(cosines, -1, 1))).max() <= 25.0 + 1e-9


def test_polygon_svg_draws_the_polygon_to_scale(flat) -> None:
    """The SVG polygon has the analysed vertices; its drawn area / scale^2 is the area."""
    import re

    analysis = LiveAnalyzer().analyse(flat)
    svg = polygon_svg(analysis)
    points = re.search(r'class="support-polygon" points="([^"]+)"', svg).group(1)
    xy = np.array([[float(v) for v in p.split(",")] for p in points.split()])
    assert xy.shape[0] == analysis.polygon.vertices.shape[0]
    area_px = 0.5 * abs(np.dot(xy[:, 0], np.roll(xy[:, 1], 1)) - np.dot(xy[:, 1],
                                                                        np.roll(xy[:, 0], 1)))
    span = np.ptp(np.vstack([c.outline_world()[:, :2] for c in flat.contacts]), axis=0).max()
    assert area_px / (560 / span) ** 2 == pytest.approx(analysis.polygon.area, rel=1e-3)
