"""`stancelab convert FILE.ine|FILE.ext`: H <-> V conversion by our double description.

A drop-in for cddlib's ``scdd``: reads cddlib text, writes cddlib text (``real`` numbers), with no
GPL or native dependency. Nothing is written over the input; an existing ``-o`` needs --force.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from cli.canonical_form import canonical_layout
from cli.console import print_note
from cli.exceptions import CliInputError
from cli.exit_codes import ExitCode
from cli.json_output import emit_text
from cli.output_files import check_output_path, write_text_output
from feasibility.exceptions import InvalidInputError, PolyhedronError
from feasibility.polyhedra import HPolyhedron, VPolyhedron, format_cdd, h_to_v, parse_cdd, v_to_h
from feasibility.polyhedra.upper_bound import max_generators
from scenes.input_limits import read_text_file

MAX_OUTPUT_ROWS = 10**9
"""Largest upper bound on the output's rows that convert attempts (the 8-cross polytope of
cddlib's examples: 1.7e8; the 200-cube: 8.3e81)."""


MAX_INPUT_BYTES = 100 * 1024 * 1024
"""Largest cddlib file read [bytes]."""


def _read(path: Path) -> str:
    try:
        return read_text_file(path, max_bytes=MAX_INPUT_BYTES, what="cddlib file")
    except InvalidInputError as exc:
        raise CliInputError(str(path), str(exc)) from None


def _check_output_bound(file: Path, source: HPolyhedron | VPolyhedron) -> None:
    """Refuse a conversion whose output may exceed :data:`MAX_OUTPUT_ROWS` rows (McMullen)."""
    if isinstance(source, HPolyhedron):
        rows, what = source.A.shape[0] + 2 * source.A_eq.shape[0], "inequalities"
    else:
        rows = source.vertices.shape[0] + source.rays.shape[0] + 2 * source.lines.shape[0]
        what = "generators"
    bound = max_generators(rows, source.dim)
    if bound > MAX_OUTPUT_ROWS:
        raise CliInputError(str(file), f"the output may have up to {bound:.3g} rows (upper "
                            f"bound theorem for {rows} {what} in dimension {source.dim}); "
                            f"convert refuses inputs whose bound exceeds {MAX_OUTPUT_ROWS:.0e}")


def convert(
    file: Annotated[Path, typer.Argument(help="cddlib .ine (H) or .ext (V) file.")],
    *,
    output: Annotated[
        Path | None, typer.Option("--output", "-o", help="Write here instead of stdout.")
    ] = None,
    canonical: Annotated[
        bool,
        typer.Option("--canonical", help="Minimal rows in a fixed order (equal sets print "
                     "equal text), instead of cddlib's layout."),
    ] = False,
    force: Annotated[
        bool, typer.Option("--force", help="Overwrite an existing output file.")
    ] = False,
) -> None:
    """Convert an H-representation to a V-representation or back (cddlib format).

    Exit status: 0 converted, 1 the polyhedron is empty, 2 bad input.
    """
    if output is not None:
        check_output_path(output, force=force, inputs=(file,))
    try:
        data = parse_cdd(_read(file))
    except PolyhedronError as exc:
        raise CliInputError(str(file), str(exc)) from exc
    source = data.polyhedron
    _check_output_bound(file, source)
    result: HPolyhedron | VPolyhedron
    try:
        if isinstance(source, HPolyhedron):
            result = h_to_v(source)
            empty = result.is_empty
            kind = "V-representation"
        else:
            result = v_to_h(source, cdd_convention=not canonical)
            empty = source.is_empty
            kind = "H-representation"
    except PolyhedronError as exc:
        raise CliInputError(str(file), f"cannot be converted: {exc}") from exc
    if canonical:
        result = canonical_layout(result)
    comment = f"{kind} of {file.name}, computed by stancelab convert (double description)"
    text = format_cdd(result, comments=(comment,),
                      vertex_free_cone=data.vertex_free_cone and not canonical)
    if output is None:
        emit_text(text)
    else:
        write_text_output(output, text)
        print_note(f"wrote {output}")
    if empty:
        raise typer.Exit(int(ExitCode.NEGATIVE))
