"""`stancelab web [SCENE]`: plan a stance interactively in the browser (a Viser server).

cli/ and web/ are sibling top layers and neither imports the other (tests/test_layering.py), so
this command checks the scene and the options here (a bad one is one line and exit 2, before
any server) and then runs the app as a child process, `python -m web`, which also keeps Viser
out of every other command's start-up. The child dies with this process: on SIGTERM, Ctrl-C or
when this process is killed outright.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path
from typing import Annotated, Any

import typer

from cli.exceptions import CliInputError

_GRAPHICS = ("auto", "light", "full")


def _check(port: int, save_dir: str | None, graphics: str) -> None:
    if not 0 <= port <= 65535:
        raise CliInputError("--port", f"must be in [0, 65535] (0: any free port), got {port}")
    if save_dir is not None and not Path(save_dir).expanduser().is_dir():
        raise CliInputError(f"--save-dir {save_dir}", "not an existing folder")
    if graphics not in _GRAPHICS:
        raise CliInputError("--graphics", f"must be one of auto, light, full, got {graphics!r}")


def web(
    scene: Annotated[
        str, typer.Argument(help="Scene file (.yaml, .json) or built-in scene name.")
    ] = "flat_double_support",
    *,
    port: Annotated[int, typer.Option(
        "--port", help="TCP port; a busy port is an error (0: any free port).")] = 8080,
    host: Annotated[
        str, typer.Option("--host", help="Interface to bind (127.0.0.1: this machine only).")
    ] = "127.0.0.1",
    save_dir: Annotated[str | None, typer.Option(
        "--save-dir", help="The one folder Load and Save as use (default: the scene's "
                           "folder, or the working directory for a built-in scene).")] = None,
    graphics: Annotated[str, typer.Option(
        "--graphics", help="auto (light unless the browser draws fast), light (no shadows, "
                           "no environment map) or full.")] = "auto",
    robustness: Annotated[
        bool, typer.Option("--robustness/--no-robustness", help="Show the force robustness.")
    ] = True,
    robot: Annotated[
        bool, typer.Option("--robot/--no-robot", help="Draw the robot's meshes.")
    ] = True,
) -> None:
    """Open the interactive stance editor: drag contacts, watch the polygon, validate.

    Prints the URL (with this launch's secret token) and the save folder on stderr and serves
    until Ctrl-C.
    """
    _check(port, save_dir, graphics)
    # the child loads the scene before it binds a port: a bad scene is its one stderr line and
    # exit 2 (the same line `check` prints), and this process never imports numpy
    command = [sys.executable, "-m", "web", scene, "--port", str(port), "--host", host,
               "--graphics", graphics, "--parent", str(os.getpid())]
    command += [] if save_dir is None else ["--save-dir", save_dir]
    command += [] if robustness else ["--no-robustness"]
    command += [] if robot else ["--no-robot"]
    raise typer.Exit(_serve(command))


def _serve(command: list[str]) -> int:
    """Run the child; SIGTERM here is passed on, and the child is always waited for."""
    child = subprocess.Popen(command)  # noqa: S603 - our own interpreter and module

    def forward(signum: int, _frame: Any) -> None:
        child.send_signal(signum)

    previous = signal.signal(signal.SIGTERM, forward)
    try:
        while True:
            try:
                return child.wait()
            except KeyboardInterrupt:  # Ctrl-C reached the child too; wait for it to stop
                continue
    finally:
        signal.signal(signal.SIGTERM, previous)
        if child.poll() is None:
            child.terminate()
            child.wait(timeout=10)
