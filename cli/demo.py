"""`make demo`: evaluate every built-in scene and print one summary table.

Each scene is checked at its CoM with the slice method (thesis 3.52-3.56) and the (3.51)
wrench test; the table shows the verdict and whether it is the scene's expected one, the CoM's
signed distance to the polygon edge [m], the (3.51) wrench margin to the nearest facet of
P(A, b) [N], the force robustness [N], the support polygon's area [m^2], the number of facets of
P(A, b) and the time [s]. A scene that fails is reported in its row; the others still run. Exit
status 0 when every verdict is as expected, 1 otherwise.

With ``--report DIR`` (what ``make demo`` runs) the library goes through `stancelab report`
instead (in parallel, with the top-view figures and 3D posture images, cached), the table is
built from its results, and the last line says where the report's index page is.
"""

from __future__ import annotations

import math
import os
import time
from pathlib import Path
from typing import Annotated, Any

import typer
from rich.table import Table
from rich.text import Text

from cli.console import print_note, stdout_console
from cli.exit_codes import ExitCode
from cli.figures.polygon_figure import save_polygon_figure
from feasibility.exceptions import StancelabError
from scenes import list_library, load_scene
from scenes.evaluation import SceneEvaluation, analyse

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


def _record_row(record: dict[str, Any]) -> tuple[list[str | Text], bool]:
    """(table row, verdict as expected) of one `stancelab report` record."""
    check = record.get("check")
    if check is None:
        return [record.get("scene") or record["file"], Text("error", style="bold red"), "NO",
                Text(str(record["error"]), style="red"), "", "", "", "", ""], False
    ok = check["expect"] is None or check["expect"] == check["verdict"]
    robust = check["robustness"]
    return [check["scene"], Text(check["verdict"], style="green" if ok else "bold red"),
            "-" if check["expect"] is None else ("yes" if ok else "NO"),
            _signed(check["com_margin"], 3), _signed(check["wrench_margin"], 0),
            "-" if robust is None else f"{round(robust) + 0:.0f}",
            f"{check['support_polygon']['area']:.4f}", str(check["cwc"]["facets"]),
            f"{check['timings']['total']:.2f}"], ok


def _report_rows(output: Path) -> tuple[list[list[str | Text]], bool, Path]:
    from cli.commands.report import run_with_progress
    from cli.report.batch import BatchOptions

    files = [str(entry.file) for entry in list_library()]
    options = BatchOptions(output=output, workers=max(1, os.cpu_count() or 1))
    result = run_with_progress(files, options)
    rows, all_ok = [], result.summary["failed"] == 0
    for record in result.records:
        row, ok = _record_row(record)
        rows.append(row)
        all_ok &= ok
    return rows, all_ok, result.index


def demo(
    *,
    figures: Annotated[
        Path | None, typer.Option("--figures", help="Also write one top-view SVG per scene here.")
    ] = None,
    report: Annotated[
        Path | None, typer.Option("--report", help="Run `stancelab report` on the library into "
                                  "this folder and build the table from it.")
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
    if report is not None:
        rows, all_ok, index = _report_rows(report)
        for row in rows:
            table.add_row(*row)
        _finish(table, all_ok, f"index page: {index}")
    if figures is not None:
        figures.mkdir(parents=True, exist_ok=True)
    all_ok = True
    for entry in list_library():
        start = time.perf_counter()
        try:
            evaluation = analyse(load_scene(entry.file))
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
    if figures is not None:
        print_note(f"wrote the figures to {figures}")
    _finish(table, all_ok)


def _finish(table: Table, all_ok: bool, last_line: str | None = None) -> None:  # noqa: FBT001
    stdout_console().print(table)
    summary = "every verdict as expected" if all_ok else "some verdicts NOT as expected"
    stdout_console().print(Text(summary, style="bold green" if all_ok else "bold red"))
    if last_line is not None:
        stdout_console().print(last_line, soft_wrap=True)
    raise typer.Exit(int(ExitCode.OK if all_ok else ExitCode.NEGATIVE))


def main() -> None:
    """Entry point of ``python -m cli.demo``."""
    typer.run(demo)


if __name__ == "__main__":
    main()
