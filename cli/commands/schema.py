"""`stancelab schema`: print (or write) the JSON Schema of scene files."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer


def schema(
    *,
    output: Annotated[
        Path | None,
        typer.Option("--output", "-o", help="Write the schema to this .json file instead."),
    ] = None,
    force: Annotated[
        bool, typer.Option("--force", help="Overwrite an existing output file.")
    ] = False,
) -> None:
    """Print the JSON Schema of scene files (point your editor's YAML plugin at it)."""
    from cli.console import print_note
    from cli.json_output import emit_text
    from cli.output_files import check_output_path, write_text_output
    from scenes import scene_json_schema

    text = json.dumps(scene_json_schema(), indent=2) + "\n"
    if output is None:
        emit_text(text)
        return
    check_output_path(output, force=force, suffixes=(".json",))
    write_text_output(output, text)
    print_note(f"wrote {output}")
