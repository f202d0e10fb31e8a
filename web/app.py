"""The `stancelab web` server: one Viser server on 127.0.0.1, one :class:`Session` per tab.

:func:`start_app` returns a running :class:`WebApp` (tests and the benchmark use it and call
:meth:`WebApp.stop`); :func:`run_app` is the command: it prints the URL and serves until
interrupted.
"""

from __future__ import annotations

import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO

from scenes import load_scene_reference
from scenes.scene import Scene
from web.robot_meshes import RobotMeshCache
from web.session import Session
from web.settings import ServerSettings

__all__ = ["AppContext", "WebApp", "run_app", "start_app"]


@dataclass
class AppContext:
    """What every session of one app shares (read-only except the mesh cache).

    Attributes:
        settings: the server settings.
        scene: the scene each new tab starts from.
        meshes: robot meshes, loaded once.
    """

    settings: ServerSettings
    scene: Scene
    meshes: RobotMeshCache = field(default_factory=RobotMeshCache)


class WebApp:
    """A running server and its sessions.

    Args:
        scene: the scene new tabs start from.
        settings: host, port and live-update options.
    """

    def __init__(self, scene: Scene, *, settings: ServerSettings) -> None:
        import viser

        self.context = AppContext(settings, scene)
        self.server = viser.ViserServer(host=settings.host, port=settings.port, verbose=False)
        self.server.gui.configure_theme(control_width="large", dark_mode=False,
                                         show_share_button=False)
        if settings.light_graphics:
            self.server.scene.configure_default_lights(enabled=True, cast_shadow=False)
            self.server.scene.configure_environment_map(None)
            self.server.scene.add_light_ambient("/ambient", intensity=1.5)
        self.server.initial_camera.position = (1.0, -1.35, 0.95)
        self.server.initial_camera.look_at = (0.05, 0.0, 0.42)
        self._sessions: dict[int, Session] = {}
        self._lock = threading.Lock()
        self.errors: list[str] = []
        self.server.on_client_connect(self._connect)
        self.server.on_client_disconnect(self._disconnect)

    def _connect(self, client: Any) -> None:
        try:
            session = Session(client, self.context)
        except Exception as exc:  # a session that cannot start must not take the server down
            self.errors.append(f"{type(exc).__name__}: {exc}")
            raise
        with self._lock:
            self._sessions[client.client_id] = session

    def _disconnect(self, client: Any) -> None:
        with self._lock:
            session = self._sessions.pop(client.client_id, None)
        if session is not None:
            session.close()

    @property
    def port(self) -> int:
        """The bound TCP port."""
        return int(self.server.get_port())

    @property
    def url(self) -> str:
        """The address to open in a browser."""
        return f"http://{self.context.settings.host}:{self.port}"

    @property
    def sessions(self) -> dict[int, Session]:
        """A copy of client id -> session."""
        with self._lock:
            return dict(self._sessions)

    def wait_for_sessions(self, count: int, *, timeout: float = 30.0) -> list[Session]:
        """Wait until at least `count` tabs have a session; return them (oldest first)."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            sessions = self.sessions
            if len(sessions) >= count:
                return [sessions[k] for k in sorted(sessions)]
            time.sleep(0.05)
        raise TimeoutError(f"{count} session(s) expected, {len(self.sessions)} connected; "
                           f"errors: {self.errors}")

    def stop(self) -> None:
        """Close the sessions and stop the server (frees the port)."""
        for session in self.sessions.values():
            session.close()
        self.server.stop()


def start_app(scene: Scene | str | Path, *, settings: ServerSettings) -> WebApp:
    """Start the server on ``settings.host:settings.port`` (0: a free port) and return it.

    Args:
        scene: a :class:`Scene`, a scene file or a built-in scene name.
        settings: server settings.

    Raises:
        SceneError: the scene cannot be loaded.
    """
    loaded = scene if isinstance(scene, Scene) else load_scene_reference(str(scene))
    return WebApp(loaded, settings=settings)


def run_app(scene_path: str | Path, *, settings: ServerSettings,
            out: TextIO | None = None) -> None:
    """Serve the app until interrupted (Ctrl-C), printing the URL first.

    Args:
        scene_path: scene file or built-in scene name the tabs start from.
        settings: server settings (127.0.0.1 by default).
        out: where the URL line goes (stderr by default).
    """
    app = start_app(scene_path, settings=settings)
    stream = out or sys.stderr
    print(f"stancelab web: {app.context.scene.name} at {app.url} (Ctrl-C stops)",  # noqa: T201
          file=stream, flush=True)
    try:
        while True:
            time.sleep(0.5)
    except KeyboardInterrupt:
        pass
    finally:
        app.stop()
