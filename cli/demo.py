"""`make demo`: evaluate every built-in scene and print one summary table.

Each scene is checked at its CoM with the slice method (thesis 3.52-3.56) and the (3.51)
wrench test; the table shows the verdict and whether it is the scene's expected one, the CoM's
signed distance to the polygon edge [m], the (3.51) wrench margin to the nearest facet of
P(A, b) [N], the force robustness [N], the support polygon's area [m^2], the number of facets of
P(A, b) and the time [s]. A scene that fails is reported in its row; the others still run. Exit
status 0 when every verdict is as expected, 1 otherwise.
"""

from __future__ import annotations

import math
import time
from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table
from rich.text import Text

from cli.console import print_note, stdout_console
from cli.exit_codes import ExitCode
from cli.figures.polygon_figure import save_polygon_figure
from feasibility.exceptions import StancelabError
from scenes import list_library, load_scene
from scenes.evaluation import SceneEvaluation, evaluate_scene

__all__ = ["demo", "main"]

_CAPTION = (
    "ok: verdict as expected; margin: CoM to support polygon edge [m]; wrench: (3.51) margin "
    "to the nearest facet of P(A, b) [N]; robust: force robustness [N]; area [m^2]; facets of "
    "P(A, b); time [s]"
)


def _signed(value: float | None, decimals: int) -> str:
    if value is None:
        return "-"
    if not math.isfinite(value):
        return "-inf" if value < 0 else "inf"
    return f"{round(value, decimals) + 0.0:+.{decimals}f}"


def _row(evaluation: SceneEvaluation, seconds: float) -> list[str | Text]:
    scene = evaluation.scene
    verdict = evaluation.verdict.value
    ok = scene.expect is None or scene.expect == verdict
    margin = evaluation.com_margin.distance if evaluation.com_margin is not None else None
    wrench = evaluation.com_check.margin if evaluation.com_check is not None else None
    robust = evaluation.robustness
    return [
        scene.name,
        Text(verdict, style="green" if ok else "bold red"),
        "-" if scene.expect is None else ("yes" if ok else "NO"),
        _signed(margin, 3),
        _signed(wrench, 0),
        "-" if robust is None else f"{round(robust) + 0:.0f}",
        f"{evaluation.polygon.area:.4f}",
        str(evaluation.wrench_set.h.A.shape[0]),
        f"{seconds:.2f}",
    ]


def demo(
    *,
    figures: Annotated[
        Path | None, typer.Option("--figures", help="Also write one top-view SVG per scene here.")
    ] = None,
) -> None:
    """Evaluate the whole built-in scene library and print a summary table."""
    table = Table(title="Stancelab: the built-in scene library", box=None, padding=(0, 1),
                  pad_edge=False, collapse_padding=True,
                  caption=_CAPTION, caption_justify="left")
    table.add_column("scene", no_wrap=True, min_width=21)
    table.add_column("verdict", no_wrap=True, min_width=10)
    for header in ("ok", "margin", "wrench", "robust", "area", "facets", "time"):
        table.add_column(header, justify="right", no_wrap=True)
    if figures is not None:
        figures.mkdir(parents=True, exist_ok=True)
    all_ok = True
    for entry in list_library():
        start = time.perf_counter()
        try:
            evaluation = evaluate_scene(load_scene(entry.file))
        except StancelabError as exc:
            all_ok = False
            table.add_row(entry.name, Text("error", style="bold red"), "NO",
                          Text(str(exc), style="red"), "", "", "", "", "")
            continue
        seconds = time.perf_counter() - start
        all_ok &= entry.expect is None or entry.expect == evaluation.verdict.value
        table.add_row(*_row(evaluation, seconds))
        if figures is not None:
            save_polygon_figure(evaluation, figures / f"{entry.file.stem}.svg")
    stdout_console().print(table)
    if figures is not None:
        print_note(f"wrote the figures to {figures}")
    summary = "every verdict as expected" if all_ok else "some verdicts NOT as expected"
    stdout_console().print(Text(summary, style="bold green" if all_ok else "bold red"))
    raise typer.Exit(int(ExitCode.OK if all_ok else ExitCode.NEGATIVE))


def main() -> None:
    """Entry point of ``python -m cli.demo``."""
    typer.run(demo)


if __name__ == "__main__":
    main()
