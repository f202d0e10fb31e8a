"""`stancelab check SCENE`: is the stance feasible at its CoM, and by how much."""

from __future__ import annotations

from typing import TYPE_CHECKING, Annotated

import typer

from cli import region_options as ro
from cli.exceptions import CliInputError

if TYPE_CHECKING:
    from feasibility.support_polygon.polygon_method import PolygonMethod

DEFAULT_METHOD = "ray_shooting"
"""The default ``--method`` of check, polygon and report (docs/support-polygon.md)."""

MethodOption = Annotated[str, typer.Option(
    "--method", metavar="slice|ray_shooting|lp",
    help="Support polygon method: ray_shooting (Bretl & Lall, the default; the old name bretl "
         "is still accepted), slice (the thesis pipeline, the cross-check) or lp (the "
         "reference).")]
"""The ``--method`` option of check, polygon and report: the library's own spelling."""


def polygon_method(text: str) -> PolygonMethod:
    """Parse ``--method`` (:meth:`PolygonMethod.parse`: ``bretl`` is an alias of ray_shooting).

    Raises:
        CliInputError: no method has that name.
    """
    from feasibility.exceptions import InvalidInputError
    from feasibility.support_polygon.polygon_method import PolygonMethod

    try:
        return PolygonMethod.parse(text)
    except InvalidInputError as exc:
        raise CliInputError("--method", str(exc).removeprefix("method ")) from exc


def parse_com(text: str) -> tuple[float, float, float]:
    """Parse ``--com X,Y,Z`` [m].

    Raises:
        CliInputError: not three finite numbers.
    """
    parts = [p.strip() for p in text.replace(" ", ",").split(",") if p.strip()]
    try:
        values = tuple(float(p) for p in parts)
    except ValueError:
        values = ()
    if len(values) != 3 or not all(abs(v) < float("inf") for v in values):
        raise CliInputError("--com", f"expected three numbers X,Y,Z in metres, got {text!r}")
    return values  # type: ignore[return-value]


def check(
    scene: Annotated[str, typer.Argument(help="Scene file (.yaml, .json) or built-in scene name.")],
    *,
    com: Annotated[
        str | None,
        typer.Option("--com", help="CoM X,Y,Z [m] to evaluate instead of the scene's."),
    ] = None,
    method: MethodOption = DEFAULT_METHOD,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON document.")] = False,
    robustness: Annotated[
        bool, typer.Option("--robustness/--no-robustness", help="Solve the robustness SOCP.")
    ] = True,
    soles: Annotated[
        str, typer.Option("--soles", metavar="scene|robot",
                          help="On a scene that names a robot: evaluate the scene's rectangles "
                               "as written, or clipped to the robot's soles (what validate "
                               "simulates).")
    ] = "scene",
    acceleration: ro.AccelerationOption = None,
    accel_box: ro.AccelBoxOption = None,
    heights: ro.HeightsOption = None,
    zmp: ro.ZmpOption = False,
    torque_limits: ro.TorqueLimitsOption = False,
    torque_fraction: ro.TorqueFractionOption = 1.0,
) -> None:
    """Check a stance: contacts, wrench cone, support polygon, CoM margin, loads.

    The region options add regions beyond the static polygon (docs/regions.md); the exit
    status stays the static verdict's. Exit status: 0 feasible, 1 infeasible (or uncertain),
    2 bad input.
    """
    from balance.robots.scene_soles import Soles, analyse_on_robot
    from cli.console import stdout_console
    from cli.exit_codes import exit_code_for
    from cli.json_output import emit_json, evaluation_to_json
    from cli.region_report import compute_regions, print_regions, regions_to_json
    from cli.text_output import print_evaluation
    from scenes import load_scene_reference
    from scenes.evaluation import AnalysisOptions

    request = ro.region_request(acceleration=acceleration, accel_box=accel_box,
                                heights=heights, zmp=zmp, torque_limits=torque_limits,
                                torque_fraction=torque_fraction)
    options = AnalysisOptions(method=polygon_method(method), robustness=robustness)
    loaded = load_scene_reference(scene)
    if com is not None:
        loaded = loaded.with_com(parse_com(com))
    if soles not in tuple(Soles):
        raise CliInputError("--soles", f"must be scene or robot, got {soles!r}")
    evaluation = analyse_on_robot(loaded, options, soles=Soles(soles))
    regions = compute_regions(evaluation, request)
    verdict, motion = evaluation.verdict, _motion_check(evaluation.scene)  # soles as evaluated
    if as_json:
        emit_json({**evaluation_to_json(evaluation), **regions_to_json(regions),
                   **({"motion": motion.to_dict()} if motion is not None else {})})
    else:
        print_evaluation(stdout_console(), evaluation)
        print_regions(stdout_console(), regions)
    if motion is not None:
        from cli.motion_output import motion_exit_verdict, print_motion_check

        if not as_json:
            print_motion_check(stdout_console(), motion)
        verdict = motion_exit_verdict(motion)
    raise typer.Exit(int(exit_code_for(verdict)))


def _motion_check(scene):
    """The per-phase check of the scene's motion (thesis 6.7.3), or None without one."""
    if scene.motion is None:
        return None
    if scene.com is None:
        raise CliInputError("--com", "a scene with a motion needs a CoM to start it from")
    from scenes.motion_check import check_motion

    return check_motion(scene)
