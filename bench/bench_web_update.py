"""Server-side latency of a gizmo move in `stancelab web` (goal: median under 20 ms, 4 contacts).

A real app is started on 127.0.0.1 (free port) and one tab is connected over its websocket, so
the measured path is the app's own: ``Session.on_gizmo`` -> pure edit -> stance (each scene
contact keeps its feasibility contact) -> ray-shooting polygon -> CoM margin (the wrench check
waits for the drag's end, as in the app) -> the polygon and marker handles
updated (messages queued to the browser) and the panel's position field refreshed. The first
contact moves around a 2 cm circle, one move per sample (30 per second, as a drag sends them);
robustness (a background SOCP, started when a drag ends) is off for the "session" rows and on
for the "+robustness" rows, where every 10th move ends a drag so the SOCP competes for the CPU.

Run: .venv/bin/python bench/bench_web_update.py
"""

from __future__ import annotations

import contextlib
import platform
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from scenes import load_scene_reference  # noqa: E402
from web.app import start_app  # noqa: E402
from web.edits import MoveContact, apply_edit  # noqa: E402
from web.live_analysis import LiveAnalyzer  # noqa: E402
from web.settings import ServerSettings  # noqa: E402

SCENES = ("ladder_hands_on_rungs", "knees_confined_space", "flat_double_support")
SAMPLES = 60
GOAL_MS = 20.0

_CAMERA = {"type": "ViewerCameraMessage", "wxyz": [1.0, 0.0, 0.0, 0.0],
           "position": [2.0, -2.0, 1.5], "fov": 1.0, "near": 0.01, "far": 100.0,
           "image_height": 600, "image_width": 800, "look_at": [0.0, 0.0, 0.5],
           "up_direction": [0.0, 0.0, 1.0]}


@contextlib.contextmanager
def _tab(port: int):
    import msgspec
    import viser
    from websockets.sync.client import connect

    with connect(f"ws://127.0.0.1:{port}", subprotocols=[f"viser-v{viser.__version__}"],
                 max_size=None) as ws:
        ws.send(msgspec.msgpack.encode(_CAMERA))
        yield ws


def _moves(scene, n: int) -> list[MoveContact]:
    contact = scene.contacts[0]
    x, y, z = contact.position
    quat = tuple(float(v) for v in _quat(contact))
    angles = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    return [MoveContact(contact.name, (x + 0.02 * np.cos(a), y + 0.02 * np.sin(a), z), quat)
            for a in angles]


def _quat(contact) -> np.ndarray:
    from web.gizmos import contact_quat_wxyz

    return contact_quat_wxyz(contact)


def _stats(samples: list[float]) -> dict[str, float]:
    ms = 1000.0 * np.array(samples)
    return {"median": float(np.median(ms)), "p90": float(np.percentile(ms, 90)),
            "max": float(ms.max())}


def _pure(scene, moves) -> dict[str, float]:
    analyzer = LiveAnalyzer()
    samples = []
    for edit in moves:
        start = time.perf_counter()
        analyzer.analyse(apply_edit(scene, edit), live=True)  # mid-drag, as a gizmo move is
        samples.append(time.perf_counter() - start)
    return _stats(samples)


def _through_session(name: str, moves, *, robustness: bool) -> dict[str, float]:
    settings = ServerSettings(port=0, robustness=robustness, show_robot=False,
                              light_graphics=True)
    app = start_app(name, settings=settings)
    try:
        with _tab(app.port):
            (session,) = app.wait_for_sessions(1)
            samples = []
            for index, edit in enumerate(moves):
                # with robustness on, every 10th move ends a drag, which starts the SOCP in
                # the background while the next drag is measured
                phase = "end" if robustness and index % 10 == 9 else "update"
                start = time.perf_counter()
                session.on_gizmo(edit, phase)
                samples.append(time.perf_counter() - start)
                time.sleep(0.03)  # a drag sends about 30 updates per second
    finally:
        app.stop()
    return _stats(samples)


def run(samples: int = SAMPLES) -> list[dict[str, object]]:
    """Measure every scene; one row per (scene, path)."""
    rows: list[dict[str, object]] = []
    for name in SCENES:
        scene = load_scene_reference(name)
        moves = _moves(scene, samples)
        rows.append({"scene": name, "contacts": len(scene.contacts), "path": "pure analysis",
                     **_pure(scene, moves)})
        rows.append({"scene": name, "contacts": len(scene.contacts), "path": "session",
                     **_through_session(name, moves, robustness=False)})
        rows.append({"scene": name, "contacts": len(scene.contacts),
                     "path": "session +robustness",
                     **_through_session(name, moves, robustness=True)})
    return rows


def report(rows: list[dict[str, object]]) -> str:
    """The table and the goal line."""
    lines = ["Gizmo move -> updated polygon, server side (ms over "
             f"{SAMPLES} moves; ray_shooting)",
             f"{'scene':24s} {'n':>2s} {'path':22s} {'median':>8s} {'p90':>8s} {'max':>8s}"]
    for r in rows:
        lines.append(f"{r['scene']:24s} {r['contacts']:2d} {r['path']:22s} {r['median']:8.2f} "
                     f"{r['p90']:8.2f} {r['max']:8.2f}")
    four = [r for r in rows if r["contacts"] == 4 and r["path"] == "session"]
    worst = max(float(r["median"]) for r in four)
    verdict = "MET" if worst < GOAL_MS else "MISSED"
    lines.append(f"goal web update, 4 contacts, median < {GOAL_MS:g} ms: worst median "
                 f"{worst:.2f} ms: {verdict}")
    return "\n".join(lines)


def main() -> None:
    """Print the platform, the table and the goal line."""
    print(f"python {platform.python_version()}, numpy {np.__version__}, {platform.machine()}")
    print(report(run()))


if __name__ == "__main__":
    main()
