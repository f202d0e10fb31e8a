"""`stancelab validate SCENE`: hold the scene's posture in MuJoCo under a balancing controller.

Settles into the posture, holds, applies the pushes, and reports pass/fall, CoM error, slip,
minimum normal forces against fmin, commanded vs simulated contact forces, torques against
limits, controller time per step and the real-time factor. Exit 0 pass, 1 fail, 2 bad input,
3 posture unreachable.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

__all__ = ["validate"]


def validate(
    scene: Annotated[str, typer.Argument(help="Scene file (.yaml, .json) or built-in scene name.")],
    *,
    duration: Annotated[float | None, typer.Option(
        "--duration", help="Simulated time [s]; default: the scene's motion.duration, else 5.")
    ] = None,
    push: Annotated[
        list[str] | None,
        typer.Option("--push", help="BODY@START:FX,FY,FZ[/DUR] force [N], or ...J for an "
                     "impulse [N·s]; repeatable. E.g. torso_link@2:0,6,0J/0.1"),
    ] = None,
    robot: Annotated[str | None, typer.Option("--robot", help="Robot name (g1, apollo, talos) or a "
                                                "YAML profile file (docs/robot-profiles.md); "
                                                "default: the scene's, else g1.")] = None,
    soft: Annotated[list[str] | None,
                    typer.Option("--soft", help="Contact on soft ground; repeatable.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
    plot: Annotated[Path | None, typer.Option("--plot", help="Write CoM/force/CoP plots "
                                                             "(.png, .svg, .pdf).")] = None,
    video: Annotated[Path | None, typer.Option("--video", help="Render an H.264 .mp4 (MuJoCo "
                                                               "on EGL, encoded by PyAV).")] = None,
    force: Annotated[bool, typer.Option("--force", help="Overwrite output files.")] = False,
    controller: Annotated[str | None, typer.Option(
        "--controller", help="mcb (6.1), mcb+ (6.3, MCB with tracking feedforward), mcb-pc "
        "(6.4, passivity control with energy tanks for moving or compliant ground), mcb-act "
        "(6.5, the CoM driven by V_P over P(A, b)), hmcb (7.2, strict task hierarchy), li-mpc "
        "(8.2 locked-inertia cQP-MPC), li-mpc-reduced (8.2.2, later steps in P(A, b)) or "
        "lipm-mpc (8.1, LIPM MPC + momentum observer, legs on position servos); default: the "
        "scene's controller.kind, else mcb; docs/controllers.md.")] = None,
    hierarchy: Annotated[str | None, typer.Option(
        "--hierarchy", help="With hmcb: com-over-int, int-over-com, confined or mcb-equivalent "
        "(thesis Table 7.2); default: the scene's controller.levels, else confined.")] = None,
    ground: Annotated[list[str] | None, typer.Option(
        "--ground", help="A platform under a contact: moving:CONTACT:AMPLITUDE:PERIOD[:CYCLES"
        "[:START]] (position servo, [m], [s]; default 2 cycles from 0.5 s) or compliant:CONTACT:"
        "STIFFNESS:DAMPING ([N/m], [N·s/m]); repeatable, added to the scene's ground:.")] = None,
    pc_tanks: Annotated[str, typer.Option(
        "--pc-tanks", metavar="TX,TY,TZ", help="mcb-pc: T_max [J] of the x, y, z group-motion "
        "tanks, starting full (thesis 3,0.2,5; 0,0,0: no tanks, rule 6.91).")] = "3,0.2,5",
    pc_margin: Annotated[str, typer.Option(
        "--pc-margin", metavar="M|none", help="mcb-pc: keep the CoM set point M [m] inside the "
        "support polygon (default 0.02); none: no protection (the thesis).")] = "0.02",
    com_step: Annotated[str | None, typer.Option(
        "--com-step", help="Step the CoM set point by DX,DY,DZ [m] at T [s] (the MPCs preview "
        "it), e.g. 0.05,0,0@1")] = None,
    state: Annotated[str, typer.Option("--state", metavar="true|estimated",
                                       help="Base state the controller reads: true (the "
                                            "simulator's, default) or estimated (contact "
                                            "kinematics and a simulated IMU, thesis 5.2).")
                     ] = "true",
    alpha_imu: Annotated[float, typer.Option("--alpha-imu", help="With --state estimated: "
                                             "trust in the IMU's tilt and rate, 0..1 (thesis "
                                             "Table 5.1: 1).")] = 1.0,
    disturbance: Annotated[list[str] | None, typer.Option(
        "--disturbance", metavar="BODY", help="Robot body whose blind force directions "
        "(thesis 7.32) to report (repeatable; default: every body in contact with nothing).")
    ] = None,
    friction_compensation: Annotated[str | None, typer.Option(
        "--friction-compensation", metavar="velocity|acceleration", help="Add the model's "
        "joint friction f to the torques: velocity, f tanh(qdot / 0.01 rad/s) (mcb, mcb+, "
        "mcb-act, mcb-pc); acceleration, f tanh(qddot / 0.5 rad/s^2) with qddot predicted from "
        "the command (mcb, mcb+, hmcb); docs/controllers.md.")] = None,
) -> None:
    """Validate a stance in simulation. Exit: 0 pass, 1 fail, 2 bad input, 3 posture unreachable.

    Exit status 3: the scene is valid but the robot cannot meet every contact with the CoM on
    target (the line says which contact is off by how much).
    """
    from balance.control.mcb_pc_setup import PcSettings
    from balance.control.mpc_setup import ComStep
    from balance.sim.pushes import Push
    from balance.validate import ValidationSettings, validate_scene
    from cli.console import print_note
    from cli.exit_codes import ExitCode
    from cli.json_output import emit_json
    from cli.output_files import check_output_path
    from scenes import load_scene_reference
    from scenes.ground_block import parse_ground

    loaded = load_scene_reference(scene)
    for output, suffixes in ((plot, (".png", ".svg", ".pdf")), (video, (".mp4",))):
        if output is not None:
            check_output_path(output, force=force, suffixes=suffixes)
    if duration is None:
        duration = loaded.motion.duration if loaded.motion is not None else 5.0
    settings = ValidationSettings(duration=duration,
                                  pushes=tuple(Push.parse(p) for p in push or ()),
                                  robot=robot, soft_contacts=tuple(soft or ()),
                                  controller=controller,
                                  hierarchy=hierarchy,
                                  com_step=ComStep.parse(com_step) if com_step else None,
                                  state=state, alpha_imu=alpha_imu,
                                  disturbance_bodies=tuple(disturbance or ()),
                                  ground=tuple(parse_ground(g) for g in ground or ()),
                                  pc=PcSettings.parse(pc_tanks, pc_margin),
                                  friction_compensation=friction_compensation)
    report = validate_scene(loaded, settings=settings)
    if plot is not None:
        from cli.figures.trajectory_plots import save_trajectory_plots
        from cli.motion_output import motion_spans

        save_trajectory_plots(report.trajectory, plot, title=f"{report.scene} ({report.robot})",
                              fall_time=report.metrics.fall_time,
                              **motion_spans(loaded, report.phases))
    if video is not None:
        from balance.sim.render import RenderUnavailable, render_video

        try:
            frames = render_video(loaded, report, video, robot=robot)
            print_note(f"video: {video} ({frames} frames)")
        except RenderUnavailable as exc:
            print_note(f"no video: {exc}")
    if as_json:
        emit_json(report.to_dict())
    else:
        _print_report(report)
    raise typer.Exit(int(ExitCode.OK if report.passed else ExitCode.NEGATIVE))


def _vec(values, digits: int) -> str:
    return "(" + ", ".join(f"{v:.{digits}f}" for v in values) + ")"


def _print_report(report) -> None:
    from cli.console import stdout_console

    console = stdout_console()
    m = report.metrics
    console.print(f"scene {report.scene} on {report.robot}: {report.outcome.value.upper()}")
    for note in report.notes:
        console.print(f"  note: {note}")
    console.print(f"  mass simulated: {report.mass_simulated:.2f} kg")
    for load in report.loads_applied:
        f, tau = load.wrench[:3], load.wrench[3:]
        console.print(f"  load {load.name}: on {load.body} at {_vec(load.point, 3)} m, "
                      f"f {_vec(f, 1)} N, tau {_vec(tau, 2)} N·m")
    console.print(f"  CoM error: max {m.com_error_max * 100:.2f} cm, "
                  f"final {m.com_error_final * 100:.2f} cm")
    console.print(f"  slip: max {m.slip_max * 1000:.1f} mm")
    for name, value in m.min_normal_force.items():
        console.print(f"  {name}: min normal force {value:.1f} N (fmin {report.fmin[name]:g} N, "
                      f"commanded min {m.min_commanded_normal_force[name]:.1f} N, "
                      f"sim-vs-commanded rms {m.force_error_rms[name]:.1f} N)")
    rank = report.support_rank
    if rank is not None:
        state = "full" if rank.full else "RANK-DEFICIENT: commanded and simulated can differ"
        console.print(f"  support Jacobian: rank {rank.rank} of {rank.rows} rows ({state})")
    for task, entry in (report.task_residuals or {}).items():
        state = "SACRIFICED" if entry["sacrificed"] else "held"
        console.print(f"  task {task} (level {entry['level']}): max |delta| "
                      f"{entry['max_force']:.2f} N, {entry['max_torque']:.3f} N·m ({state})")
    for blind in report.blind_directions:
        console.print(f"  blind to forces on {blind.body} along "
                      + ", ".join(_vec(d, 2) for d in blind.directions))
    console.print(f"  torques: max {m.torque_ratio_max * 100:.0f} % of the limit")
    console.print(f"  QP failures: {m.qp_failures}")
    b = m.breakdown_ms
    console.print(f"  controller step: median {m.controller_step_ms['median']:.3f} ms, "
                  f"p99 {m.controller_step_ms['p99']:.3f} ms (dynamics {b['dynamics']:.3f}, "
                  f"QP {b['qp']:.3f}, simulation {b['simulation']:.3f} ms)")
    console.print(f"  real-time factor: {m.real_time_factor:.2f}")
    console.print(f"  joint energy int qdot^T tau dt: {report.energy['joint_energy']:.2f} J")
    pc = report.energy.get("pc")
    if pc is not None:
        console.print("  mcb-pc tanks [J]: final " + _vec(pc["tank_levels_final"], 3) + " of "
                      + _vec(pc["tank_capacity"], 3) + "; set point offset max "
                      + _vec(pc["set_point_offset_max"], 3)
                      + f" m; guard steps {pc['guard_steps']}")
    if report.phases:
        from cli.motion_output import print_phase_rows

        print_phase_rows(console, report.phases)
