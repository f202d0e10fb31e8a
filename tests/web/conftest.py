"""Browser fixtures: Debian's chromium (/usr/bin/chromium) driven by Playwright, and the app.

Every page opened through :func:`open_page` records console errors and page errors; a test
that uses the ``console_errors`` fixture fails on any of them. Playwright drives Debian's
chromium only; it never downloads a browser of its own.
"""

from __future__ import annotations

import time
from pathlib import Path

import pytest

from web.app import start_app
from web.settings import ServerSettings

CHROMIUM = Path("/usr/bin/chromium")
"""The browser the tests drive (Debian's package)."""
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
        "--disable-component-update", "--disable-sync"]

@pytest.fixture(scope="module")
def browser():
    """One headless chromium per test module (software WebGL)."""
    if not CHROMIUM.exists():
        pytest.skip("/usr/bin/chromium is missing: `apt-get install chromium` (make test does "
                    "this)")
    sync_api = pytest.importorskip("playwright.sync_api")
    with sync_api.sync_playwright() as playwright:
        chromium = playwright.chromium.launch(executable_path=str(CHROMIUM), args=ARGS)
        yield chromium
        chromium.close()


@pytest.fixture()
def app():
    """The app on a free port, light graphics, no robot meshes, short validations."""
    settings = ServerSettings(port=0, show_robot=False, robustness=False, graphics="light",
                              validation_duration=0.4)
    server = start_app("flat_double_support", settings=settings)
    yield server
    server.stop()


@pytest.fixture()
def console_errors():
    """Console errors and page errors of every page opened by a test; the test fails on any."""
    errors: list[str] = []
    yield errors
    assert errors == [], f"browser console errors: {errors}"


def open_page(browser, app, errors: list[str] | None = None):
    """Open the app in a new page; wait for its session and panel. Returns (page, session)."""
    page = browser.new_page(viewport={"width": 1280, "height": 800})
    if errors is not None:
        page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
        page.on("pageerror", lambda exc: errors.append(str(exc)))
    page.goto(app.url)
    (session,) = app.wait_for_sessions(1)
    field(page, "Friction").wait_for(timeout=20000)
    return page, session





def wait_for(condition, timeout: float = 10.0) -> None:
    """Poll `condition` every 0.1 s until it holds (AssertionError after `timeout` s)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if condition():
            return
        time.sleep(0.1)
    raise AssertionError("condition not met in time")


def field(page, label: str):
    """The text input of the GUI row labelled `label` (Viser's labels are not aria labels)."""
    return page.locator(f"xpath=(//label[text()='{label}']/ancestor::div[2]//input)[1]")


def set_text(page, label: str, value: str) -> None:
    """Type `value` into the field labelled `label` and press Enter."""
    box = field(page, label)
    box.fill(value)
    box.press("Enter")


def text_of(page, label: str) -> str:
    """The current text of the field labelled `label`."""
    return field(page, label).input_value()
