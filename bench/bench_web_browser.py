"""Browser latency of `stancelab web` in Chromium with software WebGL (this machine has no GPU).

Three figures, each measured in Debian's chromium (headless, ``--disable-gpu``: SwiftShader)
driven by Playwright, against the app's own server:

- **edit -> readout**: a size typed into the Contacts panel, Enter pressed, until the panel's
  margin text shows the new value and the browser has drawn the next frame (timestamps taken
  in the page: ``performance.now()`` before Enter, a MutationObserver on the readout, then two
  animation frames). Goal: median under 150 ms.
- **gizmo release -> polygon**: a contact gizmo's x arrow dragged with the mouse; from the
  mouse release until the readout changed and a frame was drawn. Goal: under 300 ms.
- **launch -> usable page**: `stancelab web --port 0` started as a process until the page at
  the printed URL shows the Contacts panel. Goal: under 5 s.

Rows for ``--graphics light`` (what ``auto`` picks with software rendering) and ``full``.

Run: .venv/bin/python bench/bench_web_browser.py
"""

from __future__ import annotations

import platform
import re
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from web.app import start_app  # noqa: E402
from web.settings import ServerSettings  # noqa: E402

CHROMIUM = "/usr/bin/chromium"
ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
        "--disable-component-update", "--disable-sync"]
EDITS = 16
GOALS_MS = {"edit": 150.0, "gizmo": 300.0, "launch": 5000.0}
REPO = Path(__file__).resolve().parents[1]

_ARM = """() => {
  const status = [...document.querySelectorAll('p, div')].find(
      e => e.textContent.startsWith('Verdict:') && e.children.length > 0);
  const before = status.textContent;
  window.__done = new Promise(resolve => {
    const observer = new MutationObserver(() => {
      if (status.textContent === before) return;
      observer.disconnect();
      requestAnimationFrame(() => requestAnimationFrame(() => resolve(performance.now())));
    });
    observer.observe(status, {subtree: true, childList: true, characterData: true});
  });
  return performance.now();
}"""


_WAIT = """() => Promise.race([window.__done,
    new Promise(resolve => setTimeout(() => resolve(null), 10000))])"""


def _field(page, label: str):
    return page.locator(f"xpath=(//label[text()='{label}']/ancestor::div[2]//input)[1]")


def _open(browser, app):
    page = browser.new_page(viewport={"width": 1280, "height": 800})
    page.goto(app.url)
    (session,) = app.wait_for_sessions(1)
    _field(page, "Friction").wait_for(timeout=60000)
    time.sleep(2.0)  # first frames, fonts
    return page, session


def edit_latencies(browser, app) -> list[float]:
    """Milliseconds from Enter to the drawn readout, one per edit."""
    page, _ = _open(browser, app)
    out = []
    for i in range(EDITS):
        field = _field(page, "Size [m]")
        field.fill(f"{0.2 + 0.01 * (i % 2 + 1):g}, 0.07")
        start = page.evaluate(_ARM)
        field.press("Enter")
        done = page.evaluate(_WAIT)
        if done is not None:
            out.append(float(done) - start)
        time.sleep(0.2)
    page.close()
    return out


def _screen_point(session, world: np.ndarray, width: int, height: int) -> tuple[float, float]:
    camera = session.client.camera
    forward = np.asarray(camera.look_at) - np.asarray(camera.position)
    forward /= np.linalg.norm(forward)
    up = np.asarray(camera.up_direction, dtype=float)
    right = np.cross(forward, up)
    right /= np.linalg.norm(right)
    true_up = np.cross(right, forward)
    rel = world - np.asarray(camera.position)
    z = rel @ forward
    f = 0.5 * height / np.tan(0.5 * camera.fov)
    return 0.5 * width + f * (rel @ right) / z, 0.5 * height - f * (rel @ true_up) / z


