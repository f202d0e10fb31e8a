"""`stancelab report SCENES... -o DIR`: a static HTML report over many scenes.

Progress (a bar with counts and time left) and failed scenes go to stderr; the summary and the
path of ``index.html`` to stdout. Exit status: 0 every scene done; 1 at least one scene failed
or a requested validation could not run (both are in the report); 2 bad input (no scenes, an
unusable folder or executor).
"""

from __future__ import annotations

import enum
import os
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from cli.commands.check import DEFAULT_METHOD, MethodOption, polygon_method
from cli.exceptions import CliInputError, Interrupted

if TYPE_CHECKING:
    from cli.report.batch import BatchOptions, BatchResult

__all__ = ["Executor", "report", "run_with_progress", "summary_lines"]


class Executor(enum.StrEnum):
    """Where the scenes run."""

    LOCAL = "local"
    DASK = "dask"


def _default_workers() -> int:
    return max(1, os.cpu_count() or 1)


def summary_lines(result: BatchResult) -> list[str]:
    """The lines printed on stdout after a batch (counts, agreement, where the index is)."""
    s = result.summary
    noun = "scene" if s["scenes"] == 1 else "scenes"
    lines = [f"{s['scenes']} {noun}: {s['ok']} done ({s['cached']} from the cache), "
             f"{s['failed']} failed; {s['feasible']} feasible, {s['infeasible']} infeasible, "
             f"{s['uncertain']} uncertain"]
    if s["validation_errors"]:
        lines.append(f"{s['validation_errors']} validations could not run (see the report)")
    if s["compared"]:
        lines.append(f"prediction agrees with simulation: {s['agreed']} of {s['compared']} "
                     f"({100 * s['agreement_rate']:.0f} %)")
    lines.append(f"index page: {result.index}")
    return lines


def run_with_progress(scenes: list[str], options: BatchOptions) -> BatchResult:
    """Run the batch with a Rich progress bar on stderr (counts, elapsed, time left).

    Bad options fail before the bar starts; failed scenes are printed above the bar as they
    come in.

    Raises:
        CliInputError: see :func:`cli.report.batch.run_batch`.
        Interrupted: Ctrl-C (the workers are stopped first).
    """
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    from cli.console import print_note, stderr_console
    from cli.report.batch import check_output_folder, expand_arguments, run_batch
    from cli.report.executors import check_executor_options

    check_output_folder(options.output)
    expand_arguments(scenes, output=options.output)  # an input inside the folder: refused now
    check_executor_options(options.executor, workers=options.workers,
                           scheduler=options.scheduler)
    columns = (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(),
               TimeElapsedColumn(), TextColumn("left"), TimeRemainingColumn())
    finished = [0]
    with Progress(*columns, console=stderr_console(), transient=False) as progress:
        task = progress.add_task("scenes", total=None)

        def on_progress(done: int, total: int, record: dict[str, Any]) -> None:
            finished[0] = done
            progress.update(task, completed=done, total=total)
            for label, key in (("failed", "error"), ("validation failed", "validation_error")):
                if record.get(key):
                    progress.console.print(f"{label}: {record[key]}", soft_wrap=True,
                                           markup=False, highlight=False)

        try:
            result = run_batch(scenes, options, on_progress=on_progress)
        except KeyboardInterrupt:
            raise Interrupted(f"interrupted after {finished[0]} scenes; the workers are "
                              f"stopped, finished scenes are kept in {options.output}: rerun "
                              "the same command to resume") from None
    print_note(f"wrote {options.output / 'results.json'} and {options.output / 'results.csv'}")
    return result


def report(
    scenes: Annotated[list[str], typer.Argument(
        help="Scene files, folders, globs (quote them) or built-in scene names.")],
    *,
    output: Annotated[Path, typer.Option("-o", "--output", help="Report folder (created).")],
    validate: Annotated[bool, typer.Option(
        "--validate", help="Also validate each scene in MuJoCo (time plots, pass/fail, "
        "prediction versus physics).")] = False,
    duration: Annotated[float, typer.Option(
        "--duration", help="Simulated time of each validation [s].")] = 5.0,
    controller: Annotated[str | None, typer.Option(
        "--controller", help="Balancing controller of the validations: mcb, mcb+, mcb-pc, "
        "mcb-act, hmcb, li-mpc, li-mpc-reduced or lipm-mpc (docs/controllers.md); default: "
        "each scene's controller.kind, else mcb.")] = None,
    hierarchy: Annotated[str | None, typer.Option(
        "--hierarchy", help="With hmcb: com-over-int, int-over-com, confined or "
        "mcb-equivalent (thesis Table 7.2); default: each scene's controller.levels, else "
        "confined.")] = None,
    workers: Annotated[int | None, typer.Option(
        "--workers", help="Scenes run in parallel (default: the CPU count).")] = None,
    executor: Annotated[Executor, typer.Option(
        "--executor", help="local: a process pool; dask: a Dask cluster "
        "(pip install 'stancelab[cluster]').")] = Executor.LOCAL,
    scheduler: Annotated[str | None, typer.Option(
        "--scheduler", help="Dask scheduler address (default: a local cluster of --workers "
        "processes).")] = None,
    method: MethodOption = DEFAULT_METHOD,
    robustness: Annotated[bool, typer.Option(
        "--robustness/--no-robustness", help="Solve the robustness SOCP.")] = True,
    images: Annotated[bool, typer.Option(
        "--images/--no-images", help="Render the 3D posture image (MuJoCo, EGL).")] = True,
    cache: Annotated[bool, typer.Option(
        "--cache/--no-cache", help="Reuse results of unchanged scenes.")] = True,
    regions: Annotated[bool, typer.Option(
        "--regions/--no-regions", help="Add the robust (|a| <= 1 m/s^2) and torque-limited "
        "regions and their nested-regions figure.")] = False,
) -> None:
    """Analyse many scenes into a static HTML report with results.json and results.csv.

    Exit status: 0 all scenes done, 1 some scene failed, 2 bad input, 130 interrupted (rerun
    to resume).
    """
    from balance.validation_settings import MAX_DURATION  # lazily: the simulator stack is heavy
    from cli.console import stdout_console
    from cli.exit_codes import ExitCode
    from cli.report.batch import BatchOptions
    from cli.report.scene_job import JobSettings

    if not 0.0 < duration <= MAX_DURATION:
        raise CliInputError("--duration", f"must be > 0 and at most {MAX_DURATION:g} s, got "
                            f"{duration}")
    settings = JobSettings(method=polygon_method(method), robustness=robustness,
                           validate=validate, duration=duration, posture_image=images,
                           controller=controller, regions=regions, hierarchy=hierarchy)
    options = BatchOptions(output=output, settings=settings,
                           workers=_default_workers() if workers is None else workers,
                           executor=executor.value, scheduler=scheduler, use_cache=cache)
    result = run_with_progress(scenes, options)
    out = stdout_console()
    for line in summary_lines(result):
        out.print(line, soft_wrap=True)
    failures = result.summary["failed"] + result.summary["validation_errors"]
    code = ExitCode.NEGATIVE if failures else ExitCode.OK
    raise typer.Exit(int(code))
