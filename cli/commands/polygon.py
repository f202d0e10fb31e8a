"""`stancelab polygon SCENE -o FILE.svg|.png`: a top-view figure of the support polygon."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from cli import region_options as ro
from cli.commands.check import MethodOption, parse_com, polygon_method
from cli.console import print_note
from cli.exit_codes import exit_code_for
from cli.figures.polygon_figure import save_polygon_figure
from cli.output_files import check_output_path
from cli.region_report import compute_regions
from feasibility.support_polygon.polygon_method import PolygonMethod
from scenes import load_scene_reference
from scenes.evaluation import AnalysisOptions, analyse


def polygon(
    scene: Annotated[str, typer.Argument(help="Scene file (.yaml, .json) or built-in scene name.")],
    *,
    output: Annotated[
        Path, typer.Option("--output", "-o", help="Figure file, .svg or .png.")
    ],
    com: Annotated[
        str | None,
        typer.Option("--com", help="CoM X,Y,Z [m] to show instead of the scene's."),
    ] = None,
    method: MethodOption = PolygonMethod.SLICE.value,
    force: Annotated[
        bool, typer.Option("--force", help="Overwrite an existing output file.")
    ] = False,
    acceleration: ro.AccelerationOption = None,
    accel_box: ro.AccelBoxOption = None,
    heights: ro.HeightsOption = None,
    zmp: ro.ZmpOption = False,
    torque_limits: ro.TorqueLimitsOption = False,
    torque_fraction: ro.TorqueFractionOption = 1.0,
) -> None:
    """Draw contacts, support polygon, CoM and margin, seen from above.

    With region options the nested regions (robust, one acceleration, torque-limited, ZMP, and
    the sections over --heights) are outlined over the static polygon (options as for
    `check`). Exit status: 0 feasible, 1 infeasible (the figure is written either way), 2 bad
    input.
    """
    request = ro.region_request(acceleration=acceleration, accel_box=accel_box,
                                heights=heights, zmp=zmp, torque_limits=torque_limits,
                                torque_fraction=torque_fraction)
    options = AnalysisOptions(method=polygon_method(method), robustness=False)
    loaded = load_scene_reference(scene)
    inputs = [Path(loaded.file)] if Path(loaded.file).exists() else []
    check_output_path(output, force=force, inputs=inputs, suffixes=(".svg", ".png"))
    if com is not None:
        loaded = loaded.with_com(parse_com(com))
    evaluation = analyse(loaded, options)
    regions = compute_regions(evaluation, request) if request.any else None
    save_polygon_figure(evaluation, output, regions)
    print_note(f"wrote {output}")
    raise typer.Exit(int(exit_code_for(evaluation.verdict)))
