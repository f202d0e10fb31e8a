"""The `stancelab web` server: one Viser server on 127.0.0.1, one :class:`Session` per tab.

:func:`start_app` returns a running :class:`WebApp` (tests and the benchmark use it and call
:meth:`WebApp.stop`); :func:`run_app` is the command: it prints the URL and serves until
interrupted.
"""

from __future__ import annotations

import asyncio
import contextlib
import errno
import io
import logging
import socket
import sys
import threading
import time
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO

from feasibility.exceptions import InvalidInputError
from scenes import load_scene_reference
from scenes.scene import Scene
from web.camera import frame_scene
from web.files import save_folder
from web.guard import POLICY_VIOLATION, ConnectionGuard, OneLineLogs, app_url, new_token
from web.robot_actions import availability
from web.robot_meshes import RobotMeshCache
from web.session import Session
from web.settings import LIGHT_DPR, ServerSettings

__all__ = ["AppContext", "WebApp", "run_app", "start_app"]


@dataclass
class AppContext:
    """What every session of one app shares (read-only except the mesh cache).

    Attributes:
        settings: the server settings.
        scene: the scene each new tab starts from.
        folder: the one folder Load and Save as use.
        token: this launch's secret (also the key of the tabs' stored edits).
        availability: whether posture and validation can run (balance/ is imported in the
            background while the first page loads).
        meshes: robot meshes, loaded once.
    """

    settings: ServerSettings
    scene: Scene
    folder: Path
    token: str
    availability: Future[dict[str, str | None]]
    meshes: RobotMeshCache = field(default_factory=RobotMeshCache)


class WebApp:
    """A running server and its sessions.

    Args:
        scene: the scene new tabs start from.
        settings: host, port and live-update options.
    """

    def __init__(self, scene: Scene, *, settings: ServerSettings) -> None:
        import viser

        self.token = new_token()
        self._startup = ThreadPoolExecutor(max_workers=1, thread_name_prefix="stancelab-start")
        self.context = AppContext(settings, scene, save_folder(scene, settings.save_dir),
                                  self.token, self._startup.submit(availability))
        if settings.exact_port and settings.port != 0:
            _check_port_free(settings.host, settings.port)
        self._quiet = OneLineLogs()
        for name in _NOISY_LOGGERS:
            logging.getLogger(name).addFilter(self._quiet)
        with contextlib.redirect_stdout(io.StringIO()):  # Viser's banner has no token
            self.server = viser.ViserServer(host=settings.host, port=settings.port,
                                            verbose=False)
        self._websock = self.server._websock_server  # noqa: SLF001 - the admission hook
        self.guard = ConnectionGuard(self.token, settings.host, self.port)
        self._websock.on_client_connect(self._admit)
        if settings.exact_port and settings.port not in (0, self.port):
            self.stop()
            raise InvalidInputError(_busy(settings.port))
        self.server.gui.configure_theme(control_width="large", dark_mode=False,
                                         show_share_button=False)
        self.light = settings.light_graphics
        if self.light:
            self.server.scene.configure_default_lights(enabled=True, cast_shadow=False)
            self.server.scene.configure_environment_map(None)
            self.server.scene.add_light_ambient("/ambient", intensity=1.5)
        position, look_at = frame_scene(scene)
        self.server.initial_camera.position = position
        self.server.initial_camera.look_at = look_at
        self._sessions: dict[int, Session] = {}
        self._lock = threading.Lock()
        self.errors: list[str] = []
        self.refused: list[str] = []
        self.server.on_client_connect(self._connect)
        self.server.on_client_disconnect(self._disconnect)

    def _refusal(self, client_id: int) -> str | None:
        connection = self._websock._live_connections.get(client_id)  # noqa: SLF001
        if connection is None or connection.request is None:
            return "no request"
        return self.guard.refusal(connection.request.path, connection.request.headers)

    async def _admit(self, conn: Any) -> None:
        """First connect callback of every socket: close a refused one before it gets data."""
        reason = self._refusal(conn.client_id)
        if reason is not None:
            connection = self._websock._live_connections.get(conn.client_id)  # noqa: SLF001
            self.refused.append(reason)
            print(f"stancelab web: refused a connection ({reason})", file=sys.stderr)  # noqa: T201
            if connection is not None:
                await connection.close(POLICY_VIOLATION, "forbidden")

    def _connect(self, client: Any) -> None:
        reason = self._refusal(client.client_id)
        if reason is not None:  # a socket that raced the admission hook at start-up
            self.refused.append(reason)
            connection = self._websock._live_connections.get(client.client_id)  # noqa: SLF001
            loop = self._websock._background_event_loop  # noqa: SLF001
            if connection is not None and loop is not None:
                asyncio.run_coroutine_threadsafe(connection.close(POLICY_VIOLATION), loop)
            return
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
        """The address to open in a browser (the page, with the per-launch token)."""
        settings = self.context.settings
        return app_url(settings.host, self.port, self.token,
                       dpr=LIGHT_DPR if self.light else None)

    @property
    def websocket_url(self) -> str:
        """The websocket address a tab connects to (with the token)."""
        return self.url.partition("?websocket=")[2].partition("&")[0]

    @property
    def origin(self) -> str:
        """The page's origin, the one the websocket accepts."""
        return self.url.partition("/?")[0]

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
        self._startup.shutdown(wait=False, cancel_futures=True)
        for name in _NOISY_LOGGERS:
            logging.getLogger(name).removeFilter(self._quiet)


def _graphics_line(choice: str, *, light: bool) -> str:
    if choice == "auto":
        return ("light graphics: no GPU device here, the browser renders in software "
                "(--graphics full to override)" if light else
                "full graphics (a GPU device is present; --graphics light if it is slow)")
    return f"{choice} graphics (--graphics)"


_NOISY_LOGGERS = ("websockets.server", "websockets", "asyncio")


def _busy(port: int) -> str:
    return (f"port {port} is in use (another stancelab web?); choose another with --port, "
            "or --port 0 for any free port")


def _check_port_free(host: str, port: int) -> None:
    """Raise InvalidInputError when `port` cannot be bound on `host` (Viser would take another)."""
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    with socket.socket(family, socket.SOCK_STREAM) as probe:
        probe.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            probe.bind((host, port))
        except OSError as exc:
            if exc.errno == errno.EADDRINUSE:
                raise InvalidInputError(_busy(port)) from exc
            raise InvalidInputError(f"cannot listen on {host}:{port}: {exc.strerror}") from exc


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
            out: TextIO | None = None, stop: threading.Event | None = None) -> None:
    """Serve the app until interrupted (Ctrl-C), printing the URL first.

    Args:
        scene_path: scene file or built-in scene name the tabs start from.
        settings: server settings (127.0.0.1 by default).
        out: where the URL line goes (stderr by default).
        stop: set it to stop serving (the command sets it on SIGTERM).
    """
    stop = stop or threading.Event()
    app = start_app(scene_path, settings=settings)
    stream = out or sys.stderr
    print(f"stancelab web: {app.context.scene.name} at {app.url} (Ctrl-C stops)\n"  # noqa: T201
          f"stancelab web: Load and Save as use {app.context.folder}\n"
          f"stancelab web: {_graphics_line(settings.graphics, light=app.light)}", file=stream,
          flush=True)
    try:
        while not stop.wait(0.5):
            pass
    except KeyboardInterrupt:
        pass
    finally:
        app.stop()