def gizmo_latencies(browser, app, drags: int = 6) -> list[float]:
    """Milliseconds from mouse release (after a gizmo arrow drag) to the drawn readout."""
    from web.gizmos import GIZMO_SCALE

    page, session = _open(browser, app)
    out = []
    for i in range(drags):
        contact = session.scene.contact("left_foot")
        origin = np.array(contact.position, dtype=float)
        grab = _screen_point(session, origin + np.array([0.75 * GIZMO_SCALE, 0, 0]), 1280, 800)
        sign = 1 if i % 2 == 0 else -1
        page.mouse.move(*grab)
        page.mouse.down()
        for step in range(1, 6):
            page.mouse.move(grab[0] + sign * 8 * step, grab[1] + sign * 2 * step)
            time.sleep(0.05)
        before = session.scene.contact("left_foot").position
        start = page.evaluate(_ARM)
        page.mouse.up()
        done = page.evaluate(_WAIT)
        if done is not None:  # None: no change within 10 s (the drag missed the arrow)
            out.append(float(done) - start)
        if session.scene.contact("left_foot").position == before:
            time.sleep(0.5)
        time.sleep(0.5)
    page.close()
    return out


def launch_seconds(browser, graphics: str) -> float:
    """Seconds from starting `stancelab web` to a usable page."""
    start = time.perf_counter()
    process = subprocess.Popen([sys.executable, "-m", "cli.main", "web", "flat_double_support",
                                "--port", "0", "--graphics", graphics, "--no-robot"],
                               cwd=REPO, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                               text=True)
    try:
        url = None
        while url is None:
            line = process.stderr.readline()
            if not line:
                raise RuntimeError("stancelab web exited before printing its URL")
            found = re.search(r" at (http://\S+) ", line)
            url = found.group(1) if found else None
        page = browser.new_page(viewport={"width": 1280, "height": 800})
        page.goto(url)
        _field(page, "Friction").wait_for(timeout=60000)
        seconds = time.perf_counter() - start
        page.close()
        return seconds
    finally:
        process.terminate()
        process.wait(timeout=30)


def _stats(ms: list[float]) -> str:
    if not ms:
        return "no samples"
    a = np.array(ms)
    return f"median {np.median(a):7.1f}  p90 {np.percentile(a, 90):7.1f}  max {a.max():7.1f}"


def main(modes: tuple[str, ...] = ("light", "full")) -> None:
    """Print the platform, one line per figure and graphics mode, and the goal lines."""
    from playwright.sync_api import sync_playwright

    print(f"python {platform.python_version()}, {platform.machine()}, chromium headless "
          "(SwiftShader), 1280x800")
    results: dict[tuple[str, str], list[float]] = {}
    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=CHROMIUM, args=ARGS)
        for graphics in modes:
            settings = ServerSettings(port=0, show_robot=False, robustness=False,
                                      graphics=graphics)
            app = start_app("flat_double_support", settings=settings)
            try:
                results[("edit", graphics)] = edit_latencies(browser, app)
                results[("gizmo", graphics)] = gizmo_latencies(browser, app)
            finally:
                app.stop()
            results[("launch", graphics)] = [1000 * launch_seconds(browser, graphics)]
            for figure in ("edit", "gizmo", "launch"):
                print(f"{figure:8s} {graphics:8s} {_stats(results[(figure, graphics)])}",
                      flush=True)
        browser.close()
    print(f"{'figure':8s} {'graphics':8s} {'n':>3s}  ms")
    for (figure, graphics), ms in results.items():
        print(f"{figure:8s} {graphics:8s} {len(ms):3d}  {_stats(ms)}")
    for figure, goal in GOALS_MS.items():
        ms = results[(figure, "light")]
        value = float(np.median(ms)) if ms else float("inf")
        verdict = "MET" if value < goal else "MISSED"
        print(f"goal {figure} (light graphics) median < {goal:g} ms: {value:.1f} ms: {verdict}")


if __name__ == "__main__":
    main(tuple(sys.argv[1:]) or ("light", "full"))
