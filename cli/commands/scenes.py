"""`stancelab scenes`: list the built-in scenes (and robots), or print one scene's YAML."""

from __future__ import annotations

from typing import Annotated

import typer


def _robot_row(robot: str) -> tuple[str, float | None, str | None]:
    """(name, summed mass [kg], None), or (name, None, install line) for a missing extra."""
    from feasibility.exceptions import InvalidInputError
    from scenes.robot_registry import read_robot_model, resolve_robot

    try:
        return robot, read_robot_model(resolve_robot(robot)).mass, None
    except InvalidInputError as exc:
        return robot, None, str(exc)


def scenes(
    name: Annotated[
        str | None,
        typer.Argument(help="A built-in scene to print as YAML (a template for your own)."),
    ] = None,
    *,
    robots: Annotated[
        bool, typer.Option("--robots", help="List the built-in robots and their masses.")
    ] = False,
    frames: Annotated[
        str | None,
        typer.Option("--frames", metavar="ROBOT",
                     help="List ROBOT's contact frames (a built-in robot with a profile, or a "
                          "profile file): soles, hands, knees, shin plates, toe-off...")
    ] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON document.")] = False,
) -> None:
    """List the built-in scenes with their descriptions and sources."""
    from rich.table import Table
    from rich.text import Text

    from cli.console import stdout_console
    from cli.json_output import emit_json, emit_text
    from scenes import list_library
    from scenes.library import library_path
    from scenes.robot_registry import robot_names

    if name is not None:
        emit_text(library_path(name).read_text(encoding="utf-8"))
        return
    if frames is not None:
        from cli.frames_table import print_frames

        print_frames(frames, as_json=as_json)
        return
    if robots:
        rows = [_robot_row(r) for r in robot_names()]
        if as_json:
            emit_json({"robots": [{"name": r, "mass": m} if missing is None else
                                  {"name": r, "mass": None, "not_installed": missing}
                                  for r, m, missing in rows]})
            return
        table = Table("robot", "mass [kg]", box=None)
        for robot, mass, missing in rows:
            table.add_row(robot, f"{mass:.2f}" if missing is None else f"- ({missing})")
        stdout_console().print(table)
        return
    entries = list_library()
    if as_json:
        emit_json({"scenes": [
            {"name": e.name, "file": e.file.name, "description": e.description,
             "source": e.source, "expect": e.expect}
            for e in entries
        ]})
        return
    table = Table("scene", "expect", "description", box=None)
    for entry in entries:
        cell = Text(entry.description) + Text("\nsource: " + entry.source, style="dim")
        table.add_row(entry.name, entry.expect or "", cell)
    stdout_console().print(table)
