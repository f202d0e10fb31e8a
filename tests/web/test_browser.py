"""The app in a real browser: Debian's chromium (/usr/bin/chromium) driven by Playwright.

Each test loads the page, drives the GUI controls as a user would, and checks both what is drawn
(screenshot pixels of the polygon's colour) and the session's scene state.
"""

from __future__ import annotations

import io
import time

import numpy as np
import pytest
from scipy.spatial import ConvexHull

from tests.web.conftest import open_page as _open
from tests.web.conftest import set_text as _set_number
from tests.web.conftest import wait_for as _wait_for
from web.polygon_view import POLYGON_COLOR


def _polygon_pixels(page) -> np.ndarray:
    """Mask of screenshot pixels close to the polygon colour (the 3D view only)."""
    from PIL import Image

    image = np.asarray(Image.open(io.BytesIO(page.screenshot())).convert("RGB"), dtype=int)
    return np.all(np.abs(image - np.array(POLYGON_COLOR)) <= 40, axis=2)


def _hull_area(scene) -> float:
    corners = np.vstack([c.outline_world()[:, :2] for c in scene.contacts])
    return float(ConvexHull(corners).volume)


def test_polygon_drawn_and_follows_a_size_edit(browser, app, console_errors) -> None:
    """The polygon is on screen; growing a foot in the panel changes the polygon, the margin
    and the drawing, and the new polygon is the convex hull of the feet (flat, fmin = 0)."""
    page, session = _open(browser, app, console_errors)
    time.sleep(1.5)  # let WebGL draw
    before = _polygon_pixels(page)
    assert before.sum() > 50
    start = session.snapshot()
    assert start["area"] == pytest.approx(0.2 * 0.27, rel=1e-6)
    assert start["margin"] == pytest.approx(0.1, abs=1e-6)
    _set_number(page, "Size [m]", "0.5, 0.07")
    _wait_for(lambda: session.scene.contact("left_foot").size[0] == 0.5)
    after = session.snapshot()
    assert after["area"] == pytest.approx(_hull_area(session.scene), rel=1e-5)
    assert after["area"] > start["area"] + 0.01
    assert after["margin"] != pytest.approx(start["margin"], abs=1e-3)
    page.get_by_text(f"CoM margin: {1000 * after['margin']:.1f} mm").wait_for(timeout=5000)
    time.sleep(1.0)
    drawn = _polygon_pixels(page)
    assert drawn.sum() > 50
    assert np.logical_xor(before, drawn).sum() > 50  # the drawn outline moved
    page.close()


def test_invalid_edit_shows_message_and_keeps_scene(browser, app, console_errors) -> None:
    """A negative friction typed in the panel shows the rejection; the scene is unchanged."""
    page, session = _open(browser, app, console_errors)
    scene = session.scene
    _set_number(page, "Friction", "-0.1")
    message = "contacts[0].friction: must be >= 0, got -0.1"
    page.get_by_text(message).wait_for(timeout=5000)
    assert session.scene == scene
    assert session.snapshot()["message"] == message
    page.close()


def test_validate_runs_and_loads_playback(browser, app, console_errors) -> None:
    """"Validate" runs MuJoCo in the background, shows the outcome and enables playback."""
    page, session = _open(browser, app, console_errors)
    page.get_by_role("button", name="Validate").click()
    page.get_by_text("Outcome:").wait_for(timeout=25000)
    report = session.report
    assert report is not None
    assert report.outcome.value in ("passed", "fell", "slipped", "qp_infeasible")
    assert report.trajectory.duration == pytest.approx(0.4, abs=0.01)
    _wait_for(lambda: session.validation_panel.playback.frames > 0)
    assert not session.validation_panel.playback.slider.disabled
    page.close()


def test_a_contact_event_is_added_at_the_slider_time(browser, app, console_errors) -> None:
    """After a run, "Add contact event at this time" puts a break of the chosen contact at the
    slider's time into the scene's motion (an edit, as undoable as any)."""
    page, session = _open(browser, app, console_errors)
    page.get_by_role("button", name="Validate").click()
    _wait_for(lambda: session.validation_panel.playback.frames > 0, timeout=30.0)
    playback = session.validation_panel.playback
    _wait_for(lambda: not playback.add_event.disabled)
    playback.event_contact.value = "right_foot"
    page.get_by_role("button", name="Add contact event at this time").click()
    _wait_for(lambda: session.scene.motion is not None)
    (event,) = session.scene.motion.contacts
    assert (event.t, event.contact, event.action) == (0.0, "right_foot", "break")
    page.close()
