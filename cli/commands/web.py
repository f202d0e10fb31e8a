"""`stancelab web [SCENE]`: plan a stance interactively in the browser (a Viser server).

cli/ and web/ are sibling top layers and neither imports the other (tests/test_layering.py), so
this command checks the scene here (a bad one is one line and exit 2, before any server) and
then runs the app as a child process, `python -m web`, which also keeps Viser out of every
other command's start-up.
"""

from __future__ import annotations

import subprocess
import sys
from typing import Annotated

import typer


def web(
    scene: Annotated[
        str, typer.Argument(help="Scene file (.yaml, .json) or built-in scene name.")
    ] = "flat_double_support",
    *,
    port: Annotated[int, typer.Option("--port", help="TCP port (0: any free port).")] = 8080,
    host: Annotated[
        str, typer.Option("--host", help="Interface to bind (127.0.0.1: this machine only).")
    ] = "127.0.0.1",
    robustness: Annotated[
        bool, typer.Option("--robustness/--no-robustness", help="Show the force robustness.")
    ] = True,
    robot: Annotated[
        bool, typer.Option("--robot/--no-robot", help="Draw the robot's meshes.")
    ] = True,
) -> None:
    """Open the interactive stance editor: drag contacts, watch the polygon, validate.

    Prints the URL on stderr and serves until Ctrl-C.
    """
    from scenes import load_scene_reference

    load_scene_reference(scene)  # raises SceneError: one stderr line, exit 2
    command = [sys.executable, "-m", "web", scene, "--port", str(port), "--host", host]
    command += [] if robustness else ["--no-robustness"]
    command += [] if robot else ["--no-robot"]
    try:
        code = subprocess.call(command)
    except KeyboardInterrupt:
        code = 0
    raise typer.Exit(code)
